# The collider debugger over real frames: `testbed render --colliders` in every built render mode
# and depth mode on scenes/checks/colliders_overlay.json, judged against the collision module's
# world forms, the analytic shapes, ray tests against the scene's triangles and oracle::cgal; and
# `testbed view --colliders --dump-contacts` in an Xvfb window, its JSONL against the World's steps;
# and fw::debug::Debugger itself: sync against the World, frames in flight, the toggle.
if(TARGET fw_debug AND TARGET fw_render)
  add_executable(debugger_tests debugger_test.cpp)
  target_link_libraries(debugger_tests PRIVATE fw_debug fw_render fw_world test_vulkan GTest::gtest_main
                        testbed_warnings)
  target_compile_definitions(debugger_tests PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(debugger_tests testbed_shaders)
  gtest_discover_tests(debugger_tests
    PROPERTIES ENVIRONMENT TESTBED_VALIDATION=1 TIMEOUT 120 LABELS vulkan DISCOVERY_TIMEOUT 60)
endif()

if(TARGET testbed AND TARGET oracle_cgal)
  add_executable(overlay_render_tests overlay_render_test.cpp)
  target_link_libraries(overlay_render_tests PRIVATE fw_world fw_scene fw_render fw_debug oracle_live oracle_cgal GTest::gtest_main
                        testbed_warnings)
  target_compile_definitions(overlay_render_tests PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             TESTBED_EXE="$<TARGET_FILE:testbed>")
  add_dependencies(overlay_render_tests testbed)
  gtest_discover_tests(overlay_render_tests
    PROPERTIES ENVIRONMENT TESTBED_VALIDATION=1 TIMEOUT 300 LABELS vulkan DISCOVERY_TIMEOUT 60)
endif()

# The window: xvfb-run -a races for a display number, so these hold the xvfb lock.
# Note: each PROPERTIES value is one word; gtest_discover_tests splits a "a;b" value into words, so
# the shaders come from the build's default folder (TESTBED_SHADER_DIR is not passed).
find_program(XVFB_RUN xvfb-run)
if(TARGET testbed AND TARGET oracle_cgal AND XVFB_RUN)
  add_executable(overlay_view_tests overlay_view_test.cpp)
  target_link_libraries(overlay_view_tests PRIVATE fw_world fw_scene oracle_live nlohmann_json::nlohmann_json
                        GTest::gtest_main testbed_warnings)
  target_compile_definitions(overlay_view_tests PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                             TESTBED_EXE="$<TARGET_FILE:testbed>" XVFB_RUN="${XVFB_RUN}")
  add_dependencies(overlay_view_tests testbed)
  gtest_discover_tests(overlay_view_tests
    PROPERTIES ENVIRONMENT TESTBED_VALIDATION=1 TIMEOUT 180 LABELS window RESOURCE_LOCK xvfb DISCOVERY_TIMEOUT 60)
endif()
