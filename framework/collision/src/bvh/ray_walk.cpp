// BroadPhase ray casts: the closest hit (near child first, the limit shrinking with each hit) and
// any hit (the first found), over the float slab test of ray_box.hpp (the double test for rays it
// cannot hold). docs/broad-phase.md, "Rays".
#include "fw/collision/broad_phase.hpp"

#include "leaf.hpp"
#include "node_walk.hpp"
#include "ray_box.hpp"
#include "ray_nodes.hpp"

#include <immintrin.h>

#include <algorithm>
#include <array>
#include <bit>
#include <utility>

namespace fw::collision {
namespace {

/// A node on the closest-hit stack, with the (conservative) t at which the ray enters its bounds.
template <class T>
struct RayEntry {
  std::uint32_t node;
  T t;
};

/// The limit of a box test in the test's own type: a float limit is rounded up, never down.
inline float testLimit(double limit, float /*tag*/) { return detail::upperFloat(limit); }
inline double testLimit(double limit, double /*tag*/) { return limit; }

/// A child of a wide node on the stack: a wide node, or kLeafChild | a leaf node's first slot with its
/// leaf count; and the t at which the ray enters it.
struct WideEntry {
  std::uint32_t node, count;
  float t;
};

/// FloatRay spread over four lanes for the wide nodes: origin and 1 / dir per axis in every lane,
/// the largest of the three axes' absolute pads (a larger pad only keeps more), and per axis which
/// plane the ray meets first (inv >= 0, +inf for a zero dir: the lower one), so that no min or max
/// of the two plane t is needed.
struct WideRay {
  detail::F4 origin[3], inv[3], pad;
  int nearPlane[3], farPlane[3];  // index into RayNode::lo[0..2], hi[0..2] read as one array of 6

  explicit WideRay(const detail::FloatRay& r) {
    for (int a = 0; a < 3; ++a) {
      origin[a] = detail::splat(r.origin[a]);
      inv[a] = detail::splat(r.inv[a]);
      nearPlane[a] = r.inv[a] >= 0.0f ? a : 3 + a;
      farPlane[a] = r.inv[a] >= 0.0f ? 3 + a : a;
    }
    pad = detail::splat(std::max({r.pad[0], r.pad[1], r.pad[2]}));
  }

