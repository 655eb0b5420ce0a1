// Contacts of pairs with a hull (contact_hull.hpp; docs/collision.md, "Contacts of hulls").
//
// Every form is a convex polytope core P swept by a ball (a point, a segment, a parallelepiped or a
// hull), given by its vertices, its face normals and its edge directions. With D = A - B the
// cores' Minkowski difference and R = rA + rB:
//   - the cores apart by d (GJK closest points): separation d - R along the closest points;
//   - the cores meeting: the depth is R + p, p = min over unit L of h_A(L) + h_B(-L), the distance
//     from the origin to D's boundary. The minimum is at a facet normal of D, and every facet
//     normal of the difference of two polytopes is a face normal of A, one of B, or the cross
//     product of an edge of A and an edge of B, so those candidates give p exactly (any other
//     direction gives an upper bound, so extra candidates, such as the diagonals of triangulated
//     faces, change nothing); a D without any (a segment) takes a perpendicular.
// As in contact.cpp: the pair is scaled to unit magnitude by a power of two, the closest points
// decide within kTouching of touching, the witnesses come from pushing b's core apart to a gap of
// kPushGap, and the overlap flag is robust's verdict.
#include "contact_hull.hpp"

#include "fw/collision/pair_tests.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>
#include <variant>
#include <vector>

