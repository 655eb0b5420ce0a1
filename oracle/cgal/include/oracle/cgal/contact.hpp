// oracle::cgal contacts: the exact signed separation of two colliders and the judgement of a
// reported contact (fw::collision::Contact) by the band rule of docs/collision.md, "Contacts".
//
// For each leaf pair, with D = core A - core B (exact points) and R = rA + rB:
//   cores apart:  s* = dist(core A, core B) - R (the exact squared distance, as for the verdict);
//   cores meeting: s* = -(R + p), p = the least distance from the origin to a facet plane of the
//                  exact convex hull of D (CGAL::convex_hull_3 over an exact kernel, squared
//                  distances compared exactly; 0 when D is flat), with that facet's normal.
// A bvh's s* is the least over its leaf pairs (its deepest contact, else its nearest pair).
// A cylinder is bracketed by an inscribed and a circumscribed prism (exact_cylinder.cpp): s* is only
// known to lie in [s_out, s_in] (the circumscribed and the inscribed pair's), a reported separation
// is measured by its distance to that interval, and a normal by T_in(n) + s_out, a lower bound of its
// excess (docs/collision.md, "Cylinders").
// A reported normal n is measured by its excess: T(n) - (-s*), with T(n) = h_D(n) + R the least
// translation of b along n that leaves the pair touching (h_D the support function of D); every
// unit n has T(n) >= -s*, with equality at the exact normal and at every tied one.
#pragma once

#include "fw/collision/collider.hpp"
#include "fw/collision/contact.hpp"
#include "oracle/cgal/oracle.hpp"

#include <glm/glm.hpp>

#include <optional>

namespace oracle::cgal {

/// The exact contact of a pair.
struct ExactContact {
  Verdict verdict;                        ///< as judge(a, b)
  double separation = 0.0;                ///< s*: the distance when separated, minus the depth when colliding
  double bracket = 0.0;                   ///< with a cylinder: s* lies in [separation - bracket, separation]
  std::optional<glm::dvec3> facetNormal;  ///< the unit a->b normal of the deepest facet (cores meeting)
};

/// The exact contact of two colliders (fw::Error on invalid ones).
[[nodiscard]] ExactContact exactContact(const fw::collision::Collider& a, const fw::collision::Collider& b);

/// A reported contact judged against the exact one.
struct ContactJudgement {
  ExactContact exact;            ///< the oracle's answer
  double separationError = 0.0;  ///< |reported separation - s*|
  double normalExcess = 0.0;     ///< T(n) + s* of the nearest-to-deepest leaf pair (>= 0 up to rounding)
  bool verdictWrong = false;     ///< the overlap flag differs from the exact verdict outside the band
  bool wrong = false;            ///< verdictWrong, or an error above 2 delta (docs/collision.md, "Contacts")
};

/// Judges contact `c` reported for (a, b).
[[nodiscard]] ContactJudgement judgeContact(const fw::collision::Collider& a, const fw::collision::Collider& b,
                                            const fw::collision::Contact& c);

}  // namespace oracle::cgal
