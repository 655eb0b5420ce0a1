# The command-line contract of `testbed` (docs/commands.md: exit 0 ok, 1 a check failed, 2 bad input or
# usage), checked for every subcommand against the synopses and flags that docs/commands.md and the README
# document, written out here by hand:
#   - `testbed <cmd> --help` exits 0 and prints "usage: testbed <cmd> <synopsis>" and every flag;
#   - an unknown flag exits 2 and the message names it;
#   - a missing required option or argument exits 2 and the message names it;
#   - a number out of its range, or a value outside its choices, exits 2 naming the option, before
#     the command does anything (no output file appears).
# Plus the program itself: --help and `help` list every command (exit 0), no command or an unknown
# one exits 2, an option given twice keeps its last value, and --name=value works.
# cmake -DTESTBED=<testbed> -DSOURCE=<source dir> -DWORK=<scratch dir> -P command_line.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(scene ${SOURCE}/scenes/shapes.json)
set(shapes ${SOURCE}/tests/bvh/data/shapes.jsonl)
set(rays ${SOURCE}/tests/bvh/data/rays.jsonl)
set(failures 0)

# fail(<message>): report one failure and count it (in the caller's `failures`).
function(fail what)
  message(SEND_ERROR "${what}")
  math(EXPR failures "${failures} + 1")
  set(failures ${failures} PARENT_SCOPE)
endfunction()

# expect_contains(<text> <needle> <message>): fail(<message>) unless <text> contains <needle>.
function(expect_contains text needle what)
  string(FIND "${text}" "${needle}" pos)
  if(pos LESS 0)
    fail("${what}")
  endif()
  set(failures ${failures} PARENT_SCOPE)
endfunction()

