// Internal: the random draws the case families share (cases.cpp defines them; hull_cases.cpp, the
// hull families, uses them too), and the hull families' generator.
#pragma once

#include "fw/cases/cases.hpp"

#include <glm/glm.hpp>

namespace fw::cases::detail {

/// x, y, z = uniform(lo, hi) * scale, drawn in that order.
[[nodiscard]] glm::vec3 uniform3(RandomSource& d, double lo, double hi, double scale = 1.0);
/// A uniformly random unit vector (rejection in the unit ball).
[[nodiscard]] glm::vec3 randomUnit(RandomSource& d);
/// A random rotation (angle, then axis).
[[nodiscard]] glm::mat4 randomRotation(RandomSource& d);
/// A linear part: rotation, or rotation * non-uniform scale * rotation (shear), or plain scale.
[[nodiscard]] glm::mat4 randomLinear(RandomSource& d, bool allowShear);
/// A leaf shape of `type` (point .. capsule) centred near the local origin with size ~ `size`.
[[nodiscard]] fw::collision::Collider randomLeaf(RandomSource& d, fw::collision::ShapeType type, float size);
/// One of the course's leaf types and the capsule (point .. capsule).
[[nodiscard]] fw::collision::ShapeType randomLeafType(RandomSource& d);
/// Half the diagonal of the collider's world bounds.
[[nodiscard]] float boundRadius(const fw::collision::Collider& c);
/// Moves b so that its bound centre sits at distance t * (rA + rB) from a's, t in [tLo, tHi).
void place(RandomSource& d, const fw::collision::Collider& a, fw::collision::Collider& b, double tLo, double tHi);
/// The collider with `w` applied before its world matrix.
[[nodiscard]] fw::collision::Collider withWorld(fw::collision::Collider c, const glm::mat4& w);

/// Moves b so that its point lowest along a random direction u lands on a's point highest along u,
/// plus a gap of -1e-4 .. 1e-4 along u (drawn: u, then the gap): the pair grazes at one point.
void graze(RandomSource& d, Case& out);

/// The hull family `k` (an index into hullFamilyNames()).
[[nodiscard]] Case generateHull(RandomSource& d, int k);
/// The cylinder family `k` (an index into cylinderFamilyNames(); cylinder_cases.cpp).
[[nodiscard]] Case generateCylinder(RandomSource& d, int k);

}  // namespace fw::cases::detail
