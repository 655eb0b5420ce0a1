# tests/samples: the samples of examples/ offscreen with the validation layer (their main.cpp built
# into the test program without its main(), so a test drives frames and edits files between them),
# the input script and the benchmark report, and each sample's program for 60 frames in a window
# under a private X server (xvfb-run).
if(TARGET fw_sample AND TARGET test_image_check)
  add_executable(samples_tests input_script_test.cpp benchmark_report_test.cpp base_project_replay_test.cpp
                               deferred_shading_test.cpp
                               difference_heat_map_test.cpp scene_integration_test.cpp set_lights_test.cpp)
  target_include_directories(samples_tests PRIVATE ${CMAKE_SOURCE_DIR}/examples)
  target_link_libraries(samples_tests PRIVATE deferred_shading_parts fw_sample fw_ui fw_world fw_render fw_scene fw_core
                        test_image_check test_vulkan GTest::gtest_main testbed_warnings)
  target_compile_definitions(samples_tests PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_source_files_properties(deferred_shading_test.cpp PROPERTIES
                              COMPILE_DEFINITIONS SAMPLE_DIR="${CMAKE_SOURCE_DIR}/examples/deferred_shading")
  set_source_files_properties(scene_integration_test.cpp PROPERTIES
                              COMPILE_DEFINITIONS SAMPLE_DIR="${CMAKE_SOURCE_DIR}/examples/scene_integration")
  add_dependencies(samples_tests testbed_shaders)
  # Note: one word per property value here: gtest_discover_tests splits "A=1;B=2" into more arguments
  # and the properties after it are lost (the shader folder is compiled into fw_gpu anyway).
  gtest_discover_tests(samples_tests PROPERTIES ENVIRONMENT TESTBED_VALIDATION=1 LABELS samples TIMEOUT 180
                       DISCOVERY_TIMEOUT 60)
endif()

# colliders_test and complete_example in their own programs (the debugger, its panel and the oracle).
if(TARGET colliders_test)
  add_executable(colliders_test_sample_tests colliders_test_sample_test.cpp)
  target_include_directories(colliders_test_sample_tests PRIVATE ${CMAKE_SOURCE_DIR}/examples ${CMAKE_SOURCE_DIR}/tests)
  target_link_libraries(colliders_test_sample_tests PRIVATE fw_sample fw_ui fw_debug oracle_live fw_world fw_render
                        fw_scene fw_core GTest::gtest_main testbed_warnings)
  target_compile_definitions(colliders_test_sample_tests PRIVATE SAMPLE_DIR="${CMAKE_SOURCE_DIR}/examples/colliders_test")
  add_dependencies(colliders_test_sample_tests testbed_shaders)
  gtest_discover_tests(colliders_test_sample_tests
    PROPERTIES ENVIRONMENT TESTBED_VALIDATION=1 LABELS vulkan TIMEOUT 300 DISCOVERY_TIMEOUT 60)
endif()

if(TARGET complete_example AND TARGET oracle_cgal)
  add_executable(complete_example_sample_tests complete_example_sample_test.cpp)
  target_include_directories(complete_example_sample_tests PRIVATE ${CMAKE_SOURCE_DIR}/examples)
  target_link_libraries(complete_example_sample_tests PRIVATE fw_sample fw_ui fw_debug oracle_cgal fw_world fw_render
                        fw_scene fw_core GTest::gtest_main testbed_warnings)
  target_compile_definitions(complete_example_sample_tests PRIVATE
                             SAMPLE_DIR="${CMAKE_SOURCE_DIR}/examples/complete_example")
  add_dependencies(complete_example_sample_tests testbed_shaders)
  gtest_discover_tests(complete_example_sample_tests
    PROPERTIES ENVIRONMENT TESTBED_VALIDATION=1 LABELS vulkan TIMEOUT 300 DISCOVERY_TIMEOUT 60)
endif()

# The debugger's colour hook the two samples use (no GPU).
if(TARGET fw_debug_lines)
  add_executable(collider_colour_tests collider_colour_test.cpp)
  target_link_libraries(collider_colour_tests PRIVATE fw_debug_lines fw_base GTest::gtest_main testbed_warnings)
  gtest_discover_tests(collider_colour_tests PROPERTIES LABELS samples DISCOVERY_TIMEOUT 60)
endif()

# colliders_test and complete_example with the panel open and the player walking (panel_walk.jsonl:
# F1, W then D, X, keys 2 and 1, +), 60 frames offscreen and 60 in an Xvfb window, validation on.
find_program(XVFB_RUN xvfb-run)
foreach(sample colliders_test complete_example)
  if(TARGET ${sample})
    set(walk --frames 60 --validation --width 320 --height 180 --input ${CMAKE_CURRENT_SOURCE_DIR}/panel_walk.jsonl)
    add_test(NAME Samples.${sample}.PanelAndWalkSixtyFramesOffscreenWithoutValidationMessages
             COMMAND $<TARGET_FILE:${sample}> --offscreen ${walk})
    set_tests_properties(Samples.${sample}.PanelAndWalkSixtyFramesOffscreenWithoutValidationMessages PROPERTIES
      ENVIRONMENT "TESTBED_SHADER_DIR=${TESTBED_SHADER_DIR}" TIMEOUT 180 LABELS "samples;vulkan")
    if(XVFB_RUN)
      add_test(NAME Samples.${sample}.XvfbPanelAndWalkSixtyFramesInAWindowWithoutValidationMessages
               COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24 -noreset" $<TARGET_FILE:${sample}> ${walk})
      set_tests_properties(Samples.${sample}.XvfbPanelAndWalkSixtyFramesInAWindowWithoutValidationMessages PROPERTIES
        ENVIRONMENT "TESTBED_SHADER_DIR=${TESTBED_SHADER_DIR}" TIMEOUT 180 LABELS "samples;vulkan;window"
        RESOURCE_LOCK xvfb)
    endif()
  endif()
endforeach()

# Each sample's own program: 60 frames offscreen, and 60 in a small window under Xvfb, validation on
# (the program exits 1 on any validation message, 2 on any other failure).
# deferred_shading in the window also goes through every view, the difference view, every mode and
# a light-count change (every_view.jsonl), so the heat map is drawn into swapchain images too.
set(window_script_deferred_shading --input ${CMAKE_CURRENT_SOURCE_DIR}/every_view.jsonl)
set(window_script_scene_integration)
set(window_script_colliders_test)
set(window_script_complete_example)
foreach(sample deferred_shading scene_integration colliders_test complete_example)
  if(TARGET ${sample})
    add_test(NAME Samples.${sample}.SixtyFramesOffscreenWithoutValidationMessages
             COMMAND $<TARGET_FILE:${sample}> --offscreen --frames 60 --validation --width 160 --height 90)
    set_tests_properties(Samples.${sample}.SixtyFramesOffscreenWithoutValidationMessages PROPERTIES
      ENVIRONMENT "TESTBED_SHADER_DIR=${TESTBED_SHADER_DIR}" TIMEOUT 120 LABELS "samples;vulkan")
    find_program(XVFB_RUN xvfb-run)
    if(XVFB_RUN)
      add_test(NAME Samples.${sample}.XvfbSixtyFramesInAWindowWithoutValidationMessages
               COMMAND ${XVFB_RUN} -a -s "-screen 0 640x480x24 -noreset"
                       $<TARGET_FILE:${sample}> --frames 60 --validation --width 160 --height 90
                       ${window_script_${sample}})
      # RESOURCE_LOCK: two xvfb-run -a started at once can pick the same display number.
      set_tests_properties(Samples.${sample}.XvfbSixtyFramesInAWindowWithoutValidationMessages PROPERTIES
        ENVIRONMENT "TESTBED_SHADER_DIR=${TESTBED_SHADER_DIR}" TIMEOUT 120 LABELS "samples;vulkan;window"
        RESOURCE_LOCK xvfb)
    endif()
  endif()
endforeach()

# The flags every sample shares and `testbed samples` (command_line.cmake says what is checked).
foreach(sample deferred_shading scene_integration colliders_test complete_example)
  if(TARGET ${sample} AND TARGET testbed)
    add_test(NAME Samples.${sample}.CommandLineContract
             COMMAND ${CMAKE_COMMAND} -DSAMPLE=$<TARGET_FILE:${sample}> -DTESTBED=$<TARGET_FILE:testbed>
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/command_line_${sample} -P ${CMAKE_CURRENT_SOURCE_DIR}/command_line.cmake)
    set_tests_properties(Samples.${sample}.CommandLineContract PROPERTIES
      ENVIRONMENT "TESTBED_SHADER_DIR=${TESTBED_SHADER_DIR}" TIMEOUT 120 LABELS "samples")
  endif()
endforeach()
