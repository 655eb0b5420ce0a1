# fw::gpu wrappers on the Vulkan device (lavapipe on CI), validation layer on: any message fails.
if(TARGET fw_gpu AND TARGET fw_core)
  add_executable(gpu_tests gpu_tests.cpp)
  target_link_libraries(gpu_tests PRIVATE fw_gpu fw_core test_vulkan GTest::gtest_main testbed_warnings)
  add_dependencies(gpu_tests testbed_shaders)
  gtest_discover_tests(gpu_tests
    PROPERTIES ENVIRONMENT TESTBED_VALIDATION=1
    DISCOVERY_TIMEOUT 60)
endif()
