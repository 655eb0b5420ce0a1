// A sphere collider: local centre and radius, and its world form.
#pragma once

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>

namespace fw::collision {

/// A ball in local space (params [x, y, z, r]).
struct Sphere {
  glm::vec3 centre{0.0f};  ///< local centre
  float radius = 0.0f;     ///< local radius (>= 0)
};

/// The world form: centre Wm * c, radius r * (largest column length of Wm), the bounding sphere of
/// the scaled ellipsoid.
struct WorldSphere {
  glm::dvec3 centre{0.0};  ///< world centre
  double radius = 0.0;     ///< world radius
};

/// Largest column length of the linear part of `world`: how much a radius grows under it.
[[nodiscard]] inline double radiusScale(const glm::dmat4& world) {
  double m = 0.0;
  for (int c = 0; c < 3; ++c) m = std::max(m, glm::dot(glm::dvec3(world[c]), glm::dvec3(world[c])));
  return std::sqrt(m);
}

/// Places a sphere by the affine world matrix `world`.
[[nodiscard]] inline WorldSphere toWorld(const Sphere& sphere, const glm::dmat4& world) {
  return {glm::dvec3(world * glm::dvec4(glm::dvec3(sphere.centre), 1.0)),
          static_cast<double>(sphere.radius) * radiusScale(world)};
}

}  // namespace fw::collision
