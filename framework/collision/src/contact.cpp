// Contacts of two world forms (see contact.hpp and docs/collision.md, "Contacts").
//
// Each form is a zonotope core C = c + sum_i [-1, 1] g_i (a point: no generator; a segment: one; a
// box: three, any parallelepiped) swept by a ball of radius r. With D = A - B the cores' Minkowski
// difference (a zonotope too) and R = rA + rB:
//   - the cores apart by d: separation s = d - R along u = (pB - pA) / d (closest core points);
//   - the cores meeting: s = -(R + p), p = the least overlap min_L (sum_k |g_k . L| - |t . L|) / |L|
//     over L = g_i x g_j for every pair of the six generators (t = cB - cA), because those are the
//     facet normals of D (a flat D has its plane normal among them, a segment-like D gets a
//     perpendicular); the normal is L oriented from a to b.
// Within kTouching of touching (after scaling the pair to unit magnitude) the second method gives
// the normal, so that a direction is never taken from two nearly equal points. The witness points
// are the closest core points of A and B pushed apart along the normal to a gap of kPushGap, then
// moved back, each offset by its radius along the normal: so pointA - pointB = depth * normal.
#include "fw/collision/contact.hpp"

#include "closest_zonotope.hpp"
#include "contact_box.hpp"
#include "contact_cylinder.hpp"
#include "contact_hull.hpp"
#include "fw/collision/pair_tests.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>
#include <variant>
#include <vector>

namespace fw::collision {
namespace {

constexpr double kTouching = 1e-7;    // core distances below it (unit magnitude) take the axis method
constexpr double kPushGap = 1e-9;     // the gap the witness search pushes the cores to
constexpr double kCertified = 1e-10;  // the largest uncertainty (unit magnitude) a separated answer keeps unchecked

/// A zonotope core swept by a ball, with its vertices for GJK.
struct Core {
  glm::dvec3 centre{0.0};
  std::array<glm::dvec3, 3> generators{};
  int count = 0;  // generators used
  double radius = 0.0;
  ConvexHull hull;  // the core's vertices (radius 0)
};

Core coreOf(const WorldObb& box) {
  Core c;
  c.centre = box.centre;
  c.generators = box.halfEdges;
  c.count = 3;
  c.hull = toHull(box);
  return c;
}

Core coreOf(const PlacedCollider::Form& form) {
  return std::visit(
      [](const auto& f) {
        using F = std::decay_t<decltype(f)>;
        Core c;
        if constexpr (std::is_same_v<F, WorldPoint>) {
          c.centre = f.position;
          c.hull = toHull(f);
        } else if constexpr (std::is_same_v<F, WorldSphere>) {
          c.centre = f.centre;
          c.radius = f.radius;
          c.hull = toHull(f);
        } else if constexpr (std::is_same_v<F, WorldAabb>) {
          c = coreOf(asBox(f));
        } else if constexpr (std::is_same_v<F, PlacedObb>) {
          c = coreOf(f.box);
        } else if constexpr (std::is_same_v<F, WorldCylinder>) {
          // Never used: contact_cylinder.cpp answers cylinder pairs before a core is made.
        } else if constexpr (std::is_same_v<F, PlacedHull>) {
          // Only the canonical key (contact_hull.cpp answers hull pairs): the first four vertices.
          const std::vector<glm::dvec3>& v = f.hull->vertices;
          c.centre = v[0];
          for (std::size_t i = 1; i < 4 && i < v.size(); ++i) c.generators[i - 1] = v[i] - v[0];
        } else {
          c.centre = (f.p1 + f.p2) * 0.5;
          c.generators[0] = (f.p2 - f.p1) * 0.5;
          c.count = 1;
          c.radius = f.radius;
          c.hull = toHull(f);
        }
        c.hull.radius = 0.0;  // the core alone: the radius is kept beside it
        return c;
      },
      form);
}

/// The canonical key of a form: its type, then its core's numbers (a strict order on forms).
std::array<double, 14> keyOf(std::size_t type, const Core& c) {
  std::array<double, 14> k{static_cast<double>(type), c.centre.x, c.centre.y, c.centre.z};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) k[4 + 3 * i + j] = c.generators[i][j];
  }
  k[13] = c.radius;
  return k;
}

