// BroadPhase::closestHits: many rays per call. Four rays that start in one octant of directions go
// down the wide nodes together, one ray per lane (a child's bounds against four rays at once, one
// traversal order for the packet); any other ray takes the single-ray walk. Every ray keeps its own
// limit and best hit, and every test is as conservative as the single walk's, so each answer is
// the single walk's (both are the brute force's: the closest t, ties to the smallest id).
// docs/broad-phase.md, "Rays".
#include "fw/base/error.hpp"
#include "fw/collision/broad_phase.hpp"
#include "leaf.hpp"
#include "node_walk.hpp"
#include "ray_box.hpp"
#include "ray_nodes.hpp"

#include <immintrin.h>

#include <algorithm>
#include <array>
#include <bit>
#include <string>

namespace fw::collision {
namespace {

using detail::F4;
using detail::RayNode;
using detail::splat;

constexpr int kLanes = 4;

/// A wide-node child on the packet's stack, with each ray's entry t (+inf where it missed).
struct PacketEntry {
  F4 t;
  std::uint32_t node, count;
};

/// Four rays of one octant in four lanes: origin and 1 / dir per axis, their absolute pads (each
/// ray's largest), their float limits (rounded up; -inf in an unused lane, which then never enters
/// anything), and per axis the plane all four meet first (their signs agree: WideRay's choice).
struct Packet {
  F4 origin[3], inv[3], pad, limit;
  std::array<detail::FloatRay, kLanes> single;
  int nearPlane[3], farPlane[3];  // index into RayNode::lo[0..2], hi[0..2] read as one array of 6

