# oracle::embree: BVH ground truth. Embree 3 user geometries over the same leaves as fw::collision's
# BroadPhase (bounds = our world bounds, padded outward); rtcIntersect1 with an independent ray test
# (bisection on an exact-up-to-1e-9 segment/shape predicate) gives each ray's first hit; rtcCollide
# gives candidate pairs, which oracle::cgal filters into the true colliding pairs. Also the whole
# comparison that `testbed bvh-check`, tests/bvh and fuzz/bvh run (the random scenes are fw::cases's).
add_library(oracle_embree src/embree_scene.cpp src/reference_ray.cpp src/bvh_check.cpp)
add_library(oracle::embree ALIAS oracle_embree)
target_include_directories(oracle_embree PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oracle_embree PUBLIC fw_collision oracle_cgal PRIVATE embree Threads::Threads testbed_warnings)
