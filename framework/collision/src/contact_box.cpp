// Box-box contacts by closed forms (see contact_box.hpp and docs/collision.md, "Box pairs").
//
// Two parallelepipeds A = cA + sum [-1, 1] a_i and B = cB + sum [-1, 1] b_j, t = cB - cA. Their
// Minkowski difference is a zonotope whose facet normals are the 15 axes: A's face normals
// nA_i = a_{i+1} x a_{i+2}, B's nB_j, and the edge axes a_i x b_j. Along an axis L the overlap is
// (reach - |t . L|) / |L| with reach = sum |a_k . L| + sum |b_k . L|, taken without a cross
// product per term: a_k . nA_i is nA_i's determinant for k = i and 0 otherwise, and
// |a_k . (a_i x b_j)| = |nA_m . b_j| for the two m != i (likewise for b). The least overlap over the
// axes is minus the core separation s along its axis n (a to b):
//   - s < 0: the penetration depth (the zonotope's nearest facet);
//   - s > 0: a lower bound of the distance, which is the distance when the axis' facet holds the
//     nearest point, i.e. when the feature pair below meets across the gap.
// The features of axis n: for A's face, B's vertex deepest along -n and its projection on that
// face; for B's face, A's vertex deepest along n and its projection; for a_i x b_j, A's edge along
// a_i extremal in n and B's edge along b_j extremal in -n, and the closest points of their lines.
// Where the projected point lies on the feature (in the face's oblique coordinates, or within the
// edges' parameters), the two points are the witnesses (s < 0) or the closest points (s > 0),
// exactly: they are |s| apart along n and no pair of points can be nearer than a separating
// plane's gap. Otherwise a separated pair takes alternating clamps (the point of A nearest B's
// point, in A's frame, and back), certified by the support gap along their difference (the
// distance lies between the two); an overlapping one, or an uncertified one, goes to the general
// method (contact.cpp).
#include "contact_box.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace fw::collision {
namespace {

constexpr double kTouching = 1e-7;    // the least distance (unit magnitude) a clamped pair may certify
constexpr double kDecided = 1e-6;     // |s| beyond it needs no verdict check, as contact.cpp
constexpr double kOnFeature = 1e-9;   // how far past a feature's bounds (its own coordinates) a projection may lie
constexpr double kCertified = 1e-12;  // the largest distance error a clamped pair may carry (unit magnitude)
constexpr int kClampRounds = 16;      // alternating clamps before the general method takes over
constexpr int kCertifyEvery = 2;      // clamp rounds between two certificates
// An axis L = u x v (an edge axis a_i x b_j, or a face normal g_{i+1} x g_{i+2}) is kept only where
// |L|^2 > kParallel |u|^2 |v|^2 (sin^2 of the angle between the edges). The reach along an axis comes
// from identities (|a_k . (a_i x b_j)| = |nA_m . b_j|, a_k . nA_i = 0 for k != i) that hold for the
// exact cross product; the rounded one errs by ~4e-16 |u| |v|, so its direction, and the reach
// along it, err by ~4e-16 / sin: for nearly parallel edges (two boxes with a common world column)
// that made a spurious separating axis far outside the band. At sin = 1e-7 the error is 4e-9 of
// the pair's size; an edge axis left out moves the least overlap by at most sin times the size,
// 1e-7, under the verdict check's 1e-6 (kDecided); a box with an ill-conditioned face normal (a
// shear of more than 10^7) takes the general method (contact.cpp), whose reach is measured along
// each axis as computed.
constexpr double kParallel = 1e-14;

/// A core (a parallelepiped, or a segment: one generator, the others zero) with its face normals
/// n_i = g_{i+1} x g_{i+2} and dets_i = n_i . g_i (all zero for a segment), swept by a ball.
struct Box {
  glm::dvec3 centre{0.0};
  std::array<glm::dvec3, 3> g{};
  std::array<glm::dvec3, 3> n{};
  glm::dvec3 det{0.0};
  double radius = 0.0;
  int count = 3;  // generators: 3, or 1 for a segment
};

/// A form's core as a parallelepiped (an aabb's with axis half edges, a capsule's segment with
/// one), and its radius; false for every other form.
bool coreOf(const PlacedCollider::Form& f, WorldObb& core, double& radius) {
  radius = 0.0;
  if (const auto* o = std::get_if<PlacedObb>(&f)) {
    core = o->box;
  } else if (const auto* a = std::get_if<WorldAabb>(&f)) {
    core = asBox(*a);
  } else if (const auto* c = std::get_if<WorldCapsule>(&f)) {
    core.centre = (c->p1 + c->p2) * 0.5;
    core.halfEdges = {(c->p2 - c->p1) * 0.5, glm::dvec3(0.0), glm::dvec3(0.0)};
    radius = c->radius;
  } else {
    return false;
  }
  return true;
}

/// Whether the form (type y, core y, radius ry) comes before (type x, core x, radius rx) in the
/// canonical order of contact.cpp: its key (type, centre, generators, radius) compared
/// lexicographically as std::array's operator< does, element by element so that the usual pair
/// is decided by its first elements without forming the 14-number keys.
bool keyBefore(std::size_t ty, const WorldObb& y, double ry, std::size_t tx, const WorldObb& x, double rx) {
  const auto element = [](std::size_t type, const WorldObb& core, double radius, int i) {
    if (i == 0) return static_cast<double>(type);
    if (i < 4) return core.centre[i - 1];
    if (i < 13) return core.halfEdges[(i - 4) / 3][(i - 4) % 3];
    return radius;
  };
  for (int i = 0; i < 14; ++i) {
    const double ey = element(ty, y, ry, i), ex = element(tx, x, rx, i);
    if (ey < ex) return true;
    if (ex < ey) return false;
  }
  return false;
}

/// The largest |coordinate| of a core point (|c| + sum |g_i| per axis), or the radius if larger.
double magnitude(const WorldObb& core, double radius) {
  double m = radius;
  for (int k = 0; k < 3; ++k) {
    m = std::max(m, std::abs(core.centre[k]) + std::abs(core.halfEdges[0][k]) + std::abs(core.halfEdges[1][k]) +
                        std::abs(core.halfEdges[2][k]));
  }
  return m;
}

/// The power of two 2^-e that brings m (>= 0) to [1, 2), e = ilogb(m); 1 for m = 0. Read from the
/// exponent bits where m and the scale are normal numbers (the libm calls cost more than the rest of
/// the scaling), else by ldexp.
double unitScale(double m) {
  const auto bits = std::bit_cast<std::uint64_t>(m);
  const auto biased = static_cast<int>((bits >> 52) & 0x7ff);
  if (biased >= 1 && biased <= 2045) return std::bit_cast<double>(static_cast<std::uint64_t>(2046 - biased) << 52);
  return m > 0.0 ? std::ldexp(1.0, -std::ilogb(m)) : 1.0;
}

/// The core scaled by `scale` (a power of two: exact), its normals and determinants those of
/// prepare() (robust.cpp: the placed obb's own, scaled), computed the same way for the others.
Box prepared(const PlacedCollider::Form& form, const WorldObb& core, double radius, double scale) {
  Box b;
  b.centre = core.centre * scale;
  for (int i = 0; i < 3; ++i) b.g[i] = core.halfEdges[i] * scale;
  b.radius = radius * scale;
  b.count = std::holds_alternative<WorldCapsule>(form) ? 1 : 3;
  if (const auto* o = std::get_if<PlacedObb>(&form)) {
    const double s2 = scale * scale;
    for (int i = 0; i < 3; ++i) b.n[i] = o->normals[i] * s2;
    b.det = o->dets * (s2 * scale);
    return b;
  }
  for (int i = 0; i < 3; ++i) {
    b.n[i] = glm::cross(b.g[(i + 1) % 3], b.g[(i + 2) % 3]);
    b.det[i] = glm::dot(b.n[i], b.g[i]);
  }
  return b;
}

/// Whether the box is solid (as contact.cpp's solidBox): only then do the 15 axes decide alone;
/// and whether its face normals are well conditioned (kParallel).
bool solid(const Box& b) {
  const glm::dvec3 gg(glm::dot(b.g[0], b.g[0]), glm::dot(b.g[1], b.g[1]), glm::dot(b.g[2], b.g[2]));
  bool faces = true;
  for (int i = 0; i < 3; ++i) faces = faces && glm::dot(b.n[i], b.n[i]) > kParallel * gg[(i + 1) % 3] * gg[(i + 2) % 3];
  return faces && b.det[0] * b.det[0] > 1e-24 * gg[0] * gg[1] * gg[2];
}

/// +1 or -1 as the sign bit of x (branch-free: the signs of random pairs are unpredictable).
double sign(double x) { return std::copysign(1.0, x); }

/// The least-overlap axis: its overlap (minus the core separation), unit normal a to b, and index
/// (0-2: A's faces, 3-5: B's faces, 6 + 3 i + j: a_i x b_j).
struct Axis {
  double overlap = std::numeric_limits<double>::infinity();
  glm::dvec3 normal{0.0, 0.0, 1.0};
  int index = -1;
};

/// leastOverlap for a b of kCount generators (3: a box, 1: a segment), so that every loop below
/// has a constant trip count and unrolls with constant indices.
template <int kCount>
Axis leastOverlapOf(const Box& a, const Box& b) {
  const glm::dvec3 t = b.centre - a.centre;
  // ma[i][j] = |nA_i . b_j|, mb[i][j] = |a_i . nB_j| (a segment b: b_0 alone, no face normals).
  std::array<std::array<double, 3>, 3> ma{}, mb{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < kCount; ++j) ma[i][j] = std::abs(glm::dot(a.n[i], b.g[j]));
    if constexpr (kCount == 3) {
      for (int j = 0; j < 3; ++j) mb[i][j] = std::abs(glm::dot(a.g[i], b.n[j]));
    }
  }
  // The least x / |L| (x = reach - |t . L|) is the least x |x| / |L|^2 (the same order, no root),
  // compared as fractions (x|x| l2' < x'|x'| l2: no division either); selected without a branch, as
  // random pairs make every comparison unpredictable. The best starts as 1 / 0, above every axis;
  // only its x, t . L and |L|^2 are kept (L itself is formed again from its index).
  int best = -1;
  double bestKey = 1.0, bestL2 = 0.0, bestX = 0.0, bestAlong = 0.0;
  // `least` is the smallest |L|^2 an axis may have: 1e-280 (so that 1 / |L| is finite), and for an
  // edge axis kParallel |a_i|^2 |b_j|^2 (see kParallel).
  const auto offer = [&](int k, const glm::dvec3& axis, double reach, double least = 1e-280) {
    const double l2 = glm::dot(axis, axis), along = glm::dot(t, axis);
    const double x = reach - std::abs(along), key = x * std::abs(x);
    const bool better = (l2 > 1e-280) & (l2 > least) & (key * bestL2 < bestKey * l2);
    best = better ? k : best;
    bestKey = better ? key : bestKey;
    bestL2 = better ? l2 : bestL2;
    bestX = better ? x : bestX;
    bestAlong = better ? along : bestAlong;
  };
  for (int i = 0; i < 3; ++i) {
    offer(i, a.n[i], std::abs(a.det[i]) + ma[i][0] + ma[i][1] + ma[i][2]);
    if constexpr (kCount == 3) offer(3 + i, b.n[i], std::abs(b.det[i]) + mb[0][i] + mb[1][i] + mb[2][i]);
  }
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    const double ai = glm::dot(a.g[i], a.g[i]);
    for (int j = 0; j < kCount; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      offer(6 + 3 * i + j, glm::cross(a.g[i], b.g[j]), ma[i1][j] + ma[i2][j] + mb[i][j1] + mb[i][j2],
            kParallel * ai * glm::dot(b.g[j], b.g[j]));
    }
  }
  if (best < 0) return {};
  const glm::dvec3 L = best < 3   ? a.n[best]
                       : best < 6 ? b.n[best - 3]
                                  : glm::cross(a.g[(best - 6) / 3], b.g[(best - 6) % 3]);
  const double inverse = 1.0 / std::sqrt(bestL2);
  return {bestX * inverse, (bestAlong < 0.0 ? -inverse : inverse) * L, best};
}

