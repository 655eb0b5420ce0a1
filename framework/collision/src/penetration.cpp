// The contact of overlapping colliders only (see contact.hpp, penetration()): a separated pair is
// answered by the verdict alone (collides(): for two boxes the separating-axis test, which stops at
// the first axis that shows them apart), without the distance and closest points of contact().
#include "fw/collision/contact.hpp"

namespace fw::collision {

std::optional<Contact> penetration(const PlacedCollider& a, const PlacedCollider& b) {
  if (!collides(a, b)) return std::nullopt;
  return contact(a, b);
}

}  // namespace fw::collision
