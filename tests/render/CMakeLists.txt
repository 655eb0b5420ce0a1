# Headless forward-renderer properties on the Vulkan device (lavapipe on CI), validation layer on.
if(TARGET fw_render)
  add_executable(render_tests render_tests.cpp)
  target_link_libraries(render_tests PRIVATE fw_render fw_scene test_vulkan GTest::gtest_main testbed_warnings)
  target_compile_definitions(render_tests PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(render_tests testbed_shaders)
  gtest_discover_tests(render_tests
    PROPERTIES ENVIRONMENT TESTBED_VALIDATION=1
    DISCOVERY_TIMEOUT 60)
endif()

# The real `testbed view` in a window under a private X server (xvfb-run), validation layer on:
# it exits 1 on any validation message, and run_view.cmake also fails on any "[vulkan ...]" line.
find_program(XVFB_RUN xvfb-run)
if(TARGET testbed AND XVFB_RUN)
  add_test(NAME RenderView.XvfbThirtyFramesWithoutValidationMessages
           COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN} -DTESTBED=$<TARGET_FILE:testbed>
                   -DSCENE=${CMAKE_SOURCE_DIR}/scenes/shapes.json -DFRAMES=30 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_view.cmake)
  add_test(NAME RenderView.XvfbResizedWindowRebuildsSwapchainObjectsCleanly
           COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN} -DTESTBED=$<TARGET_FILE:testbed>
                   -DSCENE=${CMAKE_SOURCE_DIR}/scenes/shapes.json -DFRAMES=30 -DRESIZE_EVERY=6
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_view.cmake)
  # Every built mode in turn (the M key's switch, every 8 frames), each with frames drawn.
  add_test(NAME RenderView.XvfbEveryModeInTurnWithoutValidationMessages
           COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN} -DTESTBED=$<TARGET_FILE:testbed>
                   -DSCENE=${CMAKE_SOURCE_DIR}/scenes/shapes.json -DFRAMES=52 -DMODE_EVERY=8
                   "-DEXPECT_MODES=forward deferred deferred-subpass deferred-volumes deferred-tiled deferred-clustered forward" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_view.cmake)
  # deferred-subpass keeps input attachment descriptors that must follow the G-buffer across resizes.
  add_test(NAME RenderView.XvfbResizedSubpassWindowRepointsInputAttachmentsCleanly
           COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN} -DTESTBED=$<TARGET_FILE:testbed>
                   -DSCENE=${CMAKE_SOURCE_DIR}/scenes/shapes.json -DFRAMES=30 -DRESIZE_EVERY=6 -DMODE=deferred-subpass
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_view.cmake)
  set_tests_properties(RenderView.XvfbThirtyFramesWithoutValidationMessages
                       RenderView.XvfbResizedWindowRebuildsSwapchainObjectsCleanly
                       RenderView.XvfbResizedSubpassWindowRepointsInputAttachmentsCleanly
                       RenderView.XvfbEveryModeInTurnWithoutValidationMessages PROPERTIES
    ENVIRONMENT "TESTBED_VALIDATION=1;TESTBED_SHADER_DIR=${TESTBED_SHADER_DIR}"
    TIMEOUT 180 LABELS "render;vulkan;window" RESOURCE_LOCK xvfb)  # xvfb-run -a races for a display number
elseif(TARGET testbed)
  message(STATUS "tests/render: xvfb-run not found, the window test of `testbed view` is not registered")
endif()
# Without a display `testbed view` must exit 2 and say how to get one (xvfb-run -a).
if(TARGET testbed)
  add_test(NAME RenderView.NoDisplayExitsTwoNamingXvfbRun
           COMMAND ${CMAKE_COMMAND} -DTESTBED=$<TARGET_FILE:testbed> -DSCENE=${CMAKE_SOURCE_DIR}/scenes/shapes.json
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/no_display.cmake)
  set_tests_properties(RenderView.NoDisplayExitsTwoNamingXvfbRun PROPERTIES TIMEOUT 60 LABELS "render")
endif()

# Every deferred mode's composite against forward's (deferred_forward_test.cpp), on the device,
# validation layer on; the CPU reference gives the coverage.
if(TARGET fw_render AND TARGET oracle_cpu_shading AND TARGET test_image_check AND TARGET fw_cases)
  add_executable(deferred_forward_tests deferred_forward_test.cpp)
  target_include_directories(deferred_forward_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/common)
  target_link_libraries(deferred_forward_tests PRIVATE oracle_cpu_shading test_image_check test_vulkan fw_render
                                                       fw_scene fw_cases GTest::gtest_main testbed_warnings)
  target_compile_definitions(deferred_forward_tests PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(deferred_forward_tests testbed_shaders)
  gtest_discover_tests(deferred_forward_tests
    PROPERTIES ENVIRONMENT TESTBED_VALIDATION=1 TIMEOUT 300 LABELS "render;vulkan;oracle"
    DISCOVERY_TIMEOUT 60)
endif()

# Planted bugs check-render must catch and the tiny-image tolerance (check_render_test.cpp), through
# the real binary.
if(TARGET testbed AND TARGET oracle_cpu_shading AND TARGET fw_cases)
  add_executable(check_render_tests check_render_test.cpp)
  target_link_libraries(check_render_tests PRIVATE oracle_cpu_shading fw_render fw_scene fw_cases GTest::gtest_main
                                                   testbed_warnings)
  target_compile_definitions(check_render_tests PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                        TESTBED_BINARY="$<TARGET_FILE:testbed>")
  add_dependencies(check_render_tests testbed testbed_shaders)
  gtest_discover_tests(check_render_tests
    PROPERTIES ENVIRONMENT "TESTBED_VALIDATION=1;TESTBED_SHADER_DIR=${TESTBED_SHADER_DIR}" TIMEOUT 300
               LABELS "render;vulkan;oracle"
    DISCOVERY_TIMEOUT 60)
endif()
