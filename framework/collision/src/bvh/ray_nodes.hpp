// Internal: the ray walk's wide nodes. The binary SAH tree collapsed into nodes of up to four
// children whose bounds are stored axis by axis (four floats per axis and side), so that one ray
// tests all four children with a few four-lane operations. docs/broad-phase.md, "Rays".
#pragma once

#include "build_item.hpp"
#include "fw/collision/broad_phase.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace fw::collision::detail {

/// One wide node (128 bytes): up to four children, each a node of the binary array that is either
/// inner (then it has a wide node of its own, `next`), a leaf node or one leaf (`next` = kLeafChild |
/// its first slot in leafOrder, `count` its leaves, so that the walk reads no binary node). An unused lane
/// has bounds lo = hi = +inf, which every ray misses (both slab t have the sign of 1 / dir: the
/// entry or the exit is infinite the wrong way).
struct alignas(16) RayNode {
  static constexpr std::uint32_t kNoChild = 0xffffffffu;
  static constexpr std::uint32_t kLeafChild = 0x80000000u;
  F4 lo[3], hi[3];         ///< per axis x, y, z: the four children's min and max
  std::uint32_t next[4];   ///< the child's wide node, or kLeafChild | the leaf node's first slot
  std::uint32_t count[4];  ///< a leaf child's number of leaves (0 for an inner or unused lane)
};

/// Which binary node each lane of a wide node holds (kNoChild: unused), for the bounds refresh.
using RaySources = std::array<std::uint32_t, 4>;

/// The wide nodes of `nodes` (wide node 0 holds the root's children; every wide node comes after its
/// parent), or none when the root is a leaf, some inner node has more than four children (a
/// manual hierarchy: the ray walk then takes the binary array) or a slot does not fit in 31 bits.
/// A child is replaced by its own children while they fit, the one of largest surface area first,
/// then a leaf child by its leaves; a leaf node of 2 to 4 leaves left over gets a wide node of one
/// leaf per lane, so that the walk tests leaves four at a time. Bounds are not set (fillRayNodes).
void collapseRayNodes(std::span<const BvhNode> nodes, std::vector<RayNode>& wide, std::vector<RaySources>& sources);

/// Every wide node's bounds from its lanes' binary nodes or leaf slots (`slotBounds`, by slot), after
/// a build or a refit.
void fillRayNodes(std::span<const BvhNode> nodes, std::span<const Aabb> slotBounds, std::span<RayNode> wide,
                  std::span<const RaySources> sources);

}  // namespace fw::collision::detail
