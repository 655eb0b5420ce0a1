# Headless forward-renderer properties on the Vulkan device (lavapipe on CI), validation layer on.
if(TARGET fw_render)
  add_executable(render_tests render_tests.cpp)
  target_link_libraries(render_tests PRIVATE fw_render fw_scene GTest::gtest_main testbed_warnings)
  target_compile_definitions(render_tests PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(render_tests testbed_shaders)
  gtest_discover_tests(render_tests
    PROPERTIES ENVIRONMENT "TESTBED_VALIDATION=1;TESTBED_SHADER_DIR=${TESTBED_SHADER_DIR}"
    DISCOVERY_TIMEOUT 60)
endif()