  /// Each ray's conservative entry t into lane `j` of `w` (FloatRay::entry, four rays at once).
  [[nodiscard]] F4 entries(const RayNode& w, int j) const {
    const F4* planes = w.lo;  // lo[0..2] then hi[0..2]
    F4 enter = splat(0.0f), exit = splat(detail::FloatRay::kInf);
    for (int a = 0; a < 3; ++a) {
      // The plane's t first, so that a NaN (a zero dir component on that plane) bounds nothing.
      enter = detail::vmax(-(origin[a] - splat(planes[nearPlane[a]][j])) * inv[a], enter);
      exit = detail::vmin((splat(planes[farPlane[a]][j]) - origin[a]) * inv[a], exit);
    }
    const F4 rel = splat(detail::FloatRay::kRelative);
    enter = enter - enter * rel - pad;
    exit = exit + exit * rel + pad;
    const auto hit = (enter <= exit) & (enter <= limit) & (exit >= splat(0.0f));
    return hit ? enter : splat(detail::FloatRay::kInf);
  }
};

/// The lanes of `t` at or below `limit`, as bits.
int lanesWithin(F4 t, F4 limit) { return _mm_movemask_ps(reinterpret_cast<__m128>(t <= limit)); }

float smallest(F4 t) { return std::min(std::min(t[0], t[1]), std::min(t[2], t[3])); }

/// True when the direction signs (of 1 / dir: +inf for a zero component) of a and b agree.
bool sameOctant(const detail::FloatRay& a, const detail::FloatRay& b) {
  for (int i = 0; i < 3; ++i) {
    if ((a.inv[i] >= 0.0f) != (b.inv[i] >= 0.0f)) return false;
  }
  return true;
}

}  // namespace

void BroadPhase::closestHitPacket(const Ray* const* rays, const detail::FloatRay* tests, int count,
                                  std::optional<RayHit>* out) const {
  Packet p{};
  std::array<double, kLanes> limit{};
  for (int l = 0; l < kLanes; ++l) {
    const detail::FloatRay& r = tests[l < count ? l : 0];
    p.single[l] = r;
    for (int a = 0; a < 3; ++a) {
      p.origin[a][l] = r.origin[a];
      p.inv[a][l] = r.inv[a];
    }
    p.pad[l] = std::max({r.pad[0], r.pad[1], r.pad[2]});
    limit[l] = l < count ? static_cast<double>(rays[l]->tmax) : -1.0;
    p.limit[l] = l < count ? detail::upperFloat(limit[l]) : -detail::FloatRay::kInf;
    if (l < count) out[l].reset();
  }
  for (int a = 0; a < 3; ++a) {  // the caller's rays share their octant (sameOctant)
    p.nearPlane[a] = tests[0].inv[a] >= 0.0f ? a : 3 + a;
    p.farPlane[a] = tests[0].inv[a] >= 0.0f ? 3 + a : a;
  }
  detail::SmallStack<PacketEntry, detail::kWalkStack> stack;
  stack.push({splat(0.0f), 0, 0});
  while (!stack.empty()) {
    PacketEntry e = stack.pop();
    if (lanesWithin(e.t, p.limit) == 0) continue;  // equal entries are kept: a tie may have a smaller id
    // Down the child nearest to some ray; the others wait on the stack, far below near.
    while ((e.node & RayNode::kLeafChild) == 0) {
      const RayNode& w = rayNodes_[e.node];
      std::array<PacketEntry, 4> local{};
      std::array<float, 4> key{};
      std::uint32_t k = 0;
      for (int j = 0; j < 4; ++j) {
        const F4 t = p.entries(w, j);
        if (lanesWithin(t, p.limit) == 0) continue;
        const float near = smallest(t);
        std::uint32_t m = k++;
        for (; m > 0 && key[m - 1] < near; --m) {
          local[m] = local[m - 1];
          key[m] = key[m - 1];
        }
        local[m] = {t, w.next[j], w.count[j]};
        key[m] = near;
      }
      if (k == 0) break;
      for (std::uint32_t j = 0; j + 1 < k; ++j) stack.push(local[j]);
      e = local[k - 1];
    }
    if ((e.node & RayNode::kLeafChild) == 0) continue;
    const std::uint32_t first = e.node & ~RayNode::kLeafChild;
    for (std::uint32_t i = 0; i < e.count; ++i) {
      const std::uint32_t id = leafOrder_[first + i];
      for (int lanes = lanesWithin(e.t, p.limit); lanes != 0; lanes &= lanes - 1) {
        const int l = std::countr_zero(static_cast<unsigned>(lanes));
        // A leaf's own bounds first, unless it is alone in its node (its bounds are the lane's).
        if (e.count > 1 && !(p.single[l].entry(orderedBounds_[first + i], p.limit[l]) <= p.limit[l])) continue;
        const auto t = raycast(colliders_[id], leaves_[id].world, *rays[l]);
        std::optional<RayHit>& best = out[l];
        if (t && *t <= limit[l] && (!best || *t < best->t || (*t == best->t && id < best->id))) {
          best = RayHit{id, *t};
          limit[l] = *t;
          p.limit[l] = detail::upperFloat(*t);
        }
      }
    }
  }
}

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
  std::size_t i = 0;
  if (!rayNodes_.empty()) {
    for (; i + kLanes <= rays.size(); i += kLanes) {
      std::array<detail::FloatRay, kLanes> tests;
      std::array<const Ray*, kLanes> packet{};
      bool together = true;
      std::array<bool, kLanes> fast{};
      for (int l = 0; l < kLanes; ++l) {
        packet[l] = &rays[i + l];
        const auto t = detail::FloatRay::make(rays[i + l], nodes_[0].bounds);
        fast[l] = t.has_value();
        if (t) tests[l] = *t;
        together = together && fast[l] && sameOctant(tests[l], tests[0]);
      }
      if (together) {
        closestHitPacket(packet.data(), tests.data(), kLanes, &hits[i]);
        continue;
      }
      for (int l = 0; l < kLanes; ++l)
        hits[i + l] = fast[l] ? closestHitWide(rays[i + l], tests[l]) : closestHit(rays[i + l]);
    }
  }
  for (; i < rays.size(); ++i) hits[i] = closestHit(rays[i]);
}

}  // namespace fw::collision
