# CTest script: `testbed collide` and `testbed pairs` with plug-ins, through the real program.
#  - a plug-in that segfaults / hangs / answers garbage on case 2 of 5: exit 1, stderr names case 2
#    and prints the case, cases 3 and 4 still get result lines (the run went on), no testbed crash;
#  - a plug-in with another ABI version: exit 2 before any result line, the message says why;
#  - two implementations side by side with --stats: both columns and the "exactly one wrong" list,
#    whose count matches the per-case WRONG markers of the same run;
#  - --shrink twice gives identical files whose cases are still wrong by the oracle (judged again by
#    a separate `collide --oracle` run); --regress appends new cases only;
#  - pairs --impl plugin: equals pairs --impl robust on well-separated spheres and boxes.
# cmake -DTESTBED=... -DWORK=... -DDATA=... -DCORNER=... -DERICSON=... -DSEGFAULT=... -DHANG=...
#       -DGARBAGE=... -DWRONG_ABI=... -P plugin_cli.cmake
include(${CMAKE_CURRENT_LIST_DIR}/../cli/script_checks.cmake)

# Five point-point cases; case 2 is the bad plug-ins' trigger (a point at x = 666).
set(p "{\"type\": \"point\", \"params\": ")
file(WRITE ${WORK}/five.jsonl
  "{\"a\": ${p}[1,2,3]}, \"b\": ${p}[1,2,3]}}\n{\"a\": ${p}[1,2,3]}, \"b\": ${p}[3,2,1]}}\n"
  "{\"a\": ${p}[666,0,0]}, \"b\": ${p}[0,0,0]}}\n{\"a\": ${p}[4,4,4]}, \"b\": ${p}[4,4,4]}}\n"
  "{\"a\": ${p}[5,5,5]}, \"b\": ${p}[0,5,5]}}\n")

foreach(kind segfault hang garbage)
  if(kind STREQUAL "segfault")
    set(lib ${SEGFAULT})
    set(what "crash")
  elseif(kind STREQUAL "hang")
    set(lib ${HANG})
    set(what "hang")
  else()
    set(lib ${GARBAGE})
    set(what "garbage")
  endif()
  execute_process(COMMAND ${TESTBED} collide --cases ${WORK}/five.jsonl --impl plugin:${lib} --oracle cgal --plugin-timeout-ms 300
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc EQUAL 1)
    fail("${kind}: exit '${rc}', expected 1\n${out}${err}")
  endif()
  if(NOT err MATCHES "failed on case 2: ${what}" OR NOT err MATCHES "\\[666, 0, 0\\]")
    fail("${kind}: stderr does not name case 2, '${what}' and the case:\n${err}")
  endif()
  if(NOT out MATCHES "\n2 FAILED\\(${what}\\) oracle=separate WRONG\n3 collides oracle=collides( in-band)?\n4 separate oracle=separate\n")
    fail("${kind}: the result lines do not show the failure and the run going on:\n${out}")
  endif()
  if(NOT out MATCHES "5 cases, 1 wrong, [0-9] in band\n$")
    fail("${kind}: summary line:\n${out}")
  endif()
endforeach()

