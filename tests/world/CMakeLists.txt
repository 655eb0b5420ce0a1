# tests/world: the world's colliders against hand-built ones, the step's contacts against a brute
# force judged by the exact oracle (oracle::cgal), the begin / stay / end events, determinism;
# move-and-slide judged by the oracle after every step; the live check (oracle::live) of a step.
add_executable(world_tests world_colliders_test.cpp world_step_test.cpp world_events_test.cpp world_motion_test.cpp
                           world_live_check_test.cpp sample_scenes_test.cpp)
target_link_libraries(world_tests PRIVATE fw_world fw_scene fw_collision fw_cases oracle_cgal oracle_live
                      GTest::gtest_main testbed_warnings)
target_compile_definitions(world_tests PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(world_tests PROPERTIES TIMEOUT 300)
