# tests/plugin: bring your own collider. The example plug-ins (examples/plugins) judged
# against the exact oracle; plug-ins that crash, hang, answer garbage or report another ABI version,
# each built here like a user's (include/testbed/collider_plugin.h alone); shrinking; the regression
# files data/regress*.jsonl replayed; and the `testbed collide / pairs --impl plugin:` command lines.
set(bad_names segfault hang garbage wrong_abi)  # BAD_MODE 1, 2, 3, 4 of bad_plugin.c
set(mode 1)
foreach(name IN LISTS bad_names)
  add_library(bad_plugin_${name} MODULE bad_plugin.c)
  set_target_properties(bad_plugin_${name} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} C_STANDARD 90 C_VISIBILITY_PRESET hidden
    INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/include)
  target_compile_definitions(bad_plugin_${name} PRIVATE BAD_MODE=${mode})
  math(EXPR mode "${mode} + 1")
endforeach()

# cutoff_sat: a box SAT with a bug that shows only at tiny scales (an absolute cut-off on axis
# length), built like a user's plug-in; the fuzz-finding-to-regression test hunts it.
add_library(cutoff_sat MODULE cutoff_sat.c)
set_target_properties(cutoff_sat PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} C_STANDARD 90 C_VISIBILITY_PRESET hidden
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(cutoff_sat PRIVATE m)
add_library(cutoff_sat_fixed MODULE cutoff_sat.c)  # the same with the bug fixed: the "after" build
set_target_properties(cutoff_sat_fixed PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} C_STANDARD 90 C_VISIBILITY_PRESET hidden
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(cutoff_sat_fixed PRIVATE CUTOFF_SAT_FIXED)
target_link_libraries(cutoff_sat_fixed PRIVATE m)

# The example plug-ins built unchanged against the version 1 header (abi1/: include/testbed/
# collider_plugin.h as ABI version 1 left it): what a user's old build is; abi_test.cpp runs them.
foreach(name corner_sat ericson_sat)
  get_target_property(source ${name} SOURCES)
  add_library(${name}_abi1 MODULE ${PROJECT_SOURCE_DIR}/examples/plugins/${source})
  set_target_properties(${name}_abi1 PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} C_STANDARD 90 C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden INCLUDE_DIRECTORIES ${CMAKE_CURRENT_SOURCE_DIR}/abi1)
  target_link_libraries(${name}_abi1 PRIVATE m)
endforeach()

# gjk_epa built wrong on purpose (examples/plugins/gjk_epa.c, GJK_EPA_FLAW): the normal reversed
# (flipped), the depth 10% too deep (deep); contact_plugin_test.cpp and contact_cli.cmake catch them.
set(flaw 1)
foreach(name flipped deep)
  add_library(gjk_epa_${name} MODULE ${PROJECT_SOURCE_DIR}/examples/plugins/gjk_epa.c)
  set_target_properties(gjk_epa_${name} PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} C_STANDARD 99 C_VISIBILITY_PRESET hidden
    INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/include)
  target_compile_definitions(gjk_epa_${name} PRIVATE GJK_EPA_FLAW=${flaw})
  target_link_libraries(gjk_epa_${name} PRIVATE m)
  math(EXPR flaw "${flaw} + 1")
endforeach()

