# tests/core: Context on lavapipe, offscreen render + readback, window swapchain under Xvfb.
# Every test runs with TESTBED_VALIDATION=1 and ends asserting zero validation messages.
add_executable(core_tests context_test.cpp offscreen_test.cpp)
target_link_libraries(core_tests PRIVATE fw_core GTest::gtest_main testbed_warnings)
gtest_discover_tests(core_tests PROPERTIES ENVIRONMENT "TESTBED_VALIDATION=1" LABELS core TIMEOUT 120)

# The window test needs an X server: xvfb-run starts a private one for the whole executable.
add_executable(core_window_tests window_test.cpp)
target_link_libraries(core_window_tests PRIVATE fw_core GTest::gtest_main testbed_warnings)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME CoreWindow.XvfbSwapchain
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:core_window_tests>)
  set_tests_properties(CoreWindow.XvfbSwapchain PROPERTIES ENVIRONMENT "TESTBED_VALIDATION=1" TIMEOUT 120
                       LABELS "core;vulkan;window")
else()
  message(STATUS "tests/core: xvfb-run not found, the window test is not registered")
endif()
