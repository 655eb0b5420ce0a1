#include "fw/cases/exact_scale.hpp"

#include <cmath>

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

}  // namespace fw::cases
