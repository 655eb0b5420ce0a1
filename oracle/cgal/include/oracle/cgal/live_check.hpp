// oracle::cgal live check: a world's last collision step re-judged by the exact oracle, for a
// sample that shows its verdicts (the colliders test) and for the tests. No CGAL of its own: every
// pair goes through judge().
//
// The pairs judged are the step's: each pair of a mover with another collider (mover pairs once)
// whose float world bounds overlap (the broad phase's candidates), and every pair the step reported
// in contact. A pair disagrees when the step's verdict (in contact or not) differs from the oracle's
// and the oracle's verdict is outside its band (docs/collision.md, "The band"). Call it right
// after World::step(), before anything moves; it costs one bounds test per mover and collider and
// one exact judgement per candidate (meant for a handful of movers).
#pragma once

#include "fw/world/world.hpp"
#include "oracle/cgal/oracle.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace oracle::cgal {

/// A pair whose step verdict the oracle contradicts outside its band.
struct Disagreement {
  fw::world::InstanceId a = 0;  ///< the smaller instance id
  fw::world::InstanceId b = 0;  ///< the larger instance id
  bool world = false;           ///< the step's verdict: in contact
  Verdict oracle;               ///< the oracle's verdict
};

/// What the live check found.
struct LiveCheck {
  std::vector<Disagreement> disagreements;  ///< sorted by (a, b)
  std::size_t judged = 0;                   ///< pairs judged by the oracle
  std::size_t inBand = 0;                   ///< of those, in the oracle's band (never a disagreement)
};

/// One pair of a world's colliders and the oracle's verdict on it.
struct JudgedPair {
  fw::world::InstanceId a = 0;  ///< the first collider (earlier in World::colliders())
  fw::world::InstanceId b = 0;  ///< the second
  Verdict verdict;              ///< the oracle's verdict
};

/// Every pair of `world`'s colliders with a mover in it, judged by the oracle, in World::colliders()
/// order: the brute force a step's contacts must equal outside the band (a report, the tests).
[[nodiscard]] std::vector<JudgedPair> judgeMoverPairs(const fw::world::World& world);

/// Re-judges the verdicts of `world`'s last step (its contacts()).
[[nodiscard]] LiveCheck checkStep(const fw::world::World& world);
/// Re-judges `contacts` as the verdicts of a step of `world` (each pair a < b; world.contacts(), or
/// a changed copy of them when testing the check itself).
[[nodiscard]] LiveCheck checkStep(const fw::world::World& world, std::span<const fw::world::Contact> contacts);

}  // namespace oracle::cgal
