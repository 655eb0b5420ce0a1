# fw::cases: collision cases as data. The case file format of DESIGN.md (parse/format), the seeded
# random source (Draw: an engine or the fuzzer's bytes), the generator families behind
# `testbed collide --generate` and the random mixed-shape scenes and rays of `testbed bvh-check`.
# Linked by testbed, the tests, the fuzz targets and the benchmarks, so that every one of them
# draws the same cases from the same seed.
add_library(fw_cases src/cases.cpp src/random_scene.cpp)
add_library(fw::cases ALIAS fw_cases)
target_include_directories(fw_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fw_cases PUBLIC fw_collision PRIVATE fw_json testbed_warnings)
