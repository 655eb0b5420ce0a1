// Internal: the pair walk, a simultaneous descent of two trees (or of one tree with itself) that
// collects the leaf slot pairs whose bounds touch, on the caller or split into tasks.
// docs/broad-phase.md, "Pair walk".
#pragma once

#include "fw/base/tasks.hpp"
#include "node_walk.hpp"

#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace fw::collision::detail {

/// Two nodes, by index, waiting on the pair walk's stack.
struct NodePair {
  std::uint32_t a, b;
};

/// True when the walk hands the pair to the leaf test: a leaf node with itself (self walk) or two
/// leaf nodes.
inline bool isLeafPair(const BvhNode& A, const BvhNode& B) { return A.isLeaf && B.isLeaf; }

/// One step of the pair walk on the pair `p` (its bounds overlap): a leaf node pair goes to
/// `leafPair(A, B, same)` (`same`: a leaf node with itself); otherwise the inner side is opened
/// (both sides at once when both are inner) and every child pair whose bounds touch goes to `out`
/// (a GrowBuffer). For the self walk a node with itself gives each child with itself and each pair
/// of its children that touch (every unordered pair once).
template <class LeafTest>
void stepPair(std::span<const BvhNode> na, std::span<const BvhNode> nb, bool self, NodePair p,
              GrowBuffer<NodePair>& out, LeafTest& leafPair) {
  const BvhNode& A = na[p.a];
  const BvhNode& B = nb[p.b];
  if (self && p.a == p.b) {
    if (A.isLeaf) {
      leafPair(A, B, true);
      return;
    }
    out.reserve(std::size_t{A.count} * (A.count + 1) / 2);
    for (std::uint32_t i = 0; i < A.count; ++i) {
      out.pushIf({A.first + i, A.first + i}, true);
      const Aabb& ai = na[A.first + i].bounds;
      for (std::uint32_t j = i + 1; j < A.count; ++j)
        out.pushIf({A.first + i, A.first + j}, touch(ai, na[A.first + j].bounds));
    }
    return;
  }
  if (isLeafPair(A, B)) {
    leafPair(A, B, false);
    return;
  }
  if (A.isLeaf) {
    out.reserve(B.count);
    for (std::uint32_t j = 0; j < B.count; ++j) out.pushIf({p.a, B.first + j}, touch(A.bounds, nb[B.first + j].bounds));
  } else if (B.isLeaf) {
    out.reserve(A.count);
    for (std::uint32_t i = 0; i < A.count; ++i) out.pushIf({A.first + i, p.b}, touch(na[A.first + i].bounds, B.bounds));
  } else {
    out.reserve(std::size_t{A.count} * B.count);
    for (std::uint32_t i = 0; i < A.count; ++i) {
      const Aabb& ai = na[A.first + i].bounds;
      for (std::uint32_t j = 0; j < B.count; ++j)
        out.pushIf({A.first + i, B.first + j}, touch(ai, nb[B.first + j].bounds));
    }
  }
}

/// The pair walk from the pair `start` (its bounds overlap) with an explicit stack: a node pair is
/// kept only when its bounds overlap, so a popped pair is never tested again. The stack grows as
/// needed, so any depth and arity is walked.
template <class LeafTest>
void descendFrom(std::span<const BvhNode> na, std::span<const BvhNode> nb, bool self, NodePair start,
                 LeafTest&& leafPair) {
  GrowBuffer<NodePair>& stack = GrowBuffer<NodePair>::get();
  stack.reserve(1);
  stack.pushIf(start, true);
  while (stack.size > 0) stepPair(na, nb, self, stack.pop(), stack, leafPair);
}

/// Simultaneous descent of two trees (or one tree with itself when `self`) from their roots; leaf
/// node pairs go to `leafPair(A, B, same)`, which tests their leaves' bounds.
template <class LeafTest>
void descend(std::span<const BvhNode> na, std::span<const BvhNode> nb, bool self, LeafTest&& leafPair) {
  if (na.empty() || nb.empty()) return;
  if (!self && !touch(na[0].bounds, nb[0].bounds)) return;
  descendFrom(na, nb, self, {0, 0}, leafPair);
}