/// The core scaled by s (a power of two: exact).
void scale(Core& c, double s) {
  c.centre *= s;
  for (glm::dvec3& g : c.generators) g *= s;
  c.radius *= s;
  for (int i = 0; i < c.hull.count; ++i) c.hull.points[i] *= s;
}

double magnitude(const Core& c) {
  double m = c.radius;
  for (int i = 0; i < c.hull.count; ++i) {
    const glm::dvec3 p = glm::abs(c.hull.points[i]);
    m = std::max({m, p.x, p.y, p.z});
  }
  return m;
}

/// The closest points of segments p1-q1 and p2-q2 (Ericson, Real-Time Collision Detection 5.1.9;
/// a point is a segment of length 0).
CoreClosest closestSegments(const Core& a, const Core& b) {
  const glm::dvec3 p1 = a.centre - a.generators[0], p2 = b.centre - b.generators[0];
  const glm::dvec3 d1 = 2.0 * a.generators[0], d2 = 2.0 * b.generators[0], r = p1 - p2;
  const double aa = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
  double s = 0.0, t = 0.0;
  if (aa > 0.0 || e > 0.0) {
    if (!(aa > 0.0)) {
      t = std::clamp(f / e, 0.0, 1.0);
    } else {
      const double c = glm::dot(d1, r);
      if (!(e > 0.0)) {
        s = std::clamp(-c / aa, 0.0, 1.0);
      } else {
        const double bb = glm::dot(d1, d2), denom = aa * e - bb * bb;
        s = denom > 0.0 ? std::clamp((bb * f - c * e) / denom, 0.0, 1.0) : 0.0;
        t = (bb * s + f) / e;
        if (t < 0.0) {
          t = 0.0;
          s = std::clamp(-c / aa, 0.0, 1.0);
        } else if (t > 1.0) {
          t = 1.0;
          s = std::clamp((bb - c) / aa, 0.0, 1.0);
        }
      }
    }
  }
  CoreClosest out;
  out.pointA = p1 + s * d1;
  out.pointB = p2 + t * d2;
  out.distance = glm::length(out.pointB - out.pointA);
  return out;
}

/// The support gap of the cores along the unit u (a to b): the gap between the planes normal to u
/// that touch each core, a lower bound of their distance (a zonotope's support is |g . u| per
/// generator; unused generators are zero).
double supportGap(const Core& a, const Core& b, const glm::dvec3& u) {
  double gap = glm::dot(b.centre - a.centre, u);
  for (int k = 0; k < 3; ++k) gap -= std::abs(glm::dot(a.generators[k], u)) + std::abs(glm::dot(b.generators[k], u));
  return gap;
}

/// How far separated closest points may be from certified: their distance minus the support gap
/// along their direction (>= the distance's error plus the normal's excess, docs/collision.md).
double uncertainty(const Core& a, const Core& b, const CoreClosest& c) {
  if (c.overlap || !(c.distance > 0.0)) return std::numeric_limits<double>::infinity();
  return c.distance - supportGap(a, b, (c.pointB - c.pointA) / c.distance);
}

/// The cores' distance: closed form for points and segments, GJK otherwise; a separated answer
/// that its support gap does not certify to kCertified is checked against the facets of the
/// cores' difference (closest_zonotope.cpp), and the better-certified of the two is kept.
CoreClosest closestCores(const Core& a, const Core& b) {
  CoreClosest c = a.count <= 1 && b.count <= 1 ? closestSegments(a, b) : closestCorePoints(a.hull, b.hull);
  if (c.overlap || !(c.distance >= kTouching)) return c;
  const double doubt = uncertainty(a, b, c);
  if (doubt <= kCertified) return c;
  const CoreClosest f = detail::closestZonotopes({a.centre, a.generators}, {b.centre, b.generators});
  return uncertainty(a, b, f) < doubt ? f : c;
}

/// The least overlap of the cores over the facet normals of their difference, and its unit axis
/// oriented from a to b.
struct Axis {
  double overlap = std::numeric_limits<double>::infinity();
  glm::dvec3 normal{0.0, 0.0, 1.0};
};

