# tests/ui: the ImGui layer and the debugger panel (fw::ui). Offscreen, validation layer on (any
# message fails): the panel changes pixels only inside its window's rectangle, scripted clicks and
# key presses give their requests, the table rows copy the world, the panel over a forward frame
# with wireframes (TESTBED_PANEL_SHOT=FILE.png writes it); in an Xvfb window, a few frames
# with the GLFW backend and a resize.
add_executable(ui_tests panel_offscreen_test.cpp panel_rows_test.cpp panel_scene_test.cpp)
target_include_directories(ui_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/world)
target_link_libraries(ui_tests PRIVATE fw_ui fw_world fw_scene fw_render test_vulkan GTest::gtest_main
                      testbed_warnings)
add_dependencies(ui_tests testbed_shaders)
gtest_discover_tests(ui_tests PROPERTIES ENVIRONMENT TESTBED_VALIDATION=1
                     LABELS "ui;vulkan" TIMEOUT 120 DISCOVERY_TIMEOUT 60)

# The window test needs an X server: xvfb-run starts a private one (tests/core/CMakeLists.txt does
# the same; RESOURCE_LOCK xvfb keeps two xvfb-run -a from taking the same display number).
add_executable(ui_window_tests panel_window_test.cpp)
target_link_libraries(ui_window_tests PRIVATE fw_ui test_vulkan GTest::gtest_main testbed_warnings)
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME PanelWindow.XvfbFramesThroughAResize
           COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset" $<TARGET_FILE:ui_window_tests>)
  set_tests_properties(PanelWindow.XvfbFramesThroughAResize PROPERTIES ENVIRONMENT "TESTBED_VALIDATION=1"
                       TIMEOUT 120 LABELS "ui;vulkan;window" SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
                       RESOURCE_LOCK xvfb)
else()
  message(STATUS "tests/ui: xvfb-run not found, the panel window test is not registered")
endif()
