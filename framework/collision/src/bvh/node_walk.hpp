// Internal: the single-tree walks of the broad phase (explicit stack), the node refit, the
// branch-free box test, and the per-thread buffer the walks collect into.
#pragma once

#include "../tree_walk.hpp"
#include "fw/collision/broad_phase.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace fw::collision::detail {

/// Inline depth of the walks' stacks (deeper trees spill to the heap).
inline constexpr std::size_t kWalkStack = 256;

/// Aabb::overlaps without branches (the walks run it on every node pair; its verdict is as
/// random as the scene).
inline bool touch(const Aabb& a, const Aabb& b) {
  return (a.min.x <= b.max.x) & (b.min.x <= a.max.x) & (a.min.y <= b.max.y) & (b.min.y <= a.max.y) &
         (a.min.z <= b.max.z) & (b.min.z <= a.max.z);
}

/// Depth-first walk of the tree with an explicit stack: descends into every node whose bounds pass
/// `enters`, and calls `visit(slot)` for each leaf slot (position in leafOrder) held by an entered
/// leaf node. A visit that returns true ends the walk early, and then so does walkSlots (it
/// returns true).
template <class Enters, class Visit>
bool walkSlots(std::span<const BvhNode> nodes, Enters enters, Visit visit) {
  SmallStack<std::uint32_t, kWalkStack> stack;
  stack.push(0);
  while (!stack.empty()) {
    const BvhNode& node = nodes[stack.pop()];
    if (!enters(node.bounds)) continue;
    if (!node.isLeaf) {
      for (std::uint32_t i = 0; i < node.count; ++i) stack.push(node.first + i);
      continue;
    }
    for (std::uint32_t i = 0; i < node.count; ++i) {
      if (visit(node.first + i)) return true;
    }
  }
  return false;
}

/// Every node bound of `nodes`, bottom-up, from the leaf bounds in node order; with `count`, only
/// the first `count` nodes' (their children's bounds already set).
inline void refitBounds(std::span<BvhNode> nodes, std::span<const Aabb> leafBounds,
                        std::size_t count = static_cast<std::size_t>(-1)) {
  for (std::size_t k = std::min(count, nodes.size()); k-- > 0;) {
    BvhNode& node = nodes[k];
    Aabb b = Aabb::empty();
    if (node.isLeaf) {
      for (std::uint32_t i = 0; i < node.count; ++i) b = b.unite(leafBounds[node.first + i]);
    } else {
      for (std::uint32_t i = 0; i < node.count; ++i) b = b.unite(nodes[node.first + i].bounds);
    }
    node.bounds = b;
  }
}

/// A growable array used as a stack or an append buffer, one per thread and element type, reused
/// so that a query allocates only its result once the buffer has grown. An element is written
/// first and kept only where `keep` (size advances by 0 or 1), so the walks need no branch per
/// tested pair; reserve() makes room for a node pair's worth of elements beforehand.
template <class T>
struct GrowBuffer {
  std::vector<T> slots;
  std::size_t size = 0;

  /// The calling thread's buffer, emptied.
  static GrowBuffer& get() {
    thread_local GrowBuffer buffer;
    buffer.size = 0;
    return buffer;
  }
  void reserve(std::size_t more) {
    if (size + more > slots.size()) slots.resize(std::max<std::size_t>(2 * slots.size(), size + more + 64));
  }
  void pushIf(const T& v, bool keep) {
    slots[size] = v;
    size += keep ? 1u : 0u;
  }
  [[nodiscard]] T pop() { return slots[--size]; }
  [[nodiscard]] std::span<const T> view() const { return {slots.data(), size}; }
};

}  // namespace fw::collision::detail
