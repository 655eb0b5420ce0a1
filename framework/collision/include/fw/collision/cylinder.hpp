// A cylinder collider: the segment p1-p2 swept by a disk of `radius` perpendicular to it (flat
// caps), and its world form.
//
// Semantics (docs/collision.md, "Cylinders"): the set is exactly Wm * (segment + disk), the
// Minkowski sum of the segment and the disk, so under a sheared or non-uniformly scaled matrix it
// is an elliptic cylinder (the world disk is an ellipse, its axis possibly oblique to it).
#pragma once

#include <glm/glm.hpp>

#include <cmath>

namespace fw::collision {

/// A circular cylinder in local space (params [x1, y1, z1, x2, y2, z2, r]; r > 0, p1 != p2).
struct Cylinder {
  glm::vec3 p1{0.0f};   ///< centre of the first cap (local)
  glm::vec3 p2{0.0f};   ///< centre of the second cap (local)
  float radius = 0.0f;  ///< local radius (> 0)
};

/// The world form: the world segment and the world disk {s * u + t * v : s^2 + t^2 <= 1}.
struct WorldCylinder {
  glm::dvec3 p1{0.0};  ///< world centre of the first cap
  glm::dvec3 p2{0.0};  ///< world centre of the second cap
  glm::dvec3 u{0.0};   ///< Wm applied to radius * e1 (e1, e2: an orthonormal basis of the local cap plane)
  glm::dvec3 v{0.0};   ///< Wm applied to radius * e2
};

/// The point of the elliptic disk {s * u + t * v : s^2 + t^2 <= 1} farthest along d (its centre
/// when d is normal to the disk): (u (u.d) + v (v.d)) / |(u.d, v.d)|.
[[nodiscard]] inline glm::dvec3 diskSupport(const glm::dvec3& u, const glm::dvec3& v, const glm::dvec3& d) {
  const double a = glm::dot(u, d), b = glm::dot(v, d);
  const double n = std::hypot(a, b);
  if (!(n > 0.0)) return glm::dvec3(0.0);
  return u * (a / n) + v * (b / n);
}

/// A unit vector perpendicular to `axis` (non-zero): axis x the coordinate axis of its smallest
/// component, normalised.
[[nodiscard]] inline glm::dvec3 perpendicularUnit(const glm::dvec3& axis) {
  const glm::dvec3 a = glm::abs(axis);
  const glm::dvec3 k = a.x <= a.y && a.x <= a.z ? glm::dvec3(1, 0, 0)
                       : a.y <= a.z             ? glm::dvec3(0, 1, 0)
                                                : glm::dvec3(0, 0, 1);
  return glm::normalize(glm::cross(axis, k));
}

/// Places a cylinder by the affine world matrix `world`.
[[nodiscard]] inline WorldCylinder toWorld(const Cylinder& cylinder, const glm::dmat4& world) {
  const glm::dvec3 a = glm::dvec3(cylinder.p2) - glm::dvec3(cylinder.p1);
  const glm::dvec3 e1 = perpendicularUnit(a);
  const glm::dvec3 e2 = glm::normalize(glm::cross(a, e1));
  const glm::dmat3 linear(world);
  const double r = cylinder.radius;
  return {glm::dvec3(world * glm::dvec4(glm::dvec3(cylinder.p1), 1.0)),
          glm::dvec3(world * glm::dvec4(glm::dvec3(cylinder.p2), 1.0)), linear * (e1 * r), linear * (e2 * r)};
}

}  // namespace fw::collision