add_executable(plugin_tests plugin_test.cpp abi_test.cpp contact_plugin_test.cpp)
target_link_libraries(plugin_tests PRIVATE fw_plugin fw_differential fw_cases oracle_cgal GTest::gtest_main testbed_warnings)
target_compile_definitions(plugin_tests PRIVATE
  CORNER_SAT_PLUGIN="$<TARGET_FILE:corner_sat>" ERICSON_SAT_PLUGIN="$<TARGET_FILE:ericson_sat>"
  CUTOFF_SAT_PLUGIN="$<TARGET_FILE:cutoff_sat>"
  CORNER_SAT_ABI1_PLUGIN="$<TARGET_FILE:corner_sat_abi1>" ERICSON_SAT_ABI1_PLUGIN="$<TARGET_FILE:ericson_sat_abi1>"
  GJK_EPA_PLUGIN="$<TARGET_FILE:gjk_epa>" GJK_EPA_FLIPPED_PLUGIN="$<TARGET_FILE:gjk_epa_flipped>"
  GJK_EPA_DEEP_PLUGIN="$<TARGET_FILE:gjk_epa_deep>"
  SEGFAULT_PLUGIN="$<TARGET_FILE:bad_plugin_segfault>" HANG_PLUGIN="$<TARGET_FILE:bad_plugin_hang>"
  GARBAGE_PLUGIN="$<TARGET_FILE:bad_plugin_garbage>" WRONG_ABI_PLUGIN="$<TARGET_FILE:bad_plugin_wrong_abi>"
  PLUGIN_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
if(TESTBED_SANITIZE)
  target_compile_definitions(plugin_tests PRIVATE TESTBED_SANITIZED)
endif()
add_dependencies(plugin_tests corner_sat ericson_sat corner_sat_abi1 ericson_sat_abi1 gjk_epa gjk_epa_flipped gjk_epa_deep cutoff_sat bad_plugin_segfault bad_plugin_hang bad_plugin_garbage bad_plugin_wrong_abi)
gtest_discover_tests(plugin_tests PROPERTIES ENVIRONMENT "TESTBED_VALIDATION=1" TIMEOUT 300)

if(TARGET testbed)
  add_test(NAME PluginCli.CollidePairsShrinkAndFailuresThroughTheCommandLine
           COMMAND ${CMAKE_COMMAND} -DTESTBED=$<TARGET_FILE:testbed> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
                   -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data
                   -DCORNER=$<TARGET_FILE:corner_sat> -DERICSON=$<TARGET_FILE:ericson_sat>
                   -DSEGFAULT=$<TARGET_FILE:bad_plugin_segfault> -DHANG=$<TARGET_FILE:bad_plugin_hang>
                   -DGARBAGE=$<TARGET_FILE:bad_plugin_garbage> -DWRONG_ABI=$<TARGET_FILE:bad_plugin_wrong_abi>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/plugin_cli.cmake)
  set_tests_properties(PluginCli.CollidePairsShrinkAndFailuresThroughTheCommandLine PROPERTIES TIMEOUT 300)
endif()
if(TARGET testbed)
  # collide --contacts with the contact plug-in and its flawed builds: judged, shrunk, regressed.
  add_test(NAME ContactPluginCli.FlawedContactsAreCaughtShrunkAndRegressed
           COMMAND ${CMAKE_COMMAND} -DTESTBED=$<TARGET_FILE:testbed> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/contact_cli
                   -DGJK=$<TARGET_FILE:gjk_epa> -DFLIPPED=$<TARGET_FILE:gjk_epa_flipped>
                   -DDEEP=$<TARGET_FILE:gjk_epa_deep> -DCORNER=$<TARGET_FILE:corner_sat>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/contact_cli.cmake)
  set_tests_properties(ContactPluginCli.FlawedContactsAreCaughtShrunkAndRegressed PROPERTIES TIMEOUT 300)
endif()
if(TARGET fuzz_sat_replay)
  # The SAT fuzz target with a plug-in under test: the corpus finds the corner SAT's shear bug.
  add_test(NAME PluginFuzz.CornerSatUnderTestIsCaughtByTheSatCorpus
           COMMAND ${CMAKE_COMMAND} -DREPLAY=$<TARGET_FILE:fuzz_sat_replay> -DCORPUS=${PROJECT_SOURCE_DIR}/fuzz/corpus/sat
                   -DCORNER=$<TARGET_FILE:corner_sat> -DWRONG_ABI=$<TARGET_FILE:bad_plugin_wrong_abi>
                   -DFLIPPED=$<TARGET_FILE:gjk_epa_flipped> -P ${CMAKE_CURRENT_SOURCE_DIR}/plugin_fuzz.cmake)
  set_tests_properties(PluginFuzz.CornerSatUnderTestIsCaughtByTheSatCorpus PROPERTIES TIMEOUT 300)
endif()
if(TARGET fuzz_sat_replay AND TARGET testbed)
  # From a fuzz finding to a regression line with the tiny-scale bug of cutoff_sat (fuzz_to_regression.cmake).
  add_test(NAME PluginFuzz.TinyScaleFindingReplaysShrinksAndRegressesInCollide
           COMMAND ${CMAKE_COMMAND} -DREPLAY=$<TARGET_FILE:fuzz_sat_replay> -DTESTBED=$<TARGET_FILE:testbed>
                   -DCUTOFF=$<TARGET_FILE:cutoff_sat> -DFIXED=$<TARGET_FILE:cutoff_sat_fixed>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/fuzz_to_regression
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_to_regression.cmake)
  set_tests_properties(PluginFuzz.TinyScaleFindingReplaysShrinksAndRegressesInCollide PROPERTIES TIMEOUT 300)
  # The replay driver's command line, --keep-going and --print-cases (replay_driver.cmake).
  add_test(NAME FuzzReplay.BadPathsExitTwoKeepGoingCountsAndCaseLinesAreInputs
           COMMAND ${CMAKE_COMMAND} -DREPLAY=$<TARGET_FILE:fuzz_sat_replay> -DCUTOFF=$<TARGET_FILE:cutoff_sat>
                   -DCORPUS=${PROJECT_SOURCE_DIR}/fuzz/corpus/sat -DWORK=${CMAKE_CURRENT_BINARY_DIR}/replay_driver
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/replay_driver.cmake)
  set_tests_properties(FuzzReplay.BadPathsExitTwoKeepGoingCountsAndCaseLinesAreInputs PROPERTIES TIMEOUT 300)
  # --stats-json, --json and --only-wrong on a plug-in whose support and bug are known (stats_cli.cmake).
  add_test(NAME CollideStats.UnsupportedFalsePositivesAndOnlyWrongForAKnownPlugin
           COMMAND ${CMAKE_COMMAND} -DTESTBED=$<TARGET_FILE:testbed> -DCUTOFF=$<TARGET_FILE:cutoff_sat>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/stats_cli -P ${CMAKE_CURRENT_SOURCE_DIR}/stats_cli.cmake)
  set_tests_properties(CollideStats.UnsupportedFalsePositivesAndOnlyWrongForAKnownPlugin PROPERTIES TIMEOUT 300)
endif()