# run(<expected exit> <text that must appear in stdout+stderr or ""> args...)
function(run expected_rc needle)
  execute_process(COMMAND ${TESTBED} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  set(text "${out}${err}")
  string(JOIN " " command ${ARGN})
  if(NOT rc STREQUAL "${expected_rc}")
    fail("testbed ${command}: exit '${rc}', expected ${expected_rc}\n${text}")
  elseif(NOT "${needle}" STREQUAL "")
    expect_contains("${text}" "${needle}" "testbed ${command}: exit ${rc} as expected, but the output lacks '${needle}':\n${text}")
  endif()
  set(failures ${failures} PARENT_SCOPE)
  set(last_out "${out}" PARENT_SCOPE)
endfunction()

# help(<cmd> <synopsis> <flag>...): exit 0, the usage line, every flag.
function(help cmd synopsis)
  run(0 "usage: testbed ${cmd} ${synopsis}\n" ${cmd} --help)
  foreach(flag IN LISTS ARGN)
    expect_contains("${last_out}" "${flag}" "testbed ${cmd} --help does not list ${flag}:\n${last_out}")
  endforeach()
  set(failures ${failures} PARENT_SCOPE)
endfunction()

# ---- the program ----
set(commands bench-lights bvh-check collide make-assets merge-stats pairs random-scenes raycast render scene-check view)
foreach(form --help -h help)
  run(0 "usage: testbed <command>" ${form})
  foreach(cmd IN LISTS commands)
    expect_contains("${last_out}" "  ${cmd} " "testbed ${form} does not list ${cmd}:\n${last_out}")
  endforeach()
endforeach()
run(2 "usage: testbed <command>")
run(2 "unknown command 'no-such-command'" no-such-command)
run(2 "--no-such-flag" --no-such-flag)

# ---- render ----
help(render "SCENE.json --out FILE.png [options]" --out --view --width --height --device --validation --colliders
     --depth-mode --dump-contacts)
run(2 "--no-such-flag" render ${scene} --out ${WORK}/r.png --no-such-flag)
run(2 "--out" render ${scene})
run(2 "SCENE.json" render --out ${WORK}/r.png)
foreach(bad "--width;0" "--width;16385" "--height;0" "--width;wide" "--view;sideways" "--depth-mode;wire")
  list(GET bad 0 flag)
  run(2 "${flag}" render ${scene} --out ${WORK}/r.png ${bad})
endforeach()
run(2 "--dump-contacts ${WORK}/no-such-dir/c.jsonl" render ${scene} --out ${WORK}/r.png --dump-contacts
    ${WORK}/no-such-dir/c.jsonl)
if(EXISTS ${WORK}/r.png)
  fail("testbed render wrote ${WORK}/r.png although its command line was rejected")
endif()

# ---- view (every error here is found before a window or a display is needed) ----
help(view "SCENE.json [options]" --frames --width --height --device --resize-every --validation --colliders
     --depth-mode --dump-contacts)
run(2 "--no-such-flag" view ${scene} --no-such-flag)
run(2 "SCENE.json" view --frames 1)
foreach(bad "--width;0" "--height;16385" "--frames;-1" "--frames;1000000001" "--resize-every;-2" "--depth-mode;xrays")
  list(GET bad 0 flag)
  run(2 "${flag}" view ${scene} ${bad})
endforeach()

# ---- scene-check ----
help(scene-check "SCENE.json")
run(2 "--no-such-flag" scene-check ${scene} --no-such-flag)
run(2 "SCENE.json" scene-check)
run(2 "unexpected.json" scene-check ${scene} unexpected.json)

# ---- make-assets ----
help(make-assets "--out DIR" --out)
run(2 "--no-such-flag" make-assets --out ${WORK}/assets --no-such-flag)
run(2 "--out" make-assets)
if(EXISTS ${WORK}/assets)
  fail("testbed make-assets created ${WORK}/assets although its command line was rejected")
endif()

# ---- collide ----
help(collide "--cases FILE.jsonl [--impl [NAME=]robust|legacy|plugin:PATH.so]... [--oracle cgal] [--json] [--stats] [--stats-json FILE.json] [--only-wrong] [--check-regressions] [--shrink OUT.jsonl] [--regress FILE.jsonl] [--plugin-timeout-ms MS] [--shard I/N] [--contacts [--manifold]] | --generate N --seed S [--families F,...] [--types T,...] [--shard I/N] [--out FILE.jsonl | --oracle cgal ...]"
     --cases --impl --oracle --json --stats --stats-json --only-wrong --check-regressions --shrink --regress
     --plugin-timeout-ms --shard --contacts --manifold
     --generate --seed --families --types --out)
run(2 "--no-such-flag" collide --generate 1 --no-such-flag)
run(2 "--cases" collide)
run(2 "--manifold goes with --contacts" collide --generate 1 --manifold)
run(2 "--manifold: only robust answers manifolds" collide --generate 1 --contacts --manifold --impl legacy)
foreach(bad "--generate;-1" "--generate;1000000001" "--seed;-1" "--impl;fast" "--oracle;bullet" "--shard;0/4"
            "--shard;5/4" "--shard;1-4" "--families;no_such_family" "--types;cube" "--stats" "--impl;bad name=robust")
  list(GET bad 0 flag)
  run(2 "${flag}" collide --generate 1 --out ${WORK}/cases.jsonl ${bad})
endforeach()
if(EXISTS ${WORK}/cases.jsonl)
  fail("testbed collide wrote ${WORK}/cases.jsonl although its command line was rejected")
endif()

# ---- merge-stats ----
help(merge-stats "FILE.json... [--out MERGED.json]" --out)
run(2 "FILE" merge-stats)
run(2 "no_such.json: cannot read" merge-stats ${WORK}/no_such.json)
file(WRITE ${WORK}/not_stats.json "{\"cases\": 3}")
run(2 "not_stats.json: /wrong_cases: expected a count" merge-stats ${WORK}/not_stats.json)

# ---- bvh-check (every option has a default, so none is required) ----
help(bvh-check "--objects N --rays R --seed S [--threads T] [--skip-oracle]"
     --objects --rays --seed --threads --skip-oracle)
run(2 "--no-such-flag" bvh-check --objects 1 --rays 1 --skip-oracle --no-such-flag)
foreach(bad "--objects;-1" "--objects;50000001" "--rays;500000001" "--seed;-1" "--threads;1025")
  list(GET bad 0 flag)
  run(2 "${flag}" bvh-check --objects 1 --rays 1 --skip-oracle ${bad})
endforeach()
# The last of a repeated option wins; --name=value is the same as --name value.
run(0 "objects 7:" bvh-check --objects 3 --objects 7 --rays 1 --skip-oracle)
run(0 "objects 5:" bvh-check --objects=5 --rays=1 --seed=2 --skip-oracle)

# ---- bench-lights (every bad list item is refused before a device is opened) ----
help(bench-lights "[--modes M,...] [--counts 1,4,...] [--sizes WxH,...] [--sweeps ...] [--out DIR] [options]"
     --modes --counts --sizes --width --height --sweeps --out --radius --coverage --min-frames --slow-frames
     --slow-frame-ms --max-seconds --quick --device --validation --bandwidth-gbs --peak-gflops)
run(2 "--no-such-flag" bench-lights --out ${WORK}/bl --no-such-flag)
foreach(bad "--counts;0" "--counts;1,,4" "--counts;1048577" "--counts;four" "--sizes;1280" "--sizes;0x10"
            "--sweeps;fixed" "--modes;deferred-magic" "--width;16385" "--radius;0" "--width;64"
            "--peak-gflops;-1")
  list(GET bad 0 flag)
  run(2 "${flag}" bench-lights --out ${WORK}/bl ${bad})
endforeach()
if(EXISTS ${WORK}/bl)
  fail("testbed bench-lights created ${WORK}/bl although its command line was rejected")
endif()

# ---- random-scenes ----
help(random-scenes "[--count N] [--seed S] [--out DIR] [--width W] [--height H]" --count --seed --out --width --height)
foreach(bad "--count;0" "--width;16385" "--seed;-1")
  list(GET bad 0 flag)
  run(2 "${flag}" random-scenes --out ${WORK}/rs ${bad})
endforeach()

# ---- pairs ----
help(pairs "--shapes FILE.jsonl [--json] [--impl [NAME=]robust|legacy|plugin:PATH.so]... [--oracle cgal] [--plugin-timeout-ms MS]"
     --shapes --json --impl --oracle --plugin-timeout-ms)
run(2 "--oracle" pairs --shapes ${shapes} --oracle bullet)
run(2 "--no-such-flag" pairs --shapes ${shapes} --no-such-flag)
run(2 "--shapes" pairs --json)
run(2 "--impl" pairs --shapes ${shapes} --impl fast)

# ---- raycast ----
help(raycast "--shapes FILE.jsonl --rays FILE.jsonl [--json] [--any]" --shapes --rays --json --any)
run(2 "--no-such-flag" raycast --shapes ${shapes} --rays ${rays} --no-such-flag)
run(2 "--shapes" raycast --rays ${rays})
run(2 "--rays" raycast --shapes ${shapes})

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} command-line check(s) failed")
endif()
