// A point collider: local position and its world form.
#pragma once

#include <glm/glm.hpp>

namespace fw::collision {

/// A point in the collider's local space (params [x, y, z]).
struct Point {
  glm::vec3 position{0.0f};  ///< local position
};

/// The world form of a point: Wm * p, in double precision.
struct WorldPoint {
  glm::dvec3 position{0.0};  ///< world position
};

/// Places a point by the affine world matrix `world`.
[[nodiscard]] inline WorldPoint toWorld(const Point& point, const glm::dmat4& world) {
  return {glm::dvec3(world * glm::dvec4(glm::dvec3(point.position), 1.0))};
}

}  // namespace fw::collision
