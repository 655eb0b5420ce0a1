// The SIMD stages of collideBatch, one copy per SIMD target: the float box filter (batch_kernel.cpp),
// the exact box stage (batch_exact.cpp) and the float sphere-box filter (batch_sphere.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

namespace fw::collision::detail {

/// Lanes per block (one AVX-512 float vector; narrower targets run it in several vectors).
inline constexpr std::size_t kBlockLanes = 16;
/// Fields per lane: t = centre B - centre A (3), A's half edges e0, e1, e2 (9), B's f0, f1, f2 (9).
inline constexpr std::size_t kBlockFields = 21;

/// A block of pairs in structure-of-arrays form, `Fields` values of type T per lane: field[k][lane].
template <class T, std::size_t Fields>
struct alignas(64) LaneBlock {
  T field[Fields][kBlockLanes];  ///< value k of lane l at [k][l]
};

/// A block of box pairs for the float filter (fields: see kBlockFields).
using BoxLaneBlock = LaneBlock<float, kBlockFields>;

/// The filter on all 16 lanes: bit l of `decided` is set where the verdict of lane l is certain
/// for the exact boxes, bit l of `overlap` where that certain verdict is "overlap".
void filterBoxLanes(const BoxLaneBlock& block, std::uint32_t& decided, std::uint32_t& overlap);

/// Fields per lane of the exact stage: t = centre B - centre A (3, in double), A's half edges e0,
/// e1, e2 (9), B's f0, f1, f2 (9); A and B in the scalar test's canonical order.
inline constexpr std::size_t kExactFields = 21;

/// A block of box pairs for the exact stage (batch_exact.cpp), in double (fields: see kExactFields).
using ExactLaneBlock = LaneBlock<double, kExactFields>;

/// The exact stage on the first `lanes` lanes: robust.cpp's fast SAT (fastSat) in double, the same
/// operations in the same order, so bit l of `decided` is set exactly where fastSat decides lane l
/// (its bounding-sphere test aside), bit l of `overlap` where it says "overlap".
void refineBoxLanes(const ExactLaneBlock& block, std::size_t lanes, std::uint32_t& decided, std::uint32_t& overlap);

/// Fields per lane of the sphere-box filter (batch_sphere.cpp): p = sphere centre - box centre (3,
/// from the double difference), the box's half edges e0, e1, e2 (9), the radius (1; NaN where the
/// double p is nonzero but below 2^-126), 2 |box centre|_1 + |p|_1 >= |sphere centre|_1 + |box
/// centre|_1 (1, for the scalar test's slop).
inline constexpr std::size_t kSphereFields = 14;

/// A block of sphere-box pairs for the float sphere filter (fields: see kSphereFields).
using SphereLaneBlock = LaneBlock<float, kSphereFields>;

/// The sphere-box filter on all 16 lanes: bit l of `decided` is set where the verdict of lane l is
/// certain for the exact shapes and the scalar test (intersects(WorldSphere, PlacedObb)) decides it
/// on its own fast path, bit l of `overlap` where that verdict is "overlap".
void filterSphereLanes(const SphereLaneBlock& block, std::uint32_t& decided, std::uint32_t& overlap);

/// Fields per lane of the exact sphere-box stage: the box's half edges e0, e1, e2 (9), the radius
/// (1), the box's centre (3), the sphere's centre (3), all in double.
inline constexpr std::size_t kSphereExactFields = 16;

/// A block of sphere-box pairs for the exact sphere-box stage, in double (fields: see kSphereExactFields).
using SphereExactBlock = LaneBlock<double, kSphereExactFields>;

/// The exact sphere-box stage on the first `lanes` lanes: robust.cpp's sphere-box test
/// (intersects(WorldSphere, PlacedObb), prepare() included) in double, the same operations in the
/// same order, so bit l of `decided` is set exactly where that test decides lane l short of GJK (its
/// bounding-sphere test aside), bit l of `overlap` where it says "overlap".
void refineSphereLanes(const SphereExactBlock& block, std::size_t lanes, std::uint32_t& decided,
                       std::uint32_t& overlap);

}  // namespace fw::collision::detail
