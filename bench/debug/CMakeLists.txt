# bench_debug_lines: filling ColliderShow's line buffer for a mixed scene when every collider moves
# and when none does (Google Benchmark; docs/debugger.md, "Speed").
add_executable(bench_debug_lines lines_main.cpp)
target_link_libraries(bench_debug_lines PRIVATE fw_debug_lines fw_cases benchmark::benchmark testbed_warnings)