namespace fw::collision::detail {
namespace {

constexpr double kTouching = 1e-7;  // as contact.cpp: core distances below it take the axis method
constexpr double kPushGap = 1e-9;   // the gap the witness search pushes the cores to
constexpr double kDecided = 1e-6;   // separations beyond it need no verdict check

/// A polytope core swept by a ball.
struct Polytope {
  ConvexHull hull;                      // the core's vertices (radius 0)
  std::vector<glm::dvec3> faceNormals;  // unnormalised, either orientation
  std::vector<glm::dvec3> edges;        // edge directions
  double radius = 0.0;
};

Polytope boxPolytope(const WorldObb& box) {
  Polytope p;
  p.hull = toHull(box);
  const auto& e = box.halfEdges;
  for (int i = 0; i < 3; ++i) {
    p.faceNormals.push_back(glm::cross(e[(i + 1) % 3], e[(i + 2) % 3]));
    p.edges.push_back(e[i]);
  }
  return p;
}

Polytope polytopeOf(const PlacedCollider::Form& form) {
  return std::visit(
      [](const auto& f) {
        using F = std::decay_t<decltype(f)>;
        Polytope p;
        if constexpr (std::is_same_v<F, WorldAabb>) {
          p = boxPolytope(asBox(f));
        } else if constexpr (std::is_same_v<F, PlacedObb>) {
          p = boxPolytope(f.box);
        } else if constexpr (std::is_same_v<F, PlacedHull>) {
          const std::vector<glm::dvec3>& v = f.hull->vertices;
          p.hull = toHull(f);
          for (const auto& t : f.hull->shape->faces)
            p.faceNormals.push_back(glm::cross(v[t[1]] - v[t[0]], v[t[2]] - v[t[0]]));
          for (const auto& e : f.hull->shape->edges) p.edges.push_back(v[e[1]] - v[e[0]]);
        } else {
          p.hull = toHull(f);
          p.radius = p.hull.radius;
          if constexpr (std::is_same_v<F, WorldCapsule>) p.edges.push_back(f.p2 - f.p1);
        }
        p.hull.radius = 0.0;  // the core alone: the radius is kept beside it
        return p;
      },
      form);
}

/// The polytope scaled by s (a power of two: exact).
void scale(Polytope& p, double s) {
  for (glm::dvec3& v : p.hull.vertices()) v *= s;
  for (glm::dvec3& n : p.faceNormals) n *= s * s;
  for (glm::dvec3& e : p.edges) e *= s;
  p.radius *= s;
}

double magnitude(const Polytope& p) {
  double m = p.radius;
  for (const glm::dvec3& v : p.hull.vertices()) m = std::max({m, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  return m;
}

/// The least overlap of the cores and its unit axis, oriented from a to b (the way to move b out).
struct Axis {
  double overlap = std::numeric_limits<double>::infinity();
  glm::dvec3 normal{0.0, 0.0, 1.0};
};

/// The cores' extents along unit L: b moved by `up` along L, or by `down` along -L, only touches a.
void offerAxis(const Polytope& a, const Polytope& b, const glm::dvec3& L, Axis& best) {
  double maxA = -std::numeric_limits<double>::infinity(), minA = -maxA, maxB = maxA, minB = minA;
  for (const glm::dvec3& v : a.hull.vertices()) {
    const double x = glm::dot(v, L);
    maxA = std::max(maxA, x);
    minA = std::min(minA, x);
  }
  for (const glm::dvec3& v : b.hull.vertices()) {
    const double x = glm::dot(v, L);
    maxB = std::max(maxB, x);
    minB = std::min(minB, x);
  }
  const double up = maxA - minB, down = maxB - minA;
  const double overlap = std::min(up, down);
  if (overlap < best.overlap) best = {overlap, up <= down ? L : -L};
}

/// Offers L normalised, unless it is (nearly) zero.
void offerRaw(const Polytope& a, const Polytope& b, const glm::dvec3& L, double lengthScale2, Axis& best) {
  const double l2 = glm::dot(L, L);
  if (l2 > 1e-24 * lengthScale2 && l2 > 1e-280) offerAxis(a, b, L / std::sqrt(l2), best);
}

Axis leastOverlap(const Polytope& a, const Polytope& b) {
  Axis best;
  for (const Polytope* p : {&a, &b}) {
    for (const glm::dvec3& n : p->faceNormals) offerRaw(a, b, n, 1.0, best);
  }
  for (const glm::dvec3& e : a.edges) {
    for (const glm::dvec3& f : b.edges) offerRaw(a, b, glm::cross(e, f), glm::dot(e, e) * glm::dot(f, f), best);
  }
  if (std::isinf(best.overlap)) {
    // No face and no independent edge pair: D is a segment or a point; any perpendicular is least.
    glm::dvec3 g(0.0);
    for (const Polytope* p : {&a, &b}) {
      for (const glm::dvec3& e : p->edges) {
        if (glm::dot(e, e) > glm::dot(g, g)) g = e;
      }
    }
    const glm::dvec3 m = glm::abs(g);
    const glm::dvec3 axis = m.x <= m.y && m.x <= m.z ? glm::dvec3(1, 0, 0)
                            : m.y <= m.z             ? glm::dvec3(0, 1, 0)
                                                     : glm::dvec3(0, 0, 1);
    const glm::dvec3 L = glm::dot(g, g) > 0.0 ? glm::normalize(glm::cross(g, axis)) : glm::dvec3(0, 0, 1);
    offerAxis(a, b, L, best);
  }
  return best;
}

/// The contact from the cores' separation along unit n (closest points already known to be unusable).
Contact pushedContact(const Polytope& a, const Polytope& b, const glm::dvec3& n, double coreSeparation) {
  const double push = kPushGap - coreSeparation;
  Polytope moved = b;
  for (glm::dvec3& v : moved.hull.vertices()) v += push * n;
  const CoreClosest witness = closestCorePoints(a.hull, moved.hull);
  glm::dvec3 coreA, coreB;
  if (witness.overlap) {
    // Not pushed apart (the overlap was underestimated): b's core vertex deepest along -n.
    const std::span<const glm::dvec3> vb = b.hull.vertices();
    coreB = vb[0];
    for (const glm::dvec3& v : vb) {
      if (glm::dot(v, n) < glm::dot(coreB, n)) coreB = v;
    }
    coreA = coreB - coreSeparation * n;
  } else {
    coreA = witness.pointA;
    coreB = witness.pointB - push * n;
  }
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

/// The contact of two cores at unit magnitude, without the verdict (the caller reconciles it).
Contact coreContact(const Polytope& a, const Polytope& b) {
  const CoreClosest closest = closestCorePoints(a.hull, b.hull);
  if (!closest.overlap && closest.distance >= kTouching) {
    const glm::dvec3 u = (closest.pointB - closest.pointA) / closest.distance;
    Contact out;
    out.normal = u;
    out.pointA = closest.pointA + a.radius * u;
    out.pointB = closest.pointB - b.radius * u;
    const double s = closest.distance - (a.radius + b.radius);
    out.overlap = s < 0.0;
    out.depth = out.overlap ? -s : 0.0;
    out.distance = out.overlap ? 0.0 : s;
    return out;
  }
  const Axis axis = leastOverlap(a, b);
  return pushedContact(a, b, axis.normal, closest.overlap ? -std::max(axis.overlap, 0.0) : closest.distance);
}

/// The contact of two forms in the given (canonical) order.
Contact orderedContact(const PlacedCollider::Form& fa, const PlacedCollider::Form& fb) {
  Polytope a = polytopeOf(fa), b = polytopeOf(fb);
  const double m = std::max(magnitude(a), magnitude(b));
  const double s = m > 0.0 ? std::ldexp(1.0, -std::ilogb(m)) : 1.0;
  scale(a, s);
  scale(b, s);
  return withVerdict(coreContact(a, b), fa, fb, s);
}

/// Whether form y comes before form x: the lower type first, two hulls by their vertices' bytes.
bool formBefore(const PlacedCollider::Form& y, const PlacedCollider::Form& x) {
  if (y.index() != x.index()) return y.index() < x.index();
  const auto* hy = std::get_if<PlacedHull>(&y);
  const auto* hx = std::get_if<PlacedHull>(&x);
  if (hy == nullptr || hx == nullptr) return false;  // one hull at least: both are hulls here
  const std::vector<glm::dvec3>& vy = hy->hull->vertices;
  const std::vector<glm::dvec3>& vx = hx->hull->vertices;
  if (vy.size() != vx.size()) return vy.size() < vx.size();
  return std::memcmp(vy.data(), vx.data(), vy.size() * sizeof(glm::dvec3)) < 0;
}

}  // namespace

Contact withVerdict(Contact c, const PlacedCollider::Form& fa, const PlacedCollider::Form& fb, double s) {
  // Where the pair is clearly apart or clearly overlapping (|s| at least kDecided of the unit
  // magnitude, far beyond both computations' rounding: robust's verdict is right to ~1e-9, the
  // geometry to ~1e-12) they agree and the verdict is not recomputed; nearer touching, where the
  // float geometry may disagree, the verdict wins and the contact is a touching one.
  if (!(std::abs(c.separation()) >= kDecided)) {
    const bool verdict = collides(fa, fb);
    if (verdict != c.overlap) {
      c.overlap = verdict;
      c.depth = 0.0;
      c.distance = 0.0;
    }
  }
  const double back = 1.0 / s;  // a power of two: exact
  c.depth *= back;
  c.distance *= back;
  c.pointA *= back;
  c.pointB *= back;
  return c;
}

bool involvesHull(const PlacedCollider::Form& a, const PlacedCollider::Form& b) {
  return std::holds_alternative<PlacedHull>(a) || std::holds_alternative<PlacedHull>(b);
}

Contact hullContact(const PlacedCollider::Form& a, const PlacedCollider::Form& b) {
  if (formBefore(b, a)) return mirrored(orderedContact(b, a));
  return orderedContact(a, b);
}

}  // namespace fw::collision::detail
