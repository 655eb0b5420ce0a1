// An axis-aligned box collider: local bounds, and its world form (the world bounds of Wm * box,
// which grow as the box rotates).
#pragma once

#include <glm/glm.hpp>

#include <limits>

namespace fw::collision {

/// An axis-aligned box [min, max] (params [xmin, ymin, zmin, xmax, ymax, zmax]); also the float
/// world bounds returned by worldBounds(). The empty box has min > max (see Aabb::empty()).
struct Aabb {
  glm::vec3 min{0.0f};  ///< lower corner
  glm::vec3 max{0.0f};  ///< upper corner

  /// The empty box (min = +inf, max = -inf): the neutral element of unite().
  [[nodiscard]] static Aabb empty() {
    constexpr float kInf = std::numeric_limits<float>::infinity();
    return {glm::vec3(kInf), glm::vec3(-kInf)};
  }
  /// True when the box holds no point.
  [[nodiscard]] bool isEmpty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  /// The smallest box holding both.
  [[nodiscard]] Aabb unite(const Aabb& other) const { return {glm::min(min, other.min), glm::max(max, other.max)}; }
  /// True when the closed boxes share a point.
  [[nodiscard]] bool overlaps(const Aabb& other) const {
    return glm::all(glm::lessThanEqual(min, other.max)) && glm::all(glm::lessThanEqual(other.min, max));
  }
};

/// The world form of an aabb collider, in double precision: the bounds of Wm * box.
struct WorldAabb {
  glm::dvec3 min{0.0};  ///< world lower corner
  glm::dvec3 max{0.0};  ///< world upper corner
};

/// World bounds of the box under an affine `world` (centre + |M| * half extents, exact up to
/// rounding in double).
[[nodiscard]] inline WorldAabb toWorld(const Aabb& box, const glm::dmat4& world) {
  const glm::dvec3 lo(box.min), hi(box.max);
  const glm::dvec3 centre = glm::dvec3(world * glm::dvec4((lo + hi) * 0.5, 1.0));
  const glm::dvec3 half = (hi - lo) * 0.5;
  glm::dvec3 extent(0.0);
  for (int c = 0; c < 3; ++c) extent += glm::abs(glm::dvec3(world[c])) * half[c];
  return {centre - extent, centre + extent};
}

}  // namespace fw::collision
