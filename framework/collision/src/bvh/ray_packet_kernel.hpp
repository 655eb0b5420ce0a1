// Internal: the packet walk of BroadPhase::closestHits (ray_packet_kernel.cpp, one copy per SIMD
// target, chosen at run time): up to eight rays of one octant down the wide nodes together, one ray
// per lane (eight on AVX2 and AVX-512, four on SSE). docs/broad-phase.md, "Rays".
#pragma once

#include "fw/collision/broad_phase.hpp"
#include "leaf.hpp"
#include "ray_box.hpp"
#include "ray_nodes.hpp"

#include <cstdint>
#include <optional>
#include <span>

namespace fw::collision::detail {

/// Rays per packet (the widest walk's lanes).
inline constexpr int kPacketRays = 8;

/// What the packet walk reads of a tree.
struct PacketTree {
  std::span<const RayNode> wide;             ///< the wide nodes (not empty)
  std::span<const std::uint32_t> leafOrder;  ///< leaf ids by slot
  std::span<const Aabb> slotBounds;          ///< leaf bounds by slot
  std::span<const Collider> colliders;       ///< by leaf id
  std::span<const BvhLeaf> leaves;           ///< by leaf id: the world matrix the leaf test places by
};

/// The closest hits of `count` (1 .. kPacketRays) rays whose directions share one octant, with their
/// float tests: each out[l] is the single-ray walk's answer (the closest t, ties to the smallest id).
void walkPacket(const PacketTree& tree, const Ray* const* rays, const FloatRay* tests, int count,
                std::optional<RayHit>* out);

}  // namespace fw::collision::detail
