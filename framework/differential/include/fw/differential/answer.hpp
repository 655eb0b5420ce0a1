// What an implementation under test is asked (a pair of colliders) and answers: a verdict (or a
// contact), "unsupported", or a failure (a plug-in's crash, hang or garbage answer) with what happened.
#pragma once

#include "fw/collision/collider.hpp"
#include "fw/collision/contact.hpp"

#include <cstdint>
#include <string>
#include <utility>

namespace fw::differential {

/// A pair of colliders to answer (not owned).
using ColliderPair = std::pair<const fw::collision::Collider*, const fw::collision::Collider*>;

/// What an implementation did with one case.
enum class Outcome : std::uint8_t {
  Separate,     ///< answered 0
  Collides,     ///< answered 1
  Unsupported,  ///< the plug-in does not handle this pair of types (never counted as wrong)
  Crashed,      ///< the worker died on this case (signal or exit)
  Hung,         ///< no answer within the timeout (the worker was killed)
  Garbage,      ///< an answer other than 0, 1, TESTBED_COLLIDE_UNSUPPORTED
};

/// "separate", "collides", "unsupported", "crash", "hang", "garbage".
[[nodiscard]] const char* outcomeName(Outcome outcome);
/// True for Crashed, Hung, Garbage: the implementation failed on the case.
[[nodiscard]] inline bool isFailure(Outcome o) {
  return o == Outcome::Crashed || o == Outcome::Hung || o == Outcome::Garbage;
}

/// One answer, with what happened when it is a failure ("SIGSEGV (Segmentation fault)", ...).
struct Answer {
  Outcome outcome = Outcome::Separate;  ///< the verdict or the failure
  std::string detail;                   ///< empty for verdicts
};

/// One contact answer: the outcome as for verdicts (Collides / Separate: `contact` holds the numbers,
/// its overlap flag the verdict) or Unsupported or a failure (`contact` then all zero).
struct ContactAnswer {
  Answer answer;                   ///< the verdict or the failure
  fw::collision::Contact contact;  ///< depth, normal and witness points, or distance and closest points
};

}  // namespace fw::differential
