// The broad phase's facade: the queries. Each is a walk that collects candidates (bounds only:
// pair_walk.hpp, node_walk.hpp) and then one narrow-phase pass over them (collideBatch for the
// robust algorithm, the dispatcher for legacy). Build and refit are in bvh/build.cpp, the pair
// cache in bvh/pair_cache.cpp, rays in bvh/ray_walk.cpp. docs/broad-phase.md.
#include "fw/collision/broad_phase.hpp"

#include "bvh/build_item.hpp"
#include "bvh/leaf.hpp"
#include "bvh/node_walk.hpp"
#include "bvh/pair_walk.hpp"
#include "dispatch.hpp"

#include <algorithm>
#include <memory>

namespace fw::collision {
namespace {

using detail::GrowBuffer;

/// What the narrow phase needs per query, per thread and reused: placed pairs for collideBatch
/// and one verdict slot per candidate.
struct NarrowScratch {
  std::vector<PlacedPair> pairs;
  std::unique_ptr<bool[]> verdicts;  // std::vector<bool> has no span
  std::size_t capacity = 0;

  /// The calling thread's scratch, pairs cleared.
  static NarrowScratch& get() {
    thread_local NarrowScratch scratch;
    scratch.pairs.clear();
    return scratch;
  }
  /// n verdict slots (reused).
  std::span<bool> verdictsFor(std::size_t n) {
    if (capacity < n) {
      verdicts = std::make_unique<bool[]>(n);
      capacity = n;
    }
    return {verdicts.get(), n};
  }
};

}  // namespace

std::vector<std::uint32_t> BroadPhase::query(const Collider& collider, Algorithm algorithm) const {
  const glm::dmat4 w(collider.world);
  Aabb box;
  const PlacedCollider placed = PlacedCollider::place(collider, w, box);  // validates
  std::vector<std::uint32_t> out;
  if (nodes_.empty() || box.isEmpty()) return out;
  // Candidate slots (bounds overlap) first, then one narrow pass.
  GrowBuffer<std::uint32_t>& candidates = GrowBuffer<std::uint32_t>::get();
  detail::walkSlots(
      nodes_, [&](const Aabb& bounds) { return bounds.overlaps(box); },
      [&](std::uint32_t slot) {
        candidates.reserve(1);
        candidates.pushIf(slot, orderedBounds_[slot].overlaps(box));
        return false;
      });
  NarrowScratch& scratch = NarrowScratch::get();
  const std::span<bool> verdicts = scratch.verdictsFor(candidates.size);
  if (algorithm == Algorithm::Robust) {
    for (const std::uint32_t slot : candidates.view()) scratch.pairs.push_back({&batch_.collider(slot), &placed});
    collideBatch(scratch.pairs, verdicts);
  } else {
    for (std::size_t k = 0; k < candidates.size; ++k) {
      const std::uint32_t id = leafOrder_[candidates.slots[k]];
      verdicts[k] = detail::collidesPlaced(colliders_[id], leaves_[id].world, collider, w, algorithm);
    }
  }
  for (std::size_t k = 0; k < candidates.size; ++k) {
    if (verdicts[k]) out.push_back(leafOrder_[candidates.slots[k]]);
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

/// The slot pairs (a of `ordersA`, b of `orderB`) kept by `verdicts` (all when empty) as leaf id
/// pairs, a < b when `self`, sorted as one 64-bit key per pair (a in the high half), which sorts
/// faster than the pairs.
std::vector<LeafPair> sortedLeafPairs(std::span<const IndexPair> slots, std::span<const bool> verdicts,
                                      std::span<const std::uint32_t> orderA, std::span<const std::uint32_t> orderB,
                                      bool self) {
  thread_local std::vector<std::uint64_t> keys;
  keys.clear();
  for (std::size_t i = 0; i < slots.size(); ++i) {
    if (!verdicts.empty() && !verdicts[i]) continue;
    std::uint32_t a = orderA[slots[i].a], b = orderB[slots[i].b];
    if (self && b < a) std::swap(a, b);
    keys.push_back((std::uint64_t{a} << 32) | b);
  }
  std::sort(keys.begin(), keys.end());
  std::vector<LeafPair> out(keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    out[k] = {static_cast<std::uint32_t>(keys[k] >> 32), static_cast<std::uint32_t>(keys[k])};
  }
  return out;
}

}  // namespace

std::vector<LeafPair> BroadPhase::collidingSlots(std::span<const IndexPair> candidates, const BroadPhase& other,
                                                 Algorithm algorithm, bool self) const {
  NarrowScratch& scratch = NarrowScratch::get();
  const std::span<bool> verdicts = scratch.verdictsFor(candidates.size());
  if (algorithm != Algorithm::Robust) {
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const std::uint32_t a = leafOrder_[candidates[i].a], b = other.leafOrder_[candidates[i].b];
      verdicts[i] = detail::collidesPlaced(colliders_[a], leaves_[a].world, other.colliders_[b], other.leaves_[b].world,
                                           algorithm);
    }
  } else if (&other == this) {
    // Slot pairs index this tree's batch, whose compact boxes are in node order: spatially close
    // candidates read close memory.
    collideBatch(batch_, candidates, verdicts);
  } else {
    for (const IndexPair& p : candidates) scratch.pairs.push_back({&batch_.collider(p.a), &other.batch_.collider(p.b)});
    collideBatch(scratch.pairs, verdicts);
  }
  return sortedLeafPairs(candidates, verdicts, leafOrder_, other.leafOrder_, self);
}

std::span<const IndexPair> BroadPhase::candidateSlots() const {
  return detail::touchingSelfPairs(nodes_, orderedBounds_);
}

std::vector<LeafPair> BroadPhase::candidatePairs() const {
  return sortedLeafPairs(candidateSlots(), {}, leafOrder_, leafOrder_, true);
}

std::vector<LeafPair> BroadPhase::selfPairs(Algorithm algorithm) const {
  return collidingSlots(candidateSlots(), *this, algorithm, true);
}

std::vector<LeafPair> BroadPhase::pairs(const BroadPhase& other, Algorithm algorithm) const {
  GrowBuffer<IndexPair>& candidates = GrowBuffer<IndexPair>::get();
  detail::descend(nodes_, other.nodes_, false, [&](const BvhNode& A, const BvhNode& B, bool) {
    detail::appendTouching(A, orderedBounds_, B, other.orderedBounds_, false, candidates);
  });
  return collidingSlots(candidates.view(), other, algorithm, false);
}

}  // namespace fw::collision
