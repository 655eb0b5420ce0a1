// GJK distance decision between two convex hulls of a few points, each swept by a ball.
// A cylinder's core is its segment plus an elliptic disk: only its support function differs
// (coreSupport), and a curved core takes more iterations to close the bounds (kMaxCurvedIterations).
//
// The Minkowski difference D = A - B is explored through its support function
// s_D(d) = s_A(d) - s_B(-d). Each iteration keeps a simplex W of D points and the point v of conv(W)
// nearest the origin; then
//   upper bound: dist(A, B) <= |v|                 (v is a point of D)
//   lower bound: dist(A, B) >= v.w / |v|,  w = s_D(-v)   (the plane through w normal to v bounds D)
// so the decision "dist <= R" is made as soon as one bound settles it. When the bounds meet to within
// kGapTolerance * scale (scale = largest |coordinate| + 1) the upper bound decides: the answer can
// then only be wrong in that sliver, ~1e-10 of the band (docs/collision.md). Everything is in double
// precision from float inputs (products of floats are exact in double).
#include "fw/collision/pair_tests.hpp"

#include <algorithm>
#include <cmath>

namespace fw::collision {
namespace {

constexpr double kGapTolerance = 1e-11;
constexpr int kMaxIterations = 64;
constexpr int kMaxCurvedIterations = 512;
// Magnitudes above kSafeMax are scaled down (every intermediate stays in range below it); below
// kSafeMin = 1 scaled up, so that the tolerance kGapTolerance * (magnitude + 1) is relative to the
// pair's size at every scale (tiny shapes are judged as finely as unit ones).
constexpr double kSafeMax = 0x1p100;
constexpr double kSafeMin = 1.0;

bool hullsWithinScaled(const ConvexHull& a, const ConvexHull& b, double radius, double longest);

/// The disk's reach |u| + |v| (0 for every shape but a cylinder).
double diskReach(const ConvexHull& h) { return glm::length(h.diskU) + glm::length(h.diskV); }

/// How many GJK iterations a pair may take: more when a core is curved.
int iterationLimit(const ConvexHull& a, const ConvexHull& b) {
  return diskReach(a) > 0.0 || diskReach(b) > 0.0 ? kMaxCurvedIterations : kMaxIterations;
}

glm::dvec3 vertexSupport(const ConvexHull& h, const glm::dvec3& d) {
  const std::span<const glm::dvec3> p = h.vertices();
  std::size_t best = 0;
  double bestDot = glm::dot(p[0], d);
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double t = glm::dot(p[i], d);
    if (t > bestDot) {
      bestDot = t;
      best = i;
    }
  }
  return p[best];
}

}  // namespace

glm::dvec3 coreSupport(const ConvexHull& h, const glm::dvec3& d) {
  const glm::dvec3 p = vertexSupport(h, d);
  if (h.diskU == glm::dvec3(0.0) && h.diskV == glm::dvec3(0.0)) return p;
  return p + diskSupport(h.diskU, h.diskV, d);
}

namespace {

glm::dvec3 support(const ConvexHull& h, const glm::dvec3& d) { return coreSupport(h, d); }

/// A simplex of up to 4 points of D.
struct Simplex {
  std::array<glm::dvec3, 4> p{};
  int n = 0;
};

/// The nearest to the origin of several candidate points, with the simplex each was found on.
struct Nearest {
  double distance2 = std::numeric_limits<double>::infinity();
  glm::dvec3 point{};
  Simplex simplex;
  bool found = false;  // whether any candidate was kept
  /// Keeps q (found on simplex t) when it is strictly nearer than the best so far.
  void offer(const glm::dvec3& q, const Simplex& t) {
    const double d = glm::dot(q, q);
    if (d < distance2) {
      distance2 = d;
      point = q;
      simplex = t;
      found = true;
    }
  }
};

/// Nearest point to the origin on segment ab; reduces s to the supporting vertices.
glm::dvec3 nearestSegment(const glm::dvec3 a, const glm::dvec3 b, Simplex& s) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? -glm::dot(a, ab) / len2 : 0.0;
  if (t <= 0.0) {
    s.p[0] = a;
    s.n = 1;
    return a;
  }
  if (t >= 1.0) {
    s.p[0] = b;
    s.n = 1;
    return b;
  }
  s.p[0] = a;
  s.p[1] = b;
  s.n = 2;
  return a + ab * t;
}

