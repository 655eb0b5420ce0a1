// Internal: one leaf of the broad phase, by leaf id.
#pragma once

#include "fw/collision/aabb.hpp"
#include "fw/collision/placed.hpp"

#include <glm/glm.hpp>

namespace fw::collision::detail {

/// A leaf's world matrix and float world bounds.
struct BvhLeaf {
  glm::dmat4 world{1.0};  ///< build trees: the collider's world; manual trees: composed in double
  Aabb bounds = Aabb::empty();

  /// `collider` placed by `world` (validated: fw::Error otherwise), its bounds set, in one walk of
  /// its tree.
  [[nodiscard]] PlacedCollider place(const Collider& collider) {
    return PlacedCollider::place(collider, world, bounds);
  }
};

}  // namespace fw::collision::detail
