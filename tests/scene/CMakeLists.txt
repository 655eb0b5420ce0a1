# tests/scene: the JSON scene loader, the mesh loaders and the generated assets.
set(scene_test_mutation_dir ${CMAKE_CURRENT_BINARY_DIR}/mutated_scenes)
add_executable(scene_tests
  scene_load_test.cpp
  scene_errors_test.cpp
  mesh_test.cpp
  scene_mutation_test.cpp
  collider_errors_test.cpp)
target_link_libraries(scene_tests PRIVATE fw_scene nlohmann_json::nlohmann_json GTest::gtest_main testbed_warnings)
target_compile_definitions(scene_tests PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(scene_tests PROPERTIES ENVIRONMENT "TESTBED_VALIDATION=1" TIMEOUT 600)

# The real `testbed scene-check` on a sample of mutated scenes: write them, then run the binary on each.
add_executable(scene_write_mutations write_mutations.cpp)
target_link_libraries(scene_write_mutations PRIVATE nlohmann_json::nlohmann_json testbed_warnings)
target_compile_definitions(scene_write_mutations PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_test(NAME SceneCheckCli.WriteMutatedScenes COMMAND scene_write_mutations ${scene_test_mutation_dir})
set_tests_properties(SceneCheckCli.WriteMutatedScenes PROPERTIES FIXTURES_SETUP scene_mutations)
if(TARGET testbed)
  add_test(NAME SceneCheckCli.MutatedScenesExitZeroOrTwoWithOutput
           COMMAND ${CMAKE_COMMAND} -DTESTBED=$<TARGET_FILE:testbed> -DDIR=${scene_test_mutation_dir}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_scene_check.cmake)
  set_tests_properties(SceneCheckCli.MutatedScenesExitZeroOrTwoWithOutput PROPERTIES
    FIXTURES_REQUIRED scene_mutations TIMEOUT 600 ENVIRONMENT "TESTBED_VALIDATION=1")
endif()
