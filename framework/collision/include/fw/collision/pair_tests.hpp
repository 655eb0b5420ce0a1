// The pair tests, one free function per pair of world shapes, for both implementations.
//
// robust (namespace fw::collision): double precision from the floats, exact for parallelepipeds,
// correct outside the band of DESIGN.md, no heap allocation. Range: any finite float input (world
// coordinates from ~1e-76 to ~1e77): the SAT and GJK, whose intermediates reach the sixth power of
// a length, first scale the pair by an exact power of two when its magnitude leaves their safe
// range ([2^-100, 2^100] for the SAT, [1, 2^100] for GJK, whose tolerance is then relative); the
// other tests only form squares, which double holds for every float-derived input.
// legacy (namespace fw::collision::legacy): the course module's published algorithms in float.
#pragma once

#include "fw/collision/aabb.hpp"
#include "fw/collision/capsule.hpp"
#include "fw/collision/obb.hpp"
#include "fw/collision/point.hpp"
#include "fw/collision/sphere.hpp"

#include <glm/glm.hpp>

#include <array>

namespace fw::collision {

/// A convex core (the hull of up to 8 points) swept by a ball: every robust shape is one.
struct ConvexHull {
  std::array<glm::dvec3, 8> points{};  ///< hull vertices (count used)
  int count = 0;                       ///< 1 .. 8
  double radius = 0.0;                 ///< swept ball radius (0 for polytopes)
};

/// The world shape as a ConvexHull (point: 1 point; sphere: 1 point + r; aabb/obb: 8 corners;
/// capsule: 2 points + r).
[[nodiscard]] ConvexHull toHull(const WorldPoint& s);
[[nodiscard]] ConvexHull toHull(const WorldSphere& s);
[[nodiscard]] ConvexHull toHull(const WorldAabb& s);
[[nodiscard]] ConvexHull toHull(const WorldObb& s);
[[nodiscard]] ConvexHull toHull(const WorldCapsule& s);

/// GJK: true iff dist(hull(a), hull(b)) <= a.radius + b.radius, decided in double with bounds on
/// the distance (lower bound v.w/|v|, upper bound |v|) so that the answer can only be wrong when the
/// distance is within ~1e-9 * (largest |coordinate| + 1) of the radius sum, far inside the band.
[[nodiscard]] bool hullsWithin(const ConvexHull& a, const ConvexHull& b);

// ---- robust pair tests (symmetric: intersects(a, b) == intersects(b, a)) ----

/// Interval overlap on each axis (exact: the world bounds are the set).
[[nodiscard]] bool intersects(const WorldAabb& a, const WorldAabb& b);
/// min <= p <= max per axis.
[[nodiscard]] bool intersects(const WorldPoint& p, const WorldAabb& b);
/// |c - clamp(c, min, max)|^2 <= r^2: the clamp is the exact closest point of an axis-aligned box.
[[nodiscard]] bool intersects(const WorldSphere& s, const WorldAabb& b);
/// |c1 - c2|^2 <= (r1 + r2)^2.
[[nodiscard]] bool intersects(const WorldSphere& a, const WorldSphere& b);
/// Separating-axis test for two parallelepipeds with centres c, half edges e_i and f_j. A convex
/// polytope pair is disjoint iff some facet normal of the Minkowski difference separates them; those
/// normals are among n_A = e_j x e_k, n_B = f_j x f_k and e_i x f_j (no normalisation needed: the
/// test |d.L| > sum_i |e_i.L| + sum_j |f_j.L| is homogeneous in L). A separation is only accepted
/// when it exceeds a relative rounding bound, so it is never false; an overlap verdict is only
/// trusted when both boxes are solid and every cross axis well-conditioned; otherwise (flat boxes,
/// parallel or near-parallel edges, singular matrices) the answer comes from GJK.
[[nodiscard]] bool intersects(const WorldObb& a, const WorldObb& b);
/// The aabb as a parallelepiped with axis half edges, then as above.
[[nodiscard]] bool intersects(const WorldAabb& a, const WorldObb& b);

/// Everything else: dist(core A, core B) <= rA + rB via hullsWithin (exact closest points on the
/// parallelepiped or segment, no orthonormal-frame clamping).
template <class A, class B>
[[nodiscard]] bool intersects(const A& a, const B& b) {
  return hullsWithin(toHull(a), toHull(b));
}

namespace legacy {

/// The course's SAT: the 8 corners of each box projected on the 15 axes (3 + 3 face axes, 9 cross
/// products), each normalised, axes shorter than 1e-6 skipped; min/max interval overlap per axis.
/// The boxes are given by corners in one common space.
[[nodiscard]] bool satCorners(const std::array<glm::vec3, 8>& a, const std::array<glm::vec3, 3>& axesA,
                              const std::array<glm::vec3, 8>& b, const std::array<glm::vec3, 3>& axesB);

}  // namespace legacy

}  // namespace fw::collision
