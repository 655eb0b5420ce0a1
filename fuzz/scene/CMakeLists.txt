# fuzz/scene: the scene loader, the world colliders and the shape codec on JSON text (scene_fuzz.cpp).
# A normal build builds the plain replay driver (tests/scene replays fuzz/corpus/scene through it);
# TESTBED_FUZZ (preset "fuzz", clang, ASan + UBSan) also builds the libFuzzer binary:
#   fuzz_scene -max_len=131072 <work-corpus-dir> ${PROJECT_SOURCE_DIR}/fuzz/corpus/scene
add_library(fuzz_scene_target STATIC scene_fuzz.cpp)
target_link_libraries(fuzz_scene_target PUBLIC fw_scene fw_world fw_collision fw_cases fuzz_finding PRIVATE testbed_warnings)
target_compile_definitions(fuzz_scene_target PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(fuzz_scene_replay)
target_link_libraries(fuzz_scene_replay PRIVATE fuzz_replay_driver fuzz_scene_target testbed_warnings)

if(TESTBED_FUZZ)
  add_executable(fuzz_scene scene_fuzz.cpp)
  target_compile_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_scene PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_scene PRIVATE fw_scene fw_world fw_collision fw_cases fuzz_finding testbed_warnings)
  target_compile_definitions(fuzz_scene PRIVATE TESTBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
