// Contacts of pairs with a cylinder (contact_cylinder.hpp; docs/collision.md, "Cylinders").
//
// A cylinder's core is curved (its segment plus an elliptic disk), so neither the cross products of
// contact.cpp nor the facet normals of contact_hull.cpp list its least-overlap axis. Every form is
// taken by its support function alone (coreSupport: vertices, plus a cylinder's disk) and a ball
// radius; with D = core A - core B and h_D(n) = h_A(n) + h_B(-n), R = rA + rB:
//   - the cores apart by at least kTouching (GJK closest points): the separation d - R along them;
//   - otherwise the signed core overlap is p = min over unit n of h_D(n) (the origin's distance to
//     D's boundary, negative outside). EPA on the support functions finds the minimising direction
//     to ~1e-10; on a curved D it is then polished: the point x = (h_D(n) + g) n just outside D is
//     projected on D (GJK of the pushed pair) and the outward normal there, (x - proj) / |x - proj|,
//     replaces n while it lowers h_D; then a pattern search on the sphere (n turned by a step in 8
//     directions and along a cylinder's crease, the step halved down to 1e-10) for the smooth,
//     curved parts where the projection is slow. The reported normal is that n and the depth h_D(n) + R exactly the
//     translation of b along n that leaves the pair touching (what the oracle measures).
//   - cores apart, their GJK direction is polished the same way (a curved pair, such as two
//     cylinders side by side, leaves GJK short of its closest points in the lever-arm direction).
// As contact_hull.cpp: scaled to unit magnitude by a power of two, witnesses from the pair pushed
// apart to a gap of kPushGap, the overlap flag robust's verdict (withVerdict).
#include "contact_cylinder.hpp"

#include "contact_hull.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <type_traits>
#include <variant>

