// The contact oracle (see oracle/cgal/contact.hpp): the exact signed separation of every leaf pair,
// the deepest facet of the cores' Minkowski difference from an exact convex hull, and the
// judgement of a reported contact by the band rule of docs/collision.md, "Contacts".
//
// Numbers: the cores are the verdict's exact leaves (exact_leaves.hpp), translated and scaled to
// unit magnitude by one exact power of two; D = A - B is formed exactly in CGAL::Gmpzf; its hull is
// exact_hull.cpp's differenceHull (CGAL::convex_hull_3 with exact, interval-filtered predicates on
// the exact points), built once per leaf pair for the distance, the verdict and the deepest facet;
// each facet's squared distance to the origin (n . p)^2 / (n . n) is compared exactly. Only the
// final depth is rounded to double.
#include "oracle/cgal/contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "exact_leaves.hpp"
#include "exact_numbers.hpp"
#include "fw/base/error.hpp"

namespace oracle::cgal {
namespace {

using detail::Leaf;

/// The deepest facet of conv(D) for an origin inside it: its exact squared distance num2 / nn and
/// its outward unit normal (none when D is a point or collinear).
struct Facet {
  NT num2{0};
  NT nn{1};
  std::optional<glm::dvec3> normal;
};

/// The plane normal of a flat D (3 non-collinear points exist, all coplanar), none when it is
/// collinear; nullopt-with-flag false when D is full-dimensional.
struct Dimension {
  bool solid = false;
  std::optional<Vec> planeNormal;
};

Dimension dimensionOf(const std::vector<Vec>& d) {
  Dimension out;
  const std::size_t n = d.size();
  std::size_t i1 = 1;
  while (i1 < n && isZero(sub(d[i1], d[0]))) ++i1;
  if (i1 >= n) return out;
  const Vec e1 = sub(d[i1], d[0]);
  Vec normal{};
  std::size_t i2 = i1 + 1;
  for (; i2 < n; ++i2) {
    normal = cross(e1, sub(d[i2], d[0]));
    if (!isZero(normal)) break;
  }
  if (i2 >= n) return out;
  out.planeNormal = normal;
  for (std::size_t i3 = i2 + 1; i3 < n; ++i3) {
    if (!CGAL::is_zero(dot(normal, sub(d[i3], d[0])))) {
      out.solid = true;
      return out;
    }
  }
  return out;
}

/// The facet of conv(D) nearest the origin (the origin inside or on conv(D)), from its exact hull
/// when D is solid, else none (a flat D's plane normal).
Facet deepestFacet(const detail::ScaledPair& pair, const detail::DifferenceHull& hull) {
  Facet best;
  if (!hull.solid) {
    std::vector<Vec> d;
    d.reserve(pair.ta.size() * pair.tb.size());
    for (const Vec& p : pair.ta) {
      for (const Vec& q : pair.tb) d.push_back(sub(p, q));
    }
    const Dimension dim = dimensionOf(d);
    if (dim.planeNormal) best.normal = glm::normalize(toDouble(*dim.planeNormal));
    return best;
  }
  const detail::NearestFacet f = detail::nearestFacet(hull);
  best.num2 = f.num2;
  best.nn = f.nn;
  best.normal = glm::normalize(toDouble(f.normal));
  return best;
}

/// One leaf pair's exact contact and the double points of D for measuring normals.
struct LeafPairContact {
  detail::PairResult verdict;
  double separation = 0.0;
  double separationLow = 0.0;  // a cylinder pair's circumscribed separation (= separation otherwise)
  std::optional<glm::dvec3> facetNormal;
  std::vector<glm::dvec3> difference;  // D in the scaled frame, rounded (a cylinder's inscribed prism)
  double s = 1.0;                      // that frame's scale
  double radius = 0.0;                 // rA + rB (world)
};

LeafPairContact leafPairContact(const Leaf& a, const Leaf& b, const detail::Band& band) {
  if (!a.outer.empty() || !b.outer.empty()) {
    // A cylinder: the inscribed pair's contact, bracketed below by the circumscribed pair's.
    LeafPairContact inner = leafPairContact(detail::bracketSide(a, false), detail::bracketSide(b, false), band);
    const LeafPairContact outer = leafPairContact(detail::bracketSide(a, true), detail::bracketSide(b, true), band);
    inner.separationLow = outer.separation;
    inner.verdict = detail::bracketVerdict(inner.verdict, outer.verdict);
    return inner;
  }
  LeafPairContact out;
  const detail::ScaledPair pair = detail::scaleToUnit(a, b);
  out.s = pair.s;
  out.radius = a.radius + b.radius;
  out.difference.reserve(pair.ta.size() * pair.tb.size());
  for (const Vec& p : pair.ta) {
    for (const Vec& q : pair.tb) out.difference.push_back(toDouble(sub(p, q)));
  }
  // A pair with a hull builds the exact hull of D once, for its distance, verdict and facet; the
  // others take the certified distance and hull D only when the cores meet.
  const bool hullPair = a.type == fw::collision::ShapeType::Hull || b.type == fw::collision::ShapeType::Hull;
  detail::DifferenceHull hull;
  if (hullPair) hull = detail::differenceHull(pair);
  const ExactDistance d =
      hull.solid ? detail::hullDistance(hull) : detail::squaredDistance(pair, a.type, b.type, Method::Certified);
  if (CGAL::is_zero(d.num) && !hullPair) hull = detail::differenceHull(pair);
  const Facet f = CGAL::is_zero(d.num) ? deepestFacet(pair, hull) : Facet{};
  const double radiusS = out.radius * pair.s;
  out.verdict = detail::verdictOf(d, pair.ra2, pair.rb2, radiusS, band.delta * pair.s,
                                  [&] { return detail::sqrtRatio(f.num2, f.nn); });
  if (!CGAL::is_zero(d.num)) {
    out.separation = (detail::sqrtRatio(d.num, d.den) - radiusS) / pair.s;
  } else {
    out.separation = -(radiusS + detail::sqrtRatio(f.num2, f.nn)) / pair.s;
    out.facetNormal = f.normal;
  }
  out.separationLow = out.separation;
  return out;
}

/// T(n) + s*: how much more than the least translation moving b along unit n takes to touch (for
/// a cylinder the lower bound T_in(n) + s_out).
double normalExcess(const LeafPairContact& c, const glm::dvec3& n) {
  double h = -std::numeric_limits<double>::infinity();
  for (const glm::dvec3& p : c.difference) h = std::max(h, glm::dot(p, n));
  return h / c.s + c.radius + c.separationLow;
}

struct PairContacts {
  std::vector<LeafPairContact> pairs;
  ExactContact exact;
};

PairContacts allPairs(const fw::collision::Collider& a, const fw::collision::Collider& b) {
  fw::collision::validate(a);
  fw::collision::validate(b);
  PairContacts out;
  std::vector<Leaf> leavesA, leavesB;
  detail::collectLeaves(a, detail::identity(), leavesA);
  detail::collectLeaves(b, detail::identity(), leavesB);
  const detail::Band band = detail::bandOf(leavesA, leavesB);
  out.exact.separation = std::numeric_limits<double>::infinity();
  double lowest = out.exact.separation;
  // The verdict as judge(a, b) forms it from the same leaf-pair verdicts (an OR over the pairs; in
  // band when it rests on in-band pairs only), without building their hulls again.
  Verdict& v = out.exact.verdict;
  v.delta = band.delta;
  bool anyBandSeparated = false, anySolidHit = false;
  for (const Leaf& la : leavesA) {
    for (const Leaf& lb : leavesB) {
      out.pairs.push_back(leafPairContact(la, lb, band));
      const detail::PairResult& r = out.pairs.back().verdict;
      v.collides = v.collides || r.collides;
      anySolidHit = anySolidHit || (r.collides && !r.inBand);
      anyBandSeparated = anyBandSeparated || (!r.collides && r.inBand);
      if (out.pairs.back().separation < out.exact.separation) {
        out.exact.separation = out.pairs.back().separation;
        out.exact.facetNormal = out.pairs.back().facetNormal;
      }
      lowest = std::min(lowest, out.pairs.back().separationLow);
    }
  }
  v.inBand = v.collides ? !anySolidHit : anyBandSeparated;
  if (std::isfinite(out.exact.separation)) out.exact.bracket = out.exact.separation - lowest;
  return out;
}

}  // namespace

ExactContact exactContact(const fw::collision::Collider& a, const fw::collision::Collider& b) {
  return allPairs(a, b).exact;
}

ContactJudgement judgeContact(const fw::collision::Collider& a, const fw::collision::Collider& b,
                              const fw::collision::Contact& c) {
  const PairContacts all = allPairs(a, b);
  ContactJudgement j;
  j.exact = all.exact;
  const double delta = j.exact.verdict.delta;
  const double reported = c.separation();
  // The distance to [s* - bracket, s*] (the point s* for exact shapes).
  const double low = j.exact.separation - j.exact.bracket;
  j.separationError = reported == j.exact.separation  ? 0.0
                      : reported > j.exact.separation ? reported - j.exact.separation
                      : reported < low                ? low - reported
                                                      : 0.0;
  // The normal is measured against the leaf pairs that could be the deepest (nearest) one.
  j.normalExcess = all.pairs.empty() ? 0.0 : std::numeric_limits<double>::infinity();
  for (const LeafPairContact& p : all.pairs) {
    if (p.separationLow <= j.exact.separation + 2.0 * delta)
      j.normalExcess = std::min(j.normalExcess, normalExcess(p, c.normal));
  }
  j.verdictWrong = c.overlap != j.exact.verdict.collides && !j.exact.verdict.inBand;
  j.wrong = j.verdictWrong || !(j.separationError <= 2.0 * delta) || !(j.normalExcess <= 2.0 * delta);
  return j;
}

}  // namespace oracle::cgal
