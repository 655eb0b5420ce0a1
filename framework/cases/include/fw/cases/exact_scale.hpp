// fw::cases: an exact change of scale, and the scale rule every judge applies (docs/collision.md,
// "Scale invariance"): multiplying every world coordinate of a pair by 2^k changes no collision
// verdict, so a case with "scale": k is answered at 2^k times its written size and judged by the
// oracle's verdict and band of the pair as written. The fuzz targets, `testbed collide` (its
// --shrink and --regress included) and the tests all judge a scaled case this way.
#pragma once

#include "fw/cases/cases.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/contact.hpp"

#include <optional>

namespace fw::cases {

/// Multiplies c's top-level world matrix (linear part and translation) by 2^e, so every world
/// coordinate scales by exactly 2^e. False (c is then unusable) when an entry would leave the
/// normal float range, where the product is no longer exact.
[[nodiscard]] bool scaleWorldExactly(collision::Collider& c, int e);

/// The pair an implementation answers for `c`: both shapes scaled by 2^c.scale (scale 0 in the
/// result, the family kept); nullopt when that scaling is not exact.
[[nodiscard]] std::optional<Case> tryApplyScale(const Case& c);

/// tryApplyScale, or fw::Error "/scale: ..." when the scaling is not exact.
[[nodiscard]] Case applyScale(const Case& c);

/// A contact answered for a pair scaled by 2^scale, brought back to the pair as written (depth,
/// distance and points times 2^-scale: exact; the normal as it is).
[[nodiscard]] collision::Contact atUnitScale(collision::Contact c, int scale);

/// The contact robust answers for `c` (fw::collision::contact of applyScale(c)), its lengths and
/// points brought back to the pair as written (times 2^-c.scale, exact), as the contact oracle
/// judges it.
[[nodiscard]] collision::Contact contactAtScale(const Case& c);

/// The manifold robust answers for `c` (fw::collision::contactManifold of applyScale(c)), its
/// contact, points and depths brought back to the pair as written (times 2^-c.scale, exact).
[[nodiscard]] collision::Manifold manifoldAtScale(const Case& c);

}  // namespace fw::cases
