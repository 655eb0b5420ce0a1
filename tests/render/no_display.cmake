# `testbed view` without a display: exit 2 and a message that says to run it under `xvfb-run -a`.
# cmake -DTESTBED=<testbed> -DSCENE=<scene.json> -P no_display.cmake
unset(ENV{DISPLAY})
unset(ENV{WAYLAND_DISPLAY})
execute_process(COMMAND ${TESTBED} view ${SCENE} --frames 1
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "expected exit 2 without a display, got ${rc}\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT err MATCHES "xvfb-run -a")
  message(FATAL_ERROR "the error should tell how to run without a display (xvfb-run -a); stderr: ${err}")
endif()
message(STATUS "exit 2: ${err}")
