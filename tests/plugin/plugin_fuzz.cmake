# CTest script: the SAT fuzz target's replay driver with TESTBED_FUZZ_PLUGIN set. The corpus holds
# sheared boxes, so the corner SAT must be caught (an abort naming the plug-in and printing the case);
# a plug-in of another ABI version must be refused with exit 2; the contact plug-in built with its
# normal reversed is caught by the contact check (fuzz/sat judges testbed_contact too).
# cmake -DREPLAY=... -DCORPUS=... -DCORNER=... -DWRONG_ABI=... -DFLIPPED=... -P plugin_fuzz.cmake
execute_process(COMMAND ${CMAKE_COMMAND} -E env TESTBED_FUZZ_PLUGIN=${CORNER} ${REPLAY} ${CORPUS}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 240)
if(rc EQUAL 0 OR NOT err MATCHES "plug-in corner_sat [01]( at scale 2\\^-?[0-9]+)?, oracle [01] outside the band" OR NOT err MATCHES "\"world\"")
  message(FATAL_ERROR "the corner SAT under the fuzz target was not caught: exit ${rc}\n${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env TESTBED_FUZZ_PLUGIN=${WRONG_ABI} ${REPLAY} ${CORPUS}
                RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 60)
if(NOT rc EQUAL 2 OR NOT err MATCHES "ABI version 999")
  message(FATAL_ERROR "a wrong-ABI plug-in under the fuzz target: exit ${rc}\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env TESTBED_FUZZ_PLUGIN=${FLIPPED} ${REPLAY} ${CORPUS}
                RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 240)
if(NOT rc EQUAL 1 OR NOT err MATCHES "plug-in gjk_epa's contact is wrong outside the contact band: separation error [^\n]*normal excess")
  message(FATAL_ERROR "the reversed-normal contact plug-in under the fuzz target was not caught: exit ${rc}\n${err}")
endif()