Axis leastOverlap(const Box& a, const Box& b) {
  return b.count == 3 ? leastOverlapOf<3>(a, b) : leastOverlapOf<1>(a, b);
}

/// The box's vertex extremal along d (ties to the + side), leaving out generator `skip`.
glm::dvec3 extremal(const Box& box, const glm::dvec3& d, int skip = -1) {
  glm::dvec3 p = box.centre;
  for (int k = 0; k < 3; ++k) {
    if (k != skip) p += sign(glm::dot(box.g[k], d)) * box.g[k];
  }
  return p;
}

/// Whether point p (on a plane of the face normal to g_face) lies on that face: its oblique
/// coordinates along the other two generators within [-1, 1].
bool onFace(const Box& box, int face, const glm::dvec3& p) {
  const glm::dvec3 r = p - box.centre;
  for (int m = 0; m < 3; ++m) {
    if (m != face && !(std::abs(glm::dot(r, box.n[m])) <= (1.0 + kOnFeature) * std::abs(box.det[m]))) return false;
  }
  return true;
}

/// The parameters x, y of the closest points p + x u and q + y v of two lines; false when they
/// are parallel.
bool lineParameters(const glm::dvec3& p, const glm::dvec3& u, const glm::dvec3& q, const glm::dvec3& v, double& x,
                    double& y) {
  const glm::dvec3 r = p - q;
  const double uu = glm::dot(u, u), vv = glm::dot(v, v), uv = glm::dot(u, v);
  const double ru = glm::dot(r, u), rv = glm::dot(r, v);
  const double den = uu * vv - uv * uv;
  if (!(den > 0.0)) return false;
  x = (uv * rv - vv * ru) / den;
  y = (uu * rv - uv * ru) / den;
  return true;
}

