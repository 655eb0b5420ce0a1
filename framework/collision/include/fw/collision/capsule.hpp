// A capsule collider (the course lacked it): a segment swept by a ball, and its world form.
#pragma once

#include "fw/collision/sphere.hpp"

#include <glm/glm.hpp>

namespace fw::collision {

/// A segment p1-p2 swept by a ball of `radius` (params [x1, y1, z1, x2, y2, z2, r]).
struct Capsule {
  glm::vec3 p1{0.0f};   ///< first segment end (local)
  glm::vec3 p2{0.0f};   ///< second segment end (local)
  float radius = 0.0f;  ///< local radius (>= 0)
};

/// The world form: the segment Wm*p1 - Wm*p2 and the radius r * (largest column length of Wm).
struct WorldCapsule {
  glm::dvec3 p1{0.0};   ///< world first end
  glm::dvec3 p2{0.0};   ///< world second end
  double radius = 0.0;  ///< world radius
};

/// Places a capsule by the affine world matrix `world`.
[[nodiscard]] inline WorldCapsule toWorld(const Capsule& capsule, const glm::dmat4& world) {
  return {glm::dvec3(world * glm::dvec4(glm::dvec3(capsule.p1), 1.0)),
          glm::dvec3(world * glm::dvec4(glm::dvec3(capsule.p2), 1.0)),
          static_cast<double>(capsule.radius) * radiusScale(world)};
}

}  // namespace fw::collision
