# The smoke test of `testbed bench-lights --quick` (64x48, light counts 1 and 16, 3 frames; run with
# TESTBED_VALIDATION=1, so any validation message fails the command). No timing is checked: only
# that the run succeeds, writes its files, and that its rows hold properties the numbers must have
# whatever the device:
#   - the CSV header is the documented one; every mode has one row per sweep x count, and the modes
#     include forward, deferred and kernel;
#   - every row has 3 frames and a positive total time; the kernel's vs_kernel is 1;
#   - the measured lights per pixel is in [0, N] and the same for every mode at one point (one scene);
#   - fixed-radius: one radius for both counts, and more lights reach a pixel at 16 than at 1;
#   - fixed-coverage, surface-coverage and depth-complexity: the radius shrinks from 1 to 16 lights,
#     and at 16 the measured coverage is within a factor 2 of the default target (8 lights per pixel);
#   - with --bandwidth-gbs and --peak-gflops given, every row has a floor at least the time of writing
#     the image once at that bandwidth (W x H x 4 bytes), and a positive ratio to it.
# cmake -DTESTBED=<testbed> -DWORK=<scratch dir> -P bench_lights_quick.cmake
cmake_minimum_required(VERSION 3.20)  # list() keeps the empty fields of a CSV row, if() has IN_LIST
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${TESTBED} bench-lights --quick --out ${WORK} --bandwidth-gbs 10 --peak-gflops 100
                RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err TIMEOUT 600)
if(NOT rc STREQUAL "0")
  message(FATAL_ERROR "testbed bench-lights --quick: exit '${rc}'\n${out}${err}")
endif()
foreach(f lights.csv lights.json lights-fixed-radius-64x48.png lights-fixed-coverage-64x48.png
        lights-surface-coverage-64x48.png lights-depth-complexity-64x48.png)
  if(NOT EXISTS ${WORK}/${f})
    message(FATAL_ERROR "testbed bench-lights --quick did not write ${WORK}/${f}\n${out}${err}")
  endif()
endforeach()

set(problems "")  # one entry per failed property, reported together at the end

file(STRINGS ${WORK}/lights.csv lines)
list(POP_FRONT lines header)
set(columns device mode sweep width height lights radius avg_lights_per_pixel covered_pixels frames gbuffer_ms
    lighting_ms total_ms shading_ms ns_per_light_pixel ns_per_pixel_light vs_kernel wall_ms passes floor_ms vs_floor)
string(JOIN "," expected_header ${columns})
if(NOT header STREQUAL expected_header)
  list(APPEND problems "lights.csv header is\n  ${header}\nexpected\n  ${expected_header}")
endif()

# Each row into variables <mode>.<sweep>.<lights>_<column> (the quoted device name, which may hold
# commas, is dropped first).
set(modes "")
foreach(line IN LISTS lines)
  string(REGEX REPLACE "^\"[^\"]*\"," "" rest "${line}")
  string(REPLACE "," ";" fields "${rest}")
  list(LENGTH fields n)
  if(NOT n EQUAL 20)
    list(APPEND problems "lights.csv row has ${n} fields after the device, expected 20: ${line}")
    continue()
  endif()
  list(GET fields 0 mode)
  list(GET fields 1 sweep)
  list(GET fields 4 lights)
  set(key "${mode}.${sweep}.${lights}")
  if(DEFINED "${key}_seen")
    list(APPEND problems "lights.csv holds two rows for ${key}")
  endif()
  set("${key}_seen" 1)
  list(APPEND modes ${mode})
  set(i 0)
  foreach(column IN LISTS columns)
    if(column STREQUAL "device")
      continue()
    endif()
    list(GET fields ${i} value)
    set("${key}_${column}" "${value}")
    math(EXPR i "${i} + 1")
  endforeach()
endforeach()
list(REMOVE_DUPLICATES modes)
foreach(needed forward deferred kernel)
  if(NOT needed IN_LIST modes)
    list(APPEND problems "lights.csv has no rows of mode ${needed} (modes: ${modes})")
  endif()
endforeach()

foreach(sweep fixed-radius fixed-coverage surface-coverage depth-complexity)
  foreach(n 1 16)
    set(first "kernel.${sweep}.${n}")
    foreach(mode IN LISTS modes)
      set(key "${mode}.${sweep}.${n}")
      if(NOT DEFINED "${key}_seen")
        list(APPEND problems "lights.csv has no row for ${key}")
        continue()
      endif()
      if(NOT "${${key}_frames}" EQUAL 3)
        list(APPEND problems "${key}: ${${key}_frames} frames, expected 3 (--quick)")
      endif()
      if(NOT "${${key}_total_ms}" GREATER 0)
        list(APPEND problems "${key}: total_ms '${${key}_total_ms}' is not positive")
      endif()
      set(lpp "${${key}_avg_lights_per_pixel}")
      if(lpp LESS 0 OR lpp GREATER ${n})
        list(APPEND problems "${key}: ${lpp} lights per pixel, outside [0, ${n}]")
      endif()
      # 64 x 48 x 4 bytes at 10 GB/s: 1.2288e-3 ms.
      if(NOT "${${key}_floor_ms}" GREATER_EQUAL 0.0012288 OR NOT "${${key}_vs_floor}" GREATER 0)
        list(APPEND problems "${key}: floor '${${key}_floor_ms}' ms, ratio '${${key}_vs_floor}'")
      endif()
      if(NOT lpp STREQUAL "${${first}_avg_lights_per_pixel}")
        list(APPEND problems "${key}: ${lpp} lights per pixel, but ${${first}_avg_lights_per_pixel} for the kernel at the same point")
      endif()
    endforeach()
    if(NOT "${${first}_vs_kernel}" EQUAL 1)
      list(APPEND problems "${first}: vs_kernel '${${first}_vs_kernel}', expected 1")
    endif()
  endforeach()
endforeach()

set(r1 "${kernel.fixed-radius.1_radius}")
set(r16 "${kernel.fixed-radius.16_radius}")
if(NOT r1 STREQUAL r16)
  list(APPEND problems "fixed-radius: radius ${r1} at 1 light but ${r16} at 16")
endif()
set(l1 "${kernel.fixed-radius.1_avg_lights_per_pixel}")
set(l16 "${kernel.fixed-radius.16_avg_lights_per_pixel}")
if(NOT l16 GREATER l1)
  list(APPEND problems "fixed-radius: ${l16} lights per pixel at 16 lights, not more than ${l1} at 1")
endif()
foreach(sweep fixed-coverage surface-coverage depth-complexity)
  set(r1 "${kernel.${sweep}.1_radius}")
  set(r16 "${kernel.${sweep}.16_radius}")
  if(NOT r16 LESS r1)
    list(APPEND problems "${sweep}: radius ${r16} at 16 lights, not less than ${r1} at 1")
  endif()
  set(l16 "${kernel.${sweep}.16_avg_lights_per_pixel}")
  if(l16 LESS 4 OR l16 GREATER 16)
    list(APPEND problems "${sweep}: ${l16} lights per pixel at 16 lights, not within a factor 2 of the target 8")
  endif()
endforeach()

if(problems)
  list(LENGTH problems n)
  string(JOIN "\n  " text ${problems})
  message(FATAL_ERROR "${n} bench-lights check(s) failed:\n  ${text}\n${out}${err}")
endif()
