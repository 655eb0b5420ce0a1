# CTest script: `collide --generate` then `collide --cases --oracle cgal --json` must find 0 wrong
# (exit 0) and end with the summary line; a malformed line must give exit 2 naming the line; unknown
# keys are warned about; an inexact scale is refused; the generator's output is pinned (below).
execute_process(COMMAND ${TOOL} collide --generate 900 --seed 7 --out ${WORK}/gen.jsonl RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "generate failed: ${rc}")
endif()
execute_process(COMMAND ${TOOL} collide --cases ${WORK}/gen.jsonl --oracle cgal --json RESULT_VARIABLE rc OUTPUT_VARIABLE out)
string(REGEX MATCH "900 cases, 0 wrong, [0-9]+ in band\n$" summary "${out}")
if(NOT rc EQUAL 0 OR NOT summary)
  message(FATAL_ERROR "collide --oracle: rc ${rc}, summary not found")
endif()
string(FIND "${out}" "{\"index\": 0, \"collides\": " pos)
if(pos LESS 0)
  message(FATAL_ERROR "collide --json: no JSON result lines")
endif()
# case_file(NAME LINE RC STDERR-REGEX WHAT): `collide --cases` on a one-file NAME.jsonl holding LINE
# (lines joined by ";") must exit RC with stderr matching STDERR-REGEX.
function(case_file name text want_rc pattern what)
  string(REPLACE ";" "\n" text "${text}")
  file(WRITE ${WORK}/${name}.jsonl "${text}\n")
  execute_process(COMMAND ${TOOL} collide --cases ${WORK}/${name}.jsonl --oracle cgal RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL want_rc OR NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "${what}: rc ${rc} (want ${want_rc}), stderr ${err}")
  endif()
endfunction()
set(point "{\"type\": \"point\", \"params\": [0,0,0]}")
case_file(bad "{\"a\": ${point}, \"b\": ${point}};{\"a\": {\"type\": \"cube\"}}" 2 "bad.jsonl:2:" "malformed line")
case_file(nan "{\"a\": {\"type\": \"sphere\", \"params\": [0,0,0,1e39]}, \"b\": ${point}}" 2 "" "infinite radius")
# Unknown keys are warned about (with the line and JSON path) and change nothing; a scale that does
# not scale the pair exactly is exit 2 naming /scale.
case_file(typo "{\"a\": {\"type\": \"point\", \"params\": [0,0,0], \"eulerAngle\": [0,0,1]}, \"b\": ${point}}" 0
          "warning: [^\n]*typo.jsonl:1: /a/eulerAngle: unknown key \\(ignored\\)" "unknown key")
case_file(badscale "{\"a\": {\"type\": \"point\", \"params\": [1,0,0]}, \"b\": ${point}, \"scale\": 299}" 2
          "badscale.jsonl:1: /scale: " "inexact scale")
# The generator's bytes, pinned: the SHA-256 of `collide --generate 2200 --seed 7` (95 or 96 cases
# of each family). This is a regression pin, not an oracle: the hash was computed once from the generator
# (every draw sequenced, framework/cases/src/cases.cpp) and found equal in a GCC and a clang build;
# it says nothing about whether the cases are good (the 0-wrong check above does that), only that
# the same seed still gives the same cases, on every compiler. A change of draw order, or any change
# of the generator, shows here: then update the hash deliberately and say why in the commit.
# Updated once: the shape codec now writes negative zero as -0.0 ("-0" read back as +0); the cases
# are the same numbers, only those zeros' text changed (a5746cf5... before). Updated again: the
# cycle gained the six hull families after the scaled ones (17 families; the standard families'
# draws are unchanged, each case now comes at another index: be705376... before). And again: the six
# cylinder families after the hull ones (23 families, the same reason: 483ee7bc... before).
execute_process(COMMAND ${TOOL} collide --generate 2200 --seed 7 --out ${WORK}/pinned.jsonl RESULT_VARIABLE rc)
file(SHA256 ${WORK}/pinned.jsonl pinned)
set(expected bd86bcc1f2dfc20537a612ec3f64bd56be90885b1cb78f94d34174be174f614d)
if(NOT rc EQUAL 0 OR NOT pinned STREQUAL expected)
  message(FATAL_ERROR "collide --generate 2200 --seed 7 no longer gives the pinned cases: SHA-256 ${pinned}, pinned ${expected}")
endif()