/// A unit vector perpendicular to g (g != 0): g crossed with the coordinate axis least along it.
glm::dvec3 perpendicular(const glm::dvec3& g) {
  const glm::dvec3 m = glm::abs(g);
  const glm::dvec3 axis = m.x <= m.y && m.x <= m.z ? glm::dvec3(1, 0, 0)
                          : m.y <= m.z             ? glm::dvec3(0, 1, 0)
                                                   : glm::dvec3(0, 0, 1);
  return glm::normalize(glm::cross(g, axis));
}

/// With `stopBelow`, returns as soon as an axis overlaps by less than it (that axis, not the least).
Axis leastOverlap(const Core& a, const Core& b, double stopBelow = -std::numeric_limits<double>::infinity()) {
  std::array<glm::dvec3, 6> g{};
  int n = 0;
  for (const Core* c : {&a, &b}) {
    for (int i = 0; i < c->count; ++i) {
      if (glm::dot(c->generators[i], c->generators[i]) > 0.0) g[n++] = c->generators[i];
    }
  }
  const glm::dvec3 t = b.centre - a.centre;
  Axis best;
  // The overlap along L / |L|, from the unnormalised L (one square root per axis).
  const auto offer = [&](const glm::dvec3& L, double l2) {
    double reach = 0.0;
    for (int k = 0; k < n; ++k) reach += std::abs(glm::dot(g[k], L));
    const double along = glm::dot(t, L);
    const double inverse = 1.0 / std::sqrt(l2);
    const double overlap = (reach - std::abs(along)) * inverse;
    if (overlap < best.overlap) best = {overlap, (along < 0.0 ? -inverse : inverse) * L};
  };
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const glm::dvec3 L = glm::cross(g[i], g[j]);
      const double l2 = glm::dot(L, L);
      if (l2 > 1e-280) offer(L, l2);
      if (best.overlap < stopBelow) return best;
    }
  }
  if (std::isinf(best.overlap)) {
    // No two independent generators: D is a segment (any perpendicular is a least axis) or a point.
    offer(n > 0 ? perpendicular(g[0]) : glm::dvec3(0.0, 0.0, 1.0), 1.0);
  }
  return best;
}

/// Whether the core is a solid box: then the axes of leastOverlap decide the overlap on their own.
bool solidBox(const Core& c) {
  if (c.count != 3) return false;
  const auto& g = c.generators;
  const double det = glm::dot(glm::cross(g[0], g[1]), g[2]);
  return det * det > 1e-24 * glm::dot(g[0], g[0]) * glm::dot(g[1], g[1]) * glm::dot(g[2], g[2]);
}

/// The contact of two cores at unit magnitude, without the verdict (the caller reconciles it).
Contact coreContact(const Core& a, const Core& b) {
  const double R = a.radius + b.radius;
  Contact out;
  double coreSeparation = 0.0;  // distance of the cores, or minus their least overlap
  Axis axis;
  bool haveAxis = false;
  if (solidBox(a) || solidBox(b)) {
    axis = leastOverlap(a, b, kTouching);  // stops at the first axis that does not overlap clearly
    haveAxis = axis.overlap >= kTouching;
    coreSeparation = -axis.overlap;
  }
  if (!haveAxis) {
    const CoreClosest closest = closestCores(a, b);
    if (!closest.overlap && closest.distance >= kTouching) {
      const glm::dvec3 u = (closest.pointB - closest.pointA) / closest.distance;
      out.normal = u;
      out.pointA = closest.pointA + a.radius * u;
      out.pointB = closest.pointB - b.radius * u;
      const double s = closest.distance - R;
      out.overlap = s < 0.0;
      out.depth = out.overlap ? -s : 0.0;
      out.distance = out.overlap ? 0.0 : s;
      return out;
    }
    axis = leastOverlap(a, b);
    coreSeparation = closest.overlap ? -std::max(axis.overlap, 0.0) : closest.distance;
  }
  // Touching or overlapping cores: push b's core along the normal to a gap of kPushGap and take the
  // closest points there, then move b's point back.
  const glm::dvec3 n = axis.normal;
  const double push = kPushGap - coreSeparation;
  Core moved = b;
  moved.centre += push * n;
  for (int i = 0; i < moved.hull.count; ++i) moved.hull.points[i] += push * n;
  const CoreClosest witness = closestCores(a, moved);
  glm::dvec3 coreA, coreB;
  if (witness.overlap) {
    // Not pushed apart (the overlap was underestimated): b's core vertex deepest along -n.
    coreB = b.hull.points[0];
    for (int i = 1; i < b.hull.count; ++i) {
      if (glm::dot(b.hull.points[i], n) < glm::dot(coreB, n)) coreB = b.hull.points[i];
    }
    coreA = coreB - coreSeparation * n;
  } else {
    coreA = witness.pointA;
    coreB = witness.pointB - push * n;
  }
  out.normal = n;
  out.pointA = coreA + a.radius * n;
  out.pointB = coreB - b.radius * n;
  const double s = coreSeparation - R;
  out.overlap = s < 0.0;
  out.depth = out.overlap ? -s : 0.0;
  out.distance = out.overlap ? 0.0 : s;
  return out;
}

