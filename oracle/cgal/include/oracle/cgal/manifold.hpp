// oracle::cgal manifolds: a reported contact manifold (fw::collision::Manifold) judged by the rules
// of docs/collision.md, "Manifolds", each measured with the exact oracle:
//   count:    0 for a separated pair, 1 to 4 for a colliding one;
//   surfaces: each point_a lies on or inside a, each point_b on or inside b, within 2 delta (the
//             exact separation of the point from the shape, the point as a point collider; a
//             cylinder by its circumscribed prism, the lower end of its bracket);
//   gap:      point_a - point_b = depth * the contact's normal within 2 delta, depth >= 0;
//   deepest:  the deepest point's depth is the contact's depth within 2 delta;
//   distinct: no two points share both positions.
// A point whose float point collider would move it by more than delta / 100 is left unjudged for
// the surface rule (counted apart), never passed.
#pragma once

#include "fw/collision/collider.hpp"
#include "fw/collision/contact.hpp"

#include <string>

namespace oracle::cgal {

/// A manifold judged.
struct ManifoldJudgement {
  bool wrong = false;      ///< some rule is broken
  std::string rule;        ///< the first broken rule: "count", "surfaces", "gap", "deepest", "distinct"
  double worst = 0.0;      ///< the largest excess over the rules' measures, in units of delta
  int unjudgedPoints = 0;  ///< points the surface rule could not judge exactly (see above)
};

/// Judges manifold `m` reported for (a, b); `delta` is the pair's band (oracle::cgal::judge(a, b).delta).
[[nodiscard]] ManifoldJudgement judgeManifold(const fw::collision::Collider& a, const fw::collision::Collider& b,
                                              const fw::collision::Manifold& m, double delta);

}  // namespace oracle::cgal
