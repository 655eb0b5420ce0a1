# The real `testbed reference` and `testbed check-render` (exit codes 0 / 1 / 2, the PNGs they
# write). Called with -DTESTBED=<binary> -DSOURCE=<source dir> -DWORK=<scratch folder>.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(scene ${SOURCE}/scenes/shapes.json)

function(run expected_rc)
  execute_process(COMMAND ${TESTBED} ${ARGN} WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  if(NOT rc STREQUAL "${expected_rc}")
    message(FATAL_ERROR "testbed ${ARGN}: exit '${rc}', expected ${expected_rc}\n${out}${err}")
  endif()
  if("${out}${err}" MATCHES "\\[vulkan")
    message(FATAL_ERROR "testbed ${ARGN}: validation messages\n${out}${err}")
  endif()
  set(last_output "${out}${err}" PARENT_SCOPE)
endfunction()

function(expect_files)
  foreach(f IN LISTS ARGN)
    if(NOT EXISTS ${WORK}/${f})
      message(FATAL_ERROR "expected ${WORK}/${f} to be written")
    endif()
  endforeach()
endfunction()

# reference: every view, the specular one included.
foreach(view composite albedo normal position depth specular)
  run(0 reference ${scene} --out ${view}.png --view ${view} --width 64 --height 48)
  expect_files(${view}.png)
endforeach()
run(2 reference ${scene} --out bad.png --view shiny)
run(2 reference ${WORK}/missing.json --out bad.png)

# check-render within the tolerance of docs/rendering.md, with --keep: the metrics and the three PNGs.
run(0 check-render ${scene} --width 96 --height 64 --keep kept)
foreach(word "pixels compared" "coverage mismatches" "within 2 steps" "largest difference" "PSNR")
  if(NOT last_output MATCHES "${word}")
    message(FATAL_ERROR "check-render did not print '${word}':\n${last_output}")
  endif()
endforeach()
expect_files(kept/shapes-forward-composite-result.png kept/shapes-forward-composite-reference.png
             kept/shapes-forward-composite-diff.png)
# Over a tolerance of 0 steps (lavapipe's float shading is never bit-identical to double): exit 1,
# and the PNGs are written into ./check-render without --keep.
run(1 check-render ${scene} --width 96 --height 64 --steps 0 --min-within 100)
expect_files(check-render/shapes-forward-composite-result.png check-render/shapes-forward-composite-diff.png)
# Bad input: exit 2.
run(2 check-render ${WORK}/missing.json)
run(2 check-render ${scene} --view shiny --width 32 --height 32)
# The deferred mode and the specular view, on the device it names.
run(0 check-render ${scene} --mode deferred --view specular --width 64 --height 48)
if(NOT last_output MATCHES "device: ")
  message(FATAL_ERROR "check-render did not print the device name:\n${last_output}")
endif()
run(0 check-render ${scene} --mode deferred-subpass --width 32 --height 32)  # every mode of docs/render-modes.md is built
run(2 check-render ${scene} --mode deferred-sideways)
run(2 check-render ${scene} --width 0)
message(STATUS "reference / check-render: every exit code and file as expected")
