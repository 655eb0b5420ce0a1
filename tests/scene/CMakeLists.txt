# tests/scene: the JSON scene loader, the mesh loaders and the generated assets.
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

# scene_cli_test(<writer.cpp> <folder> <write test> <run test> <script> [-D...]): the program
# scene_<writer> writes scenes into <folder> (a fixture), then <script> runs `testbed` on them.
function(scene_cli_test writer folder write_test run_test script)
  get_filename_component(name ${writer} NAME_WE)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${folder})
  add_executable(scene_${name} ${writer})
  target_link_libraries(scene_${name} PRIVATE nlohmann_json::nlohmann_json testbed_warnings)
  target_compile_definitions(scene_${name} PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_test(NAME ${write_test} COMMAND scene_${name} ${dir})
  set_tests_properties(${write_test} PROPERTIES FIXTURES_SETUP ${folder})
  if(TARGET testbed)
    add_test(NAME ${run_test} COMMAND ${CMAKE_COMMAND} -DTESTBED=$<TARGET_FILE:testbed> -DDIR=${dir} ${ARGN}
                                      -P ${script})
    set_tests_properties(${run_test} PROPERTIES
      FIXTURES_REQUIRED ${folder} TIMEOUT 600 ENVIRONMENT "TESTBED_VALIDATION=1")
  endif()
endfunction()

# The real `testbed scene-check` on a sample of mutated scenes: write them, then run the binary on each.
scene_cli_test(write_mutations.cpp mutated_scenes SceneCheckCli.WriteMutatedScenes
               SceneCheckCli.MutatedScenesExitZeroOrTwoWithOutput ${CMAKE_CURRENT_SOURCE_DIR}/run_scene_check.cmake)
# --strict in the scene commands: the unknown-key mutants of every shipped scene.
scene_cli_test(write_unknown_keys.cpp unknown_key_scenes SceneStrictCli.WriteUnknownKeyMutants
               SceneStrictCli.UnknownKeysWarnedByRenderAndRefusedByStrict
               ${PROJECT_SOURCE_DIR}/tests/cli/strict_scenes.cmake -DWORK=${CMAKE_CURRENT_BINARY_DIR}/strict_work)
# scripts/check-render-all.sh from the caller's folder, and its exit 2 on bad input.
if(TARGET testbed)
  add_test(NAME CheckRenderAllScript.CallerPathsAndBadInputExitTwo
           COMMAND ${CMAKE_COMMAND} -DTESTBED=$<TARGET_FILE:testbed> -DSOURCE=${PROJECT_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/check_render_all -P
                   ${PROJECT_SOURCE_DIR}/tests/cli/check_render_all_script.cmake)
  set_tests_properties(CheckRenderAllScript.CallerPathsAndBadInputExitTwo PROPERTIES TIMEOUT 600)
endif()

# The fuzz/scene corpus, replayed through the plain driver (fuzz/scene/CMakeLists.txt builds it).
if(TARGET fuzz_scene_replay)
  add_test(NAME FuzzScene.CorpusReplaysClean COMMAND fuzz_scene_replay ${PROJECT_SOURCE_DIR}/fuzz/corpus/scene)
endif()
