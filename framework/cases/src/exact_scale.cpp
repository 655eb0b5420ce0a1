#include "fw/cases/exact_scale.hpp"

#include "fw/base/error.hpp"

#include <cmath>
#include <string>

namespace fw::cases {

bool scaleWorldExactly(collision::Collider& c, int e) {
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 3; ++row) {
      const float x = c.world[col][row];
      const float y = std::ldexp(x, e);
      // Exact iff y is a normal float that scales back to x (no overflow, no subnormal rounding).
      if (x != 0.0f && (!std::isnormal(y) || std::ldexp(y, -e) != x)) return false;
      c.world[col][row] = y;
    }
  }
  return true;
}

std::optional<Case> tryApplyScale(const Case& c) {
  Case out = c;
  out.scale = 0;
  if (c.scale == 0) return out;
  if (!scaleWorldExactly(out.a, c.scale) || !scaleWorldExactly(out.b, c.scale)) return std::nullopt;
  return out;
}

Case applyScale(const Case& c) {
  std::optional<Case> out = tryApplyScale(c);
  if (!out) {
    throw fw::Error("/scale: expected an exponent k for which 2^k scales both world matrices exactly, got " +
                    std::to_string(c.scale) + " (an entry would leave the normal float range)");
  }
  return std::move(*out);
}

collision::Contact atUnitScale(collision::Contact c, int scale) {
  const double back = std::ldexp(1.0, -scale);
  c.depth *= back;
  c.distance *= back;
  c.pointA *= back;
  c.pointB *= back;
  return c;
}

collision::Contact contactAtScale(const Case& c) {
  const Case scaled = applyScale(c);
  return atUnitScale(collision::contact(scaled.a, scaled.b), c.scale);
}

collision::Manifold manifoldAtScale(const Case& c) {
  const Case scaled = applyScale(c);
  collision::Manifold m = collision::contactManifold(collision::PlacedCollider::place(scaled.a),
                                                     collision::PlacedCollider::place(scaled.b));
  m.contact = atUnitScale(m.contact, c.scale);
  const double back = std::ldexp(1.0, -c.scale);
  for (collision::ManifoldPoint& q : m.points) {
    q.pointA *= back;
    q.pointB *= back;
    q.depth *= back;
  }
  return m;
}

}  // namespace fw::cases
