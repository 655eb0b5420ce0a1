// Internal: one leaf of the broad phase, by leaf id.
#pragma once

#include "fw/collision/aabb.hpp"
#include "fw/collision/placed.hpp"

#include <glm/glm.hpp>

namespace fw::collision::detail {

/// A leaf's world matrix and float world bounds, and the collider placed by that matrix (moved to
/// the tree's node-order array when the leaves are ordered).
struct BvhLeaf {
  glm::dmat4 world{1.0};  ///< build trees: the collider's world; manual trees: composed in double
  Aabb bounds = Aabb::empty();
  PlacedCollider placed;

  /// Places `collider` by `world`: validates it (fw::Error otherwise), placed and bounds, in one
  /// walk of its tree.
  void place(const Collider& collider) { placed = PlacedCollider::place(collider, world, bounds); }
};

}  // namespace fw::collision::detail
