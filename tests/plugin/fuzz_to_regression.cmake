# CTest script: from a fuzz finding to a regression line, as a user goes (README, "Fuzzing a
# plug-in"), with cutoff_sat (a box SAT whose bug shows only at tiny scales) under test:
#  - the SAT replay driver's --random inputs find it and write each finding as a case line that
#    carries its "scale"; the same seed gives the same findings, another seed other ones;
#  - that line is WRONG for the plug-in in `testbed collide` (judged by the fuzzer's rule: answered
#    at 2^k, judged at unit scale), right for robust, and right for the plug-in without its scale;
#  - --shrink gives a smaller case (fewer digits; a shrinker that returns its input fails here) that
#    a separate collide run still finds wrong; --regress appends it, and that file stays wrong;
#  - before/after: --impl NAME= aliases put the buggy and the fixed build side by side, and
#    --check-regressions holds for the buggy build and fails for the fixed one.
# cmake -DREPLAY=... -DTESTBED=... -DCUTOFF=... -DFIXED=... -DWORK=... -P fuzz_to_regression.cmake
include(${CMAKE_CURRENT_LIST_DIR}/../cli/script_checks.cmake)

foreach(run a b)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env TESTBED_FUZZ_PLUGIN=${CUTOFF} ${REPLAY} --random 1500 --seed 1
                          --keep-going --findings ${WORK}/findings_${run}.jsonl
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc EQUAL 1 OR NOT out MATCHES "replayed 1500 of 1500 inputs, ([0-9]+) findings" OR CMAKE_MATCH_1 EQUAL 0)
    fail("the replay did not find the cut-off bug (exit ${rc}, want 1):\n${out}${err}")
  endif()
  set(count_${run} ${CMAKE_MATCH_1})
endforeach()
if(NOT err MATCHES "plug-in cutoff_sat 1 at scale 2\\^-[0-9]+, oracle 0 outside the band")
  fail("the finding does not name the plug-in and the scale:\n${err}")
endif()
file(READ ${WORK}/findings_a.jsonl findings_a)
file(READ ${WORK}/findings_b.jsonl findings_b)
file(STRINGS ${WORK}/findings_a.jsonl lines)
list(LENGTH lines n_lines)
if(NOT findings_a STREQUAL findings_b OR NOT n_lines EQUAL count_a)
  fail("--random 1500 --seed 1 twice: different findings, or not one case line per finding (${n_lines} lines, ${count_a} findings)")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env TESTBED_FUZZ_PLUGIN=${CUTOFF} ${REPLAY} --random 1500 --seed 2
                        --keep-going --findings ${WORK}/findings_seed2.jsonl
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET TIMEOUT 120)
file(READ ${WORK}/findings_seed2.jsonl findings_seed2)
if(findings_seed2 STREQUAL findings_a)
  fail("--random with seeds 1 and 2 found the same cases")
endif()

list(GET lines 0 finding)
if(NOT finding MATCHES "\"scale\": -[0-9]+")
  fail("the finding's case line carries no negative scale:\n${finding}")
endif()
file(WRITE ${WORK}/finding.jsonl "${finding}\n")
execute_process(COMMAND ${TESTBED} collide --cases ${WORK}/finding.jsonl --impl plugin:${CUTOFF} --impl robust --oracle cgal
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 1 OR NOT out MATCHES "^0 plugin:cutoff_sat=collides robust=separate oracle=separate WRONG: plugin:cutoff_sat\n")
  fail("the finding is not wrong for the plug-in alone in collide (exit ${rc}):\n${out}${err}")
endif()
string(REGEX REPLACE ", \"scale\": -[0-9]+" "" unscaled "${finding}")
file(WRITE ${WORK}/unscaled.jsonl "${unscaled}\n")
execute_process(COMMAND ${TESTBED} collide --cases ${WORK}/unscaled.jsonl --impl plugin:${CUTOFF} --oracle cgal
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 0)
  fail("without its scale the finding should be right for the plug-in (the bug is a tiny-scale one): exit ${rc}\n${out}${err}")
