// Internal: the dispatcher's unchecked door, for the broad phase (whose leaves carry world matrices
// composed in double).
#pragma once

#include "fw/collision/collider.hpp"

#include <glm/glm.hpp>

namespace fw::collision::detail {

/// The verdict of collidesWith(a, b, algorithm) with `worldA` / `worldB` in place of a.world /
/// b.world (composed in double for the leaves of a manual hierarchy). Checks nothing: both
/// colliders must be valid (validate()) and both matrices finite and affine.
[[nodiscard]] bool collidesPlaced(const Collider& a, const glm::dmat4& worldA, const Collider& b,
                                  const glm::dmat4& worldB, Algorithm algorithm);

}  // namespace fw::collision::detail