/// The witness or closest points of the axis' feature pair, at core separation s = -overlap;
/// false where the projection misses the feature.
bool featurePoints(const Box& a, const Box& b, const Axis& axis, glm::dvec3& pointA, glm::dvec3& pointB) {
  const glm::dvec3& n = axis.normal;
  const double s = -axis.overlap;
  if (axis.index < 3) {
    pointB = extremal(b, -n);
    pointA = pointB - s * n;
    return onFace(a, axis.index, pointA);
  }
  if (axis.index < 6) {
    pointA = extremal(a, n);
    pointB = pointA + s * n;
    return onFace(b, axis.index - 3, pointB);
  }
  const int i = (axis.index - 6) / 3, j = (axis.index - 6) % 3;
  const glm::dvec3 ea = extremal(a, n, i), eb = extremal(b, -n, j);
  const glm::dvec3 &u = a.g[i], &v = b.g[j];
  double x = 0.0, y = 0.0;
  if (!lineParameters(ea, u, eb, v, x, y)) return false;
  if (!(std::abs(x) <= 1.0 + kOnFeature && std::abs(y) <= 1.0 + kOnFeature)) return false;
  pointA = ea + std::clamp(x, -1.0, 1.0) * u;
  pointB = eb + std::clamp(y, -1.0, 1.0) * v;
  return true;
}

