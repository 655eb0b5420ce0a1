// Internal: the pair walk, a simultaneous descent of two trees (or of one tree with itself) that
// collects the leaf slot pairs whose bounds touch. docs/broad-phase.md, "Pair walk".
#pragma once

#include "node_walk.hpp"

#include <cstdint>
#include <span>

namespace fw::collision::detail {

/// Two nodes, by index, waiting on the pair walk's stack.
struct NodePair {
  std::uint32_t a, b;
};

/// Simultaneous descent of two trees (or one tree with itself when `self`): a node pair is kept
/// only when its bounds overlap (so a popped pair is never tested again), the inner side is opened
/// (both sides at once when both are inner), and leaf node pairs go to `leafPair(A, B, same)`,
/// which tests their leaves' bounds (`same`: a leaf node with itself). The stack grows as needed,
/// so any depth and arity is walked.
template <class LeafTest>
void descend(std::span<const BvhNode> na, std::span<const BvhNode> nb, bool self, LeafTest&& leafPair) {
  if (na.empty() || nb.empty()) return;
  if (!self && !touch(na[0].bounds, nb[0].bounds)) return;
  GrowBuffer<NodePair>& stack = GrowBuffer<NodePair>::get();
  stack.reserve(1);
  stack.pushIf({0, 0}, true);
  while (stack.size > 0) {
    const NodePair p = stack.pop();
    const BvhNode& A = na[p.a];
    const BvhNode& B = nb[p.b];
    if (self && p.a == p.b) {
      if (A.isLeaf) {
        leafPair(A, B, true);
        continue;
      }
      stack.reserve(std::size_t{A.count} * (A.count + 1) / 2);
      for (std::uint32_t i = 0; i < A.count; ++i) {
        stack.pushIf({A.first + i, A.first + i}, true);
        const Aabb& ai = na[A.first + i].bounds;
        for (std::uint32_t j = i + 1; j < A.count; ++j)
          stack.pushIf({A.first + i, A.first + j}, touch(ai, na[A.first + j].bounds));
      }
      continue;
    }
    if (A.isLeaf && B.isLeaf) {
      leafPair(A, B, false);
      continue;
    }
    // Open the inner side(s): both at once when both are inner (every child pair tested here).
    if (A.isLeaf) {
      stack.reserve(B.count);
      for (std::uint32_t j = 0; j < B.count; ++j)
        stack.pushIf({p.a, B.first + j}, touch(A.bounds, nb[B.first + j].bounds));
    } else if (B.isLeaf) {
      stack.reserve(A.count);
      for (std::uint32_t i = 0; i < A.count; ++i)
        stack.pushIf({A.first + i, p.b}, touch(na[A.first + i].bounds, B.bounds));
    } else {
      stack.reserve(std::size_t{A.count} * B.count);
      for (std::uint32_t i = 0; i < A.count; ++i) {
        const Aabb& ai = na[A.first + i].bounds;
        for (std::uint32_t j = 0; j < B.count; ++j)
          stack.pushIf({A.first + i, B.first + j}, touch(ai, nb[B.first + j].bounds));
      }
    }
  }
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

/// The self pairs of a tree over `bounds` (leaf bounds by slot): every slot pair whose bounds
/// touch, in walk order, into the calling thread's buffer.
inline std::span<const IndexPair> touchingSelfPairs(std::span<const BvhNode> nodes, std::span<const Aabb> bounds) {
  GrowBuffer<IndexPair>& found = GrowBuffer<IndexPair>::get();
  descend(nodes, nodes, true,
          [&](const BvhNode& A, const BvhNode& B, bool same) { appendTouching(A, bounds, B, bounds, same, found); });
  return found.view();
}

}  // namespace fw::collision::detail
