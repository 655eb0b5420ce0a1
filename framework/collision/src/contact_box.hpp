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

}  // namespace fw::collision
