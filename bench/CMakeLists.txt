# Google Benchmark programs (bench/README.md): the narrow phase against FCL and Bullet, the broad
# phase and rays against Bullet's dbvt and Embree. scripts/bench.sh builds and runs them; the quick
# smoke test (bench_quick) runs that script with tiny sizes.
if(NOT fcl_FOUND)
  message(FATAL_ERROR "bench/: FCL not found (Debian libfcl-dev; or configure with -DTESTBED_BUILD_BENCH=OFF)")
endif()
if(NOT BULLET_FOUND)
  message(FATAL_ERROR "bench/: Bullet not found (Debian libbullet-dev; or configure with -DTESTBED_BUILD_BENCH=OFF)")
endif()

# Bullet's config (Debian 3.24, single precision) sets variables with paths relative to its root.
add_library(bench_bullet INTERFACE)
target_include_directories(bench_bullet SYSTEM INTERFACE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
target_link_libraries(bench_bullet INTERFACE BulletCollision LinearMath)
target_compile_definitions(bench_bullet INTERFACE ${BULLET_DEFINITIONS})

# What both programs share: flags, help, the check that fails the run loudly.
add_library(bench_common STATIC src/bench_common.cpp)
target_include_directories(bench_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(bench_common PUBLIC benchmark::benchmark fw_cases fw_collision PRIVATE testbed_warnings)

add_executable(bench_narrow src/narrow_main.cpp src/pair_sets.cpp src/narrow_peers.cpp src/contact_peers.cpp)
target_link_libraries(bench_narrow PRIVATE bench_common oracle_cgal fcl bench_bullet testbed_warnings)

# The collision step of fw::world and its Bullet peer (src/step_peers.*): bench_broad's step rows
# time them, bench_world checks them pair for pair and measures the world's resident set.
add_library(bench_step STATIC src/step_peers.cpp)
target_link_libraries(bench_step PUBLIC bench_common fw_world bench_bullet PRIVATE testbed_warnings)

add_executable(bench_broad src/broad_main.cpp src/broad_scene.cpp src/broad_peers.cpp src/broad_rays.cpp src/broad_step.cpp)
target_link_libraries(bench_broad PRIVATE bench_common bench_step oracle_embree embree bench_bullet Threads::Threads
                                          testbed_warnings)
# The many-cores rows (--threads): the peers' placement on TBB too (it comes with Embree).
find_package(TBB QUIET CONFIG)
if(TBB_FOUND)
  target_link_libraries(bench_broad PRIVATE TBB::tbb)
  target_compile_definitions(bench_broad PRIVATE BENCH_HAVE_TBB=1)
endif()

add_executable(bench_world src/world_main.cpp)
target_link_libraries(bench_world PRIVATE bench_step testbed_warnings)
# The debugger's line buffer (bench/debug/).
add_subdirectory(debug)

if(TESTBED_BUILD_TESTS)
  # The smoke test: both programs at tiny sizes through scripts/bench.sh (no build, no timing
  # assertions); it fails when a pair count disagrees or an output (JSON, CSV, PNG) is missing.
  enable_testing()
  add_test(NAME bench_quick
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/bench.sh --quick --no-build --build-dir ${PROJECT_BINARY_DIR}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/quick)
  set_tests_properties(bench_quick PROPERTIES TIMEOUT 600 LABELS bench)
  # bench_world at a small size: its check pass fails the run when ours and Bullet's pairs differ.
  add_test(NAME BenchWorld.PairsEqualBulletOnASmallScene COMMAND bench_world --statics=2000 --movers=50 --frames=100)
  set_tests_properties(BenchWorld.PairsEqualBulletOnASmallScene PROPERTIES TIMEOUT 120 LABELS bench)
endif()
