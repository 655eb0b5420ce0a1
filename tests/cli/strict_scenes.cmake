# Strictness of the scene commands (docs/commands.md, --strict): the unknown-key mutants of every
# shipped scene (written by scene_write_unknown_keys into DIR) are warned about by `testbed render`,
# each key with its JSON path, and refused by --strict (exit 2, the path named) in render,
# check-render and view, before anything is drawn.
#   NAME_all.json: every object with an unknown key: render warns about each path (exit 0), and
#                  render --strict lists each path (exit 2);
#   single.txt:    one mutant per kind of object: render, check-render and view --strict exit 2
#                  naming its path.
# cmake -DTESTBED=<testbed> -DDIR=<mutants> -DWORK=<scratch dir> -P strict_scenes.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(failures 0)

# check(<expected exit> <needle list var> args...): run testbed; the exit and every needle must match.
function(check expected needles)
  execute_process(COMMAND ${TESTBED} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 120)
  string(JOIN " " command ${ARGN})
  if(NOT rc STREQUAL "${expected}")
    message(SEND_ERROR "testbed ${command}: exit '${rc}', expected ${expected}\n${out}${err}")
    math(EXPR failures "${failures} + 1")
  endif()
  foreach(needle IN LISTS ${needles})
    string(FIND "${out}${err}" "${needle}" at)
    if(at LESS 0)
      message(SEND_ERROR "testbed ${command}: no \"${needle}\" in\n${out}${err}")
      math(EXPR failures "${failures} + 1")
    endif()
  endforeach()
  set(failures ${failures} PARENT_SCOPE)
endfunction()

file(GLOB all_scenes ${DIR}/*_all.json)
list(LENGTH all_scenes scene_count)
if(scene_count EQUAL 0)
  message(FATAL_ERROR "no mutants in ${DIR}")
endif()
set(keys 0)
foreach(scene IN LISTS all_scenes)
  string(REGEX REPLACE "\\.json$" ".paths" paths_file "${scene}")
  file(STRINGS ${paths_file} paths)
  set(warned "")
  set(refused "")
  foreach(path IN LISTS paths)
    list(APPEND warned "warning: ${scene}: ${path}: unknown key (ignored)")
    list(APPEND refused "${scene}: ${path}: unknown key (ignored)")
    math(EXPR keys "${keys} + 1")
  endforeach()
  check(0 warned render ${scene} --out ${WORK}/frame.png --width 8 --height 8)
  list(APPEND refused "warnings, errors under --strict")
  check(2 refused render ${scene} --out ${WORK}/strict.png --strict)
endforeach()
if(EXISTS ${WORK}/strict.png)
  message(SEND_ERROR "render --strict wrote an image for a scene it refused")
  math(EXPR failures "${failures} + 1")
endif()

file(STRINGS ${DIR}/single.txt singles)
list(LENGTH singles single_count)
foreach(line IN LISTS singles)
  string(REPLACE "|" ";" parts "${line}")
  list(GET parts 0 scene)
  list(GET parts 1 path)
  set(refused "${scene}: ${path}: unknown key (ignored)")
  check(2 refused render ${scene} --out ${WORK}/strict.png --strict)
  check(2 refused check-render ${scene} --keep ${WORK}/keep --strict)
  check(2 refused view ${scene} --strict)
endforeach()
message(STATUS "${scene_count} scenes, ${keys} unknown keys warned about and refused; ${single_count} single "
               "mutants refused by render, check-render and view --strict; ${failures} failures")
