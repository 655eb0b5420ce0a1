// The pair tests, one free function per pair of world shapes, for both algorithms (Algorithm::Robust,
// Algorithm::Legacy).
//
// robust (namespace fw::collision): double precision from the floats, exact for parallelepipeds,
// correct outside the band (docs/collision.md, "The band"), no heap allocation. Range: any finite float input (world
// coordinates from ~1e-76 to ~1e77): the SAT and GJK, whose intermediates reach the sixth power of
// a length, first scale the pair by an exact power of two when its magnitude leaves their safe
// range ([2^-100, 2^100] for the SAT, [1, 2^100] for GJK, whose tolerance is then relative); the
// other tests only form squares, which double holds for every float-derived input.
// legacy (namespace fw::collision::legacy): the course module's published algorithms in float.
#pragma once

#include "fw/collision/aabb.hpp"
#include "fw/collision/capsule.hpp"
#include "fw/collision/cylinder.hpp"
#include "fw/collision/hull.hpp"
#include "fw/collision/obb.hpp"
#include "fw/collision/point.hpp"
#include "fw/collision/sphere.hpp"

#include <glm/glm.hpp>

#include <array>
#include <span>
#include <vector>

namespace fw::collision {

/// A convex core (the hull of a few points, plus an elliptic disk for a cylinder) swept by a ball:
/// every robust shape is one.
struct ConvexHull {
  std::array<glm::dvec3, 8> points{};  ///< hull vertices (count used), when `many` is empty
  int count = 0;                       ///< 1 .. 8 (0 when `many` holds the vertices)
  double radius = 0.0;                 ///< swept ball radius (0 for polytopes)
  std::vector<glm::dvec3> many;        ///< a hull collider's vertices (any number; copied per test)
  glm::dvec3 diskU{0.0};               ///< a cylinder's disk {s u + t v : s^2 + t^2 <= 1}, added to the
  glm::dvec3 diskV{0.0};               ///< hull of the points (Minkowski sum); zero for other shapes