namespace fw::collision::detail {
namespace {

constexpr double kTouching = 1e-7;   // as contact.cpp: core distances below it take the depth path
constexpr double kPushGap = 1e-9;    // the gap the witness search pushes the cores to
constexpr double kPolishGap = 1e-3;  // how far outside D the polish projects from (unit magnitude)
constexpr int kPolishSteps = 24;
constexpr int kMaxDescentMoves = 400;

/// A core (points, and a cylinder's disk) swept by a ball.
struct SupportShape {
  ConvexHull core;  // radius 0
  double radius = 0.0;
};

SupportShape shapeOf(const PlacedCollider::Form& form) {
  return std::visit(
      [](const auto& f) {
        SupportShape s;
        s.core = toHull(f);
        s.radius = s.core.radius;
        s.core.radius = 0.0;
        return s;
      },
      form);
}

double magnitude(const SupportShape& s) {
  double m = s.radius;
  for (const glm::dvec3& v : s.core.vertices()) m = std::max({m, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  for (const glm::dvec3& v : {s.core.diskU, s.core.diskV})
    m = std::max({m, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  return m;
}

void scale(SupportShape& s, double f) {
  for (glm::dvec3& v : s.core.vertices()) v *= f;
  s.core.diskU *= f;
  s.core.diskV *= f;
  s.radius *= f;
}

/// The core moved by t.
ConvexHull moved(ConvexHull h, const glm::dvec3& t) {
  for (glm::dvec3& v : h.vertices()) v += t;
  return h;
}

/// h_D(n) = h_A(n) + h_B(-n): how far b's core must move along n to touch a's only.
double overlapAlong(const ConvexHull& a, const ConvexHull& b, const glm::dvec3& n) {
  return glm::dot(coreSupport(a, n), n) - glm::dot(coreSupport(b, -n), n);
}

/// Lowers h_D along n by projecting the point (h_D(n) + g) n (just outside D) onto D: the outward
/// normal at the projection, while it lowers h_D (a descent: never worse than the start).
glm::dvec3 polish(const ConvexHull& a, const ConvexHull& b, glm::dvec3 n) {
  double h = overlapAlong(a, b, n);
  for (int step = 0; step < kPolishSteps; ++step) {
    const glm::dvec3 push = (h + kPolishGap) * n;
    const CoreClosest c = closestCorePoints(a, moved(b, push));
    if (c.overlap || !(c.distance > 0.0)) break;
    const glm::dvec3 next = (c.pointB - c.pointA) / c.distance;
    const double hn = overlapAlong(a, b, next);
    if (!(hn < h)) break;
    n = next;
    h = hn;
  }
  return n;
}

/// The directions the pattern search turns n toward: 8 around its tangent plane, and both ways along
/// each cylinder core's crease (h_D has a crease where n is perpendicular to that core's segment,
/// along which only a turn about the segment descends: a point near a cylinder's axis, say).
struct Turns {
  std::array<glm::dvec3, 12> t{};
  int count = 0;
};

Turns turnsAt(const ConvexHull& a, const ConvexHull& b, const glm::dvec3& n) {
  Turns out;
  const glm::dvec3 t1 = perpendicularUnit(n), t2 = glm::cross(n, t1);
  for (int k = 0; k < 8; ++k) {
    const double angle = 0.7853981633974483 * k;
    out.t[static_cast<std::size_t>(out.count++)] = std::cos(angle) * t1 + std::sin(angle) * t2;
  }
  for (const ConvexHull* c : {&a, &b}) {
    if (c->count != 2 || (c->diskU == glm::dvec3(0.0) && c->diskV == glm::dvec3(0.0))) continue;
    const glm::dvec3 t = glm::cross(c->points[1] - c->points[0], n);
    const double l = glm::length(t);
    if (!(l > 0.0)) continue;
    out.t[static_cast<std::size_t>(out.count++)] = t / l;
    out.t[static_cast<std::size_t>(out.count++)] = -t / l;
  }
  return out;
}

/// Lowers h_D(n) by a pattern search on the sphere: n turned by `step` toward each of turnsAt's
/// directions, the first that lowers h_D taken, the step halved when none does.
glm::dvec3 descend(const ConvexHull& a, const ConvexHull& b, glm::dvec3 n) {
  double h = overlapAlong(a, b, n);
  int moves = 0;
  for (double step = 1e-2; step > 1e-10 && moves < kMaxDescentMoves;) {
    const Turns turns = turnsAt(a, b, n);
    bool moved = false;
    for (int k = 0; k < turns.count && !moved; ++k) {
      const glm::dvec3 m = glm::normalize(n + step * turns.t[static_cast<std::size_t>(k)]);
      const double hm = overlapAlong(a, b, m);
      if (hm < h) {
        n = m;
        h = hm;
        moved = true;
      }
    }
    if (moved)
      ++moves;
    else
      step *= 0.5;
  }
  return n;
}

/// The direction n refined: projection, pattern search, projection.
glm::dvec3 refine(const ConvexHull& a, const ConvexHull& b, const glm::dvec3& n) {
  return polish(a, b, descend(a, b, polish(a, b, n)));
}

/// The contact of core points coreA, coreB along unit n with the cores' signed separation s (b's
/// core beyond a's by s along n), each point moved out by its shape's radius.
Contact fromCores(const SupportShape& a, const SupportShape& b, const glm::dvec3& coreA, const glm::dvec3& coreB,
                  const glm::dvec3& n, double coreSeparation) {
  Contact out;
  out.normal = n;
  out.pointA = coreA + a.radius * n;
  out.pointB = coreB - b.radius * n;
  const double s = coreSeparation - (a.radius + b.radius);
  out.overlap = s < 0.0;
  out.depth = out.overlap ? -s : 0.0;
  out.distance = out.overlap ? 0.0 : s;
  return out;
}

/// The contact along unit n with the signed core overlap p = h_D(n): witnesses from the pair
/// pushed apart to kPushGap (b's and a's support points if the push fell short).
Contact alongNormal(const SupportShape& a, const SupportShape& b, const glm::dvec3& n, double p) {
  const double push = p + kPushGap;
  const CoreClosest w = closestCorePoints(a.core, moved(b.core, push * n));
  glm::dvec3 coreA, coreB;
  if (w.overlap) {
    coreB = coreSupport(b.core, -n);
    coreA = coreB + p * n;
  } else {
    coreA = w.pointA;
    coreB = w.pointB - push * n;
  }
  return fromCores(a, b, coreA, coreB, n, -p);
}

/// The contact of two shapes at unit magnitude, without the verdict (the caller reconciles it).
Contact shapeContact(const SupportShape& a, const SupportShape& b) {
  const CoreClosest closest = closestCorePoints(a.core, b.core);
  if (!closest.overlap && closest.distance >= kTouching) {
    const glm::dvec3 u = (closest.pointB - closest.pointA) / closest.distance;
    const glm::dvec3 n = refine(a.core, b.core, u);
    if (n != u) return alongNormal(a, b, n, overlapAlong(a.core, b.core, n));
    return fromCores(a, b, closest.pointA, closest.pointB, u, closest.distance);
  }
  const EpaResult epa = epaNormal(a.core, b.core);
  glm::dvec3 n = refine(a.core, b.core, epa.normal);
  if (!epa.contains) {
    // No tetrahedron around the origin (touching, or a flat D): the best coordinate axis, refined, too.
    glm::dvec3 seed = n;
    for (int k = 0; k < 6; ++k) {
      glm::dvec3 axis(0.0);
      axis[k / 2] = k % 2 == 0 ? 1.0 : -1.0;
      if (overlapAlong(a.core, b.core, axis) < overlapAlong(a.core, b.core, seed)) seed = axis;
    }
    const glm::dvec3 other = refine(a.core, b.core, seed);
    if (overlapAlong(a.core, b.core, other) < overlapAlong(a.core, b.core, n)) n = other;
  }
  return alongNormal(a, b, n, overlapAlong(a.core, b.core, n));
}

Contact orderedContact(const PlacedCollider::Form& fa, const PlacedCollider::Form& fb) {
  SupportShape a = shapeOf(fa), b = shapeOf(fb);
  const double m = std::max(magnitude(a), magnitude(b));
  const double s = m > 0.0 && std::isfinite(m) ? std::ldexp(1.0, -std::ilogb(m)) : 1.0;
  scale(a, s);
  scale(b, s);
  return withVerdict(shapeContact(a, b), fa, fb, s);
}

/// Whether form y comes before form x: the lower type first, two cylinders by their bytes.
bool formBefore(const PlacedCollider::Form& y, const PlacedCollider::Form& x) {
  if (y.index() != x.index()) return y.index() < x.index();
  const auto* cy = std::get_if<WorldCylinder>(&y);
  const auto* cx = std::get_if<WorldCylinder>(&x);
  if (cy == nullptr || cx == nullptr) return false;  // one cylinder at least: both are cylinders here
  static_assert(sizeof(WorldCylinder) == 12 * sizeof(double), "a world cylinder is plain doubles");
  return std::memcmp(cy, cx, sizeof(WorldCylinder)) < 0;
}

}  // namespace

bool involvesCylinder(const PlacedCollider::Form& a, const PlacedCollider::Form& b) {
  return std::holds_alternative<WorldCylinder>(a) || std::holds_alternative<WorldCylinder>(b);
}

Contact cylinderContact(const PlacedCollider::Form& a, const PlacedCollider::Form& b) {
  if (formBefore(b, a)) return mirrored(orderedContact(b, a));
  return orderedContact(a, b);
}

}  // namespace fw::collision::detail