/// Appends the slot pairs (a of leaf node A, b of leaf node B; b after a when `same`, a leaf node
/// with itself) whose leaf bounds touch.
inline void appendTouching(const BvhNode& A, std::span<const Aabb> boundsA, const BvhNode& B,
                           std::span<const Aabb> boundsB, bool same, GrowBuffer<IndexPair>& out) {
  out.reserve(std::size_t{A.count} * B.count);
  for (std::uint32_t i = 0; i < A.count; ++i) {
    const Aabb& ba = boundsA[A.first + i];
    for (std::uint32_t j = same ? i + 1 : 0; j < B.count; ++j) {
      out.pushIf({A.first + i, B.first + j}, touch(ba, boundsB[B.first + j]));
    }
  }
}

/// Trees of fewer nodes (both together) are walked on the caller alone.
inline constexpr std::size_t kParallelWalkNodes = 1 << 14;
/// How many node pairs the frontier of a parallel walk holds at least (when the trees have them).
inline constexpr std::size_t kFrontierPairs = 1024;

/// The first node pairs of the walk of the roots, opened breadth first on the caller, a whole level
/// at a time, until at least `want` wait or only leaf pairs are left. Walking each one from its pair
/// (descendFrom) and joining their output in this order finds the walk's pairs in an order that
/// depends on the trees alone.
inline std::vector<NodePair> walkFrontier(std::span<const BvhNode> na, std::span<const BvhNode> nb, bool self,
                                          std::size_t want) {
  GrowBuffer<NodePair> level, next;
  level.reserve(1);
  level.pushIf({0, 0}, self || touch(na[0].bounds, nb[0].bounds));
  const auto never = [](const BvhNode&, const BvhNode&, bool) {};
  bool opened = true;
  while (level.size > 0 && level.size < want && opened) {
    next.size = 0;
    opened = false;
    for (const NodePair p : level.view()) {
      if (isLeafPair(na[p.a], nb[p.b])) {
        next.reserve(1);
        next.pushIf(p, true);
        continue;
      }
      opened = true;
      stepPair(na, nb, self, p, next, never);
    }
    std::swap(level, next);
  }
  return {level.view().begin(), level.view().end()};
}

/// The slot pairs of the walk of two trees (or of one with itself when `self`; `bounds*`: leaf
/// bounds by slot) whose leaf bounds touch, into the calling thread's GrowBuffer. Large trees are
/// walked as tasks on up to `threads` threads, one per frontier pair, each into its own buffer,
/// joined in frontier order: the list is the same on any thread count.
inline std::span<const IndexPair> touchingPairs(std::span<const BvhNode> na, std::span<const Aabb> boundsA,
                                                std::span<const BvhNode> nb, std::span<const Aabb> boundsB, bool self,
                                                int threads) {
  GrowBuffer<IndexPair>& found = GrowBuffer<IndexPair>::get();
  if (na.empty() || nb.empty()) return found.view();
  const auto into = [&](GrowBuffer<IndexPair>& out) {
    return [&](const BvhNode& A, const BvhNode& B, bool same) { appendTouching(A, boundsA, B, boundsB, same, out); };
  };
  if (na.size() + (self ? 0 : nb.size()) < kParallelWalkNodes) {
    descend(na, nb, self, into(found));
    return found.view();
  }
  const std::vector<NodePair> starts = walkFrontier(na, nb, self, kFrontierPairs);
  thread_local std::vector<GrowBuffer<IndexPair>> partsOfThisThread;
  std::vector<GrowBuffer<IndexPair>>& parts = partsOfThisThread;  // the caller's, also inside tasks
  if (parts.size() < starts.size()) parts.resize(starts.size());
  forEachTask(starts.size(), threads, [&](std::size_t t) {
    parts[t].size = 0;
    descendFrom(na, nb, self, starts[t], into(parts[t]));
  });
  std::vector<std::size_t> offset(starts.size() + 1, 0);
  for (std::size_t t = 0; t < starts.size(); ++t) offset[t + 1] = offset[t] + parts[t].size;
  found.reserve(offset.back());
  found.size = offset.back();
  forEachTask(starts.size(), threads, [&](std::size_t t) {
    if (parts[t].size > 0)
      std::memcpy(&found.slots[offset[t]], parts[t].slots.data(), parts[t].size * sizeof(IndexPair));
  });
  return found.view();
}

}  // namespace fw::collision::detail
