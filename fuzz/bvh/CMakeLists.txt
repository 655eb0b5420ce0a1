# fuzz/bvh: the libFuzzer target for fw::collision::BroadPhase (built with TESTBED_FUZZ, clang).
# Run: fuzz_bvh -max_total_time=1800 <work-corpus-dir> ${PROJECT_SOURCE_DIR}/fuzz/corpus/bvh
# The corpus is replayed by tests/bvh (bvh_fuzz_replay) in every normal build.
if(TESTBED_FUZZ)
  add_executable(fuzz_bvh bvh_fuzz.cpp)
  target_compile_options(fuzz_bvh PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_bvh PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_bvh PRIVATE oracle_embree fw_collision fw_cases fuzz_finding testbed_warnings)
endif()
