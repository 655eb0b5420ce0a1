# CTest script: sharded judging is exact (docs/commands.md, "Campaigns"). The 4 shards of
# `collide --generate` concatenate to the single run's file byte for byte; the 4 shards judged
# (robust and legacy side by side, so that there are wrong cases and an "only legacy" list) and
# merged by `testbed merge-stats` give exactly the single run's --stats-json; so does
# scripts/campaign.sh over GNU parallel on the local cores, with another shard count; a shard
# judged from the file (--cases --shard) gives the same stats as the generated shard.
# cmake -DTESTBED=... -DCAMPAIGN=... -DWORK=... -P shards.cmake
include(${CMAKE_CURRENT_LIST_DIR}/../cli/script_checks.cmake)
set(run --generate 1500 --seed 5)
set(judge --impl robust --impl legacy --oracle cgal)

execute_process(COMMAND ${TESTBED} collide ${run} --out ${WORK}/single.jsonl RESULT_VARIABLE rc)
execute_process(COMMAND ${TESTBED} collide ${run} ${judge} --stats-json ${WORK}/single.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE single_out)
if(NOT rc EQUAL 1 OR NOT single_out MATCHES "\n1500 cases, [1-9][0-9]* wrong")
  fail("the single run should find legacy wrong somewhere (exit ${rc})")
endif()
set(concat "")
set(stats "")
foreach(i 1 2 3 4)
  execute_process(COMMAND ${TESTBED} collide ${run} --shard ${i}/4 --out ${WORK}/shard${i}.jsonl)
  file(READ ${WORK}/shard${i}.jsonl part)
  string(APPEND concat "${part}")
  execute_process(COMMAND ${TESTBED} collide ${run} --shard ${i}/4 ${judge} --stats-json ${WORK}/shard${i}.json
                  OUTPUT_VARIABLE out)
  list(APPEND stats ${WORK}/shard${i}.json)
endforeach()
file(READ ${WORK}/single.jsonl single_cases)
if(NOT concat STREQUAL single_cases)
  fail("the 4 generated shards do not concatenate to the single run's cases")
endif()
execute_process(COMMAND ${TESTBED} merge-stats ${stats} --out ${WORK}/merged.json RESULT_VARIABLE rc OUTPUT_VARIABLE out)
file(READ ${WORK}/single.json single)
file(READ ${WORK}/merged.json merged)
if(NOT rc EQUAL 1 OR NOT merged STREQUAL single)
  fail("4 shards merged differ from the single run (merge-stats exit ${rc}):\n${merged}\n---\n${single}")
endif()
string(REGEX MATCH "only legacy: [0-9]+ \\(cases [0-9, .]+\\)" only "${out}")
if(NOT only)
  fail("merge-stats printed no 'only legacy' list:\n${out}")
endif()

execute_process(COMMAND ${TESTBED} collide --cases ${WORK}/single.jsonl --shard 3/4 ${judge} --stats-json ${WORK}/file3.json
                OUTPUT_VARIABLE out)
file(READ ${WORK}/file3.json file3)
file(READ ${WORK}/shard3.json shard3)
if(NOT file3 STREQUAL shard3)
  fail("--cases --shard 3/4 judges differently from --generate --shard 3/4")
endif()
if(NOT out MATCHES "^750 ")  # the first case of shard 3 keeps its number in the whole run
  fail("--cases --shard 3/4 does not number its cases as in the whole run:\n${out}")
endif()

execute_process(COMMAND ${CAMPAIGN} --cases 1500 --seed 5 --shards 7 --jobs 2 --impl robust --impl legacy
                        --testbed ${TESTBED} --out ${WORK}/campaign
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
file(READ ${WORK}/campaign/merged.json campaign)
if(NOT rc EQUAL 1 OR NOT campaign STREQUAL single)
  fail("scripts/campaign.sh (7 shards, GNU parallel) differs from the single run (exit ${rc}):\n${out}${err}")
endif()
execute_process(COMMAND ${CAMPAIGN} --cases 10 --shards nine RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--shards expects a whole number")
  fail("campaign.sh with a bad --shards: exit ${rc}\n${err}")
endif()

finish("shard")