/// The point of the box nearest q (a point of the box in any case): q's coordinates along each
/// generator clamped to [-1, 1], then the free ones (not clamped) solved again from the clamped
/// feature's origin, so that edges a rounding off orthogonal (float frames) cost no accuracy.
/// `edge` receives the edge the point is on when one coordinate alone is free.
/// An edge origin + [-1, 1] g[axis] of a box (axis -1: the point is not inside an edge).
struct Edge {
  glm::dvec3 origin{0.0};
  int axis = -1;
};

glm::dvec3 clamped(const Box& box, const glm::dvec3& q, Edge& edge) {
  const glm::dvec3 r = q - box.centre;
  glm::dvec3 origin = box.centre;
  std::array<int, 3> free{};
  int nFree = 0;
  for (int k = 0; k < 3; ++k) {
    const double gg = glm::dot(box.g[k], box.g[k]);
    if (!(gg > 0.0)) continue;  // a segment's missing generators
    const double x = glm::dot(r, box.g[k]) / gg;
    if (x >= 1.0 || x <= -1.0) {
      origin += (x > 0.0 ? 1.0 : -1.0) * box.g[k];
    } else {
      free[nFree++] = k;
    }
  }
  edge = {origin, nFree == 1 ? free[0] : -1};
  if (nFree == 3) return q;  // inside
  const glm::dvec3 w = q - origin;
  if (nFree == 0) return origin;
  const glm::dvec3& u = box.g[free[0]];
  if (nFree == 1) return origin + std::clamp(glm::dot(w, u) / glm::dot(u, u), -1.0, 1.0) * u;
  // Two free coordinates: the projection on the face's plane, in its oblique coordinates.
  const glm::dvec3& v = box.g[free[1]];
  const double uu = glm::dot(u, u), vv = glm::dot(v, v), uv = glm::dot(u, v), wu = glm::dot(w, u), wv = glm::dot(w, v);
  const double den = uu * vv - uv * uv;
  const double x = std::clamp((wu * vv - wv * uv) / den, -1.0, 1.0),
               y = std::clamp((wv * uu - wu * uv) / den, -1.0, 1.0);
  return origin + x * u + y * v;
}

