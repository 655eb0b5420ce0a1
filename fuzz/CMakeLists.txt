# Fuzz targets. fuzz/sat: bytes -> a pair of shapes (any types, random transforms with shear, and
# the adversarial families); aborts when robust disagrees with the exact oracle outside the band.
# A normal build builds only the plain replay driver (tests replay fuzz/corpus/sat through it);
# -DTESTBED_FUZZ=ON (preset "fuzz", clang) also builds the libFuzzer binary.
# fuzz_finding: how a target reports a finding (abort under libFuzzer, thrown to the replay driver);
# fuzz_replay_driver: the replay driver's main (link it with a target's library or sources).
add_library(fuzz_finding STATIC finding.cpp)
target_link_libraries(fuzz_finding PRIVATE testbed_warnings)
add_library(fuzz_replay_driver OBJECT replay_main.cpp)
target_link_libraries(fuzz_replay_driver PUBLIC fuzz_finding fw_cases PRIVATE CLI11::CLI11 testbed_warnings)

add_library(fuzz_sat_target STATIC sat/sat_target.cpp)
target_link_libraries(fuzz_sat_target PUBLIC fw_collision fw_cases fw_plugin oracle_cgal fuzz_finding PRIVATE testbed_warnings)

add_executable(fuzz_sat_replay)
target_link_libraries(fuzz_sat_replay PRIVATE fuzz_replay_driver fuzz_sat_target testbed_warnings)

if(TESTBED_FUZZ)
  add_executable(fuzz_sat sat/sat_target.cpp)
  target_compile_options(fuzz_sat PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_sat PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_sat PRIVATE fw_collision fw_cases fw_plugin oracle_cgal fuzz_finding testbed_warnings)
endif()

# The replay test is registered in tests/collision/CMakeLists.txt (testing is enabled after this folder).

# fuzz/bvh: the broad phase against brute force, Embree and the exact oracle (libFuzzer target only
# with TESTBED_FUZZ; its corpus replay is built by tests/bvh).
add_subdirectory(bvh)

# fuzz/scene: the scene loader, the world colliders and the shape codec (its corpus replay is
# registered in tests/scene).
add_subdirectory(scene)