  /// The conservative entry t of the segment [0, limit] into each of a wide node's four children
  /// (FloatRay::entry on four lanes: the children are the lanes), and the lanes hit as bits. With
  /// inv = +inf (a zero dir) a plane the origin lies on gives NaN, which the min and max skip.
  [[nodiscard]] int entries(const detail::RayNode& w, float limit, detail::F4& enter) const {
    using detail::F4;
    const F4* planes = w.lo;  // lo[0..2] then hi[0..2]
    F4 exit = detail::splat(detail::FloatRay::kInf);
    enter = detail::splat(0.0f);
    for (int a = 0; a < 3; ++a) {
      // The plane's t first: vmax / vmin return their second operand when the first is NaN (a zero
      // dir component on that plane, which bounds nothing).
      enter = detail::vmax(-(origin[a] - planes[nearPlane[a]]) * inv[a], enter);
      exit = detail::vmin((planes[farPlane[a]] - origin[a]) * inv[a], exit);
    }
    // enter >= 0 (it started at 0); exit < 0 is a miss whatever its padding, so |exit| = exit.
    const F4 rel = detail::splat(detail::FloatRay::kRelative);
    enter = enter - enter * rel - pad;
    exit = exit + exit * rel + pad;
    const auto hit = (enter <= exit) & (enter <= detail::splat(limit)) & (exit >= detail::splat(0.0f));
    return _mm_movemask_ps(reinterpret_cast<__m128>(hit));
  }
};

}  // namespace

std::optional<RayHit> BroadPhase::closestHitWide(const Ray& ray, const detail::FloatRay& test) const {
  using detail::RayNode;
  std::optional<RayHit> best;
  double limit = ray.tmax;
  float limitF = detail::upperFloat(limit);
  if (!(test.entry(nodes_[0].bounds, limitF) <= limitF)) return best;
  const WideRay wide(test);
  // Entries: a wide node, or kLeafChild | a binary leaf node; with the t the ray enters it.
  detail::SmallStack<WideEntry, detail::kWalkStack> stack;
  stack.push({0, 0, 0.0f});
  while (!stack.empty()) {
    const WideEntry e = stack.pop();
    if (e.t > limitF) continue;  // equal entries are kept: a tie may have a smaller id
    std::uint32_t at = e.node, count = e.count;
    // Down the nearest child hit; the other children hit wait on the stack, far below near.
    while ((at & RayNode::kLeafChild) == 0) {
      const RayNode& w = rayNodes_[at];
      detail::F4 t;
      int mask = wide.entries(w, limitF, t);
      if (mask == 0) break;
      if ((mask & (mask - 1)) == 0) {
        const int j = std::countr_zero(static_cast<unsigned>(mask));
        at = w.next[j];
        count = w.count[j];
        continue;
      }
      std::array<WideEntry, 4> local{};
      std::uint32_t k = 0;
      for (; mask != 0; mask &= mask - 1) {  // insertion sort, far first
        const int j = std::countr_zero(static_cast<unsigned>(mask));
        const WideEntry c{w.next[j], w.count[j], t[j]};
        std::uint32_t m = k++;
        for (; m > 0 && local[m - 1].t < c.t; --m) local[m] = local[m - 1];
        local[m] = c;
      }
      for (std::uint32_t j = 0; j + 1 < k; ++j) stack.push(local[j]);
      at = local[k - 1].node;
      count = local[k - 1].count;
    }
    if ((at & RayNode::kLeafChild) == 0) continue;
    const std::uint32_t first = at & ~RayNode::kLeafChild;
    for (std::uint32_t i = 0; i < count; ++i) {
      // A leaf's own bounds first, unless it is alone in its node (its bounds are the lane's).
      if (count > 1 && !(test.entry(orderedBounds_[first + i], limitF) <= limitF)) continue;
      const std::uint32_t id = leafOrder_[first + i];
      const auto t = raycast(colliders_[id], leaves_[id].world, ray);
      if (t && *t <= limit && (!best || *t < best->t || (*t == best->t && id < best->id))) {
        best = RayHit{id, *t};
        limit = *t;
        limitF = detail::upperFloat(limit);
      }
    }
  }
  return best;
}

template <class BoxTest>
std::optional<RayHit> BroadPhase::closestHitWith(const Ray& ray, const BoxTest& test) const {
  using T = decltype(test.entry(Aabb{}, 0));
  std::optional<RayHit> best;
  double limit = ray.tmax;
  T limitT = testLimit(limit, T{});
  const T rootT = test.entry(nodes_[0].bounds, limitT);
  if (!(rootT <= limitT)) return best;
  detail::SmallStack<RayEntry<T>, detail::kWalkStack> stack;
  stack.push({0, rootT});
  while (!stack.empty()) {
    const RayEntry<T> e = stack.pop();
    if (e.t > limitT) continue;  // equal entries are kept: a tie may have a smaller id
    const BvhNode& node = nodes_[e.node];
    if (node.isLeaf) {
      for (std::uint32_t i = 0; i < node.count; ++i) {
        if (!(test.entry(orderedBounds_[node.first + i], limitT) <= limitT)) continue;
        const std::uint32_t id = leafOrder_[node.first + i];
        const auto t = raycast(colliders_[id], leaves_[id].world, ray);
        if (t && *t <= limit && (!best || *t < best->t || (*t == best->t && id < best->id))) {
          best = RayHit{id, *t};
          limit = *t;
          limitT = testLimit(limit, T{});
        }
      }
      continue;
    }
    if (node.count == 2) {  // the SAH tree's nodes: the nearer child on top
      const T t0 = test.entry(nodes_[node.first].bounds, limitT);
      const T t1 = test.entry(nodes_[node.first + 1].bounds, limitT);
      const bool firstNear = t0 <= t1;
      const RayEntry<T> nearE{node.first + (firstNear ? 0u : 1u), firstNear ? t0 : t1};
      const RayEntry<T> farE{node.first + (firstNear ? 1u : 0u), firstNear ? t1 : t0};
      if (farE.t <= limitT) stack.push(farE);
      if (nearE.t <= limitT) stack.push(nearE);
      continue;
    }
    // Any other arity (manual hierarchies): push far to near, so the nearest is visited first.
    std::array<RayEntry<T>, 8> local{};
    std::uint32_t k = 0;
    for (std::uint32_t i = 0; i < node.count; ++i) {
      const T t = test.entry(nodes_[node.first + i].bounds, limitT);
      if (!(t <= limitT)) continue;
      if (k == local.size()) {  // wide manual node: no ordering for the rest
        stack.push({node.first + i, t});
        continue;
      }
      local[k++] = {node.first + i, t};
    }
    for (std::uint32_t i = 1; i < k; ++i) {  // insertion sort, far first
      for (std::uint32_t j = i; j > 0 && local[j - 1].t < local[j].t; --j) std::swap(local[j - 1], local[j]);
    }
    for (std::uint32_t i = 0; i < k; ++i) stack.push(local[i]);
  }
  return best;
}

std::optional<RayHit> BroadPhase::closestHit(const Ray& ray) const {
  validate(ray);
  if (nodes_.empty()) return std::nullopt;
  refreshRayNodes();
  if (const auto fast = detail::FloatRay::make(ray, nodes_[0].bounds))
    return rayNodes_.empty() ? closestHitWith(ray, *fast) : closestHitWide(ray, *fast);
  return closestHitWith(ray, detail::DoubleRay{glm::dvec3(ray.origin), glm::dvec3(ray.dir)});
}

template <class BoxTest>
bool BroadPhase::anyHitWith(const Ray& ray, const BoxTest& test) const {
  using T = decltype(test.entry(Aabb{}, 0));
  const T limit = testLimit(ray.tmax, T{});
  return detail::walkSlots(
      nodes_, [&](const Aabb& bounds) { return test.entry(bounds, limit) <= limit; },
      [&](std::uint32_t slot) {
        const std::uint32_t id = leafOrder_[slot];
        return test.entry(orderedBounds_[slot], limit) <= limit && raycast(colliders_[id], leaves_[id].world, ray);
      });
}

bool BroadPhase::anyHit(const Ray& ray) const {
  validate(ray);
  if (nodes_.empty()) return false;
  if (const auto fast = detail::FloatRay::make(ray, nodes_[0].bounds)) return anyHitWith(ray, *fast);
  return anyHitWith(ray, detail::DoubleRay{glm::dvec3(ray.origin), glm::dvec3(ray.dir)});
}

}  // namespace fw::collision