/// The contact of two forms in the given order (the caller puts them in canonical order).
Contact orderedContact(const PlacedCollider::Form& fa, const Core& a0, const PlacedCollider::Form& fb, const Core& b0) {
  Core a = a0, b = b0;
  const double m = std::max(magnitude(a), magnitude(b));
  const double s = m > 0.0 ? std::ldexp(1.0, -std::ilogb(m)) : 1.0;
  scale(a, s);
  scale(b, s);
  // The verdict is the robust one (contact_hull.hpp, withVerdict).
  return detail::withVerdict(coreContact(a, b), fa, fb, s);
}

}  // namespace

Contact mirrored(const Contact& c) {
  Contact m = c;
  m.normal = -c.normal;
  m.pointA = c.pointB;
  m.pointB = c.pointA;
  return m;
}

Contact contact(const PlacedCollider::Form& fa, const PlacedCollider::Form& fb) {
  if (detail::involvesCylinder(fa, fb)) return detail::cylinderContact(fa, fb);
  if (detail::involvesHull(fa, fb)) return detail::hullContact(fa, fb);
  if (const std::optional<Contact> boxes = boxContact(fa, fb)) return *boxes;  // closed forms (contact_box.cpp)
  const Core a = coreOf(fa), b = coreOf(fb);
  if (keyOf(fb.index(), b) < keyOf(fa.index(), a)) return mirrored(orderedContact(fb, b, fa, a));
  return orderedContact(fa, a, fb, b);
}

namespace {

/// Whether placed collider y comes before x in the canonical order (type, leaf count, leaf keys).
bool placedBefore(const PlacedCollider& y, const PlacedCollider& x) {
  if (y.type() != x.type()) return y.type() < x.type();
  if (y.type() != ShapeType::Bvh)
    return keyOf(y.form().index(), coreOf(y.form())) < keyOf(x.form().index(), coreOf(x.form()));
  if (y.leaves().size() != x.leaves().size()) return y.leaves().size() < x.leaves().size();
  for (std::size_t i = 0; i < y.leaves().size(); ++i) {
    const auto ky = keyOf(y.leaves()[i].form().index(), coreOf(y.leaves()[i].form()));
    const auto kx = keyOf(x.leaves()[i].form().index(), coreOf(x.leaves()[i].form()));
    if (ky != kx) return ky < kx;
  }
  return false;
}

}  // namespace

Contact contact(const PlacedCollider& a, const PlacedCollider& b) {
  const bool treeA = a.type() == ShapeType::Bvh, treeB = b.type() == ShapeType::Bvh;
  if (!treeA && !treeB) return contact(a.form(), b.form());
  // A bvh pair is walked in one canonical order, so that ties between leaf pairs fall the same way
  // for (a, b) and (b, a).
  if (placedBefore(b, a)) return mirrored(contact(b, a));
  const std::span<const PlacedCollider> la = treeA ? a.leaves() : std::span<const PlacedCollider>(&a, 1);
  const std::span<const PlacedCollider> lb = treeB ? b.leaves() : std::span<const PlacedCollider>(&b, 1);
  Contact best;
  best.distance = std::numeric_limits<double>::infinity();
  bool found = false;
  for (const PlacedCollider& x : la) {
    for (const PlacedCollider& y : lb) {
      const Contact c = contact(x.form(), y.form());
      if (!found || c.separation() < best.separation()) best = c;
      found = true;
    }
  }
  return best;
}

Contact contact(const Collider& a, const Collider& b) {
  return contact(PlacedCollider::place(a), PlacedCollider::place(b));
}

}  // namespace fw::collision
