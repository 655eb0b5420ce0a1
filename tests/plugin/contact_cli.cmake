# CTest script: `testbed collide --contacts` with contact plug-ins (ABI 2), through the real program.
#  - the reversed-normal build of gjk_epa is wrong on the generated cases (exit 1); --shrink writes
#    one line per wrong case, each marked "contact_rule": "normal", and replaying that file the
#    flawed build is wrong on every line while the right build and robust are right on all of them;
#  - robust's contacts shrink by the same path (nothing wrong: an empty file, exit 0);
#  - the too-deep build shrinks to "contact_rule": "separation"; --regress appends new cases only;
#  - an implementation without contacts (legacy, a plug-in without testbed_contact) and two --impl
#    are refused with exit 2.
# cmake -DTESTBED=... -DWORK=... -DGJK=... -DFLIPPED=... -DDEEP=... -DCORNER=... -P contact_cli.cmake
include(${CMAKE_CURRENT_LIST_DIR}/../cli/script_checks.cmake)

set(gen --generate 8 --seed 5 --contacts --oracle cgal)
execute_process(COMMAND ${TESTBED} collide ${gen} --impl plugin:${FLIPPED} --shrink ${WORK}/flipped.jsonl
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
string(REGEX MATCHALL " WRONG\n" wrongLines "${out}")
list(LENGTH wrongLines wrong)
file(STRINGS ${WORK}/flipped.jsonl shrunk)
list(LENGTH shrunk lines)
if(NOT rc EQUAL 1 OR wrong LESS 2 OR NOT out MATCHES "8 cases, ${wrong} wrong")
  fail("flipped normal: exit ${rc} (want 1), ${wrong} WRONG lines\n${out}${err}")
endif()
if(lines LESS 1 OR lines GREATER wrong)
  fail("flipped normal: ${lines} shrunk lines for ${wrong} wrong cases")
endif()
foreach(line IN LISTS shrunk)
  if(NOT line MATCHES "\"answer\": \"contact\", \"contact_rule\": \"normal\", \"source_index\": [0-7]}$")
    fail("a shrunk line without its rule: ${line}")
  endif()
endforeach()

# The shrunk cases replayed: still wrong for the flawed build, right for the right one and robust.
execute_process(COMMAND ${TESTBED} collide --cases ${WORK}/flipped.jsonl --contacts --oracle cgal --impl plugin:${FLIPPED}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1 OR NOT out MATCHES "\n${lines} cases, ${lines} wrong")
  fail("replaying the shrunk cases on the flawed build: exit ${rc}\n${out}${err}")
endif()
foreach(impl plugin:${GJK} robust)
  execute_process(COMMAND ${TESTBED} collide --cases ${WORK}/flipped.jsonl --contacts --oracle cgal --impl ${impl}
                          --shrink ${WORK}/none.jsonl
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  file(READ ${WORK}/none.jsonl none)
  if(NOT rc EQUAL 0 OR NOT out MATCHES "\n${lines} cases, 0 wrong" OR NOT none STREQUAL "")
    fail("replaying the shrunk cases with ${impl}: exit ${rc}, shrunk '${none}'\n${out}${err}")
  endif()
endforeach()

# The too-deep build: wrong by the separation; --regress appends the new cases once.
foreach(round 1 2)
  execute_process(COMMAND ${TESTBED} collide ${gen} --impl plugin:${DEEP} --regress ${WORK}/regress.jsonl
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  file(STRINGS ${WORK}/regress.jsonl kept)
  list(LENGTH kept n${round})
  if(NOT rc EQUAL 1)
    fail("too deep, round ${round}: exit ${rc}\n${out}${err}")
  endif()
endforeach()
if(n1 LESS 1 OR NOT n1 EQUAL n2 OR NOT err MATCHES "0 new regression cases appended")
  fail("--regress: ${n1} lines after the first run, ${n2} after the second\n${err}")
endif()
foreach(line IN LISTS kept)
  if(NOT line MATCHES "\"contact_rule\": \"separation\"")
    fail("a too-deep line not wrong by its separation: ${line}")
  endif()
endforeach()

# Refused before any case: no contacts, or more than one implementation.
foreach(impl legacy plugin:${CORNER})
  execute_process(COMMAND ${TESTBED} collide ${gen} --impl ${impl} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "answers no contacts" OR NOT out STREQUAL "")
    fail("--contacts --impl ${impl}: exit ${rc} (want 2)\n${out}${err}")
  endif()
endforeach()
execute_process(COMMAND ${TESTBED} collide ${gen} --impl robust --impl plugin:${GJK} RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "one --impl")
  fail("--contacts with two --impl: exit ${rc} (want 2)\n${err}")
endif()
finish("contact plug-in command-line")
