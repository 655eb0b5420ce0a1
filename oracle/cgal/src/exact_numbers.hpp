// The exact numbers of the collision oracle, shared by exact_collide.cpp (leaves, verdict, band)
// and certified_distance.cpp (the distance certificates and the depth inside a hull): CGAL::Gmpzf
// (exact arbitrary-precision binary floating point, no division) and exact 3-vectors of it.
#pragma once

#include <glm/glm.hpp>

#include <CGAL/Gmpzf.h>

#include <array>
#include <optional>
#include <vector>

#include "fw/collision/collider.hpp"

namespace oracle::cgal {

using NT = CGAL::Gmpzf;
/// An exact point or direction.
using Vec = std::array<NT, 3>;

inline Vec sub(const Vec& p, const Vec& q) { return {p[0] - q[0], p[1] - q[1], p[2] - q[2]}; }
inline NT dot(const Vec& p, const Vec& q) { return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]; }
inline Vec cross(const Vec& p, const Vec& q) {
  return {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]};
}
inline bool isZero(const Vec& p) { return CGAL::is_zero(p[0]) && CGAL::is_zero(p[1]) && CGAL::is_zero(p[2]); }
/// `p` rounded to double.
inline glm::dvec3 toDouble(const Vec& p) {
  return {CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2])};
}

/// The exact squared distance num / den between two cores, when a certificate settles it.
struct ExactDistance {
  NT num{0};
  NT den{1};
};

/// The squared distance between the cores conv(A) and conv(B) (of shape types ta and tb), when an
/// exact certificate proves it: the min-norm point of D = A - B found in double over candidate
/// simplices and proved by exact barycentrics and the KKT condition, or dist = 0 proved by an
/// exact separating-axis test over a complete axis set; nullopt when none does (the caller falls
/// back to CGAL's QP).
[[nodiscard]] std::optional<ExactDistance> certifiedDistance(const std::vector<Vec>& A, fw::collision::ShapeType ta,
                                                             const std::vector<Vec>& B, fw::collision::ShapeType tb);

/// Depth of the origin inside conv(points) (>= 0; 0 when the hull is flat): the smallest distance
/// from the origin to a facet plane, from CGAL's convex hull (exact predicates, double planes).
[[nodiscard]] double depthInside(const std::vector<glm::dvec3>& points);

}  // namespace oracle::cgal
