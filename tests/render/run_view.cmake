# Runs the real `testbed view` under xvfb-run and checks what a person would: exit 0, no validation
# message ("[vulkan ...]" lines from fw::core::Context), every frame drawn, and, with resizes, the
# swapchain objects rebuilt after each one.
# cmake -DXVFB_RUN=... -DTESTBED=... -DSCENE=... -DFRAMES=N [-DMODE=M] [-DRESIZE_EVERY=K] [-DMODE_EVERY=K -DEXPECT_MODES="a b"] -P run_view.cmake
set(extra)
if(DEFINED MODE)
  list(APPEND extra --mode ${MODE})
endif()
if(DEFINED RESIZE_EVERY)
  set(extra --resize-every ${RESIZE_EVERY})
endif()
if(DEFINED MODE_EVERY)
  list(APPEND extra --mode forward --mode-every ${MODE_EVERY})
endif()
execute_process(COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset"
                        ${TESTBED} view ${SCENE} --frames ${FRAMES} --validation --width 400 --height 300 ${extra}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "stdout:\n${out}\nstderr:\n${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "testbed view exited with ${rc} (1: validation messages, 2: bad input / no display)")
endif()
if("${out}${err}" MATCHES "\\[vulkan ")
  message(FATAL_ERROR "the validation layer printed messages (above)")
endif()
if(NOT out MATCHES "testbed view: ${FRAMES} frames, swapchain objects built ([0-9]+) time")
  message(FATAL_ERROR "expected the summary line with ${FRAMES} frames")
endif()
set(builds ${CMAKE_MATCH_1})
if(DEFINED EXPECT_MODES AND NOT out MATCHES "modes shown: ${EXPECT_MODES}\n")
  message(FATAL_ERROR "expected the modes '${EXPECT_MODES}' to be shown in turn")
endif()
if(DEFINED RESIZE_EVERY)
  # 1 build at start + one per resize; the window system may deliver the last resize after the
  # final frame, so that one is not required.
  math(EXPR resizes "(${FRAMES} - 1) / ${RESIZE_EVERY}")
  math(EXPR wanted "${resizes}")
  if(builds LESS wanted)
    message(FATAL_ERROR "${resizes} resizes, but the swapchain objects were built only ${builds} time(s)")
  endif()
endif()
