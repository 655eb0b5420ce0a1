// fw::cases: an exact change of scale for metamorphic checks (the fuzz target and the float-range
// tests): multiplying world coordinates by a power of two changes no collision verdict.
#pragma once

#include "fw/collision/collider.hpp"

namespace fw::cases {

/// Multiplies c's top-level world matrix (linear part and translation) by 2^e, so every world
/// coordinate scales by exactly 2^e. False (c is then unusable) when an entry would leave the
/// normal float range, where the product is no longer exact.
[[nodiscard]] bool scaleWorldExactly(collision::Collider& c, int e);

}  // namespace fw::cases
