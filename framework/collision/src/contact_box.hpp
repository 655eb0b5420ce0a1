// Box-box contacts by closed forms (src/contact_box.cpp; docs/collision.md, "Box pairs").
#pragma once

#include "fw/collision/contact.hpp"

#include <array>
#include <optional>

namespace fw::collision {

/// The contact of two boxes (aabb or obb, sheared too) by the separating-axis test over their 15
/// axes and the closest features of the least-overlap (or largest-gap) axis, in the same canonical
/// order as contact(); nullopt where a form is not a solid box or where no feature pair certifies
/// the answer (then the caller's general method answers).
[[nodiscard]] std::optional<Contact> boxContact(const PlacedCollider::Form& a, const PlacedCollider::Form& b);

/// boxContact's answer and where it came from (what the box manifold builds on).
struct BoxContact {
  std::optional<Contact> contact;  ///< boxContact(a, b)
  bool swapped = false;            ///< whether the canonical order is (b, a)
  /// The least-overlap axis in the canonical order whose feature pair gave the contact (0-2: the
  /// first box's face normals, 3-5: the second's, 6 + 3 i + j: edge i of the first x edge j of the
  /// second), or -1 (clamped points, or no contact).
  int axis = -1;
};

/// Whether the forms are two obbs whose inner balls overlap (innerBallsOverlap): a verdict known
/// without an axis, which penetration() and penetrationManifold() need not ask.
[[nodiscard]] inline bool surelyOverlapping(const PlacedCollider& a, const PlacedCollider& b) {
  const auto* oa = std::get_if<PlacedObb>(&a.form());
  const auto* ob = std::get_if<PlacedObb>(&b.form());
  return oa != nullptr && ob != nullptr && innerBallsOverlap(*oa, *ob);
}

/// mirrored(c) where `mirror`, else c, bit for bit, without a branch: the canonical order is a coin
/// flip per pair, which a branch mispredicts half the time.
[[nodiscard]] inline Contact mirroredIf(const Contact& c, bool mirror) {
  const std::array<glm::dvec3, 2> points{c.pointA, c.pointB};
  Contact out = c;
  out.normal = c.normal * (1.0 - 2.0 * static_cast<double>(mirror));  // -1 or 1: exact
  out.pointA = points[static_cast<std::size_t>(mirror)];
  out.pointB = points[static_cast<std::size_t>(!mirror)];
  return out;
}

/// boxContact(a, b) with the canonical order and the axis behind it.
[[nodiscard]] BoxContact boxContactOf(const PlacedCollider::Form& a, const PlacedCollider::Form& b);

}  // namespace fw::collision
