// BroadPhase::closestHits: many rays per call. Up to eight consecutive rays whose directions lie in
// one octant go down the wide nodes together (the packet walk of ray_packet_kernel.cpp, one ray per
// SIMD lane); any other ray takes the single-ray walk. Every ray keeps its own limit and best hit,
// and every test is as conservative as the single walk's, so each answer is the single walk's (both
// are the brute force's: the closest t, ties to the smallest id). docs/broad-phase.md, "Rays".
#include "fw/base/error.hpp"
#include "fw/collision/broad_phase.hpp"
#include "leaf.hpp"
#include "node_walk.hpp"
#include "ray_box.hpp"
#include "ray_nodes.hpp"
#include "ray_packet_kernel.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <string>

namespace fw::collision {
namespace {

/// True when the direction signs (of 1 / dir: +inf for a zero component) of a and b agree.
bool sameOctant(const detail::FloatRay& a, const detail::FloatRay& b) {
  for (int i = 0; i < 3; ++i) {
    if ((a.inv[i] >= 0.0f) != (b.inv[i] >= 0.0f)) return false;
  }
  return true;
}

}  // namespace

void BroadPhase::closestHits(std::span<const Ray> rays, std::span<std::optional<RayHit>> hits) const {
  if (hits.size() != rays.size()) {
    throw fw::Error("BroadPhase::closestHits: " + std::to_string(rays.size()) + " rays but room for " +
                    std::to_string(hits.size()) + " answers (expected as many)");
  }
  for (std::size_t i = 0; i < rays.size(); ++i) {
    try {
      validate(rays[i]);
    } catch (const fw::Error& e) {
      throw fw::Error("BroadPhase::closestHits: ray " + std::to_string(i) + ": " + e.what());
    }
  }
  refreshRayNodes();
  std::size_t i = 0;
  if (!rayNodes_.empty()) {
    constexpr int kRays = detail::kPacketRays;
    const detail::PacketTree tree{rayNodes_, leafOrder_, orderedBounds_, colliders_, leaves_};
    for (; i + kRays <= rays.size(); i += kRays) {
      std::array<detail::FloatRay, kRays> tests;
      std::array<const Ray*, kRays> packet{};
      std::array<bool, kRays> fast{};
      // The longest run from the first ray that the float test holds, in the first ray's octant.
      int together = 0;
      for (int l = 0; l < kRays; ++l) {
        packet[l] = &rays[i + l];
        const auto t = detail::FloatRay::make(rays[i + l], nodes_[0].bounds);
        fast[l] = t.has_value();
        if (t) tests[l] = *t;
        if (together == l && fast[l] && sameOctant(tests[l], tests[0])) ++together;
      }
      // Fewer rays than half a packet walk faster alone (random rays share an octant 1 time in 8).
      if (together < kRays / 2) together = 0;
      if (together > 0) detail::walkPacket(tree, packet.data(), tests.data(), together, &hits[i]);
      for (int l = together; l < kRays; ++l)
        hits[i + l] = fast[l] ? closestHitWide(rays[i + l], tests[l]) : closestHit(rays[i + l]);
    }
  }
  for (; i < rays.size(); ++i) hits[i] = closestHit(rays[i]);
}

}  // namespace fw::collision
