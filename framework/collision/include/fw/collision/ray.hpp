// Ray casts against every collider type (point, sphere, aabb, obb incl. shear and flat boxes,
// capsule, bvh, hull, cylinder): the first point of the closed shape along the ray.
//
// A ray is origin + t * dir for t in [0, tmax]; dir need not be unit length and t is in units of dir
// (docs/formats.md, "Rays file"). A ray that starts inside (or on) a shape hits it at t = 0. All arithmetic
// is double precision from the float inputs.
//
// Per shape (the math is in ray.cpp):
//  - sphere:  the quadratic |o + t d - c|^2 = r^2 in the cancellation-free form (closest approach).
//  - aabb:    slabs against the world bounds of Wm * box.
//  - obb:     the parallelepiped c + sum s_i e_i, |s_i| <= 1, as an intersection of slabs
//             |n . (x - c)| <= sum_k |n . e_k| for its face normals n = e_j x e_k (valid for any n,
//             so sheared boxes need no orthonormal frame). A flat box (rank 2) adds its in-plane edge
//             normals m x e_k, m the plane normal; a box of rank 1 is a segment, of rank 0 a point.
//  - capsule: the union of its two end balls and its lateral cylinder (first hit = the smallest).
//  - hull: the ray clipped by its face planes (a hull flattened by a singular matrix: its triangles).
//  - cylinder: in the frame of its axis and disk (an elliptic cylinder becomes the unit circular one):
//             the slab of the caps and the quadratic of the lateral surface.
//  - point / segments: hit only when exactly on the ray (within ~1e-12 relative): in practice never.
//  - bvh:     the closest hit over its leaves (matrices composed in double), children pruned by their
//             world bounds.
#pragma once

#include "fw/collision/aabb.hpp"
#include "fw/collision/collider.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>

namespace fw::collision {

/// A ray segment origin + t * dir, 0 <= t <= tmax (dir need not be unit length).
struct Ray {
  glm::vec3 origin{0.0f};                          ///< start point (t = 0)
  glm::vec3 dir{0.0f, 0.0f, 1.0f};                 ///< direction; t is in units of |dir|
  float tmax = std::numeric_limits<float>::max();  ///< farthest t considered (>= 0)
};

/// Throws fw::Error unless origin, dir and tmax are finite, tmax >= 0 and dir.dir > 0 in float
/// (a zero direction, or one whose squared length underflows, is bad input).
void validate(const Ray& ray);

/// The first t in [0, tmax] where the ray meets the collider (under `world`, replacing
/// collider.world); nullopt if it misses. No validation.
[[nodiscard]] std::optional<double> raycast(const Collider& collider, const glm::dmat4& world, const Ray& ray);
/// The same with the collider's own world matrix.
[[nodiscard]] std::optional<double> raycast(const Collider& collider, const Ray& ray);

/// The ray's entry t into a float box, widened by a few ulps so that it never exceeds the entry
/// into any shape inside the box; nullopt if the ray segment [0, tmax] misses the box.
[[nodiscard]] std::optional<double> rayBoxEntry(const Aabb& box, const glm::dvec3& origin, const glm::dvec3& dir,
                                                double tmax);

}  // namespace fw::collision