/// Nearest point to the origin on triangle abc (Ericson, Real-Time Collision Detection 5.1.5, with
/// p = 0); a degenerate (collinear) triangle falls back to its three edges.
glm::dvec3 nearestTriangle(const glm::dvec3 a, const glm::dvec3 b, const glm::dvec3 c, Simplex& s) {
  const glm::dvec3 ab = b - a, ac = c - a;
  const glm::dvec3 n = glm::cross(ab, ac);
  const double n2 = glm::dot(n, n);
  if (!(n2 > 1e-24 * glm::dot(ab, ab) * glm::dot(ac, ac))) {
    Nearest nearest;
    Simplex tmp;
    const glm::dvec3 pts[3] = {a, b, c};
    for (int i = 0; i < 3; ++i) nearest.offer(nearestSegment(pts[i], pts[(i + 1) % 3], tmp), tmp);
    s = nearest.simplex;
    return nearest.point;
  }
  // The simplex is reduced to the feature the nearest point lies on: one vertex or one edge p->q.
  const auto vertex = [&s](const glm::dvec3& p) {
    s.p[0] = p;
    s.n = 1;
    return p;
  };
  const auto edge = [&s](const glm::dvec3& p, const glm::dvec3& q, double t) {
    s.p[0] = p;
    s.p[1] = q;
    s.n = 2;
    return p + t * (q - p);
  };
  const glm::dvec3 ap = -a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0) return vertex(a);
  const glm::dvec3 bp = -b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3) return vertex(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return edge(a, b, d1 / (d1 - d3));
  const glm::dvec3 cp = -c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6) return vertex(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return edge(a, c, d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return edge(b, c, (d4 - d3) / ((d4 - d3) + (d5 - d6)));
  // Inside the face: the projection of the origin on the plane.
  s.p[0] = a;
  s.p[1] = b;
  s.p[2] = c;
  s.n = 3;
  return n * (glm::dot(a, n) / n2);
}

/// Nearest point to the origin on tetrahedron abcd. Returns false (and leaves the simplex whole)
/// when the origin is strictly inside a solid tetrahedron.
bool nearestTetrahedron(Simplex& s, glm::dvec3& v) {
  const glm::dvec3 a = s.p[0], b = s.p[1], c = s.p[2], d = s.p[3];
  // Faces and the vertex opposite each.
  const glm::dvec3 face[4][3] = {{a, b, c}, {a, c, d}, {a, d, b}, {b, d, c}};
  const glm::dvec3 opposite[4] = {d, b, c, a};
  bool inside = true;
  bool candidate[4];
  for (int f = 0; f < 4; ++f) {
    const glm::dvec3 n = glm::cross(face[f][1] - face[f][0], face[f][2] - face[f][0]);
    const double signOrigin = glm::dot(-face[f][0], n);
    const double signOpposite = glm::dot(opposite[f] - face[f][0], n);
    // The origin is on the opposite vertex's side only when both are strictly non-zero and agree;
    // a flat tetrahedron makes every face a candidate, which is right.
    candidate[f] = !(signOrigin * signOpposite > 0.0);
    inside = inside && !candidate[f];
  }
  if (inside) return false;
  Nearest nearest;
  for (int f = 0; f < 4; ++f) {
    if (!candidate[f]) continue;
    Simplex t;
    const glm::dvec3 q = nearestTriangle(face[f][0], face[f][1], face[f][2], t);
    nearest.offer(q, t);
  }
  if (nearest.found) v = nearest.point;
  s = nearest.simplex;
  return true;
}

/// The hull scaled by s (a power of two: exact, unless a coordinate falls below 2^-1022 * s).
ConvexHull scaledHull(const ConvexHull& h, double s) {
  ConvexHull out = h;
  for (glm::dvec3& p : out.vertices()) p *= s;
  out.radius *= s;
  out.diskU *= s;
  out.diskV *= s;
  return out;
}

/// Largest |coordinate| or radius of the two hulls.
double maxMagnitude(const ConvexHull& a, const ConvexHull& b) {
  double m = std::max(a.radius, b.radius);
  for (const ConvexHull* h : {&a, &b}) {
    for (const glm::dvec3& p : h->vertices()) m = std::max({m, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    for (const glm::dvec3& p : {h->diskU, h->diskV}) m = std::max({m, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  }
  return m;
}

}  // namespace

bool intersects(const PlacedHull& a, const PlacedHull& b) {
  // As hullsWithin(toHull(a), toHull(b)), on the same vertices: storage reused, contents set here.
  thread_local ConvexHull ha, hb;
  ha.many.assign(a.hull->vertices.begin(), a.hull->vertices.end());
  hb.many.assign(b.hull->vertices.begin(), b.hull->vertices.end());
  return hullsWithin(ha, hb);
}

bool hullsWithin(const ConvexHull& a, const ConvexHull& b) {
  const double radius = a.radius + b.radius;
  double longest = 0.0;
  for (const glm::dvec3& p : a.vertices()) longest = std::max(longest, glm::length(p));
  for (const glm::dvec3& p : b.vertices()) longest = std::max(longest, glm::length(p));
  longest += std::max(diskReach(a), diskReach(b));
  // Range: the triangle and tetrahedron steps form products of up to six lengths (and 1e-24 times
  // four), so they are only safe for magnitudes up to 2^100; below 1 the tolerance's "+ 1" would make
  // it absolute. Outside [1, 2^100] (finite floats reach world coordinates of ~1e77 and ~1e-76) both
  // hulls are scaled by an exact power of two that brings the largest magnitude to [1, 2): the
  // verdict is scale-invariant and the tolerance stays relative.
  const double magnitude = std::max(longest, radius);
  if (!(magnitude <= kSafeMax) || (magnitude < kSafeMin && magnitude > 0.0)) {
    const double m = maxMagnitude(a, b);
    if (m > 0.0 && std::isfinite(m)) {
      const double s = std::ldexp(1.0, -std::ilogb(m));
      const ConvexHull as = scaledHull(a, s), bs = scaledHull(b, s);
      return hullsWithinScaled(as, bs, as.radius + bs.radius,
                               std::isfinite(longest) ? longest * s : maxMagnitude(as, bs) * std::sqrt(3.0));
    }
  }
  return hullsWithinScaled(a, b, radius, longest);
}

namespace {

bool hullsWithinScaled(const ConvexHull& a, const ConvexHull& b, double radius, double longest) {
  const double scale = longest + 1.0 + radius;
  const double tolerance = kGapTolerance * scale;

  Simplex s;
  glm::dvec3 v = a.vertices()[0] - b.vertices()[0];
  s.p[0] = v;
  s.n = 1;
  double lower = 0.0;
  for (int iter = 0, limit = iterationLimit(a, b); iter < limit; ++iter) {
    const double vv = glm::dot(v, v);
    const double upper = std::sqrt(vv);
    if (upper <= radius) return true;
    if (upper <= tolerance) return true;  // touching to within rounding: in band either way
    const glm::dvec3 w = support(a, -v) - support(b, v);
    const double vw = glm::dot(v, w);
    lower = std::max(lower, vw / upper);
    if (lower > radius) return false;
    if (upper - lower <= tolerance) return upper <= radius + tolerance;
    // w must be new; a repeat means no progress is possible at this precision.
    for (int i = 0; i < s.n; ++i) {
      if (s.p[i] == w) return upper <= radius + tolerance;
    }
    s.p[s.n++] = w;
    switch (s.n) {
      case 2: v = nearestSegment(s.p[0], s.p[1], s); break;
      case 3: v = nearestTriangle(s.p[0], s.p[1], s.p[2], s); break;
      default:
        if (!nearestTetrahedron(s, v)) return true;  // origin inside D: overlap
        break;
    }
  }
  // Not converged (does not happen on the tested families): decide on the midpoint of the bounds.
  return 0.5 * (lower + glm::length(v)) <= radius;
}

}  // namespace

namespace {

/// Barycentric coordinates of v, a point of conv(s), over the reduced simplex s (1 to 3 points).
/// A triangle's come from cross products (sub-areas over the area, both along the normal), not
/// from its Gram matrix: a sliver of D (a long edge beside a short one, as a long segment against
/// a small box gives) squares the Gram matrix's condition number, and the points' error along the
/// long edge grows with it (docs/collision.md, "How robust computes it").
std::array<double, 3> barycentric(const Simplex& s, const glm::dvec3& v) {
  const glm::dvec3 e1 = s.p[1] - s.p[0], e2 = s.p[2] - s.p[0], q = v - s.p[0];
  if (s.n == 2) {
    const double len2 = glm::dot(e1, e1);
    const double t = len2 > 0.0 ? std::clamp(glm::dot(q, e1) / len2, 0.0, 1.0) : 0.0;
    return {1.0 - t, t, 0.0};
  }
  if (s.n == 3) {
    const glm::dvec3 n = glm::cross(e1, e2);
    const double n2 = glm::dot(n, n);
    if (n2 > 0.0) {
      const double u = glm::dot(glm::cross(q, e2), n) / n2, w = glm::dot(glm::cross(e1, q), n) / n2;
      return {1.0 - u - w, u, w};
    }
  }
  return {1.0, 0.0, 0.0};
}

}  // namespace

// The same iteration as hullsWithinScaled, run to convergence. Each simplex point's A and B
// supports sit in a pool of four slots (slot[i] is point i's; matched by value after every
// reduction), so that the nearest point v = sum l_i w_i of D gives pointA = sum l_i a_i and
// pointB = sum l_i b_i. Rounding can make the iteration cycle near a face: it stops when |v| no
// longer falls, and answers with the nearest state seen.
CoreClosest closestCorePoints(const ConvexHull& a, const ConvexHull& b) {
  struct Support {
    glm::dvec3 pa, pb;
  };
  std::array<Support, 4> pool{};
  std::array<int, 4> slot{};
  pool[0] = {a.vertices()[0], b.vertices()[0]};
  const double tolerance = 1e-13 * (maxMagnitude(a, b) + 1.0);
  Simplex s;
  s.p[0] = pool[0].pa - pool[0].pb;
  s.n = 1;
  glm::dvec3 v = s.p[0];
  CoreClosest best;
  double bestVV = std::numeric_limits<double>::infinity();
  for (int iter = 0, limit = iterationLimit(a, b); iter < limit; ++iter) {
    const double vv = glm::dot(v, v);
    if (!(vv < bestVV)) break;  // no progress: rounding has reached the nearest point
    bestVV = vv;
    if (std::sqrt(vv) <= tolerance) return {true, 0.0, {}, {}};
    const std::array<double, 3> l = barycentric(s, v);
    best.pointA = glm::dvec3(0.0);
    best.pointB = glm::dvec3(0.0);
    for (int i = 0; i < s.n && i < 3; ++i) {
      best.pointA += l[i] * pool[slot[i]].pa;
      best.pointB += l[i] * pool[slot[i]].pb;
    }
    const glm::dvec3 pa = support(a, -v), pb = support(b, v);
    const glm::dvec3 w = pa - pb;
    // w no nearer along v (relatively, or to within the absolute tolerance): v is the nearest point.
    if (vv - glm::dot(v, w) <= std::max(1e-12 * vv, tolerance * std::sqrt(vv))) break;
    bool repeat = false;
    int used = 0;
    for (int i = 0; i < s.n; ++i) {
      repeat = repeat || s.p[i] == w;
      used |= 1 << slot[i];
    }
    if (repeat) break;
    int free = 0;
    while ((used >> free) & 1) ++free;
    pool[free] = {pa, pb};
    slot[s.n] = free;
    s.p[s.n++] = w;
    const Simplex before = s;
    const std::array<int, 4> beforeSlot = slot;
    switch (s.n) {
      case 2: v = nearestSegment(s.p[0], s.p[1], s); break;
      case 3: v = nearestTriangle(s.p[0], s.p[1], s.p[2], s); break;
      default:
        if (!nearestTetrahedron(s, v)) return {true, 0.0, {}, {}};
        break;
    }
    for (int i = 0; i < s.n; ++i) {
      for (int k = 0; k < before.n; ++k) {
        if (before.p[k] == s.p[i]) slot[i] = beforeSlot[k];
      }
    }
  }
  best.distance = glm::length(best.pointA - best.pointB);
  return best;
}

}  // namespace fw::collision
