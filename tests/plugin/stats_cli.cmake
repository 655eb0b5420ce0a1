# CTest script: what `collide --stats-json`, --only-wrong and --json say about a plug-in whose
# behaviour is known by construction: cutoff_sat answers aabb and obb pairs only (every other pair
# type must count as unsupported, none as answered) and its bug can only say "collides" for
# separated boxes at tiny scales (false positives, no false negatives, all in tiny_scale).
# cmake -DTESTBED=... -DCUTOFF=... -DWORK=... -P stats_cli.cmake
include(${CMAKE_CURRENT_LIST_DIR}/../cli/script_checks.cmake)

execute_process(COMMAND ${TESTBED} collide --generate 2200 --seed 3 --impl plugin:${CUTOFF} --impl robust --oracle cgal
                        --json --stats-json ${WORK}/stats.json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
file(READ ${WORK}/stats.json stats)
string(JSON name GET "${stats}" impls 0 name)
if(NOT rc EQUAL 1 OR NOT name STREQUAL "plugin:cutoff_sat")
  fail("collide --stats-json: exit ${rc}, first implementation '${name}'\n${err}")
endif()
string(JSON pairs GET "${stats}" impls 0 by_pair)
string(JSON n_pairs LENGTH "${pairs}")
math(EXPR last "${n_pairs} - 1")
foreach(k RANGE ${last})
  string(JSON pair MEMBER "${pairs}" ${k})
  foreach(key cases answered unsupported false_negatives)
    string(JSON ${key} GET "${pairs}" ${pair} ${key})
  endforeach()
  if(pair MATCHES "^(aabb|obb)-(aabb|obb)$")
    if(NOT answered EQUAL cases OR NOT unsupported EQUAL 0)
      fail("${pair}: ${answered} answered, ${unsupported} unsupported of ${cases}: a box pair is answered")
    endif()
  elseif(NOT unsupported EQUAL cases OR NOT answered EQUAL 0)
    fail("${pair}: ${answered} answered, ${unsupported} unsupported of ${cases}: cutoff_sat supports boxes only")
  endif()
  if(NOT false_negatives EQUAL 0)
    fail("${pair}: ${false_negatives} false negatives (the cut-off can only make false positives)")
  endif()
endforeach()
string(JSON fp GET "${stats}" impls 0 total false_positives)
string(JSON fp_tiny GET "${stats}" impls 0 by_family tiny_scale false_positives)
if(fp EQUAL 0 OR NOT fp EQUAL fp_tiny)
  fail("false positives: ${fp} in all, ${fp_tiny} in tiny_scale (want all of them there, and some)")
endif()
# The per-case JSON lines: the false positives are the lines where the plug-in says collides, the
# oracle separate, outside the band; unsupported shows as an "outcome", not as a verdict.
string(REGEX MATCHALL "\"collides\": {\"plugin:cutoff_sat\": true, \"robust\": false}, \"oracle\": false, \"in_band\": false"
       fp_lines "${out}")
list(LENGTH fp_lines n_fp_lines)
string(FIND "${out}" "\"outcome\": {\"plugin:cutoff_sat\": \"unsupported\"}" unsupported_at)
if(NOT n_fp_lines EQUAL fp OR unsupported_at LESS 0)
  fail("--json: ${n_fp_lines} false-positive lines for ${fp} counted, or no unsupported outcome shown")
endif()

execute_process(COMMAND ${TESTBED} collide --generate 2200 --seed 3 --impl plugin:${CUTOFF} --oracle cgal --only-wrong
                RESULT_VARIABLE rc OUTPUT_VARIABLE out TIMEOUT 120)
string(REGEX MATCHALL "\n[0-9]+ collides oracle=separate WRONG" wrong_lines "\n${out}")
list(LENGTH wrong_lines n_wrong)
string(REGEX MATCH "\n2200 cases, ([0-9]+) wrong" summary "${out}")
if(NOT rc EQUAL 1 OR NOT n_wrong EQUAL fp OR NOT CMAKE_MATCH_1 EQUAL fp OR out MATCHES "\n[0-9]+ (separate|unsupported)")
  fail("--only-wrong: ${n_wrong} WRONG lines, summary '${summary}', ${fp} false positives:\n${out}")
endif()

finish("stats")
