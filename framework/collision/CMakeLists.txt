# fw::collision: shapes (point, sphere, aabb, obb, capsule, bvh, hull, cylinder), pairwise tests in two
# algorithms (robust, legacy), the Collider value and its dispatcher, the broad phase (BVH,
# src/bvh/) and box fitting.
# The params layout table and the one SHAPE/ray JSON codec (shape_layout.hpp, shape_codec.hpp;
# shape_json.hpp for users of fw::json). No Vulkan: it builds and tests on any machine.
# The batched filters (src/batch_kernel.cpp, batch_exact.cpp, batch_sphere.cpp) are compiled for
# every x86-64 SIMD target by Google Highway (libhwy-dev) and picked at run time.
find_package(hwy REQUIRED)
# Hull colliders are built by qhull's reentrant C library (libqhull-dev: Qhull::qhull_r).
find_package(Qhull REQUIRED)
fw_add_module(collision
  SOURCES src/collider.cpp src/dispatch.cpp src/robust.cpp src/gjk.cpp src/legacy.cpp src/fit.cpp
          src/collider_children.cpp src/ray.cpp src/shape_layout.cpp src/shape_codec.cpp src/hull.cpp src/contact_hull.cpp src/hull_epa.cpp src/hull_support.cpp
          src/contact_cylinder.cpp src/support_epa.cpp
          src/placed.cpp src/batch.cpp src/batch_kernel.cpp src/batch_exact.cpp src/batch_sphere.cpp src/contact.cpp
          src/contact_box.cpp src/closest_zonotope.cpp src/contact_manifold.cpp src/penetration.cpp
          src/broad_phase.cpp src/bvh/build.cpp src/bvh/sah_builder.cpp src/bvh/pair_cache.cpp src/bvh/ray_walk.cpp
          src/bvh/ray_nodes.cpp src/bvh/ray_packet.cpp src/bvh/ray_packet_kernel.cpp src/bvh/morton_builder.cpp src/bvh/radix_sort.cpp
  PUBLIC_DEPS fw_base glm::glm
  PRIVATE_DEPS fw_json fw_tasks Eigen3::Eigen hwy::hwy Qhull::qhull_r)
# The exact stages (batch_exact.cpp, batch_sphere.cpp) repeat robust.cpp's double arithmetic bit for
# bit: none may fuse a product into a sum (FMA) where another does not.
set_source_files_properties(src/robust.cpp src/batch_exact.cpp src/batch_sphere.cpp PROPERTIES COMPILE_OPTIONS
                            -ffp-contract=off)
# The hull supports (hull_support.cpp) pick the same vertex on every SIMD target: no FMA either.
set_source_files_properties(src/hull_support.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# batch_kernel.cpp re-includes itself once per SIMD target (HWY_TARGET_INCLUDE names it from src/).
target_include_directories(fw_collision PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The parallel BVH build (BroadPhase, BuildOptions::threads) runs on fw::forEachTask (fw_tasks).
