// The broad phase's facade: the queries. Each is a walk that collects candidates (bounds only:
// pair_walk.hpp, node_walk.hpp) and then one narrow-phase pass over them (collideBatch for the
// robust algorithm, the dispatcher for legacy). Build and refit are in bvh/build.cpp, the pair
// cache in bvh/pair_cache.cpp, rays in bvh/ray_walk.cpp. docs/broad-phase.md.
#include "fw/collision/broad_phase.hpp"

#include "bvh/build_item.hpp"
#include "bvh/leaf.hpp"
#include "bvh/node_walk.hpp"
#include "bvh/pair_walk.hpp"
#include "bvh/radix_sort.hpp"
#include "dispatch.hpp"

#include "fw/base/tasks.hpp"

#include <algorithm>
#include <bit>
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

/// Work split into chunks of this many pairs (or leaves) for the tree's threads.
constexpr std::size_t kChunk = 1 << 14;

/// fn(begin, end) over [0, n) in chunks of kChunk, on up to `threads` threads when there are several.
template <class Fn>
void inChunks(std::size_t n, int threads, const Fn& fn) {
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  fw::forEachTask(chunks, chunks > 1 ? threads : 1,
                  [&](std::size_t c) { fn(c * kChunk, std::min(n, (c + 1) * kChunk)); });
}

/// The slot pairs (a of `orderA`, b of `orderB`) kept by `verdicts` (all when empty) as leaf id
/// pairs, a < b when `self`, sorted as one key per pair ((a << w) | b, w the bits of the largest
/// id below `ids`) by the parallel radix sort on up to `threads` threads: the same list on any count.
std::vector<LeafPair> sortedLeafPairs(std::span<const IndexPair> slots, std::span<const bool> verdicts,
                                      std::span<const std::uint32_t> orderA, std::span<const std::uint32_t> orderB,
                                      bool self, std::size_t ids, int threads) {
  const int w = std::max(1, static_cast<int>(std::bit_width(ids > 1 ? ids - 1 : 1)));
  const std::uint64_t mask = (std::uint64_t{1} << w) - 1;
  thread_local std::vector<std::uint64_t> keysOfThisThread, spareOfThisThread;
  std::vector<std::uint64_t>& keys = keysOfThisThread;  // the caller's, also inside tasks
  const std::size_t chunks = (slots.size() + kChunk - 1) / kChunk;
  std::vector<std::size_t> offset(chunks + 1, 0);
  const auto kept = [&](std::size_t i) { return verdicts.empty() || verdicts[i]; };
  inChunks(slots.size(), threads, [&](std::size_t begin, std::size_t end) {
    std::size_t k = 0;
    for (std::size_t i = begin; i < end; ++i) k += kept(i) ? 1 : 0;
    offset[begin / kChunk + 1] = k;
  });
  for (std::size_t c = 0; c < chunks; ++c) offset[c + 1] += offset[c];
  keys.resize(offset.back());
  inChunks(slots.size(), threads, [&](std::size_t begin, std::size_t end) {
    std::size_t k = offset[begin / kChunk];
    for (std::size_t i = begin; i < end; ++i) {
      if (!kept(i)) continue;
      std::uint32_t a = orderA[slots[i].a], b = orderB[slots[i].b];
      if (self && b < a) std::swap(a, b);
      keys[k++] = (std::uint64_t{a} << w) | b;
    }
  });
  if (keys.size() < 4096)
    std::sort(keys.begin(), keys.end());
  else
    detail::radixSort(keys, spareOfThisThread, 0, 2 * w, threads);
  std::vector<LeafPair> out(keys.size());
  inChunks(keys.size(), threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k)
      out[k] = {static_cast<std::uint32_t>(keys[k] >> w), static_cast<std::uint32_t>(keys[k] & mask)};
  });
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
    // candidates read close memory. Chunks on the tree's threads (each verdict is the pair's own).
    inChunks(candidates.size(), threads_, [&](std::size_t begin, std::size_t end) {
      collideBatch(batch_, candidates.subspan(begin, end - begin), verdicts.subspan(begin, end - begin));
    });
  } else {
    for (const IndexPair& p : candidates) scratch.pairs.push_back({&batch_.collider(p.a), &other.batch_.collider(p.b)});
    const std::span<const PlacedPair> placedPairs = scratch.pairs;
    inChunks(candidates.size(), threads_, [&](std::size_t begin, std::size_t end) {
      collideBatch(placedPairs.subspan(begin, end - begin), verdicts.subspan(begin, end - begin));
    });
  }
  return sortedLeafPairs(candidates, verdicts, leafOrder_, other.leafOrder_, self,
                         std::max(colliders_.size(), other.colliders_.size()), threads_);
}

std::span<const IndexPair> BroadPhase::candidateSlots() const {
  return detail::touchingPairs(nodes_, orderedBounds_, nodes_, orderedBounds_, true, threads_);
}

std::vector<LeafPair> BroadPhase::candidatePairs() const {
  return sortedLeafPairs(candidateSlots(), {}, leafOrder_, leafOrder_, true, colliders_.size(), threads_);
}

std::vector<LeafPair> BroadPhase::selfPairs(Algorithm algorithm) const {
  return collidingSlots(candidateSlots(), *this, algorithm, true);
}

std::vector<LeafPair> BroadPhase::pairs(const BroadPhase& other, Algorithm algorithm) const {
  const std::span<const IndexPair> candidates =
      detail::touchingPairs(nodes_, orderedBounds_, other.nodes_, other.orderedBounds_, false, threads_);
  return collidingSlots(candidates, other, algorithm, false);
}

}  // namespace fw::collision
