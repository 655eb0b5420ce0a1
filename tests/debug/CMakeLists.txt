# Debugger tests without a GPU: every wireframe generator against its analytic shape (the collision
# module's own placed corners and bounds, distances to centres and segments, grazing view rays),
# tree boxes against node bounds and brute-force depths, contact lines against contact()'s output,
# and ColliderShow's toggles, colours and dirty ranges against a show built from scratch.
add_executable(debug_tests wireframes_test.cpp tree_lines_test.cpp contact_lines_test.cpp collider_show_test.cpp)
target_link_libraries(debug_tests PRIVATE fw_debug_lines fw_cases GTest::gtest_main testbed_warnings)
gtest_discover_tests(debug_tests PROPERTIES TIMEOUT 120)

# The GPU half on the Vulkan device (lavapipe on CI), validation layer on: a known box drawn
# offscreen lies on its projected edges; uploads follow what changed per frame in flight.
if(TARGET fw_debug)
  add_executable(debug_gpu_tests collider_lines_test.cpp)
  target_link_libraries(debug_gpu_tests PRIVATE fw_debug test_vulkan GTest::gtest_main testbed_warnings)
  add_dependencies(debug_gpu_tests testbed_shaders)
  gtest_discover_tests(debug_gpu_tests
    PROPERTIES ENVIRONMENT TESTBED_VALIDATION=1 TIMEOUT 120
    DISCOVERY_TIMEOUT 60)
endif()
