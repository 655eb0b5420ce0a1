# CTest script: the fuzz replay driver as a command (docs/commands.md, "Fuzz replay drivers"):
# --help exits 0; a missing path, an unreadable file and an option typo exit 2 naming what failed,
# before any input runs; without --keep-going the first finding stops the run (exit 1), with it every
# finding is counted (the count equals the case lines written); --print-cases turns inputs into case
# lines that, replayed as inputs, find the same finding.
# cmake -DREPLAY=... -DCUTOFF=... -DCORPUS=... -DWORK=... -P replay_driver.cmake
include(${CMAKE_CURRENT_LIST_DIR}/../cli/script_checks.cmake)
macro(replay)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env TESTBED_FUZZ_PLUGIN=${CUTOFF} ${REPLAY} ${ARGN}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
endmacro()

replay(--help)
if(NOT rc EQUAL 0 OR NOT out MATCHES "--keep-going" OR NOT out MATCHES "--random")
  fail("--help: exit ${rc}\n${out}${err}")
endif()
replay(${CORPUS} ${WORK}/no_such_input)
if(NOT rc EQUAL 2 OR NOT err MATCHES "no_such_input: no such file or directory" OR out MATCHES "replayed")
  fail("a missing path: exit ${rc} (want 2, naming it, before any input runs)\n${out}${err}")
endif()
file(WRITE ${WORK}/locked "x")
file(CHMOD ${WORK}/locked PERMISSIONS OWNER_WRITE)
execute_process(COMMAND test -r ${WORK}/locked RESULT_VARIABLE readable)
if(NOT readable EQUAL 0)  # root reads any file: the check only means something for other users
  replay(${WORK}/locked)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "locked: cannot read")
    fail("an unreadable file: exit ${rc} (want 2, naming it)\n${err}")
  endif()
endif()
replay(--keep-goign ${CORPUS})
if(NOT rc EQUAL 2 OR NOT err MATCHES "keep-goign")
  fail("an option typo: exit ${rc} (want 2, naming it)\n${err}")
endif()
replay()
if(NOT rc EQUAL 2 OR NOT err MATCHES "no inputs")
  fail("no inputs: exit ${rc} (want 2)\n${err}")
endif()

replay(--random 1000 --seed 5 --findings ${WORK}/first.jsonl)
file(STRINGS ${WORK}/first.jsonl first)
list(LENGTH first n_first)
if(NOT rc EQUAL 1 OR NOT out MATCHES "replayed ([0-9]+) of 1000 inputs, 1 findings" OR NOT n_first EQUAL 1)
  fail("without --keep-going the first finding must end the run (exit ${rc}, ${n_first} lines):\n${out}")
elseif(CMAKE_MATCH_1 EQUAL 1000)
  fail("the run went on after its finding:\n${out}")
endif()
replay(--random 1000 --seed 5 --keep-going --findings ${WORK}/all.jsonl)
file(STRINGS ${WORK}/all.jsonl all)
list(LENGTH all n_all)
if(NOT rc EQUAL 1 OR NOT out MATCHES "replayed 1000 of 1000 inputs, ([0-9]+) findings" OR NOT CMAKE_MATCH_1 EQUAL n_all
   OR n_all LESS 2)
  fail("--keep-going: exit ${rc}, ${n_all} case lines:\n${out}")
else()
  list(GET all 0 first_of_all)
  if(NOT first_of_all STREQUAL first)
    fail("--keep-going's first finding differs from the stopping run's")
  endif()
endif()

# --print-cases turns corpus inputs into case lines; the finding's case line, as an input, finds it again.
replay(--print-cases ${CORPUS})
string(REGEX MATCHALL "\n" newlines "${out}")
list(LENGTH newlines n_printed)
if(NOT rc EQUAL 0 OR n_printed LESS 100 OR NOT out MATCHES "^\\{\"a\": \\{\"type\": ")
  fail("--print-cases: exit ${rc}, ${n_printed} lines\n${err}")
endif()
file(WRITE ${WORK}/as_input "${first}")
replay(${WORK}/as_input)
if(NOT rc EQUAL 1 OR NOT err MATCHES "finding in [^\n]*as_input: plug-in cutoff_sat 1 at scale")
  fail("the finding's case line as a fuzz input: exit ${rc}\n${out}${err}")
endif()

finish("replay-driver")
