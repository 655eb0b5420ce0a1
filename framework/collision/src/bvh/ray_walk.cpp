// BroadPhase ray casts: the closest hit (children visited near to far, the limit shrinking with
// each hit) and any hit (the first found). docs/broad-phase.md, "Rays".
#include "fw/collision/broad_phase.hpp"

#include "leaf.hpp"
#include "node_walk.hpp"

#include <array>
#include <utility>

namespace fw::collision {
namespace {

/// A node on the closest-hit stack, with the t at which the ray enters its bounds.
struct RayEntry {
  std::uint32_t node;
  double t;
};

}  // namespace

std::optional<RayHit> BroadPhase::closestHit(const Ray& ray) const {
  validate(ray);
  std::optional<RayHit> best;
  if (nodes_.empty()) return best;
  const glm::dvec3 o(ray.origin), d(ray.dir);
  double limit = ray.tmax;
  const auto rootT = rayBoxEntry(nodes_[0].bounds, o, d, limit);
  if (!rootT) return best;
  detail::SmallStack<RayEntry, detail::kWalkStack> stack;
  stack.push({0, *rootT});
  while (!stack.empty()) {
    const RayEntry e = stack.pop();
    if (e.t > limit) continue;  // equal entries are kept: a tie may have a smaller id
    const BvhNode& node = nodes_[e.node];
    if (node.isLeaf) {
      for (std::uint32_t i = 0; i < node.count; ++i) {
        const std::uint32_t id = leafOrder_[node.first + i];
        const detail::BvhLeaf& leaf = leaves_[id];
        if (!rayBoxEntry(leaf.bounds, o, d, limit)) continue;
        const auto t = raycast(colliders_[id], leaf.world, ray);
        if (t && *t <= limit && (!best || *t < best->t || (*t == best->t && id < best->id))) {
          best = RayHit{id, *t};
          limit = *t;
        }
      }
      continue;
    }
    // Push the children far to near, so the nearest is visited first.
    std::array<RayEntry, 8> local{};
    std::uint32_t k = 0;
    for (std::uint32_t i = 0; i < node.count; ++i) {
      const auto t = rayBoxEntry(nodes_[node.first + i].bounds, o, d, limit);
      if (!t) continue;
      if (k == local.size()) {  // wide manual node: no ordering for the rest
        stack.push({node.first + i, *t});
        continue;
      }
      local[k++] = {node.first + i, *t};
    }
    for (std::uint32_t i = 1; i < k; ++i) {  // insertion sort, far first
      for (std::uint32_t j = i; j > 0 && local[j - 1].t < local[j].t; --j) std::swap(local[j - 1], local[j]);
    }
    for (std::uint32_t i = 0; i < k; ++i) stack.push(local[i]);
  }
  return best;
}

bool BroadPhase::anyHit(const Ray& ray) const {
  validate(ray);
  if (nodes_.empty()) return false;
  const glm::dvec3 o(ray.origin), d(ray.dir);
  const double limit = ray.tmax;
  return detail::walkSlots(
      nodes_, [&](const Aabb& bounds) { return rayBoxEntry(bounds, o, d, limit).has_value(); },
      [&](std::uint32_t slot) {
        const std::uint32_t id = leafOrder_[slot];
        const detail::BvhLeaf& leaf = leaves_[id];
        return rayBoxEntry(leaf.bounds, o, d, limit) && raycast(colliders_[id], leaf.world, ray);
      });
}

}  // namespace fw::collision
