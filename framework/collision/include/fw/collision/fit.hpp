// Fitting bounding boxes to point sets (mesh vertices), in the points' own space.
//
// CONTRACT (used by fw::scene for the "collider": "AABB"/"OBB" shorthand; extend, do not break).
#pragma once

#include <glm/glm.hpp>

#include <span>

namespace fw::collision {

/// A box [min, max] placed by `frame` (a rigid rotation, maybe with translation) in the points' space:
/// the set { frame * p : min <= p <= max }.
struct FittedBox {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  glm::mat4 frame{1.0f};
};

/// The course's local-box fit: per-axis min/max of the points; frame = identity.
/// Empty input throws fw::Error; NaN/Inf input throws fw::Error.
[[nodiscard]] FittedBox fitAABB(std::span<const glm::vec3> points);

/// A tight oriented fit (PCA of the convex hull, refined): frame is a rotation, the box contains
/// every point and its volume is never larger than fitAABB's.
[[nodiscard]] FittedBox fitOBB(std::span<const glm::vec3> points);

}  // namespace fw::collision