/// The closest points of segments p + [-1, 1] u and q + [-1, 1] v: the lines' parameters, x
/// clamped, y from it (clamped), then x again from y where y was clamped.
bool segmentPoints(const glm::dvec3& u, const glm::dvec3& p, const glm::dvec3& v, const glm::dvec3& q,
                   glm::dvec3& pointP, glm::dvec3& pointQ) {
  double x = 0.0, y = 0.0;
  if (!lineParameters(p, u, q, v, x, y)) return false;
  x = std::clamp(x, -1.0, 1.0);
  y = glm::dot(p + x * u - q, v) / glm::dot(v, v);
  if (std::abs(y) > 1.0) {
    y = std::clamp(y, -1.0, 1.0);
    x = std::clamp(glm::dot(q + y * v - p, u) / glm::dot(u, u), -1.0, 1.0);
  }
  pointP = p + x * u;
  pointQ = q + y * v;
  return true;
}

/// Whether the points of separated boxes are their closest points to within kCertified: the
/// support gap along their difference (a lower bound of the distance) is that near their distance.
bool certified(const Box& a, const Box& b, const glm::dvec3& pointA, const glm::dvec3& pointB) {
  const glm::dvec3 w = pointB - pointA;
  const double d = glm::length(w);
  if (!(d >= kTouching)) return false;
  const glm::dvec3 u = w / d;
  double gap = glm::dot(b.centre - a.centre, u);
  for (int k = 0; k < 3; ++k) gap -= std::abs(glm::dot(a.g[k], u)) + std::abs(glm::dot(b.g[k], u));
  return d - gap <= kCertified;
}

/// The closest points of separated boxes by alternating clamps from B's vertex deepest along -n,
/// certified every kCertifyEvery rounds and where they stop moving; false when none certifies.
bool clampedPoints(const Box& a, const Box& b, const glm::dvec3& n, glm::dvec3& pointA, glm::dvec3& pointB) {
  pointB = extremal(b, -n);
  for (int round = 1; round <= kClampRounds; ++round) {
    Edge ea, eb;
    pointA = clamped(a, pointB, ea);
    const glm::dvec3 next = clamped(b, pointA, eb);
    const bool still = next == pointB;
    pointB = next;
    if ((still || round % kCertifyEvery == 0) && certified(a, b, pointA, pointB)) return true;
    // On two edges, where the clamps converge slowest: their closest points directly.
    if (ea.axis >= 0 && eb.axis >= 0 &&
        segmentPoints(a.g[ea.axis], ea.origin, b.g[eb.axis], eb.origin, pointA, pointB) &&
        certified(a, b, pointA, pointB))
      return true;
    if (still) return false;
  }
  return false;
}