# A crash shrinks too: to a case that still crashes the plug-in, with the trigger point kept.
execute_process(COMMAND ${TESTBED} collide --cases ${WORK}/five.jsonl --impl plugin:${SEGFAULT} --oracle cgal --shrink ${WORK}/crash.jsonl
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
file(READ ${WORK}/crash.jsonl crash)
if(NOT rc EQUAL 1 OR NOT crash MATCHES "^\\{\"a\": \\{\"type\": \"point\", \"params\": \\[666, 0, 0\\][^\n]*\"answer\": \"crash\", \"source_index\": 2\\}\n$")
  fail("shrinking the crash: exit ${rc}, file:\n${crash}\n${err}")
endif()

execute_process(COMMAND ${TESTBED} collide --cases ${WORK}/five.jsonl --impl plugin:${WRONG_ABI}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 2 OR NOT err MATCHES "ABI version 999, the testbed needs 1 or 2" OR NOT out STREQUAL "")
  fail("wrong ABI: exit '${rc}' (want 2), stdout '${out}', stderr '${err}'")
endif()

# Side by side.
execute_process(COMMAND ${TESTBED} collide --generate 900 --seed 11 --out ${WORK}/gen.jsonl)
execute_process(COMMAND ${TESTBED} collide --cases ${WORK}/gen.jsonl --impl robust --impl plugin:${CORNER} --impl plugin:${ERICSON}
                        --oracle cgal --stats
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
if(NOT out MATCHES "wrong by pair type \\(cases\\) +robust +plugin:corner_sat +plugin:ericson_sat\n")
  fail("--stats: no side-by-side header:\n${out}")
endif()
string(REGEX MATCHALL "\n[0-9]+ [^\n]*WRONG: plugin:ericson_sat\n" only_ericson "${out}")
list(LENGTH only_ericson n_only)
string(REGEX MATCH "only plugin:ericson_sat: ([0-9]+)" m "${out}")
if(NOT m OR NOT CMAKE_MATCH_1 EQUAL n_only OR n_only EQUAL 0)
  fail("--stats: 'only plugin:ericson_sat: ${CMAKE_MATCH_1}', but ${n_only} lines are wrong for it alone:\n${out}")
endif()
if(NOT out MATCHES "\nrobust: 0 wrong, 0 failed, 0 unsupported\n" OR NOT rc EQUAL 1)
  fail("side by side: robust must be right, the plug-ins wrong somewhere (exit 1): exit ${rc}\n${out}")
endif()

# Shrinking: deterministic, still wrong by the oracle, regression file appends new cases only.
foreach(run 1 2)
  execute_process(COMMAND ${TESTBED} collide --cases ${DATA}/sheared_obb_legacy.jsonl --impl plugin:${CORNER} --oracle cgal
                          --shrink ${WORK}/shrunk${run}.jsonl --regress ${WORK}/regress.jsonl
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL 1)
    fail("shrink run ${run}: exit ${rc} (the input case is wrong: want 1)\n${out}${err}")
  endif()
endforeach()
file(READ ${WORK}/shrunk1.jsonl s1)
file(READ ${WORK}/shrunk2.jsonl s2)
if(NOT s1 STREQUAL s2 OR s1 STREQUAL "")
  fail("two shrink runs differ (or are empty):\n${s1}\n${s2}")
endif()
file(STRINGS ${WORK}/regress.jsonl regress_lines)
list(LENGTH regress_lines n_regress)
if(NOT n_regress EQUAL 1)
  fail("--regress twice with the same case: ${n_regress} lines, want 1")
endif()
execute_process(COMMAND ${TESTBED} collide --cases ${WORK}/shrunk1.jsonl --impl plugin:${CORNER} --impl robust --oracle cgal
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT out MATCHES "\n?0 plugin:corner_sat=[a-z]+ robust=[a-z]+ oracle=[a-z]+ WRONG: plugin:corner_sat\n")
  fail("the shrunk case is not wrong for the corner SAT alone by the oracle:\n${out}${err}")
endif()
if(s1 MATCHES "\"bvh\"")
  fail("the shrunk case still has a bvh:\n${s1}")
endif()

# pairs through the plug-in: well-separated or clearly overlapping spheres and boxes, where every
# correct test agrees with robust.
file(WRITE ${WORK}/shapes.jsonl
  "{\"type\": \"sphere\", \"params\": [0,0,0,1]}\n{\"type\": \"sphere\", \"params\": [1.5,0,0,1]}\n"
  "{\"type\": \"aabb\", \"params\": [1,-0.5,-0.5,3,0.5,0.5]}\n{\"type\": \"aabb\", \"params\": [10,10,10,11,11,11]}\n"
  "{\"type\": \"obb\", \"params\": [10.5,10.5,10.5,12,12,12]}\n{\"type\": \"point\", \"params\": [-5,-5,-5]}\n"
  "{\"type\": \"sphere\", \"params\": [-5,-5,-4.5,1]}\n{\"type\": \"point\", \"params\": [20,20,20]}\n")
execute_process(COMMAND ${TESTBED} pairs --shapes ${WORK}/shapes.jsonl --impl robust RESULT_VARIABLE rc1 OUTPUT_VARIABLE robust_out)
execute_process(COMMAND ${TESTBED} pairs --shapes ${WORK}/shapes.jsonl --impl plugin:${CORNER} RESULT_VARIABLE rc2 OUTPUT_VARIABLE plugin_out
                ERROR_VARIABLE err)
if(NOT rc1 EQUAL 0 OR NOT rc2 EQUAL 0 OR NOT robust_out STREQUAL plugin_out OR NOT robust_out MATCHES "\n5 pairs\n$")
  fail("pairs: robust (exit ${rc1}) and plug-in (exit ${rc2}) differ or miss the 5 pairs:\n${robust_out}---\n${plugin_out}${err}")
endif()
# Several implementations and the oracle, as in collide: every pair line names each answer and the
# oracle's verdict; robust and the corner SAT agree with the oracle on these shapes (exit 0), and the
# pair count is the oracle's.
execute_process(COMMAND ${TESTBED} pairs --shapes ${WORK}/shapes.jsonl --impl robust --impl corner=plugin:${CORNER} --oracle cgal
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCHALL "\n?[0-9]+ [0-9]+ robust=collides corner=collides oracle=collides( in-band)?\n" agreeing "${out}")
list(LENGTH agreeing n_agreeing)
if(NOT rc EQUAL 0 OR NOT n_agreeing EQUAL 5 OR NOT out MATCHES "\ncorner: 5 pairs, 0 wrong, 0 failed, 0 unsupported\n5 pairs\n$")
  fail("pairs with two --impl and --oracle: exit ${rc}, ${n_agreeing} agreeing lines:\n${out}${err}")
endif()
execute_process(COMMAND ${TESTBED} pairs --shapes ${WORK}/shapes.jsonl --impl plugin:${WRONG_ABI} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "ABI version 999")
  fail("pairs with a wrong ABI: exit ${rc}, ${err}")
endif()

finish("plug-in command-line")
