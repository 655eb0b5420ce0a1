# The command line of every `testbed` subcommand (CLI11): --help, unknown and missing options, values
# out of range or outside their choices, each with the exit code of DESIGN.md and a message that names
# the option.
if(TARGET testbed)
  add_test(NAME TestbedCli.EveryCommandHelpsAndRejectsBadOptionsWithExitTwo
           COMMAND ${CMAKE_COMMAND} -DTESTBED=$<TARGET_FILE:testbed> -DSOURCE=${CMAKE_SOURCE_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work -P ${CMAKE_CURRENT_SOURCE_DIR}/command_line.cmake)
  set_tests_properties(TestbedCli.EveryCommandHelpsAndRejectsBadOptionsWithExitTwo PROPERTIES TIMEOUT 300)
endif()