endif()

execute_process(COMMAND ${TESTBED} collide --cases ${WORK}/finding.jsonl --impl plugin:${CUTOFF} --oracle cgal
                        --shrink ${WORK}/shrunk.jsonl --regress ${WORK}/regress.jsonl
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
file(STRINGS ${WORK}/shrunk.jsonl shrunk)
list(LENGTH shrunk n_shrunk)
if(NOT rc EQUAL 1 OR NOT n_shrunk EQUAL 1)
  fail("--shrink: exit ${rc}, ${n_shrunk} shrunk lines (want 1):\n${out}${err}")
else()
  # Smaller: fewer digits in its numbers (the keys --shrink adds carry none but source_index's 0).
  string(REGEX REPLACE "[^0-9]" "" digits_before "${finding}")
  string(REGEX REPLACE ", \"impl\".*$" "" shrunk_case "${shrunk}")
  string(REGEX REPLACE "[^0-9]" "" digits_after "${shrunk_case}")
  string(LENGTH "${digits_before}" before)
  string(LENGTH "${digits_after}" after)
  if(NOT after LESS before OR NOT shrunk MATCHES "\"scale\": -[0-9]+" OR NOT shrunk MATCHES "\"family\": \"")
    fail("the shrunk case is not smaller (${after} digits, was ${before}) or lost its scale or family:\n${shrunk}")
  endif()
endif()
foreach(file shrunk regress)
  execute_process(COMMAND ${TESTBED} collide --cases ${WORK}/${file}.jsonl --impl plugin:${CUTOFF} --oracle cgal
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc EQUAL 1 OR NOT out MATCHES "^0 collides oracle=separate WRONG\n")
    fail("${file}.jsonl is no longer wrong for the plug-in (exit ${rc}):\n${out}${err}")
  endif()
endforeach()

# Before/after: the buggy and the fixed build side by side under aliases (the same plug-in name
# without them is exit 2), and --check-regressions replays the regression file through whichever
# build is given: it holds for the buggy one and no longer for the fixed one.
execute_process(COMMAND ${TESTBED} collide --cases ${WORK}/finding.jsonl --impl buggy=plugin:${CUTOFF}
                        --impl fixed=plugin:${FIXED} --oracle cgal
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 1 OR NOT out MATCHES "^0 buggy=collides fixed=separate oracle=separate WRONG: buggy\n")
  fail("the two builds side by side under aliases (exit ${rc}):\n${out}${err}")
endif()
execute_process(COMMAND ${TESTBED} collide --cases ${WORK}/finding.jsonl --impl plugin:${CUTOFF} --impl plugin:${FIXED}
                        --oracle cgal
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 2 OR NOT err MATCHES "given twice \\(tell them apart with --impl NAME=")
  fail("two builds of one plug-in without aliases: exit ${rc} (want 2 and the hint)\n${err}")
endif()
foreach(build CUTOFF FIXED)
  execute_process(COMMAND ${TESTBED} collide --cases ${WORK}/regress.jsonl --impl plugin:${${build}} --impl robust
                          --oracle cgal --check-regressions
                  RESULT_VARIABLE rc_${build} OUTPUT_VARIABLE out_${build} ERROR_VARIABLE err_${build} TIMEOUT 60)
endforeach()
if(NOT rc_CUTOFF EQUAL 0 OR NOT out_CUTOFF MATCHES "regressions: 2 expectations, 2 hold, 0 do not")
  fail("--check-regressions with the buggy build: exit ${rc_CUTOFF}\n${out_CUTOFF}${err_CUTOFF}")
endif()
if(NOT rc_FIXED EQUAL 1 OR NOT err_FIXED MATCHES "plugin:cutoff_sat is no longer wrong on it")
  fail("--check-regressions with the fixed build: exit ${rc_FIXED} (want 1)\n${out_FIXED}${err_FIXED}")
endif()

finish("fuzz-to-regression")
