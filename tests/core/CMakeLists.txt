# tests/core: Context on lavapipe, offscreen render + readback, window swapchain under Xvfb.
# Every test runs with TESTBED_VALIDATION=1 and ends asserting zero validation messages.
add_executable(core_tests context_test.cpp offscreen_test.cpp pass_timer_test.cpp)
target_link_libraries(core_tests PRIVATE fw_core test_vulkan GTest::gtest_main testbed_warnings)
gtest_discover_tests(core_tests PROPERTIES ENVIRONMENT "TESTBED_VALIDATION=1" LABELS core TIMEOUT 120)

# The window test needs an X server: xvfb-run starts a private one for the whole executable.
add_executable(core_window_tests window_test.cpp)
target_link_libraries(core_window_tests PRIVATE fw_core GTest::gtest_main testbed_warnings)
find_program(XVFB_RUN xvfb-run)
find_program(JWM jwm)  # a small window manager (Debian jwm): X11 windows are iconified only by one
# A GTEST_SKIP inside these entries is reported by CTest as "skipped", not as "passed".
set(gtest_skipped "\\[  SKIPPED \\]")
if(XVFB_RUN)
  add_test(NAME CoreWindow.XvfbSwapchain
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset" $<TARGET_FILE:core_window_tests>
                   --gtest_filter=-CoreWindow.MinimisedByTheWindowManager*)
  # -noreset: Xvfb otherwise resets when its last client disconnects, and a test that opens the next
  # window at that moment cannot connect ("Failed to open display"); the tests here open several in turn.
  # RESOURCE_LOCK: two xvfb-run -a started at once can pick the same display number (one server
  # fails, both clients use the other's, which goes away when that test ends).
  set_tests_properties(CoreWindow.XvfbSwapchain PROPERTIES ENVIRONMENT "TESTBED_VALIDATION=1" TIMEOUT 120
                       LABELS "core;vulkan;window" SKIP_REGULAR_EXPRESSION "${gtest_skipped}" RESOURCE_LOCK xvfb)
  if(JWM)
    # jwm manages the Xvfb display from the start; the test waits for it to iconify the window.
    # (twm was tried: it exits on a server without core fonts, as Xvfb here is.)
    add_test(NAME CoreWindow.XvfbMinimiseUnderWindowManager
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset"
                     sh -c "${JWM} & exec \"$0\" --gtest_filter=CoreWindow.MinimisedByTheWindowManager*"
                     $<TARGET_FILE:core_window_tests>)
    set_tests_properties(CoreWindow.XvfbMinimiseUnderWindowManager PROPERTIES
                         ENVIRONMENT "TESTBED_VALIDATION=1;TESTBED_WINDOW_MANAGER=jwm" TIMEOUT 120
                         LABELS "core;vulkan;window" SKIP_REGULAR_EXPRESSION "${gtest_skipped}" RESOURCE_LOCK xvfb)
  else()
    message(STATUS "tests/core: jwm not found (apt-get install jwm), the minimise test is not registered")
  endif()
else()
  message(STATUS "tests/core: xvfb-run not found, the window test is not registered")
endif()
