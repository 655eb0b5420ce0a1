# Collision tests: hand-made cases per pair type, seeded differential tests against the exact
# oracle (oracle::cgal), symmetry, rigid-motion invariance, legacy's known failures, fitting.
add_executable(collision_tests
  shapes_test.cpp differential_test.cpp legacy_test.cpp fit_test.cpp oracle_test.cpp deep_test.cpp extreme_test.cpp)
target_link_libraries(collision_tests PRIVATE fw_collision fw_cases oracle_cgal nlohmann_json::nlohmann_json
                      GTest::gtest_main testbed_warnings)
target_compile_definitions(collision_tests PRIVATE COLLISION_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(collision_tests PROPERTIES ENVIRONMENT "TESTBED_VALIDATION=1" TIMEOUT 300)

# The `collide` subcommand of the real program: exit codes, summary line, generated cases.
add_test(NAME CollideCommand.GeneratedCasesHaveNoWrongAnswer
         COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:testbed> -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/collide_command.cmake)

# The fuzz corpus, replayed through the plain driver (fuzz/CMakeLists.txt builds it).
if(TARGET fuzz_sat_replay)
  add_test(NAME FuzzSat.CorpusReplaysClean COMMAND fuzz_sat_replay ${PROJECT_SOURCE_DIR}/fuzz/corpus/sat)
endif()
