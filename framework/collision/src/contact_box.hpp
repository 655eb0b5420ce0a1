// Box-box contacts by closed forms (src/contact_box.cpp; docs/collision.md, "Box pairs").
#pragma once

#include "fw/collision/contact.hpp"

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

/// boxContact(a, b) with the canonical order and the axis behind it.
[[nodiscard]] BoxContact boxContactOf(const PlacedCollider::Form& a, const PlacedCollider::Form& b);

}  // namespace fw::collision