  /// The vertices: `many` when it is used, else the first `count` points.
  [[nodiscard]] std::span<const glm::dvec3> vertices() const {
    return many.empty() ? std::span<const glm::dvec3>(points.data(), static_cast<std::size_t>(count))
                        : std::span<const glm::dvec3>(many);
  }
  /// The vertices, writable.
  [[nodiscard]] std::span<glm::dvec3> vertices() {
    return many.empty() ? std::span<glm::dvec3>(points.data(), static_cast<std::size_t>(count))
                        : std::span<glm::dvec3>(many);
  }
};

/// The world shape as a ConvexHull (point: 1 point; sphere: 1 point + r; aabb/obb: 8 corners;
/// capsule: 2 points + r).
[[nodiscard]] ConvexHull toHull(const WorldPoint& s);
[[nodiscard]] ConvexHull toHull(const WorldSphere& s);
[[nodiscard]] ConvexHull toHull(const WorldAabb& s);
[[nodiscard]] ConvexHull toHull(const WorldObb& s);
[[nodiscard]] ConvexHull toHull(const WorldCapsule& s);
/// A hull collider: its world vertices (copied into `many`).
[[nodiscard]] ConvexHull toHull(const PlacedHull& s);
/// A cylinder: its segment's two ends and its disk.
[[nodiscard]] ConvexHull toHull(const WorldCylinder& s);
/// The support point of a core (its vertices' and its disk's) farthest along d, radius ignored.
[[nodiscard]] glm::dvec3 coreSupport(const ConvexHull& h, const glm::dvec3& d);

/// GJK: true iff dist(hull(a), hull(b)) <= a.radius + b.radius, decided in double with bounds on
/// the distance (lower bound v.w/|v|, upper bound |v|) so that the answer can only be wrong when the
/// distance is within ~1e-9 * (largest |coordinate| + 1) of the radius sum, far inside the band.
[[nodiscard]] bool hullsWithin(const ConvexHull& a, const ConvexHull& b);

/// The closest points of two hulls' cores (radii ignored), from the same GJK iteration.
struct CoreClosest {
  bool overlap = false;    ///< the cores meet (to within rounding): the points below are unset
  double distance = 0.0;   ///< |pointB - pointA| (0 when overlap)
  glm::dvec3 pointA{0.0};  ///< a point of core A nearest core B
  glm::dvec3 pointB{0.0};  ///< a point of core B nearest core A
};
/// GJK distance of the cores: closest points to within ~1e-12 of the pair's size, or overlap.
/// The caller scales the pair to unit magnitude first (contact.cpp does).
[[nodiscard]] CoreClosest closestCorePoints(const ConvexHull& a, const ConvexHull& b);

// ---- robust pair tests (symmetric: intersects(a, b) == intersects(b, a)) ----

/// Interval overlap on each axis (exact: the world bounds are the set).
[[nodiscard]] bool intersects(const WorldAabb& a, const WorldAabb& b);
/// min <= p <= max per axis.
[[nodiscard]] bool intersects(const WorldPoint& p, const WorldAabb& b);
/// |c - clamp(c, min, max)|^2 <= r^2: the clamp is the exact closest point of an axis-aligned box.
[[nodiscard]] bool intersects(const WorldSphere& s, const WorldAabb& b);
/// |c1 - c2|^2 <= (r1 + r2)^2.
[[nodiscard]] bool intersects(const WorldSphere& a, const WorldSphere& b);
/// An oriented box made ready for many pair tests (once per box, not per pair): the parallelepiped,
/// its face normals n_i = e_{i+1} x e_{i+2} (unnormalised), the projections dets_i = n_i . e_i (each
/// det[e_0 e_1 e_2] in exact arithmetic, rounded separately) and the largest L1 length of a half
/// edge, which scales every rounding bound; a bounding-sphere radius for a first rejection.
struct PlacedObb {
  WorldObb box;                         ///< the parallelepiped
  std::array<glm::dvec3, 3> normals{};  ///< face normals (unnormalised)
  glm::dvec3 dets{0.0};                 ///< normals[i] . halfEdges[i]
  double edgeScale = 0.0;               ///< max_i |halfEdges[i]|_1
  double radius = 0.0;                  ///< >= the largest centre-to-corner distance
};
/// The face normals, determinants and scale of a box.
[[nodiscard]] PlacedObb prepare(const WorldObb& box);
/// The box's 8 corners.
[[nodiscard]] ConvexHull toHull(const PlacedObb& s);

/// Separating-axis test of two parallelepipeds in the first box's face frame (see robust.cpp):
/// each box's face normals projected once, every cross axis from those projections without a cross
/// product, each verdict taken only when it exceeds a rounding bound; near-parallel edges decided by
/// an erosion argument; GJK only where neither decides (touching within rounding, flat or singular
/// boxes, extreme magnitudes).
[[nodiscard]] bool intersects(const PlacedObb& a, const PlacedObb& b);
/// The same, preparing both first.
[[nodiscard]] bool intersects(const WorldObb& a, const WorldObb& b);
/// The aabb as a parallelepiped with axis half edges, then as above.
[[nodiscard]] bool intersects(const WorldAabb& a, const PlacedObb& b);
/// The same, preparing the box first.
[[nodiscard]] bool intersects(const WorldAabb& a, const WorldObb& b);
/// Slab lower bound and clamped-point upper bound of the distance (exact for orthogonal edges),
/// GJK between them.
[[nodiscard]] bool intersects(const WorldSphere& s, const PlacedObb& b);
/// The same, preparing the box first.
[[nodiscard]] bool intersects(const WorldSphere& s, const WorldObb& b);
/// A point is a sphere of radius 0.
[[nodiscard]] bool intersects(const WorldPoint& p, const PlacedObb& b);
/// The same, preparing the box first.
[[nodiscard]] bool intersects(const WorldPoint& p, const WorldObb& b);

/// Alternating projections give a box point and a segment point: their distance bounds the gap from
/// above, the support planes normal to their difference from below; GJK between them.
[[nodiscard]] bool intersects(const PlacedObb& b, const WorldCapsule& s);
/// The aabb as an axis-aligned placed box, then as above.
[[nodiscard]] bool intersects(const WorldAabb& a, const WorldCapsule& s);

/// Two hulls: hullsWithin on their world vertices (copied into per-thread scratch, not allocated per call).
[[nodiscard]] bool intersects(const PlacedHull& a, const PlacedHull& b);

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
