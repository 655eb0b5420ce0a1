# The command line of every `testbed` subcommand (CLI11): --help, unknown and missing options, values
# out of range or outside their choices, each with the exit code of docs/commands.md and a message that names
# the option.
if(TARGET testbed)
  add_test(NAME TestbedCli.EveryCommandHelpsAndRejectsBadOptionsWithExitTwo
           COMMAND ${CMAKE_COMMAND} -DTESTBED=$<TARGET_FILE:testbed> -DSOURCE=${CMAKE_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -P ${CMAKE_CURRENT_SOURCE_DIR}/command_line.cmake)
  set_tests_properties(TestbedCli.EveryCommandHelpsAndRejectsBadOptionsWithExitTwo PROPERTIES TIMEOUT 300)
endif()
# `testbed bench-lights --quick`: the lighting benchmark's smoke test (rows, columns and the
# properties of its measured coverage; no timing is checked), with the validation layer on.
if(TARGET testbed)
  add_test(NAME BenchLights.QuickRunWritesEveryRowWithSaneCoverage
           COMMAND ${CMAKE_COMMAND} -DTESTBED=$<TARGET_FILE:testbed> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/bench_lights
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/bench_lights_quick.cmake)
  set_tests_properties(BenchLights.QuickRunWritesEveryRowWithSaneCoverage PROPERTIES
                       ENVIRONMENT "TESTBED_VALIDATION=1" TIMEOUT 600 LABELS bench)
endif()
# scripts/fuzz.sh and scripts/campaign.sh: --help before anything, bad arguments exit 2 (scripts.cmake).
add_test(NAME Scripts.FuzzAndCampaignHelpFirstAndRefuseBadArgumentsWithExitTwo
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/scripts
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/scripts.cmake)
