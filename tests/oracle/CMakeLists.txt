# tests/oracle: the CPU shading reference's own properties, against hand-built expectations (no GPU):
# its projection and the library camera's against the pinhole frustum, the top-left fill rule on
# pixel centres, the sampler, the G-buffer rounding, the mirror rule, light superposition, the
# culling, and the image comparison's metrics.
if(TARGET oracle_cpu_shading AND TARGET test_image_check)
  add_executable(cpu_shading_tests cpu_shading_test.cpp compare_test.cpp)
  target_include_directories(cpu_shading_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)
  target_link_libraries(cpu_shading_tests PRIVATE oracle_cpu_shading test_image_check fw_scene GTest::gtest_main
                                                  testbed_warnings)
  target_compile_definitions(cpu_shading_tests PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(cpu_shading_tests PROPERTIES TIMEOUT 300 LABELS "oracle" DISCOVERY_TIMEOUT 60)
endif()

# oracle_render_tests(<target> <sources>...): a test executable of the Vulkan renderers against the
# reference (lavapipe on CI, validation layer on: any message fails), with tests/common's helpers.
function(oracle_render_tests target)
  add_executable(${target} ${ARGN})
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)
  target_link_libraries(${target} PRIVATE oracle_cpu_shading test_image_check test_vulkan fw_render fw_scene
                                          GTest::gtest_main testbed_warnings)
  target_compile_definitions(${target} PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(${target} testbed_shaders)
  gtest_discover_tests(${target}
    PROPERTIES ENVIRONMENT TESTBED_VALIDATION=1 TIMEOUT 300
               LABELS "render;vulkan;oracle"
    DISCOVERY_TIMEOUT 60)
endfunction()

if(TARGET oracle_cpu_shading AND TARGET test_image_check AND TARGET fw_render)
  # The shipped scenes in every view, lights, the rasteriser's rules, the deferred G-buffer.
  oracle_render_tests(reference_match_tests reference_match_test.cpp deferred_gbuffer_test.cpp)
  # Every built mode on the textured and the unseen check scenes, the position view, deferred-subpass.
  oracle_render_tests(reference_modes_tests reference_modes_test.cpp)
  # deferred-tiled and deferred-volumes against the full-screen deferred loop (GPU, validation on).
  if(TARGET fw_cases)
    oracle_render_tests(deferred_modes_tests deferred_modes_test.cpp)
    target_link_libraries(deferred_modes_tests PRIVATE fw_cases)
  endif()
endif()

# The commands themselves.
if(TARGET testbed)
  add_test(NAME CheckRenderCli.ExitCodesMetricsAndImages
           COMMAND ${CMAKE_COMMAND} -DTESTBED=$<TARGET_FILE:testbed> -DSOURCE=${CMAKE_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/check_render_cli -P ${CMAKE_CURRENT_SOURCE_DIR}/check_render_cli.cmake)
  set_tests_properties(CheckRenderCli.ExitCodesMetricsAndImages PROPERTIES
    ENVIRONMENT "TESTBED_VALIDATION=1;TESTBED_SHADER_DIR=${TESTBED_SHADER_DIR}" TIMEOUT 300 LABELS "render;vulkan;oracle")
endif()