/// The contact of a solid box a and a box or segment core b at unit magnitude, in canonical order,
/// without the verdict check: the cores' separation and points, then b's radius. `index` receives
/// the least-overlap axis' index where its features gave the points, else -1.
std::optional<Contact> unitContact(const Box& a, const Box& b, int& index) {
  const Axis axis = leastOverlap(a, b);
  index = -1;
  if (axis.index < 0) return std::nullopt;
  Contact c;
  c.normal = axis.normal;
  double s = -axis.overlap;  // the core separation
  if (featurePoints(a, b, axis, c.pointA, c.pointB)) {
    index = axis.index;
  } else {
    if (s < 0.0 || !clampedPoints(a, b, axis.normal, c.pointA, c.pointB)) return std::nullopt;
    s = glm::length(c.pointB - c.pointA);
    c.normal = (c.pointB - c.pointA) / s;
  }
  s -= b.radius;
  c.pointB -= b.radius * c.normal;
  c.overlap = s < 0.0;
  c.depth = c.overlap ? -s : 0.0;
  c.distance = c.overlap ? 0.0 : s;
  return c;
}

/// The contact of the two forms in the given (canonical) order: a a box, b a box or a capsule.
std::optional<Contact> orderedBoxContact(const PlacedCollider::Form& fa, const WorldObb& ca,
                                         const PlacedCollider::Form& fb, const WorldObb& cb, double rb, int& index) {
  index = -1;
  const double m = std::max(magnitude(ca, 0.0), magnitude(cb, rb));
  const double scale = unitScale(m);  // a power of two: exact
  const Box a = prepared(fa, ca, 0.0, scale), b = prepared(fb, cb, rb, scale);
  const bool segment = fb.index() == static_cast<std::size_t>(ShapeType::Capsule);
  if (!solid(a) || (!segment && !solid(b))) return std::nullopt;
  std::optional<Contact> c = unitContact(a, b, index);
  if (!c) return std::nullopt;
  // The verdict is robust's, as in contact.cpp: rechecked only within kDecided of touching.
  if (!(std::abs(c->separation()) >= kDecided)) {
    const bool verdict = collides(fa, fb);
    if (verdict != c->overlap) {
      c->overlap = verdict;
      c->depth = 0.0;
      c->distance = 0.0;
    }
  }
  const double back = 1.0 / scale;
  c->depth *= back;
  c->distance *= back;
  c->pointA *= back;
  c->pointB *= back;
  return c;
}

/// boxContact(fa, fb), with the canonical order (`swapped`: it is (fb, fa)) and the axis of
/// orderedBoxContact in it.
std::optional<Contact> orderedOrMirrored(const PlacedCollider::Form& fa, const PlacedCollider::Form& fb, bool& swapped,
                                         int& axis) {
  WorldObb ca, cb;
  double ra = 0.0, rb = 0.0;
  const auto capsule = static_cast<std::size_t>(ShapeType::Capsule);
  if ((fa.index() == capsule && fb.index() == capsule) || !coreOf(fa, ca, ra) || !coreOf(fb, cb, rb))
    return std::nullopt;
  // In canonical order a box (aabb, obb) comes before a capsule (contact.cpp's key starts with the type).
  swapped = keyBefore(fb.index(), cb, rb, fa.index(), ca, ra);
  if (swapped) {
    const std::optional<Contact> c = orderedBoxContact(fb, cb, fa, ca, ra, axis);
    return c ? std::optional<Contact>(mirrored(*c)) : std::nullopt;
  }
  return orderedBoxContact(fa, ca, fb, cb, rb, axis);
}

}  // namespace

BoxContact boxContactOf(const PlacedCollider::Form& fa, const PlacedCollider::Form& fb) {
  BoxContact out;
  out.contact = orderedOrMirrored(fa, fb, out.swapped, out.axis);
  if (!out.contact) out.axis = -1;
  return out;
}

std::optional<Contact> boxContact(const PlacedCollider::Form& fa, const PlacedCollider::Form& fb) {
  bool swapped = false;
  int axis = -1;
  return orderedOrMirrored(fa, fb, swapped, axis);
}

}  // namespace fw::collision
