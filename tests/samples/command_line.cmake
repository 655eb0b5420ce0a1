# The command line every sample shares (docs/samples.md "Flags"; exit 0 ok, 1 validation messages,
# 2 bad input), and `testbed samples`:
#   - --help exits 0 and lists every flag and the sample's keys;
#   - an unknown flag, a value out of range, --out without --offscreen, --json without --benchmark,
#     a missing --input file exit 2 naming the flag; a bad input script exits 2 naming FILE:LINE: /field;
#   - without a display (and without --offscreen) exit 2 naming xvfb-run;
#   - --benchmark --json writes a report with the device, fps and per-pass times;
#   - `testbed samples` lists every sample with its command.
# cmake -DSAMPLE=<program> -DTESTBED=<testbed> -DWORK=<scratch dir> -P command_line.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(failures 0)

function(run program expected_rc needle)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY ${program} ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  string(JOIN " " command ${ARGN})
  string(FIND "${out}${err}" "${needle}" pos)
  if(NOT rc STREQUAL "${expected_rc}" OR pos LESS 0)
    message(SEND_ERROR "${program} ${command}: exit '${rc}' (expected ${expected_rc}), output must contain '${needle}':\n${out}${err}")
    math(EXPR failures "${failures} + 1")
  endif()
  set(failures ${failures} PARENT_SCOPE)
  set(last_out "${out}" PARENT_SCOPE)
endfunction()

get_filename_component(name ${SAMPLE} NAME)
run(${SAMPLE} 0 "keys:" --help)
foreach(flag --offscreen --frames --out --input --mode --scene --width --height --device --validation --benchmark --json)
  string(FIND "${last_out}" "${flag}" pos)
  if(pos LESS 0)
    message(SEND_ERROR "${name} --help does not list ${flag}")
    math(EXPR failures "${failures} + 1")
  endif()
endforeach()
run(${SAMPLE} 2 "--no-such-flag" --no-such-flag)
run(${SAMPLE} 2 "--frames" --offscreen --frames 0)
run(${SAMPLE} 2 "--mode" --offscreen --mode sideways)
run(${SAMPLE} 2 "--out" --out ${WORK}/x.png)
run(${SAMPLE} 2 "--json" --offscreen --json ${WORK}/x.json)
run(${SAMPLE} 2 "--input" --offscreen --input ${WORK}/missing.jsonl)
file(WRITE ${WORK}/bad.jsonl "{\"frame\": 1, \"key\": \"W\", \"action\": \"press\"}\n{\"frame\": 2, \"key\": \"W\", \"action\": \"hold\"}\n")
run(${SAMPLE} 2 "${WORK}/bad.jsonl:2: /action: expected press|release|tap, got \"hold\"" --offscreen --input ${WORK}/bad.jsonl)
run(${SAMPLE} 2 "xvfb-run -a" --frames 1)
if(EXISTS ${WORK}/x.png OR EXISTS ${WORK}/x.json)
  message(SEND_ERROR "${name} wrote a file although its command line was rejected")
  math(EXPR failures "${failures} + 1")
endif()
run(${SAMPLE} 0 "fps (median)" --offscreen --benchmark --frames 4 --width 64 --height 36 --json ${WORK}/bench.json)
file(READ ${WORK}/bench.json report)
foreach(key "\"device\"" "\"fps\"" "\"cpu_frame_ms\"" "\"passes\"" "\"p99\"")
  string(FIND "${report}" "${key}" pos)
  if(pos LESS 0)
    message(SEND_ERROR "${name} --benchmark --json: the report lacks ${key}:\n${report}")
    math(EXPR failures "${failures} + 1")
  endif()
endforeach()
run(${TESTBED} 0 "${name}\n  teaches:" samples)
run(${TESTBED} 2 "--no-such-flag" samples --no-such-flag)
if(failures GREATER 0)
  message(FATAL_ERROR "${failures} command-line check(s) failed")
endif()
