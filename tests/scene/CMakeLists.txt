# tests/scene: the JSON scene loader, the mesh loaders and the generated assets.
set(scene_test_mutation_dir ${CMAKE_CURRENT_BINARY_DIR}/mutated_scenes)
add_executable(scene_tests
  scene_load_test.cpp
  scene_errors_test.cpp
  mesh_test.cpp
  scene_mutation_test.cpp
  collider_errors_test.cpp
  collider_mutation_test.cpp)
target_link_libraries(scene_tests PRIVATE fw_scene fw_world nlohmann_json::nlohmann_json GTest::gtest_main testbed_warnings)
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

# --strict in the scene commands: the unknown-key mutants of every shipped scene (tests/cli/strict_scenes.cmake).
set(scene_test_unknown_key_dir ${CMAKE_CURRENT_BINARY_DIR}/unknown_key_scenes)
add_executable(scene_write_unknown_keys write_unknown_keys.cpp)
target_link_libraries(scene_write_unknown_keys PRIVATE nlohmann_json::nlohmann_json testbed_warnings)
target_compile_definitions(scene_write_unknown_keys PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_test(NAME SceneStrictCli.WriteUnknownKeyMutants COMMAND scene_write_unknown_keys ${scene_test_unknown_key_dir})
set_tests_properties(SceneStrictCli.WriteUnknownKeyMutants PROPERTIES FIXTURES_SETUP scene_unknown_keys)
if(TARGET testbed)
  add_test(NAME SceneStrictCli.UnknownKeysWarnedByRenderAndRefusedByStrict
           COMMAND ${CMAKE_COMMAND} -DTESTBED=$<TARGET_FILE:testbed> -DDIR=${scene_test_unknown_key_dir}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/strict_work -P ${PROJECT_SOURCE_DIR}/tests/cli/strict_scenes.cmake)
  set_tests_properties(SceneStrictCli.UnknownKeysWarnedByRenderAndRefusedByStrict PROPERTIES
    FIXTURES_REQUIRED scene_unknown_keys TIMEOUT 600 ENVIRONMENT "TESTBED_VALIDATION=1")
endif()

# The fuzz/scene corpus, replayed through the plain driver (fuzz/scene/CMakeLists.txt builds it).
if(TARGET fuzz_scene_replay)
  add_test(NAME FuzzScene.CorpusReplaysClean COMMAND fuzz_scene_replay ${PROJECT_SOURCE_DIR}/fuzz/corpus/scene)
endif()
