// Internal: walks over Collider trees with explicit stacks (a case or scene may nest a bvh 100,000
// levels deep, so nothing here recurses on the input's depth), and the inline-storage stack they use.
//
// Placement: a child is placed by parent world * child.world, composed in double, the same product
// everywhere (dispatcher, placement, world bounds, ray casts, the broad phase's manual hierarchies).
#pragma once

#include "fw/collision/aabb.hpp"
#include "fw/collision/collider.hpp"

#include <glm/glm.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <new>
#include <string>
#include <type_traits>
#include <vector>

namespace fw::collision::detail {

/// What is wrong with a world matrix (float or double): a non-finite entry or a last row other
/// than 0 0 0 1; empty when it is finite and affine. validate() and PlacedCollider::place share it.
template <class Matrix>
[[nodiscard]] std::string worldMatrixProblem(const Matrix& m) {
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) {
      if (!std::isfinite(m[col][row])) {
        return "world matrix entry (column " + std::to_string(col) + ", row " + std::to_string(row) +
               ") is NaN or infinite";
      }
    }
  }
  if (m[0][3] != 0 || m[1][3] != 0 || m[2][3] != 0 || m[3][3] != 1) {
    return "world matrix is not affine (its last row must be 0 0 0 1)";
  }
  return {};
}

/// Throws fw::Error naming the problem unless this one node (not its children) is valid: finite
/// params, a finite affine world matrix, radii >= 0, min <= max, children only on a bvh.
void checkNode(const Collider& node);

/// Throws fw::Error unless `bounds` (the float world bounds of `collider`) are finite: float bounds
/// cannot hold world coordinates beyond the float range (finite inputs can reach ~1e77).
void checkFloatRange(const Collider& collider, const Aabb& bounds);

/// A LIFO stack with inline storage for the common depth; spills to the heap only beyond it. The
/// inline slots are raw storage (nothing is initialised until pushed), so a stack that stays
/// shallow costs no more than its pushes. T must be trivially copyable.
template <class T, std::size_t N>
class SmallStack {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>);

 public:
  SmallStack() = default;
  SmallStack(const SmallStack&) = delete;
  SmallStack& operator=(const SmallStack&) = delete;

  void push(const T& v) {
    if (size_ < N)
      new (slot(size_)) T(v);
    else
      spill_.push_back(v);
    ++size_;
  }
  [[nodiscard]] T pop() {
    --size_;
    if (size_ >= N) {
      T v = spill_.back();
      spill_.pop_back();
      return v;
    }
    return *slot(size_);
  }
  /// The element on top (the stack must not be empty).
  [[nodiscard]] T& top() { return size_ - 1 < N ? *slot(size_ - 1) : spill_.back(); }
  [[nodiscard]] bool empty() const { return size_ == 0; }

 private:
  T* slot(std::size_t i) { return std::launder(reinterpret_cast<T*>(storage_) + i); }
  alignas(T) std::byte storage_[N * sizeof(T)];
  std::vector<T> spill_;
  std::size_t size_ = 0;
};

/// Calls enter(node) for every node under `root` (bvh nodes included, root first) and
/// visit(leaf, world) for every non-bvh leaf placed by `world`, depth first, children in order
/// (pre-order); stops and returns true as soon as visit does. A non-bvh root is its own leaf.
/// Memory: one stack entry per level of the current path (inline up to 16 levels).
template <class Enter, class Visit>
bool anyLeafEntering(const Collider& root, const glm::dmat4& world, Enter&& enter, Visit&& visit) {
  enter(root);
  if (root.type != ShapeType::Bvh) return visit(root, world);
  struct StackEntry {
    const Collider* node;
    glm::dmat4 world;
    std::size_t next;  // the next child to visit
  };
  SmallStack<StackEntry, 16> stack;
  stack.push({&root, world, 0});
  while (!stack.empty()) {
    StackEntry& top = stack.top();
    if (top.next == top.node->children.size()) {
      (void)stack.pop();
      continue;
    }
    const Collider& child = top.node->children[top.next++];
    const glm::dmat4 w = top.world * glm::dmat4(child.world);
    enter(child);
    if (child.type == ShapeType::Bvh) {
      stack.push({&child, w, 0});  // `top` is not used after this (push may move it)
    } else if (visit(child, w)) {
      return true;
    }
  }
  return false;
}

/// anyLeafEntering without a call per node.
template <class Visit>
bool anyLeaf(const Collider& root, const glm::dmat4& world, Visit&& visit) {
  return anyLeafEntering(
      root, world, [](const Collider&) {}, visit);
}

/// Calls enter(node) for every node and visit(leaf, world) for every non-bvh leaf, depth first.
template <class Enter, class Visit>
void forEachLeafEntering(const Collider& root, const glm::dmat4& world, Enter&& enter, Visit&& visit) {
  (void)anyLeafEntering(root, world, enter, [&](const Collider& c, const glm::dmat4& w) {
    visit(c, w);
    return false;
  });
}

/// Calls visit(leaf, world) for every non-bvh leaf, depth first.
template <class Visit>
void forEachLeaf(const Collider& root, const glm::dmat4& world, Visit&& visit) {
  forEachLeafEntering(
      root, world, [](const Collider&) {}, visit);
}

/// One node of a flattened tree: the collider, its composed world matrix, the index one past its
/// subtree (pre-order: a node's descendants are the nodes i + 1 .. end - 1) and its float world
/// bounds (rounded outward; may be infinite when the world coordinates leave the float range).
struct FlatNode {
  const Collider* collider = nullptr;
  glm::dmat4 world{1.0};
  std::uint32_t end = 0;
  Aabb bounds = Aabb::empty();
};

/// The float world bounds of one non-bvh leaf, rounded outward, unchecked (infinite beyond the
/// float range).
[[nodiscard]] Aabb leafBoundsUnchecked(const Collider& leaf, const glm::dmat4& world);

/// The whole tree in pre-order with every node's bounds (leaves: leafBoundsUnchecked; a bvh: the
/// union of its children's; an empty bvh: Aabb::empty()). Linear time and memory.
[[nodiscard]] std::vector<FlatNode> flatten(const Collider& root, const glm::dmat4& world);

}  // namespace fw::collision::detail
