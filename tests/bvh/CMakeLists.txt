# tests/bvh: fw::collision::BroadPhase (pairs, queries, rays, refit, degenerate trees) against brute
# force, Embree + the exact CGAL oracle and an independent ray reference; the invariants a planted bug
# breaks (pair cache at its margin, nested node bounds); the fuzz/bvh corpus replay.
add_executable(bvh_tests bvh_test.cpp bvh_invariants_test.cpp bvh_rays_test.cpp bvh_parallel_test.cpp)
find_package(hwy REQUIRED)  # bvh_rays_test forces each SIMD target of the packet walk
target_link_libraries(bvh_tests PRIVATE oracle_embree fw_collision fw_cases GTest::gtest_main testbed_warnings hwy::hwy)
gtest_discover_tests(bvh_tests PROPERTIES ENVIRONMENT "TESTBED_VALIDATION=1" TIMEOUT 600)

# Replays every input of fuzz/corpus/bvh through the fuzz target's check (no libFuzzer needed).
add_executable(bvh_fuzz_replay ${PROJECT_SOURCE_DIR}/fuzz/bvh/bvh_fuzz.cpp)
target_link_libraries(bvh_fuzz_replay PRIVATE fuzz_replay_driver oracle_embree fw_collision fw_cases testbed_warnings)
add_test(NAME BvhFuzz.CorpusReplaysWithoutMismatch COMMAND bvh_fuzz_replay ${PROJECT_SOURCE_DIR}/fuzz/corpus/bvh)
set_tests_properties(BvhFuzz.CorpusReplaysWithoutMismatch PROPERTIES ENVIRONMENT "TESTBED_VALIDATION=1" TIMEOUT 600)

# The command-line contracts of docs/commands.md on hand-made files (answers worked out by hand).
if(TARGET testbed)
  add_test(NAME BvhCli.PairsAndRaycastAnswerHandWorkedFiles
           COMMAND ${CMAKE_COMMAND} -DTESTBED=$<TARGET_FILE:testbed> -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check.cmake)
  set_tests_properties(BvhCli.PairsAndRaycastAnswerHandWorkedFiles PROPERTIES ENVIRONMENT "TESTBED_VALIDATION=1" TIMEOUT 300)
endif()
