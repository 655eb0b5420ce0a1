// oracle::cgal: exact answers for fw::collision, from the same floats read as exact rationals.
//
// Verdict: every leaf of each collider becomes an exact convex core (world corners / centre /
// segment ends, computed exactly in CGAL::Gmpzf from the float params and the exactly composed
// float matrices) plus an exact squared radius (r^2 * max column length^2). A leaf pair collides iff
//   dist(core A, core B) <= rA + rB,
// decided exactly: CGAL::Polytope_distance_d gives dist^2 = num / den exactly, and with a = rA^2,
// b = rB^2 the test sqrt(num/den) <= sqrt(a) + sqrt(b) is, with t = num - den (a + b),
//   t <= 0  or  t^2 <= 4 a b den^2          (all exact dyadic arithmetic).
// A bvh is the OR over its leaves (empty: false).
//
// Band (DESIGN.md): delta = 1e-5 * (M + 1), M = the largest |coordinate| of any world core point
// plus the largest world radius of the pair. Growing both shapes by delta grows their Minkowski
// difference D = A - B by 2 delta; shrinking both shrinks D by 2 delta (taken on D, so that thin
// shapes - points, flat boxes - are still judged: a point deep inside a box is not in band). So a
// leaf pair is in band iff the origin is within 2 delta of the boundary of D:
//   separated:  dist(core A, core B) <= rA + rB + 2 delta;
//   colliding:  penetration depth <= 2 delta, depth = rA + rB - dist when the cores are apart, and
//               rA + rB + (distance from the origin to the nearest facet of conv(core A - core B))
//               when they meet (CGAL::convex_hull_3; 0 when that hull is flat).
// For a bvh: colliding and in band iff every colliding leaf pair is in band; separated and in band
// iff some leaf pair is. The verdict is exact; the band's edges are placed in double precision
// (delta is a tolerance, not an exact quantity).
#pragma once

#include "fw/collision/collider.hpp"

#include <glm/glm.hpp>

#include <span>

namespace oracle::cgal {

/// The oracle's answer for one pair.
struct Verdict {
  bool collides = false;  ///< exact: the closed sets share a point
  bool inBand = false;    ///< the verdict flips when both shapes grow or shrink by delta (see above)
  double delta = 0.0;     ///< the band half-width used
};

/// Judges one pair exactly. Throws fw::Error on invalid colliders (NaN, Inf, ...).
[[nodiscard]] Verdict judge(const fw::collision::Collider& a, const fw::collision::Collider& b);

/// Volume of CGAL's optimal oriented bounding box of the points (CGAL::oriented_bounding_box).
[[nodiscard]] double optimalBoxVolume(std::span<const glm::vec3> points);

}  // namespace oracle::cgal
