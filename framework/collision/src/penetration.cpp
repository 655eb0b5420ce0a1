// The contact of overlapping colliders only (see contact.hpp, penetration()): a separated pair is
// answered without the distance and closest points of contact(). Two boxes ask the verdict first
// (collides(): the separating-axis test, which stops at the first axis that shows them apart);
// every other pair computes its contact, which is as cheap as their verdict or cheaper.
#include "fw/collision/contact.hpp"

namespace fw::collision {
namespace {

bool box(ShapeType t) { return t == ShapeType::Aabb || t == ShapeType::Obb; }

}  // namespace

std::optional<Contact> penetration(const PlacedCollider& a, const PlacedCollider& b) {
  if (box(a.type()) && box(b.type()) && !collides(a, b)) return std::nullopt;
  const Contact c = contact(a, b);
  if (!c.overlap) return std::nullopt;
  return c;
}

}  // namespace fw::collision
