# tests/oracle: the CPU shading reference's own properties, against hand-built expectations (no GPU):
# its projection and the library camera's against the pinhole frustum, the top-left fill rule on
# pixel centres, the sampler, the G-buffer rounding, the mirror rule, light superposition, the
# culling, and the image comparison's metrics.
if(TARGET oracle_cpu_shading AND TARGET test_image_check)
  add_executable(cpu_shading_tests cpu_shading_test.cpp compare_test.cpp)
  target_include_directories(cpu_shading_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)
  target_link_libraries(cpu_shading_tests PRIVATE oracle_cpu_shading test_image_check fw_scene GTest::gtest_main
                                                  testbed_warnings)
  gtest_discover_tests(cpu_shading_tests PROPERTIES TIMEOUT 300 LABELS "oracle" DISCOVERY_TIMEOUT 60)
endif()
