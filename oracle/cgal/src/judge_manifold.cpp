// The manifold rules of oracle/cgal/manifold.hpp, each measured with the exact contact oracle
// (no CGAL here: exactContact does the exact part).
#include "oracle/cgal/manifold.hpp"

#include "fw/base/error.hpp"
#include "oracle/cgal/contact.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <optional>

namespace oracle::cgal {
namespace {

using fw::collision::Collider;

/// The exact signed separation of point p from c (<= 0: on or inside it), for a cylinder the lower
/// end of the oracle's bracket (its circumscribed prism: a point on the surface lies outside the
/// inscribed one); nullopt when p as a float point collider is not within delta / 100 of p, or the
/// oracle refuses it.
std::optional<double> pointSeparation(const glm::dvec3& p, const Collider& c, double delta) {
  const glm::vec3 f(p);
  if (!(glm::length(glm::dvec3(f) - p) <= 0.01 * delta)) return std::nullopt;
  try {
    const ExactContact e = exactContact(Collider::point(f), c);
    return e.separation - e.bracket;
  } catch (const fw::Error&) {
    return std::nullopt;
  }
}

/// Marks `rule` broken in j (the first broken rule is the one named).
void breakRule(ManifoldJudgement& j, const char* rule) {
  if (j.wrong) return;
  j.wrong = true;
  j.rule = rule;
}

/// Records `excess` (in delta units; above 2, or not a number, breaks `rule`) in j.
void measure(ManifoldJudgement& j, const char* rule, double excess) {
  if (std::isfinite(excess)) j.worst = std::max(j.worst, excess);
  if (!(excess <= 2.0)) breakRule(j, rule);
}

}  // namespace

ManifoldJudgement judgeManifold(const Collider& a, const Collider& b, const fw::collision::Manifold& m, double delta) {
  ManifoldJudgement j;
  const fw::collision::Contact& c = m.contact;
  if (m.count < (c.overlap ? 1 : 0) || m.count > (c.overlap ? 4 : 0)) {
    breakRule(j, "count");
    return j;
  }
  double deepest = 0.0;
  for (int i = 0; i < m.count; ++i) {
    const fw::collision::ManifoldPoint& q = m.points[static_cast<std::size_t>(i)];
    for (const auto& [p, shape] : {std::pair{q.pointA, &a}, std::pair{q.pointB, &b}}) {
      const std::optional<double> s = pointSeparation(p, *shape, delta);
      if (s) measure(j, "surfaces", *s / delta);
      j.unjudgedPoints += s ? 0 : 1;
    }
    measure(j, "gap", glm::length(q.pointA - q.pointB - q.depth * c.normal) / delta);
    if (!(q.depth >= 0.0)) breakRule(j, "gap");
    deepest = std::max(deepest, q.depth);
    for (int k = 0; k < i; ++k) {
      const fw::collision::ManifoldPoint& o = m.points[static_cast<std::size_t>(k)];
      if (o.pointA == q.pointA && o.pointB == q.pointB) breakRule(j, "distinct");
    }
  }
  if (m.count > 0) measure(j, "deepest", std::abs(deepest - c.depth) / delta);
  return j;
}

}  // namespace oracle::cgal
