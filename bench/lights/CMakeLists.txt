# The lighting benchmark (bench/README.md) as a library: `testbed bench-lights` (testbed/bench_lights.cpp)
# is its command line. Built with testbed, whatever TESTBED_BUILD_BENCH says.
add_library(bench_lights STATIC bench_scene.cpp cull_stats.cpp floor.cpp shade_kernel.cpp rows.cpp run.cpp)
target_include_directories(bench_lights PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bench_lights PUBLIC fw_core PRIVATE fw_gpu fw_render fw_scene fw_cases oracle_cpu_shading
                      nlohmann_json::nlohmann_json testbed_warnings)
# bench/report.py writes the tables and plots (run.cpp runs it from the source tree).
target_compile_definitions(bench_lights PRIVATE TESTBED_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
