// The packet walk of closestHits, compiled by Google Highway for every x86-64 target and chosen at
// run time (HWY_DYNAMIC_DISPATCH). A wide node's child is tested against all the packet's rays at
// once (one ray per lane: FloatRay::entry's padded slab test, the children's bounds broadcast);
// the children are walked in one order for the packet (nearest to any ray first), each ray keeps
// its own limit and best hit, and a leaf is cast for every ray whose lane entered it (the exact
// raycast in double). Every test is at least as conservative as the single walk's, so no box an
// exact hit lies in is skipped, and the answers are the single walk's bit for bit.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "bvh/ray_packet_kernel.cpp"
#include <hwy/foreach_target.h>  // re-includes this file once per target (must precede highway.h)

#include <hwy/highway.h>

#include "bvh/node_walk.hpp"
#include "bvh/ray_packet_kernel.hpp"

#include <algorithm>
#include <cstddef>

HWY_BEFORE_NAMESPACE();
namespace fw::collision::detail {
namespace HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;
using D = hn::CappedTag<float, kPacketRays>;
using V = hn::Vec<D>;

/// A wide-node child waiting on the packet's stack, with each ray's entry t (+inf where it missed).
struct PacketEntry {
  float t[kPacketRays];
  std::uint32_t node, count;
};

/// The packet's rays in lanes: origin and 1 / dir per axis, each ray's largest absolute pad, and
/// per axis the plane every ray meets first (their signs agree).
struct Lanes {
  V origin[3], inv[3], pad;
  int nearPlane[3], farPlane[3];  // index into RayNode::lo[0..2], hi[0..2] read as one array of 6
};

/// Each ray's conservative entry t into child `j` of `w` (+inf where it misses or enters beyond its
/// limit): FloatRay::entry on the lanes. The plane's t is the first operand of each min and max, so
/// a NaN (a zero dir component on that plane) bounds nothing.
HWY_INLINE V childEntries(const Lanes& r, const RayNode& w, int j, V limit) {
  const D d;
  const F4* planes = w.lo;  // lo[0..2] then hi[0..2]
  const V inf = hn::Set(d, FloatRay::kInf);
  V enter = hn::Zero(d), exit = inf;
  for (int a = 0; a < 3; ++a) {
    const V tNear = hn::Mul(hn::Neg(hn::Sub(r.origin[a], hn::Set(d, planes[r.nearPlane[a]][j]))), r.inv[a]);
    const V tFar = hn::Mul(hn::Sub(hn::Set(d, planes[r.farPlane[a]][j]), r.origin[a]), r.inv[a]);
    enter = hn::IfThenElse(hn::Gt(tNear, enter), tNear, enter);
    exit = hn::IfThenElse(hn::Lt(tFar, exit), tFar, exit);
  }
  const V rel = hn::Set(d, FloatRay::kRelative);
  enter = hn::Sub(hn::Sub(enter, hn::Mul(enter, rel)), r.pad);
  exit = hn::Add(hn::Add(exit, hn::Mul(exit, rel)), r.pad);
  const auto hit = hn::And(hn::And(hn::Le(enter, exit), hn::Le(enter, limit)), hn::Ge(exit, hn::Zero(d)));
  return hn::IfThenElse(hit, enter, inf);
}

/// The lanes of `t` at or below `limit`, as bits.
HWY_INLINE unsigned lanesWithin(V t, V limit) {
  const D d;
  std::uint8_t bits[8] = {};
  hn::StoreMaskBits(d, hn::Le(t, limit), bits);
  return bits[0];
}

/// The walk of `count` <= Lanes(d) rays (see walkPacket).
void walkLanes(const PacketTree& tree, const Ray* const* rays, const FloatRay* tests, std::size_t count,
               std::optional<RayHit>* out) {
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  alignas(32) float origin[3][kPacketRays], inv[3][kPacketRays], pad[kPacketRays], limitF[kPacketRays];
  double limit[kPacketRays];
  for (std::size_t l = 0; l < lanes; ++l) {
    const FloatRay& r = tests[l < count ? l : 0];
    for (int a = 0; a < 3; ++a) {
      origin[a][l] = r.origin[a];
      inv[a][l] = r.inv[a];
    }
    pad[l] = std::max({r.pad[0], r.pad[1], r.pad[2]});
    limit[l] = l < count ? static_cast<double>(rays[l]->tmax) : -1.0;
    // -inf in an unused lane: it then enters nothing.
    limitF[l] = l < count ? upperFloat(limit[l]) : -FloatRay::kInf;
    if (l < count) out[l].reset();
  }
  Lanes r;
  for (int a = 0; a < 3; ++a) {
    r.origin[a] = hn::Load(d, origin[a]);
    r.inv[a] = hn::Load(d, inv[a]);
    r.nearPlane[a] = tests[0].inv[a] >= 0.0f ? a : 3 + a;
    r.farPlane[a] = tests[0].inv[a] >= 0.0f ? 3 + a : a;
  }
  r.pad = hn::Load(d, pad);
  V limitV = hn::Load(d, limitF);
  SmallStack<PacketEntry, kWalkStack> stack;
  PacketEntry root{};
  stack.push(root);
  while (!stack.empty()) {
    PacketEntry e = stack.pop();
    if (lanesWithin(hn::LoadU(d, e.t), limitV) == 0) continue;  // equal entries are kept: a tie may have a smaller id
    // Down the child nearest to some ray; the others wait on the stack, far below near.
    while ((e.node & RayNode::kLeafChild) == 0) {
      const RayNode& w = tree.wide[e.node];
      PacketEntry local[4];
      float key[4];
      std::uint32_t k = 0;
      for (int j = 0; j < 4; ++j) {
        const V t = childEntries(r, w, j, limitV);
        if (lanesWithin(t, limitV) == 0) continue;
        const float near = hn::GetLane(hn::MinOfLanes(d, t));
        std::uint32_t m = k++;
        for (; m > 0 && key[m - 1] < near; --m) {
          local[m] = local[m - 1];
          key[m] = key[m - 1];
        }
        hn::StoreU(t, d, local[m].t);
        local[m].node = w.next[j];
        local[m].count = w.count[j];
        key[m] = near;
      }
      if (k == 0) break;
      for (std::uint32_t j = 0; j + 1 < k; ++j) stack.push(local[j]);
      e = local[k - 1];
    }
    if ((e.node & RayNode::kLeafChild) == 0) continue;
    const std::uint32_t first = e.node & ~RayNode::kLeafChild;
    const V entered = hn::LoadU(d, e.t);
    for (std::uint32_t i = 0; i < e.count; ++i) {
      const std::uint32_t id = tree.leafOrder[first + i];
      for (unsigned bits = lanesWithin(entered, limitV); bits != 0; bits &= bits - 1) {
        const int l = __builtin_ctz(bits);
        // A leaf's own bounds first, unless it is alone in its node (its bounds are the lane's).
        if (e.count > 1 && !(tests[l].entry(tree.slotBounds[first + i], limitF[l]) <= limitF[l])) continue;
        const auto t = raycast(tree.colliders[id], tree.leaves[id].world, *rays[l]);
        std::optional<RayHit>& best = out[l];
        if (t && *t <= limit[l] && (!best || *t < best->t || (*t == best->t && id < best->id))) {
          best = RayHit{id, *t};
          limit[l] = *t;
          limitF[l] = upperFloat(*t);
          limitV = hn::Load(d, limitF);
        }
      }
    }
  }
}

/// walkPacket for this target: the rays in groups of Lanes(d).
void WalkPacket(const PacketTree* tree, const Ray* const* rays, const FloatRay* tests, int count,
                std::optional<RayHit>* out) {
  const auto lanes = static_cast<int>(hn::Lanes(D()));
  for (int first = 0; first < count; first += lanes)
    walkLanes(*tree, rays + first, tests + first, static_cast<std::size_t>(std::min(lanes, count - first)),
              out + first);
}

}  // namespace HWY_NAMESPACE
}  // namespace fw::collision::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace fw::collision::detail {

HWY_EXPORT(WalkPacket);

void walkPacket(const PacketTree& tree, const Ray* const* rays, const FloatRay* tests, int count,
                std::optional<RayHit>* out) {
  HWY_DYNAMIC_DISPATCH(WalkPacket)(&tree, rays, tests, count, out);
}

}  // namespace fw::collision::detail
#endif
