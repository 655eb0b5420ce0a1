// Internal: GJK and a certified EPA on the difference of two point sets (src/hull_epa.cpp), the fast
// path of contact_hull.cpp's hull pairs (docs/collision.md, "Contacts of hulls").
#pragma once

#include "fw/collision/hull.hpp"

#include <glm/glm.hpp>

namespace fw::collision::detail {

/// What hullPenetration found for the cores A = conv(a), B = conv(b) at unit magnitude.
struct HullPenetration {
  /// Apart: GJK converged with the cores apart by `value`; Deep: the origin is inside D = A - B and
  /// `value` is h_D(normal), certified within kEpaCertificate of the least over unit directions;
  /// Unsure: neither could be shown (touching, a flat D, rounding, too many vertices).
  enum class Kind { Apart, Deep, Unsure };
  Kind kind = Kind::Unsure;         ///< what was shown
  double value = 0.0;               ///< Apart: the cores' distance; Deep: the core overlap p
  glm::dvec3 normal{0, 0, 1};       ///< unit: Apart, from A's point to B's; Deep, D's outward normal
  glm::dvec3 pointA{0}, pointB{0};  ///< the cores' witness points (Deep: pointA - pointB = p normal)
};

/// The largest gap between EPA's upper bound h_D(n) and its lower bound (its polytope's nearest
/// facet) for which Deep is answered (at unit magnitude).
inline constexpr double kEpaCertificate = 1e-10;

/// GJK on D = conv(a) - conv(b) (their vertices, supported over their coordinate runs) to convergence; where the origin
/// is inside, EPA from GJK's tetrahedron, stopping only on a certified facet (docs/collision.md, "Contacts of hulls").
/// `start` is GJK's first direction (b's centroid minus a's), `magnitude` the pair's largest
/// |coordinate|, `unit` the power of two that length scales to 1 (every tolerance is that of the
/// pair scaled to unit magnitude, without scaling it).
[[nodiscard]] HullPenetration hullPenetration(const WorldHull& a, const WorldHull& b, const glm::dvec3& start,
                                              double magnitude, double unit);

}  // namespace fw::collision::detail
