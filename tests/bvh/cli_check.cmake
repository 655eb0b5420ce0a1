# `testbed pairs` / `testbed raycast` on hand-made files whose answers are worked out by hand:
#   shapes: 0 sphere (0,0,0) r 1; 1 sphere (2,0,0) r 1 (touches 0 at (1,0,0)); 2 aabb [10,12]^3;
#           3 point (11,11,11) (inside 2); 4 unit obb moved to (0,20,0).
#   pairs: (0,1), (2,3).
#   rays: 0 from (-5,0,0) along +x hits sphere 0 at t 4; 1 from (0,20,-5) with dir (0,0,2) hits the
#         obb face z = -1 at t 2; 2 misses; 3 starts inside the aabb (and on the point): shape 2, t 0.
# A shapes file with a bad line 2 must exit 2 and name line 2. A ray whose dir is zero, or whose
# squared length underflows (1e-45), is bad input: exit 2 naming the line and the field.
function(run_expect expected_rc expected_out)
  execute_process(COMMAND ${TESTBED} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expected_rc)
    message(FATAL_ERROR "testbed ${ARGN}: exit ${rc}, expected ${expected_rc}\n${out}${err}")
  endif()
  if(NOT "${expected_out}" STREQUAL "" AND NOT out STREQUAL expected_out)
    message(FATAL_ERROR "testbed ${ARGN}: output\n${out}expected\n${expected_out}")
  endif()
  set(last_err "${err}" PARENT_SCOPE)
endfunction()

run_expect(0 "0 1\n2 3\n2 pairs\n" pairs --shapes ${DATA}/shapes.jsonl)
run_expect(0 "{\"a\": 0, \"b\": 1}\n{\"a\": 2, \"b\": 3}\n2 pairs\n" pairs --shapes ${DATA}/shapes.jsonl --json)
run_expect(0 "0 hit 0 4\n1 hit 4 2\n2 miss\n3 hit 2 0\n4 rays, 3 hits\n"
           raycast --shapes ${DATA}/shapes.jsonl --rays ${DATA}/rays.jsonl)
run_expect(0 "0 hit\n1 hit\n2 miss\n3 hit\n4 rays, 3 hits\n"
           raycast --shapes ${DATA}/shapes.jsonl --rays ${DATA}/rays.jsonl --any)
run_expect(2 "" pairs --shapes ${DATA}/bad_shapes.jsonl)
if(NOT last_err MATCHES "bad_shapes.jsonl:2:")
  message(FATAL_ERROR "the error does not name line 2: ${last_err}")
endif()
run_expect(2 "" raycast --shapes ${DATA}/shapes.jsonl --rays ${DATA}/zero_dir_rays.jsonl)
if(NOT last_err MATCHES "zero_dir_rays.jsonl:2: /dir: expected a nonzero direction")
  message(FATAL_ERROR "the zero direction is not named with its line and field: ${last_err}")
endif()
run_expect(2 "" raycast --shapes ${DATA}/shapes.jsonl --rays ${DATA}/tiny_dir_rays.jsonl)
if(NOT last_err MATCHES "tiny_dir_rays.jsonl:1: /dir: expected a direction whose squared length is a normal float")
  message(FATAL_ERROR "the underflowing direction is not named with its line and field: ${last_err}")
endif()
run_expect(0 "" pairs --help)
run_expect(0 "" raycast --help)
run_expect(0 "" bvh-check --help)
run_expect(0 "" bvh-check --objects 300 --rays 500 --seed 3)
