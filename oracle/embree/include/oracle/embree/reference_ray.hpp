// A reference ray cast, independent of fw::collision::raycast: the first t at which the segment
// origin .. origin + t * dir touches the shape. "The segment [0, t] touches the shape" is monotone in
// t, and is decided by fw::collision::hullsWithin (GJK with distance bounds, wrong only within
// ~1e-9 of the shape's size, far inside the band), so bisection finds the first hit to ~1e-12
// relative. Slow (~60 GJK calls per hit) but shares no formula with the ray tests under test.
#pragma once

#include "fw/collision/collider.hpp"
#include "fw/collision/pair_tests.hpp"
#include "fw/collision/ray.hpp"

#include <glm/glm.hpp>

#include <optional>

namespace oracle::embree {

/// The leaf shape `leaf` (not a bvh) placed by `world`, as a convex hull swept by a ball.
[[nodiscard]] fw::collision::ConvexHull hullOf(const fw::collision::Collider& leaf, const glm::dmat4& world);

/// First hit t in [0, tmax] of the ray on the collider (bvh: over its leaves); nullopt on a miss.
[[nodiscard]] std::optional<double> referenceRaycast(const fw::collision::Collider& collider, const glm::dvec3& origin,
                                                     const glm::dvec3& dir, double tmax);

/// The ray segment origin .. origin + t * dir as a capsule collider of radius 0 (for oracle::cgal).
[[nodiscard]] fw::collision::Collider segmentCollider(const fw::collision::Ray& ray, double t);

}  // namespace oracle::embree
