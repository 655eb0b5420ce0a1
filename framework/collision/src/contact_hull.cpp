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

#include "hull_epa.hpp"

#include "fw/collision/pair_tests.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <type_traits>
#include <variant>
#include <vector>

namespace fw::collision::detail {
namespace {

constexpr double kTouching = 1e-7;  // as contact.cpp: core distances below it take the axis method
constexpr double kPushGap = 1e-9;   // the gap the witness search pushes the cores to
constexpr double kDecided = 1e-6;   // separations beyond it need no verdict check
// Two hulls apart by at least kGjkApart take GJK's closest points (hull_epa.cpp). GJK stops within
// ~1e-13 of the distance d, so its direction is within sqrt(2e-13 / d) of the true one: 0.014 rad
// at 1e-9 (collide --generate 100000 --seed 14 over the hull families: largest normal error
// 0.008 delta, against 0.002 delta when 1e-7 was the bound). Nearer pairs take the separating-axis test.
constexpr double kGjkApart = 1e-9;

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
Contact pushedContact(const ConvexHull& a, double ra, const ConvexHull& b, double rb, const glm::dvec3& n,
                      double coreSeparation) {
  const double push = kPushGap - coreSeparation;
  thread_local ConvexHull moved;  // scratch: its storage is reused, its contents set here
  moved.count = b.count;
  moved.points = b.points;
  moved.many.assign(b.many.begin(), b.many.end());
  for (glm::dvec3& v : moved.vertices()) v += push * n;
  const CoreClosest witness = closestCorePoints(a, moved);
  glm::dvec3 coreA, coreB;
  if (witness.overlap) {
    // Not pushed apart (the overlap was underestimated): b's core vertex deepest along -n.
    const std::span<const glm::dvec3> vb = b.vertices();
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
  out.pointA = coreA + ra * n;
  out.pointB = coreB - rb * n;
  const double s = coreSeparation - (ra + rb);
  out.overlap = s < 0.0;
  out.depth = out.overlap ? -s : 0.0;
  out.distance = out.overlap ? 0.0 : s;
  return out;
}

/// The contact of cores apart by at least kTouching (two hulls: kGjkApart), from their closest points.
Contact closestContact(const CoreClosest& closest, double ra, double rb) {
  const glm::dvec3 u = (closest.pointB - closest.pointA) / closest.distance;
  Contact out;
  out.normal = u;
  out.pointA = closest.pointA + ra * u;
  out.pointB = closest.pointB - rb * u;
  const double s = closest.distance - (ra + rb);
  out.overlap = s < 0.0;
  out.depth = out.overlap ? -s : 0.0;
  out.distance = out.overlap ? 0.0 : s;
  return out;
}

/// The contact of two cores at unit magnitude, without the verdict (the caller reconciles it).
Contact coreContact(const Polytope& a, const Polytope& b) {
  const CoreClosest closest = closestCorePoints(a.hull, b.hull);
  if (!closest.overlap && closest.distance >= kTouching) return closestContact(closest, a.radius, b.radius);
  const Axis axis = leastOverlap(a, b);
  return pushedContact(a.hull, a.radius, b.hull, b.radius, axis.normal,
                       closest.overlap ? -std::max(axis.overlap, 0.0) : closest.distance);
}

// ---- Two solid hulls: the separating-axis test over their Gauss maps ----
//
// Each face of a hull is a point of its Gauss map (its outward unit normal), each edge the arc
// between its two faces' points. A facet normal of D = A - B from an edge pair is where an arc of
// A crosses an arc of -B (B's map negated); there both edges support their hulls, so the pair's
// value h_A(L) + h_B(-L) is L . (pA - pB) for L = eA x eB oriented outward, in O(1). Arcs whose
// sign tests clearly fail are skipped; tests within kArcTolerance of zero take the full support
// (an upper bound of p whether or not they cross). Edges between (nearly) coplanar triangles (the
// diagonals of a triangulated face) are a point of the map: their facet would be within
// kCoplanar of the face's, whose own candidate stands for it.

constexpr double kArcTolerance = 1e-7;  // |sign test| below it: undecided (the full support decides)
constexpr double kCoplanar = 1e-8;      // |a x b| below it (a . b > 0): the edge is a face's diagonal

/// Per-thread scratch of the solid hull path: storage reused by every call; no result is kept.
struct HullScratch {
  ConvexHull a, b;
  std::vector<glm::dvec3> normalsA, normalsB;  // unit outward face normals
  std::vector<glm::dvec3> arcsB;               // unit arc-plane normals of B's tried edges (of -B)
  std::vector<double> side;                    // -n . arc of A's current edge, for each face n of B
  std::vector<double> valuesA, valuesB;        // h_D at each face's point of the map (its candidate value)
  std::vector<glm::dvec3> pointsA, pointsB;    // D's support point there (a vertex of A minus one of B)
  std::vector<double> lengthsA, lengthsB;      // their lengths
  std::vector<double> sagsA, sagsB;            // each edge's bound of 1 - cos(its arc's angle / 2)
  std::vector<std::uint32_t> listB;            // B's edges not ruled out by their bound
  std::vector<std::uint64_t> masksB;           // those edges: the bits of their two faces
  std::vector<std::uint32_t> candidates;       // those that may cross A's current arc
};

/// The hull's world vertices times s (a power of two: exact).
void scaledInto(const PlacedHull& h, double s, ConvexHull& out) {
  out.count = 0;
  out.radius = 0.0;
  out.many.resize(h.hull->vertices.size());
  for (std::size_t i = 0; i < out.many.size(); ++i) out.many[i] = h.hull->vertices[i] * s;
}

/// The power of two that brings magnitude m to [1, 2).
double unitScale(double m) { return m > 0.0 ? std::ldexp(1.0, -std::ilogb(m)) : 1.0; }

/// The unit outward triangle normals (negated for -B) and each edge's sag bound (see arcBound);
/// false where the Gauss map would be ill-conditioned (a flat or knife-thin world hull, an edge
/// with one face). The arcs' plane normals are made where an edge is tried (arcNormal).
bool gaussMap(const HullShape& shape, std::span<const glm::dvec3> v, bool negate, std::vector<glm::dvec3>& normals,
              std::vector<double>& sags) {
  if (shape.edgeFaces.size() != shape.edges.size()) return false;
  normals.resize(shape.faces.size());
  double volume = 0.0;  // 6 times the signed volume (the orientation under the world matrix)
  for (std::size_t i = 0; i < shape.faces.size(); ++i) {
    const auto& f = shape.faces[i];
    normals[i] = glm::cross(v[f[1]] - v[f[0]], v[f[2]] - v[f[0]]);
    volume += glm::dot(v[f[0]] - v[0], normals[i]);
  }
  if (!(std::abs(volume) > 1e-9)) return false;
  const double sign = (volume > 0.0) != negate ? 1.0 : -1.0;
  for (glm::dvec3& n : normals) {
    const double l = glm::length(n);
    if (!(l > 0.0)) return false;
    n *= sign / l;
  }
  sags.resize(shape.edges.size());
  for (std::size_t i = 0; i < shape.edges.size(); ++i) {
    const auto [f, g] = shape.edgeFaces[i];
    if (g == ~0u) return false;
    const double cosine = glm::dot(normals[f], normals[g]);
    if (cosine < -0.99 && glm::length(glm::cross(normals[f], normals[g])) < kCoplanar) return false;  // a knife edge
    // 1 - cos(angle / 2) = 1 - sqrt(1 - u), u = (1 - cos angle) / 2, is at most u/2 + u^2/2 on [0, 1].
    const double u = std::clamp(0.5 * (1.0 - cosine), 0.0, 1.0);
    sags[i] = 0.5 * u + 0.5 * u * u;
  }
  return true;
}

/// The unit normal of the plane of the arc from face normal f to g (g x f), or zero for an edge
/// between (nearly) coplanar faces.
glm::dvec3 arcNormal(const std::vector<glm::dvec3>& normals, std::uint32_t f, std::uint32_t g) {
  const glm::dvec3 c = glm::cross(normals[g], normals[f]);
  const double l = glm::length(c);
  return l < kCoplanar ? glm::dvec3(0.0) : c / l;
}

/// max over the vertices of v . L.
double support(std::span<const glm::dvec3> vertices, const glm::dvec3& L) {
  double m = -std::numeric_limits<double>::infinity();
  for (const glm::dvec3& v : vertices) m = std::max(m, glm::dot(v, L));
  return m;
}

/// The vertex with the largest v . L.
const glm::dvec3& supportVertex(std::span<const glm::dvec3> vertices, const glm::dvec3& L) {
  std::size_t best = 0;
  double m = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const double x = glm::dot(vertices[i], L);
    if (x > m) {
      m = x;
      best = i;
    }
  }
  return vertices[best];
}

/// Whether sign tests x and y (of one arc's ends against the other's plane) clearly agree in sign.
bool sameSide(double x, double y) {
  return (x > kArcTolerance && y > kArcTolerance) || (x < -kArcTolerance && y < -kArcTolerance);
}

/// The edge-pair candidates of A's edge i against every edge of B (docs/collision.md, "Contacts of
/// hulls"). B's faces' sides of the arc's plane are bits (B has at most 64 faces here), so that the
/// edges of B whose arcs cannot meet the plane are dropped without a branch per edge.
void offerEdgePairs(const HullShape& sa, const HullShape& sb, HullScratch& w, std::size_t i, const glm::dvec3& arcA,
                    const glm::dvec3& centreA, Axis& best) {
  const auto [fa, ga] = sa.edgeFaces[i];
  const glm::dvec3 &a = w.normalsA[fa], &b = w.normalsA[ga];
  const std::span<const glm::dvec3> va = w.a.vertices(), vb = w.b.vertices();
  const glm::dvec3 pA = va[sa.edges[i][0]], eA = va[sa.edges[i][1]] - pA;
  std::uint64_t above = 0, near = 0;  // bit h: B's face h (of -B) above the arc's plane; within kArcTolerance of it
  for (std::size_t h = 0; h < w.normalsB.size(); ++h) {
    const double x = glm::dot(w.normalsB[h], arcA);
    w.side[h] = x;
    above |= static_cast<std::uint64_t>(x > 0.0) << h;
    near |= static_cast<std::uint64_t>(std::abs(x) <= kArcTolerance) << h;
  }
  std::size_t count = 0;
  for (std::size_t k = 0; k < w.listB.size(); ++k) {
    const std::uint64_t m = w.masksB[k], up = above & m;
    w.candidates[count] = w.listB[k];
    count += static_cast<std::size_t>((up != 0 && up != m) || (near & m) != 0);
  }
  for (std::size_t k = 0; k < count; ++k) {
    const std::size_t j = w.candidates[k];
    const auto [fb, gb] = sb.edgeFaces[j];
    const double cba = w.side[fb], dba = w.side[gb];
    const double adc = glm::dot(a, w.arcsB[j]), bdc = glm::dot(b, w.arcsB[j]);
    if (sameSide(adc, bdc) || sameSide(cba, -bdc)) continue;  // apart, or on opposite hemispheres
    const glm::dvec3 pB = vb[sb.edges[j][0]], eB = vb[sb.edges[j][1]] - pB;
    glm::dvec3 L = glm::cross(eA, eB);
    const double l2 = glm::dot(L, L);
    if (!(l2 > 1e-24 * glm::dot(eA, eA) * glm::dot(eB, eB)) || !(l2 > 1e-280)) continue;  // parallel edges
    L /= std::sqrt(l2);
    const bool crossing = std::min({std::abs(cba), std::abs(dba), std::abs(adc), std::abs(bdc)}) > kArcTolerance;
    if (crossing) {
      if (glm::dot(L, pA - centreA) < 0.0) L = -L;
      const double value = glm::dot(L, pA - pB);
      if (value < best.overlap) best = {value, L};
    } else {
      for (const glm::dvec3& M : {L, -L}) {
        const double value = support(va, M) + support(vb, -M);
        if (value < best.overlap) best = {value, M};
      }
    }
  }
}

/// A lower bound of h_D over an edge's arc (unit ends a, b) from D's support points x_a, x_b at its
/// ends: h_D(L) >= L . x, and along the arc L . x is a sinusoid of amplitude at most |x|, which dips
/// below the lesser of its end values by at most |x| (1 - cos(angle / 2)) <= |x| sag.
double arcBound(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& xa, const glm::dvec3& xb, double lengthA,
                double lengthB, double sag) {
  const double fromA = std::min(glm::dot(a, xa), glm::dot(b, xa)) - lengthA * sag;
  const double fromB = std::min(glm::dot(a, xb), glm::dot(b, xb)) - lengthB * sag;
  return std::max(fromA, fromB);
}

/// The least h_A(L) + h_B(-L) over D's facet normals (the cores meeting or within kTouching). Edge
/// pairs are tried only where both edges' arc bounds are below the least value found so far.
Axis solidLeastOverlap(const HullShape& sa, const HullShape& sb, HullScratch& w) {
  constexpr double kMargin = 1e-12;  // rounding of the bounds (unit magnitude)
  Axis best;
  const std::span<const glm::dvec3> va = w.a.vertices(), vb = w.b.vertices();
  w.valuesA.resize(sa.faces.size());
  w.valuesB.resize(sb.faces.size());
  w.pointsA.resize(sa.faces.size());
  w.pointsB.resize(sb.faces.size());
  w.lengthsA.resize(sa.faces.size());
  w.lengthsB.resize(sb.faces.size());
  for (std::size_t f = 0; f < sa.faces.size(); ++f) {
    const glm::dvec3& n = w.normalsA[f];
    w.pointsA[f] = va[sa.faces[f][0]] - supportVertex(vb, -n);
    w.valuesA[f] = glm::dot(n, w.pointsA[f]);
    w.lengthsA[f] = glm::length(w.pointsA[f]);
    if (w.valuesA[f] < best.overlap) best = {w.valuesA[f], n};
  }
  for (std::size_t f = 0; f < sb.faces.size(); ++f) {
    const glm::dvec3& m = w.normalsB[f];  // -B's outward normal: L = m
    w.pointsB[f] = supportVertex(va, m) - vb[sb.faces[f][0]];
    w.valuesB[f] = glm::dot(m, w.pointsB[f]);
    w.lengthsB[f] = glm::length(w.pointsB[f]);
    if (w.valuesB[f] < best.overlap) best = {w.valuesB[f], m};
  }
  glm::dvec3 centreA(0.0);
  for (const glm::dvec3& v : va) centreA += v;
  centreA /= static_cast<double>(va.size());
  w.side.resize(sb.faces.size());
  w.arcsB.resize(sb.edges.size());
  w.listB.clear();
  w.masksB.clear();
  for (std::size_t j = 0; j < sb.edges.size(); ++j) {
    const auto [f, g] = sb.edgeFaces[j];
    if (arcBound(w.normalsB[f], w.normalsB[g], w.pointsB[f], w.pointsB[g], w.lengthsB[f], w.lengthsB[g], w.sagsB[j]) >
        best.overlap + kMargin)
      continue;
    w.arcsB[j] = arcNormal(w.normalsB, f, g);
    if (w.arcsB[j] == glm::dvec3(0.0)) continue;
    w.listB.push_back(static_cast<std::uint32_t>(j));
    w.masksB.push_back(std::uint64_t{1} << f | std::uint64_t{1} << g);
  }
  w.candidates.resize(w.listB.size());
  for (std::size_t i = 0; i < sa.edges.size(); ++i) {
    const auto [f, g] = sa.edgeFaces[i];
    if (arcBound(w.normalsA[f], w.normalsA[g], w.pointsA[f], w.pointsA[g], w.lengthsA[f], w.lengthsA[g], w.sagsA[i]) >
        best.overlap + kMargin)
      continue;
    const glm::dvec3 arc = arcNormal(w.normalsA, f, g);
    if (arc != glm::dvec3(0.0)) offerEdgePairs(sa, sb, w, i, arc, centreA, best);
  }
  return best;
}

/// The contact of two hulls by their Gauss maps, or nullopt where one is not solid enough for them;
/// `gjk` is hullPenetration's answer, which certifiedHullContact could not use: the cores within
/// kGjkApart (Apart) or meeting (Deep or Unsure: touching, or EPA not certain).
std::optional<Contact> solidHullContact(const PlacedHull& ha, const PlacedHull& hb, const PlacedCollider::Form& fa,
                                        const PlacedCollider::Form& fb, const HullPenetration& gjk) {
  thread_local HullScratch w;
  const double s = unitScale(std::max(ha.hull->magnitude, hb.hull->magnitude));
  scaledInto(ha, s, w.a);
  scaledInto(hb, s, w.b);
  CoreClosest closest;
  closest.overlap = gjk.kind != HullPenetration::Kind::Apart;
  closest.distance = closest.overlap ? 0.0 : gjk.value * s;  // exact: s is a power of two
  const HullShape &sa = *ha.hull->shape, &sb = *hb.hull->shape;
  if (sb.faces.size() > 64) return std::nullopt;  // the face bits of offerEdgePairs
  if (!gaussMap(sa, w.a.vertices(), false, w.normalsA, w.sagsA) ||
      !gaussMap(sb, w.b.vertices(), true, w.normalsB, w.sagsB))
    return std::nullopt;
  const Axis axis = solidLeastOverlap(sa, sb, w);
  // normalsB were negated for -B; the arcs of B are those of -B (both ends negated).
  return withVerdict(
      pushedContact(w.a, 0.0, w.b, 0.0, axis.normal, closest.overlap ? -std::max(axis.overlap, 0.0) : closest.distance),
      fa, fb, s);
}

/// The contact of two hulls by GJK and the certified EPA (hull_epa.hpp), or nullopt where that is
/// unsure (touching within kGjkApart, a flat difference, rounding): the separating-axis test decides then,
/// from hullPenetration's answer, left in `p`.
std::optional<Contact> certifiedHullContact(const PlacedHull& ha, const PlacedHull& hb, const PlacedCollider::Form& fa,
                                            const PlacedCollider::Form& fb, HullPenetration& p) {
  const double m = std::max(ha.hull->magnitude, hb.hull->magnitude), s = unitScale(m);
  // Run at the world's size (the tolerances scaled instead): scaling by s is exact, so the answer
  // is the scaled pair's, brought to unit magnitude for withVerdict by exact products.
  p = hullPenetration(*ha.hull, *hb.hull, hb.hull->centroid - ha.hull->centroid, m, 1.0 / s);
  if (p.kind == HullPenetration::Kind::Apart && p.value * s >= kGjkApart)
    return withVerdict(closestContact({false, p.value * s, p.pointA * s, p.pointB * s}, 0.0, 0.0), fa, fb, s);
  if (p.kind != HullPenetration::Kind::Deep) return std::nullopt;
  Contact c;
  c.normal = p.normal;
  c.pointA = p.pointA * s;
  c.pointB = p.pointB * s;
  c.overlap = true;
  c.depth = p.value * s;
  return withVerdict(c, fa, fb, s);
}

/// The contact of two forms in the given (canonical) order.
Contact orderedContact(const PlacedCollider::Form& fa, const PlacedCollider::Form& fb) {
  const auto* ha = std::get_if<PlacedHull>(&fa);
  const auto* hb = std::get_if<PlacedHull>(&fb);
  if (ha != nullptr && hb != nullptr) {
    HullPenetration gjk;
    if (const std::optional<Contact> c = certifiedHullContact(*ha, *hb, fa, fb, gjk)) return *c;
    if (const std::optional<Contact> c = solidHullContact(*ha, *hb, fa, fb, gjk)) return *c;
  }
  Polytope a = polytopeOf(fa), b = polytopeOf(fb);
  const double m = std::max(magnitude(a), magnitude(b));
  const double s = m > 0.0 ? std::ldexp(1.0, -std::ilogb(m)) : 1.0;
  scale(a, s);
  scale(b, s);
  return withVerdict(coreContact(a, b), fa, fb, s);
}

/// Whether form y comes before form x: the lower type first, two hulls by their vertex counts,
/// centroids' bytes and vertices' bytes.
bool formBefore(const PlacedCollider::Form& y, const PlacedCollider::Form& x) {
  if (y.index() != x.index()) return y.index() < x.index();
  const auto* hy = std::get_if<PlacedHull>(&y);
  const auto* hx = std::get_if<PlacedHull>(&x);
  if (hy == nullptr || hx == nullptr) return false;  // one hull at least: both are hulls here
  const std::vector<glm::dvec3>& vy = hy->hull->vertices;
  const std::vector<glm::dvec3>& vx = hx->hull->vertices;
  if (vy.size() != vx.size()) return vy.size() < vx.size();
  // The centroids (beside the count: the vertices are read only when they tie), then the vertices.
  if (const int c = std::memcmp(&hy->hull->centroid, &hx->hull->centroid, sizeof(glm::dvec3)); c != 0) return c < 0;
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
