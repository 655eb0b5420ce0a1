// Internal: contacts of pairs with a cylinder (src/contact_cylinder.cpp), which contact.cpp's
// contact(Form, Form) hands over to, and the support-function EPA they use (src/support_epa.cpp).
#pragma once

#include "fw/collision/contact.hpp"
#include "fw/collision/pair_tests.hpp"
#include "fw/collision/placed.hpp"

#include <glm/glm.hpp>

namespace fw::collision::detail {

/// Whether either form is a cylinder (then cylinderContact answers the pair).
[[nodiscard]] bool involvesCylinder(const PlacedCollider::Form& a, const PlacedCollider::Form& b);

/// The contact of two forms of which at least one is a cylinder; symmetric as contact(): the pair is
/// put in a canonical order first (type, then the cylinders' bytes).
[[nodiscard]] Contact cylinderContact(const PlacedCollider::Form& a, const PlacedCollider::Form& b);

/// What the support-function EPA found for two cores (radii ignored) at unit magnitude.
struct EpaResult {
  bool contains = false;       ///< the origin is inside D = A - B (then `normal` is EPA's nearest facet's)
  glm::dvec3 normal{0, 0, 1};  ///< unit: D's outward normal nearest the origin (contains), else -v/|v|
};

/// GJK on D = A - B with the simplex kept, then (origin inside) EPA on the cores' support functions
/// (coreSupport): the unit direction n minimising h_D(n) to EPA's tolerance (~1e-9 at unit magnitude).
[[nodiscard]] EpaResult epaNormal(const ConvexHull& a, const ConvexHull& b);

}  // namespace fw::collision::detail
