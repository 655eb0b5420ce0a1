# scripts/check-render-all.sh from another folder: a scene path relative to the caller's folder is
# found (exit 0 within tolerance), and bad input exits 2: a scene that does not exist, an option
# without its value, a mode check-render refuses.
# cmake -DTESTBED=<testbed> -DSOURCE=<source dir> -DWORK=<scratch dir> -P check_render_all_script.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/caller)
file(COPY_FILE ${SOURCE}/scenes/shapes.json ${WORK}/caller/local.json)
file(COPY ${SOURCE}/scenes/assets DESTINATION ${WORK}/caller)
set(script ${SOURCE}/scripts/check-render-all.sh)
set(failures 0)
# run(<expected exit> <needle> args...): the script from ${WORK}/caller.
function(run expected needle)
  execute_process(COMMAND bash ${script} --testbed ${TESTBED} --width 40 --height 30 ${ARGN}
                  WORKING_DIRECTORY ${WORK}/caller RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  TIMEOUT 300)
  string(JOIN " " command ${ARGN})
  string(FIND "${out}${err}" "${needle}" at)
  if(NOT rc STREQUAL "${expected}" OR at LESS 0)
    message(SEND_ERROR "check-render-all.sh ${command}: exit '${rc}' (expected ${expected}), "
                       "wanted \"${needle}\" in\n${out}${err}")
    math(EXPR failures "${failures} + 1")
  endif()
  set(failures ${failures} PARENT_SCOPE)
endfunction()
run(0 "1 of 1 checks within tolerance" --modes forward --views composite local.json)
run(2 "no scene file 'missing.json'" --modes forward --views composite missing.json)
run(2 "--modes needs a value" local.json --modes)
run(2 "checks refused as bad input" --modes no-such-mode --views composite local.json)
if(failures GREATER 0)
  message(FATAL_ERROR "${failures} failures")
endif()
