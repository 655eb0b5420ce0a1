# Collision tests: hand-made cases per pair type, seeded differential tests against the exact
# oracle (oracle::cgal), symmetry, rigid-motion invariance, legacy's known failures, fitting.
set(tb ${PROJECT_SOURCE_DIR}/testbed)

add_executable(collision_tests
  shapes_test.cpp differential_test.cpp legacy_test.cpp fit_test.cpp oracle_test.cpp ${tb}/collide_cases.cpp)
target_include_directories(collision_tests PRIVATE ${tb})
target_link_libraries(collision_tests PRIVATE fw_collision oracle_cgal nlohmann_json::nlohmann_json
                      GTest::gtest_main testbed_warnings)
gtest_discover_tests(collision_tests PROPERTIES ENVIRONMENT "TESTBED_VALIDATION=1" TIMEOUT 300)

# The `collide` subcommand alone (testbed's main + args + collide), so its exit codes can be tested
# without the Vulkan modules.
add_executable(testbed_collide_only ${tb}/main.cpp ${tb}/args.cpp ${tb}/collide.cpp ${tb}/collide_cases.cpp)
target_include_directories(testbed_collide_only PRIVATE ${tb})
target_link_libraries(testbed_collide_only PRIVATE fw_collision oracle_cgal nlohmann_json::nlohmann_json testbed_warnings)
add_test(NAME CollideCommand.GeneratedCasesHaveNoWrongAnswer
         COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:testbed_collide_only> -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/collide_command.cmake)

# The fuzz corpus, replayed through the plain driver (fuzz/CMakeLists.txt builds it).
if(TARGET fuzz_sat_replay)
  add_test(NAME FuzzSat.CorpusReplaysClean COMMAND fuzz_sat_replay ${PROJECT_SOURCE_DIR}/fuzz/corpus/sat)
endif()
