# Collision tests: hand-made cases per pair type, seeded differential tests against the exact
# oracle (oracle::cgal), symmetry, rigid-motion invariance, legacy's known failures, fitting, and
# the shape codec (round trips, error pointers, 100,000-level nesting, the extreme families).
find_package(hwy REQUIRED)  # batch_test forces each SIMD target of the batched filter
add_executable(collision_tests
  shapes_test.cpp differential_test.cpp legacy_test.cpp fit_test.cpp oracle_test.cpp codec_test.cpp deep_test.cpp
  extreme_test.cpp placed_test.cpp batch_test.cpp contact_test.cpp contact_box_test.cpp hull_test.cpp
  contact_sheared_test.cpp manifold_test.cpp manifold_judge_test.cpp cylinder_test.cpp hull_epa_test.cpp)
target_link_libraries(collision_tests PRIVATE fw_collision fw_cases fw_differential oracle_cgal
                      GTest::gtest_main testbed_warnings hwy::hwy)
target_compile_definitions(collision_tests PRIVATE COLLISION_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(collision_tests PROPERTIES ENVIRONMENT "TESTBED_VALIDATION=1" TIMEOUT 300)

# The `collide` subcommand of the real program: exit codes, summary line, generated cases.
add_test(NAME CollideCommand.GeneratedCasesHaveNoWrongAnswer
         COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:testbed> -DWORK=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/collide_command.cmake)

# Sharded judging and its merge are exact, through collide --shard, merge-stats and scripts/campaign.sh.
add_test(NAME CollideShards.FourShardsAndTheParallelCampaignMergeToTheSingleRunExactly
         COMMAND ${CMAKE_COMMAND} -DTESTBED=$<TARGET_FILE:testbed> -DCAMPAIGN=${PROJECT_SOURCE_DIR}/scripts/campaign.sh
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/shards -P ${CMAKE_CURRENT_SOURCE_DIR}/shards.cmake)
set_tests_properties(CollideShards.FourShardsAndTheParallelCampaignMergeToTheSingleRunExactly PROPERTIES TIMEOUT 300)

# The fuzz corpus, replayed through the plain driver (fuzz/CMakeLists.txt builds it).
if(TARGET fuzz_sat_replay)
  add_test(NAME FuzzSat.CorpusReplaysClean COMMAND fuzz_sat_replay ${PROJECT_SOURCE_DIR}/fuzz/corpus/sat)
endif()

# Deep nesting through the real commands (docs/collision.md, "Deep trees"): exit 0 or 2, never a crash, at 10,000 and
# 100,000 levels, for every command that reads shapes (the parser and codec, validate, world
# bounds, the dispatcher, the broad phase and rays all walk with explicit stacks).
if(TARGET testbed)
  foreach(depth 10000 100000)
    add_test(NAME DeepNesting.AllCommandsExitZeroOrTwoAt${depth}Levels
             COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:testbed> -DWORK=${CMAKE_CURRENT_BINARY_DIR} -DDEPTH=${depth}
                     "-DCOMMANDS=collide;pairs;raycast" -P ${CMAKE_CURRENT_SOURCE_DIR}/deep_nesting.cmake)
    set_tests_properties(DeepNesting.AllCommandsExitZeroOrTwoAt${depth}Levels PROPERTIES TIMEOUT 120)
  endforeach()
endif()

# `collide --contacts` through the real program: every generated family judged by the contact oracle
# (docs/collision.md, "Contacts"), and the JSON keys of docs/commands.md.
if(TARGET testbed)
  add_test(NAME CollideContacts.GeneratedContactsHaveNoWrongAnswer
           COMMAND testbed collide --generate 440 --seed 24 --contacts --oracle cgal --stats)
  set_tests_properties(CollideContacts.GeneratedContactsHaveNoWrongAnswer PROPERTIES
                       PASS_REGULAR_EXPRESSION "440 cases, 0 wrong, [0-9]+ in band" TIMEOUT 120)
  add_test(NAME CollideContacts.JsonLinesCarryDepthNormalAndPoints
           COMMAND testbed collide --generate 4 --seed 1 --contacts --json)
  set_tests_properties(CollideContacts.JsonLinesCarryDepthNormalAndPoints PROPERTIES
                       PASS_REGULAR_EXPRESSION "\"collides\": true, \"depth\": [-0-9.e]+, \"normal\": \\[[^]]+\\], \"point_a\": \\[[^]]+\\], \"point_b\": \\[[^]]+\\]}.*\"collides\": false, \"distance\": [-0-9.e]+, \"point_a\"" TIMEOUT 60)
  # --manifold: robust's manifolds of every family judged by oracle::cgal::judgeManifold.
  add_test(NAME CollideContacts.ManifoldsOfEveryFamilyPassTheirRules
           COMMAND testbed collide --generate 600 --seed 31 --contacts --manifold --oracle cgal --stats)
  set_tests_properties(CollideContacts.ManifoldsOfEveryFamilyPassTheirRules PROPERTIES
                       PASS_REGULAR_EXPRESSION "manifolds: 600 judged, 0 wrong, 0 points[^\n]*\n600 cases, 0 wrong" TIMEOUT 120)
  # Contact runs shard and merge exactly too (collide --contacts --stats-json, merge-stats, campaign.sh --contacts).
  add_test(NAME CollideContacts.ShardsAndTheCampaignMergeToTheSingleRunExactly
           COMMAND ${CMAKE_COMMAND} -DTESTBED=$<TARGET_FILE:testbed> -DCAMPAIGN=${PROJECT_SOURCE_DIR}/scripts/campaign.sh
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/contact_shards -P ${CMAKE_CURRENT_SOURCE_DIR}/contact_shards.cmake)
  set_tests_properties(CollideContacts.ShardsAndTheCampaignMergeToTheSingleRunExactly PROPERTIES TIMEOUT 300)
endif()
