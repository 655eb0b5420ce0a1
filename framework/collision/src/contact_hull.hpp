// Internal: contacts of pairs with a hull collider (src/contact_hull.cpp), which contact.cpp's
// contact(Form, Form) hands over to.
#pragma once

#include "fw/collision/contact.hpp"
#include "fw/collision/placed.hpp"

namespace fw::collision::detail {

/// The contact `c` of forms (fa, fb) computed at the scale s (a power of two): its flag made robust's
/// verdict where it is within 1e-6 (unit magnitude) of touching (then depth or distance 0 if they
/// disagree), then scaled back to the world (docs/collision.md, "Contacts"). contact.cpp and
/// contact_hull.cpp both finish with it.
[[nodiscard]] Contact withVerdict(Contact c, const PlacedCollider::Form& fa, const PlacedCollider::Form& fb, double s);

/// Whether either form is a hull (then hullContact answers the pair).
[[nodiscard]] bool involvesHull(const PlacedCollider::Form& a, const PlacedCollider::Form& b);

/// The contact of two forms of which at least one is a hull; symmetric as contact(): the pair is
/// put in a canonical order first (type, then the vertices' bytes).
[[nodiscard]] Contact hullContact(const PlacedCollider::Form& a, const PlacedCollider::Form& b);

}  // namespace fw::collision::detail
