// oracle::cgal: exact answers for fw::collision, from the same floats read as exact rationals.
//
// Verdict: every leaf of each collider becomes an exact convex core (world corners / centre /
// segment ends, computed exactly in CGAL::Gmpzf from the float params and the exactly composed
// float matrices) plus an exact squared radius (r^2 * max column length^2). A leaf pair collides iff
//   dist(core A, core B) <= rA + rB,
// decided exactly: dist^2 = num / den exactly - from a certificate (the min-norm point of
// conv(core A - core B) on a simplex found in double, proved optimal by exact barycentric and KKT
// checks; or dist = 0 proved by an exact separating-axis test over a complete axis set), else from
// CGAL::Polytope_distance_d (last resort; see oracleStats). With a = rA^2,
// b = rB^2 the test sqrt(num/den) <= sqrt(a) + sqrt(b) is, with t = num - den (a + b),
//   t <= 0  or  t^2 <= 4 a b den^2          (all exact dyadic arithmetic).
// A bvh is the OR over its leaves (empty: false).
//
// Band (docs/collision.md): delta = 1e-5 * (M + 1), M = the largest |coordinate| of any world core point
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
// (delta is a tolerance, not an exact quantity), after scaling each leaf pair by an exact power of
// two to unit magnitude and converting exact ratios by mantissa and exponent, so no conversion
// overflows or underflows at any finite float input (world coordinates ~1e-76 .. ~1e77).
// Trees of any depth are walked with explicit stacks.
#pragma once

#include "fw/collision/collider.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <span>

namespace oracle::cgal {

/// The oracle's answer for one pair.
struct Verdict {
  bool collides = false;  ///< exact: the closed sets share a point
  bool inBand = false;    ///< the verdict flips when both shapes grow or shrink by delta (see above)
  double delta = 0.0;     ///< the band half-width used
};

/// Counts of leaf pairs that needed an exact distance (past the bounding-box filter): settled by
/// the exact certificates (min-norm simplex of the Minkowski difference with exact KKT check, or
/// exact separating-axis overlap proof), or by the last-resort CGAL::Polytope_distance_d QP.
struct OracleStats {
  std::uint64_t certified = 0;  ///< leaf pairs settled by a certificate
  std::uint64_t qp = 0;         ///< leaf pairs that still reached the QP
};

/// Process-wide counters since start (set ORACLE_CGAL_STATS=1 to print them at exit).
[[nodiscard]] OracleStats oracleStats();

/// Judges one pair exactly. Throws fw::Error on invalid colliders (NaN, Inf, ...).
[[nodiscard]] Verdict judge(const fw::collision::Collider& a, const fw::collision::Collider& b);

/// How the exact squared distance of a leaf pair is found.
enum class Method {
  Certified,  ///< exact certificates first, CGAL::Polytope_distance_d only when none applies
  QpOnly,     ///< always CGAL::Polytope_distance_d (the reference for testing the certificates)
};

/// Judges one pair exactly with the given method (the verdict does not depend on it).
[[nodiscard]] Verdict judge(const fw::collision::Collider& a, const fw::collision::Collider& b, Method method);

/// Volume of CGAL's optimal oriented bounding box of the points (CGAL::oriented_bounding_box).
[[nodiscard]] double optimalBoxVolume(std::span<const glm::vec3> points);

}  // namespace oracle::cgal
