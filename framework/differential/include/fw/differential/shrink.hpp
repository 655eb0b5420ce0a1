// Shrinking a failing collision case to a minimal one that still fails the same way, for regression
// files (`testbed collide --shrink`). The still-fails check is passed in (the testbed's check asks
// the implementation under test and the exact oracle), so this library stays free of oracle/.
//
// Greedy and deterministic (the same case and check give the same result on every run): passes are
// tried in a fixed order until none makes progress, each change kept only when `stillFails` says the
// smaller case fails the same way:
//  1. structure: replace a shape by one of its subtrees or leaves (world matrices composed), drop a
//     bvh child, flatten a single-child bvh;
//  2. shift: move both shapes by the same translation (towards the origin: smaller coordinates);
//  3. matrices: identity, translation only, pure rotation (Gram-Schmidt of the linear part), no
//     translation;
//  4. numbers: each parameter and matrix entry to 0, else to fewer significant digits;
//  5. scale: a case's "scale" to 0, else halved towards 0 (candidates must stay exactly scalable).
// Every change strictly simplifies one measure, and the number of checks is capped, so it ends.
#pragma once

#include "fw/cases/cases.hpp"

#include <cstddef>
#include <functional>

namespace fw::differential {

/// True when the candidate (always valid: validate() passed) still fails the way the original did.
using StillFails = std::function<bool(const fw::cases::Case&)>;

/// Limits of one shrink.
struct ShrinkOptions {
  std::size_t maxChecks = 20000;  ///< stillFails calls at most (then the best case so far is returned)
};

/// The outcome of one shrink.
struct ShrinkResult {
  fw::cases::Case shrunk;        ///< the smallest failing case found (the input if nothing was smaller)
  std::size_t checks = 0;        ///< stillFails calls made
  bool budgetExhausted = false;  ///< maxChecks was reached before a fixed point
};

/// How big a case is (what shrinking reduces).
struct CaseSize {
  std::size_t shapes = 0;             ///< nodes of both trees (bvh nodes included)
  std::size_t nontrivialNumbers = 0;  ///< used params and 3x4 matrix entries that are not 0 (diagonal: not 1)
  std::size_t digits = 0;             ///< significant decimal digits over all those numbers
};

/// Shrinks `failing` (which must satisfy stillFails) by the passes above.
[[nodiscard]] ShrinkResult shrinkCase(const fw::cases::Case& failing, const StillFails& stillFails,
                                      const ShrinkOptions& options = {});

/// The size of a case.
[[nodiscard]] CaseSize measure(const fw::cases::Case& c);

/// Significant decimal digits needed to write f so that it reads back as the same float (0 for 0).
[[nodiscard]] int significantDigits(float f);

}  // namespace fw::differential
