# fw::cases: collision cases as data. The case file format of docs/formats.md (parse/format), the
# seeded random source (RandomSource: an engine or the fuzzer's bytes), the generator families behind
# `testbed collide --generate` and the random mixed-shape scenes and rays of `testbed bvh-check`.
# Linked by testbed, the tests, the fuzz targets and the benchmarks, so that every one of them
# draws the same cases from the same seed.
fw_add_module(cases SOURCES src/cases.cpp src/random_source.cpp src/random_scene.cpp src/random_render_scene.cpp src/exact_scale.cpp src/hull_cases.cpp src/cylinder_cases.cpp PUBLIC_DEPS fw_collision PRIVATE_DEPS fw_json)
