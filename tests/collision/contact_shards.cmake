# CTest script: a contacts run shards and merges exactly (docs/commands.md, "Campaigns"). The 3
# shards of `collide --generate --contacts --oracle cgal`, their --stats-json files merged by
# `testbed merge-stats`, give byte for byte the single run's file (counts add up, the largest
# errors are kept); so does scripts/campaign.sh --contacts with another shard count. Verdict and
# contact files do not mix, and a broken contact file is refused by its JSON path.
# cmake -DTESTBED=... -DCAMPAIGN=... -DWORK=... -P contact_shards.cmake
include(${CMAKE_CURRENT_LIST_DIR}/../cli/script_checks.cmake)
set(run --generate 300 --seed 9 --contacts --oracle cgal)

execute_process(COMMAND ${TESTBED} collide ${run} --only-wrong --stats-json ${WORK}/single.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "300 cases, 0 wrong")
  fail("the single contacts run (exit ${rc}):\n${out}")
endif()
file(READ ${WORK}/single.json single)
if(NOT single MATCHES "\"kind\": \"contacts\"" OR NOT single MATCHES "\"by_family\"")
  fail("the contacts --stats-json file has no kind or families:\n${single}")
endif()
set(stats "")
foreach(i 1 2 3)
  execute_process(COMMAND ${TESTBED} collide ${run} --shard ${i}/3 --only-wrong --stats-json ${WORK}/shard${i}.json)
  list(APPEND stats ${WORK}/shard${i}.json)
endforeach()
execute_process(COMMAND ${TESTBED} merge-stats ${stats} --out ${WORK}/merged.json RESULT_VARIABLE rc OUTPUT_VARIABLE out)
file(READ ${WORK}/merged.json merged)
if(NOT rc EQUAL 0 OR NOT merged STREQUAL single OR NOT out MATCHES "depth err/delta.*\n300 cases, 0 wrong, [0-9]+ in band")
  fail("3 contact shards merged differ from the single run (exit ${rc}):\n${out}\n${merged}\n---\n${single}")
endif()

execute_process(COMMAND ${CAMPAIGN} --contacts --cases 300 --seed 9 --shards 4 --jobs 2 --testbed ${TESTBED}
                        --out ${WORK}/campaign
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
file(READ ${WORK}/campaign/merged.json campaign)
if(NOT rc EQUAL 0 OR NOT campaign STREQUAL single)
  fail("scripts/campaign.sh --contacts (4 shards) differs from the single run (exit ${rc}):\n${out}${err}")
endif()

execute_process(COMMAND ${TESTBED} collide --generate 20 --seed 9 --oracle cgal --stats-json ${WORK}/verdicts.json)
execute_process(COMMAND ${TESTBED} merge-stats ${WORK}/shard1.json ${WORK}/verdicts.json
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "verdicts.json: /kind: expected \"contacts\"")
  fail("merge-stats of a contact and a verdict file: exit ${rc}\n${err}")
endif()
execute_process(COMMAND ${TESTBED} merge-stats ${WORK}/verdicts.json ${WORK}/shard1.json
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "shard1.json: /kind: a contacts run's stats")
  fail("merge-stats of a verdict and a contact file: exit ${rc}\n${err}")
endif()
string(REGEX REPLACE "\"separation_error\": [0-9.e+-]+" "\"separation_error\": -1" broken "${single}")
file(WRITE ${WORK}/broken.json "${broken}")
execute_process(COMMAND ${TESTBED} merge-stats ${WORK}/broken.json RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "broken.json: /by_pair/[a-z-]+/separation_error: expected an error in band units")
  fail("merge-stats of a contact file with a negative error: exit ${rc}\n${err}")
endif()

finish("contact shard")
