// oracle::embree: the brute-force references that BroadPhase answers are compared with in the BVH
// tests and the BVH fuzz target: every pair and every object tried, no tree.
#pragma once

#include "fw/collision/broad_phase.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/ray.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace oracle::embree {

/// All pairs i < j that collide by the narrow phase alone, sorted. With prefilterByBounds, only
/// pairs whose world bounds overlap are tried (the world bounds are then computed for every object).
[[nodiscard]] inline std::vector<fw::collision::LeafPair> bruteForcePairs(
    std::span<const fw::collision::Collider> objects, bool prefilterByBounds) {
  std::vector<fw::collision::Aabb> bounds;
  if (prefilterByBounds)
    for (const auto& c : objects) bounds.push_back(fw::collision::worldBounds(c));
  std::vector<fw::collision::LeafPair> out;
  for (std::uint32_t i = 0; i < objects.size(); ++i) {
    for (std::uint32_t j = i + 1; j < objects.size(); ++j) {
      if (prefilterByBounds && !bounds[i].overlaps(bounds[j])) continue;
      if (fw::collision::collidesWith(objects[i], objects[j])) out.push_back({i, j});
    }
  }
  return out;
}

/// The closest hit by casting against every object (ties: the smallest id); nullopt on a miss.
[[nodiscard]] inline std::optional<fw::collision::RayHit> bruteForceHit(
    std::span<const fw::collision::Collider> objects, const fw::collision::Ray& ray) {
  std::optional<fw::collision::RayHit> best;
  for (std::uint32_t i = 0; i < objects.size(); ++i) {
    const auto t = fw::collision::raycast(objects[i], ray);
    if (t && (!best || *t < best->t)) best = fw::collision::RayHit{i, *t};
  }
  return best;
}

}  // namespace oracle::embree
