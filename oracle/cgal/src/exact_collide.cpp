// The exact collision oracle (see oracle.hpp for the definitions of the verdict and the band).
//
// Numbers: every float of the input is a dyadic rational; CGAL::Gmpzf (exact arbitrary-precision
// binary floating point, no division) holds sums and products of them exactly, so world points and
// composed matrices are exact. The squared distance between two cores is an exact quotient of two
// Gmpzf, found by certificates in that same number type (certifiedDistance): the candidate simplex
// of the Minkowski difference D = A - B nearest the origin is chosen in double (all simplices for
// small D, the faces of CGAL's hull of D otherwise), then proved exactly (barycentrics >= 0 and
// the KKT condition x . (d - x) >= 0 for every point d of D); dist = 0 is proved by an exact
// separating-axis test over all cross products of edge directions (complete: D is a zonotope) or
// by an exact zero point of a flat D. CGAL::Polytope_distance_d (an exact QP solver, practically
// endless on some far near-parallel inputs) is only the last resort; ORACLE_CGAL_STATS=1 prints
// how often it is reached, ORACLE_CGAL_DEBUG=1 the leaf types of each such pair.
//
// Speed: a leaf pair whose double bounding boxes (inflated by the radii and by a rounding margin)
// are further apart than 2 delta is certainly separated and outside the band: no QP is needed.
#include "oracle/cgal/oracle.hpp"

#include "fw/base/error.hpp"

#include <CGAL/Gmpzf.h>
#include <CGAL/Homogeneous.h>
#include <CGAL/Polytope_distance_d.h>
#include <CGAL/Polytope_distance_d_traits_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

namespace oracle::cgal {
namespace {

using fw::collision::Collider;
using fw::collision::ShapeType;
using NT = CGAL::Gmpzf;
using K = CGAL::Homogeneous<NT>;
using ExactPoint = K::Point_3;
using Traits = CGAL::Polytope_distance_d_traits_3<K, NT, NT>;
using Distance = CGAL::Polytope_distance_d<Traits>;

/// An exact affine matrix: rows 0..2, columns 0..3 (column 3 is the translation).
struct Affine {
  std::array<std::array<NT, 4>, 3> m;
};

Affine toAffine(const glm::mat4& w) {
  Affine a;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) a.m[r][c] = NT(static_cast<double>(w[c][r]));
  }
  return a;
}

Affine compose(const Affine& p, const Affine& q) {
  Affine out;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      NT s = c == 3 ? p.m[r][3] : NT(0);
      for (int k = 0; k < 3; ++k) s = s + p.m[r][k] * q.m[k][c];
      out.m[r][c] = s;
    }
  }
  return out;
}

std::array<NT, 3> apply(const Affine& a, double x, double y, double z) {
  std::array<NT, 3> out;
  const NT p[3] = {NT(x), NT(y), NT(z)};
  for (int r = 0; r < 3; ++r) out[r] = a.m[r][0] * p[0] + a.m[r][1] * p[1] + a.m[r][2] * p[2] + a.m[r][3];
  return out;
}

/// One convex leaf: exact core points, exact squared radius, and double copies for the filters.
struct Leaf {
  std::vector<std::array<NT, 3>> points;
  NT radius2{0};
  double radius = 0.0;
  std::vector<glm::dvec3> approx;  // the points in double (rounded)
  ShapeType type = ShapeType::Point;
  // For the erosion (double): obb centre and half edges; aabb bounds.
  glm::dvec3 centre{0.0};
  std::array<glm::dvec3, 3> halfEdges{};
};

glm::dvec3 toDouble(const std::array<NT, 3>& p) {
  return {CGAL::to_double(p[0]), CGAL::to_double(p[1]), CGAL::to_double(p[2])};
}

void finish(Leaf& leaf) {
  leaf.approx.clear();
  for (const auto& p : leaf.points) leaf.approx.push_back(toDouble(p));
}

NT maxColumn2(const Affine& a) {
  NT best(0);
  for (int c = 0; c < 3; ++c) {
    const NT s = a.m[0][c] * a.m[0][c] + a.m[1][c] * a.m[1][c] + a.m[2][c] * a.m[2][c];
    if (s > best) best = s;
  }
  return best;
}

Leaf makeLeaf(const Collider& c, const Affine& w) {
  Leaf leaf;
  leaf.type = c.type;
  auto at = [&](const glm::vec3& p) { return apply(w, p.x, p.y, p.z); };
  auto setRadius = [&](float r) {
    leaf.radius2 = NT(static_cast<double>(r)) * NT(static_cast<double>(r)) * maxColumn2(w);
    leaf.radius = std::sqrt(CGAL::to_double(leaf.radius2));
  };
  switch (c.type) {
    case ShapeType::Point: leaf.points.push_back(at(c.asPoint().position)); break;
    case ShapeType::Sphere: {
      const fw::collision::Sphere s = c.asSphere();
      leaf.points.push_back(at(s.centre));
      setRadius(s.radius);
      break;
    }
    case ShapeType::Capsule: {
      const fw::collision::Capsule s = c.asCapsule();
      leaf.points.push_back(at(s.p1));
      leaf.points.push_back(at(s.p2));
      setRadius(s.radius);
      break;
    }
    case ShapeType::Aabb:
    case ShapeType::Obb: {
      glm::vec3 bmin, bmax;
      if (c.type == ShapeType::Aabb) {
        const fw::collision::Aabb box = c.asAabb();
        bmin = box.min, bmax = box.max;
      } else {
        const fw::collision::Obb box = c.asObb();
        bmin = box.min, bmax = box.max;
      }
      std::array<std::array<NT, 3>, 8> corners;
      for (int k = 0; k < 8; ++k) {
        corners[k] = apply(w, (k & 1) ? bmax.x : bmin.x, (k & 2) ? bmax.y : bmin.y, (k & 4) ? bmax.z : bmin.z);
      }
      if (c.type == ShapeType::Obb) {
        leaf.points.assign(corners.begin(), corners.end());
      } else {
        std::array<NT, 3> lo = corners[0], hi = corners[0];
        for (const auto& q : corners) {
          for (int i = 0; i < 3; ++i) {
            if (q[i] < lo[i]) lo[i] = q[i];
            if (hi[i] < q[i]) hi[i] = q[i];
          }
        }
        for (int k = 0; k < 8; ++k) leaf.points.push_back({(k & 1) ? hi[0] : lo[0], (k & 2) ? hi[1] : lo[1], (k & 4) ? hi[2] : lo[2]});
      }
      finish(leaf);
      const glm::dvec3 c0 = leaf.approx[0];
      leaf.centre = (leaf.approx[0] + leaf.approx[7]) * 0.5;
      leaf.halfEdges = {(leaf.approx[1] - c0) * 0.5, (leaf.approx[2] - c0) * 0.5, (leaf.approx[4] - c0) * 0.5};
      return leaf;
    }
    case ShapeType::Bvh: break;
  }
  finish(leaf);
  return leaf;
}

void collectLeaves(const Collider& c, const Affine& parent, std::vector<Leaf>& out) {
  const Affine w = compose(parent, toAffine(c.world));
  if (c.type == ShapeType::Bvh) {
    for (const Collider& child : c.children) collectLeaves(child, w, out);
  } else {
    out.push_back(makeLeaf(c, w));
  }
}

Affine identity() {
  Affine a;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) a.m[r][c] = NT(r == c ? 1 : 0);
  }
  return a;
}

/// Depth of the origin inside conv(points) (>= 0; 0 when the hull is flat): the smallest distance
/// from the origin to a facet plane, from CGAL's convex hull (exact predicates, double planes).
double depthInside(const std::vector<glm::dvec3>& pts) {
  using E = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<E::Point_3> p;
  p.reserve(pts.size());
  for (const glm::dvec3& q : pts) p.emplace_back(q.x, q.y, q.z);
  // Full-dimensional? (exact predicates)
  std::size_t i1 = 1, i2 = 0, i3 = 0;
  while (i1 < p.size() && p[i1] == p[0]) ++i1;
  if (i1 >= p.size()) return 0.0;
  for (i2 = i1 + 1; i2 < p.size() && CGAL::collinear(p[0], p[i1], p[i2]); ++i2) {}
  if (i2 >= p.size()) return 0.0;
  for (i3 = i2 + 1; i3 < p.size() && CGAL::coplanar(p[0], p[i1], p[i2], p[i3]); ++i3) {}
  if (i3 >= p.size()) return 0.0;
  CGAL::Surface_mesh<E::Point_3> hull;
  CGAL::convex_hull_3(p.begin(), p.end(), hull);
  double depth = std::numeric_limits<double>::infinity();
  for (auto f : hull.faces()) {
    std::array<glm::dvec3, 3> v{};
    int k = 0;
    for (auto vd : CGAL::vertices_around_face(hull.halfedge(f), hull)) {
      if (k < 3) {
        const E::Point_3& q = hull.point(vd);
        v[k] = {q.x(), q.y(), q.z()};
      }
      ++k;
    }
    const glm::dvec3 n = glm::cross(v[1] - v[0], v[2] - v[0]);
    const double len = glm::length(n);
    if (!(len > 0.0)) continue;
    depth = std::min(depth, std::abs(glm::dot(v[0], n)) / len);
  }
  return std::isfinite(depth) ? depth : 0.0;
}

// ---- Exact certificates (tried before the QP) -------------------------------------------------
using Vec = std::array<NT, 3>;

Vec sub(const Vec& p, const Vec& q) { return {p[0] - q[0], p[1] - q[1], p[2] - q[2]}; }
NT dot(const Vec& p, const Vec& q) { return p[0] * q[0] + p[1] * q[1] + p[2] * q[2]; }
Vec cross(const Vec& p, const Vec& q) {
  return {p[1] * q[2] - p[2] * q[1], p[2] * q[0] - p[0] * q[2], p[0] * q[1] - p[1] * q[0]};
}
bool isZero(const Vec& p) { return CGAL::is_zero(p[0]) && CGAL::is_zero(p[1]) && CGAL::is_zero(p[2]); }

/// The exact squared distance num / den between two cores, when a certificate settles it.
struct ExactDistance {
  NT num{0};
  NT den{1};
};

/// A simplex of D = A - B (1 to 3 points), as index pairs (i into A, j into B).
struct Simplex {
  int n = 0;
  std::array<std::pair<int, int>, 3> v{};
  double norm2 = 0.0;
};

/// The edge directions of a core (a box: its 3 edges; a segment: its direction; a point: none).
std::vector<Vec> edgeDirections(const std::vector<Vec>& pts, ShapeType type) {
  if ((type == ShapeType::Obb || type == ShapeType::Aabb) && pts.size() == 8) {
    return {sub(pts[1], pts[0]), sub(pts[2], pts[0]), sub(pts[4], pts[0])};
  }
  if (pts.size() == 2) return {sub(pts[1], pts[0])};
  return {};
}

/// Min-norm point of conv(D) by double search over simplices, then exact KKT verification:
/// x = X / det is in conv(D) (exact barycentrics >= 0) and det (X . d) >= X . X for every d in D.
/// Origin inside D: an exact separating-axis test over a complete axis set finds no separation.
std::optional<ExactDistance> certifiedDistance(const std::vector<Vec>& A, ShapeType ta, const std::vector<Vec>& B,
                                               ShapeType tb) {
  const std::size_t na = A.size(), nb = B.size();
  std::vector<glm::dvec3> d;
  std::vector<std::pair<int, int>> idx;
  d.reserve(na * nb);
  for (std::size_t i = 0; i < na; ++i) {
    for (std::size_t j = 0; j < nb; ++j) {
      d.push_back(toDouble(A[i]) - toDouble(B[j]));
      idx.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  }
  const std::size_t n = d.size();
  const double tol = 1e-9;
  std::vector<Simplex> cands;
  auto push = [&](Simplex s) { cands.push_back(s); };
  // Candidate simplices: all points, pairs, triples (D has at most 64 points; triples only when
  // small, else from CGAL's hull of D).
  for (std::size_t i = 0; i < n; ++i) push({1, {idx[i]}, glm::dot(d[i], d[i])});
  auto pairCand = [&](std::size_t i, std::size_t j) {
    const glm::dvec3 e = d[j] - d[i];
    const double den = glm::dot(e, e);
    if (!(den > 0.0)) return;
    const double t = -glm::dot(d[i], e) / den;
    if (t < -tol || t > 1.0 + tol) return;
    const glm::dvec3 x = d[i] + t * e;
    push({2, {idx[i], idx[j]}, glm::dot(x, x)});
  };
  auto triCand = [&](std::size_t i, std::size_t j, std::size_t k) {
    const glm::dvec3 e1 = d[j] - d[i], e2 = d[k] - d[i];
    const double g00 = glm::dot(e1, e1), g01 = glm::dot(e1, e2), g11 = glm::dot(e2, e2);
    const double det = g00 * g11 - g01 * g01;
    if (!(det > 1e-300)) return;
    const double r0 = -glm::dot(d[i], e1), r1 = -glm::dot(d[i], e2);
    const double l1 = (r0 * g11 - r1 * g01) / det, l2 = (g00 * r1 - g01 * r0) / det;
    if (l1 < -tol || l2 < -tol || l1 + l2 > 1.0 + tol) return;
    const glm::dvec3 x = d[i] + l1 * e1 + l2 * e2;
    push({3, {idx[i], idx[j], idx[k]}, glm::dot(x, x)});
  };
  bool hullDone = false;
  if (n > 16) {
    using E = CGAL::Exact_predicates_inexact_constructions_kernel;
    std::vector<E::Point_3> p;
    p.reserve(n);
    for (const glm::dvec3& q : d) p.emplace_back(q.x, q.y, q.z);
    std::size_t i1 = 1, i2 = 0, i3 = 0;
    while (i1 < n && p[i1] == p[0]) ++i1;
    if (i1 < n) {
      for (i2 = i1 + 1; i2 < n && CGAL::collinear(p[0], p[i1], p[i2]); ++i2) {}
    }
    if (i1 < n && i2 < n) {
      for (i3 = i2 + 1; i3 < n && CGAL::coplanar(p[0], p[i1], p[i2], p[i3]); ++i3) {}
    }
    if (i1 < n && i2 < n && i3 < n) {
      CGAL::Surface_mesh<E::Point_3> hull;
      CGAL::convex_hull_3(p.begin(), p.end(), hull);
      // Map hull vertices back to D's indices (first equal point).
      auto find = [&](const E::Point_3& q) {
        for (std::size_t i = 0; i < n; ++i) {
          if (p[i] == q) return i;
        }
        return n;
      };
      for (auto f : hull.faces()) {
        std::array<std::size_t, 3> v{n, n, n};
        int k = 0;
        for (auto vd : CGAL::vertices_around_face(hull.halfedge(f), hull)) {
          if (k < 3) v[static_cast<std::size_t>(k)] = find(hull.point(vd));
          ++k;
        }
        if (k != 3 || v[0] == n || v[1] == n || v[2] == n) continue;
        triCand(v[0], v[1], v[2]);
        pairCand(v[0], v[1]);
        pairCand(v[1], v[2]);
        pairCand(v[2], v[0]);
      }
      hullDone = true;
    }
  }
  if (!hullDone) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        pairCand(i, j);
        for (std::size_t k = j + 1; k < n; ++k) triCand(i, j, k);
      }
    }
  }
  std::sort(cands.begin(), cands.end(), [](const Simplex& x, const Simplex& y) { return x.norm2 < y.norm2; });

  auto dpoint = [&](std::pair<int, int> ij) { return sub(A[static_cast<std::size_t>(ij.first)], B[static_cast<std::size_t>(ij.second)]); };
  // The exact point X / det of a candidate simplex, when its exact barycentrics are all >= 0.
  auto exactPoint = [&](const Simplex& s) -> std::optional<std::pair<Vec, NT>> {
    Vec X;
    NT det(1);
    const Vec d0 = dpoint(s.v[0]);
    if (s.n == 1) {
      X = d0;
    } else if (s.n == 2) {
      const Vec e = sub(dpoint(s.v[1]), d0);
      det = dot(e, e);
      const NT t = -dot(d0, e);
      if (!(det > NT(0)) || t < NT(0) || t > det) return std::nullopt;
      for (std::size_t r = 0; r < 3; ++r) X[r] = det * d0[r] + t * e[r];
    } else {
      const Vec e1 = sub(dpoint(s.v[1]), d0), e2 = sub(dpoint(s.v[2]), d0);
      const NT g00 = dot(e1, e1), g01 = dot(e1, e2), g11 = dot(e2, e2);
      det = g00 * g11 - g01 * g01;
      const NT r0 = -dot(d0, e1), r1 = -dot(d0, e2);
      const NT l1 = r0 * g11 - r1 * g01, l2 = g00 * r1 - g01 * r0;
      if (!(det > NT(0)) || l1 < NT(0) || l2 < NT(0) || l1 + l2 > det) return std::nullopt;
      for (std::size_t r = 0; r < 3; ++r) X[r] = det * d0[r] + l1 * e1[r] + l2 * e2[r];
    }
    return std::make_pair(X, det);
  };
  const std::size_t tries = std::min<std::size_t>(cands.size(), 8);
  for (std::size_t c = 0; c < tries; ++c) {
    const std::optional<std::pair<Vec, NT>> point = exactPoint(cands[c]);
    if (!point) continue;
    const Vec& X = point->first;
    const NT& det = point->second;
    if (isZero(X)) return ExactDistance{NT(0), NT(1)};
    // KKT: min over d of X . d = min_A X . a - max_B X . b, must be >= X . X / det.
    NT minA = dot(X, A[0]), maxB = dot(X, B[0]);
    for (const Vec& p : A) {
      const NT v = dot(X, p);
      if (v < minA) minA = v;
    }
    for (const Vec& q : B) {
      const NT v = dot(X, q);
      if (maxB < v) maxB = v;
    }
    const NT xx = dot(X, X);
    if (det * (minA - maxB) >= xx) return ExactDistance{xx, det * det};
  }
  // Origin inside D? When D is full-dimensional (the edge directions of both cores span space), the
  // cross products of all pairs of edge directions include every facet normal of D, so an exact
  // separating-axis test over them is complete: no strict separation means dist = 0.
  std::vector<Vec> edges = edgeDirections(A, ta);
  {
    const std::vector<Vec> eb = edgeDirections(B, tb);
    edges.insert(edges.end(), eb.begin(), eb.end());
  }
  bool solid = false;
  for (std::size_t i = 0; i < edges.size() && !solid; ++i) {
    for (std::size_t j = i + 1; j < edges.size() && !solid; ++j) {
      const Vec c = cross(edges[i], edges[j]);
      for (std::size_t k = j + 1; k < edges.size() && !solid; ++k) solid = !CGAL::is_zero(dot(c, edges[k]));
    }
  }
  if (!solid) {
    // D is flat: the origin in D lies in a triangle (or segment, point) of D's points; the exact
    // candidates near the origin were tried above, try the rest of the near-zero ones.
    for (std::size_t c = tries; c < cands.size() && c < 256; ++c) {
      if (cands[c].norm2 > 1e-20 * (1.0 + cands[0].norm2)) break;
      if (const auto X = exactPoint(cands[c]); X && isZero(X->first)) return ExactDistance{NT(0), NT(1)};
    }
    return std::nullopt;
  }
  for (std::size_t i = 0; i < edges.size(); ++i) {
    for (std::size_t j = i + 1; j < edges.size(); ++j) {
      const Vec ax = cross(edges[i], edges[j]);
      if (isZero(ax)) continue;
      NT loA = dot(ax, A[0]), hiA = loA, loB = dot(ax, B[0]), hiB = loB;
      for (const Vec& p : A) {
        const NT v = dot(ax, p);
        if (v < loA) loA = v;
        if (hiA < v) hiA = v;
      }
      for (const Vec& q : B) {
        const NT v = dot(ax, q);
        if (v < loB) loB = v;
        if (hiB < v) hiB = v;
      }
      if (hiA < loB || hiB < loA) return std::nullopt;  // separated: the candidates above were wrong
    }
  }
  return ExactDistance{NT(0), NT(1)};
}

/// How often the certificates settled a leaf pair, and how often the QP was still needed.
std::atomic<std::uint64_t> gCertified{0}, gQp{0};

struct PairResult {
  bool collides = false;
  bool inBand = false;
};

/// The exact verdict for two leaves and the band flag: with D = core A - core B swept by
/// R = rA + rB, the pair is in band iff the origin is within 2 delta of the boundary of D:
/// separated and dist <= R + 2 delta, or colliding with penetration depth <= 2 delta
/// (depth = R - dist when the cores are apart, R + depth of the origin inside conv(D) otherwise).
PairResult judgeLeaves(const Leaf& a, const Leaf& b, double delta, double scale, Method method) {
  // Certified quick rejection: separated bounding boxes bound the distance from below.
  glm::dvec3 loA(1e300), hiA(-1e300), loB(1e300), hiB(-1e300);
  for (const glm::dvec3& p : a.approx) {
    loA = glm::min(loA, p);
    hiA = glm::max(hiA, p);
  }
  for (const glm::dvec3& p : b.approx) {
    loB = glm::min(loB, p);
    hiB = glm::max(hiB, p);
  }
  const glm::dvec3 gap = glm::max(loB - hiA, loA - hiB);
  const double boxGap = std::max({gap.x, gap.y, gap.z});
  const double margin = 1e-9 * scale;
  const double radius = a.radius + b.radius;
  if (boxGap - margin > radius + 2.0 * delta + margin) return {false, false};

  // Translating both by the same exact point changes no distance; a short (integer) origin keeps
  // the exact numbers short.
  const std::array<NT, 3> origin = {NT(std::round(a.approx[0].x)), NT(std::round(a.approx[0].y)),
                                    NT(std::round(a.approx[0].z))};
  std::vector<Vec> ta, tb;
  ta.reserve(a.points.size());
  tb.reserve(b.points.size());
  for (const auto& p : a.points) ta.push_back(sub(p, origin));
  for (const auto& p : b.points) tb.push_back(sub(p, origin));
  NT num, den;
  std::optional<ExactDistance> cd;
  if (method == Method::Certified) cd = certifiedDistance(ta, a.type, tb, b.type);
  if (cd) {
    ++gCertified;
    num = cd->num;
    den = cd->den;
  } else {
    // Last resort: CGAL's exact QP (slow, and very slow on some near-degenerate inputs).
    ++gQp;
    if (std::getenv("ORACLE_CGAL_DEBUG")) std::fprintf(stderr, "QP %d %d %zu %zu\n", int(a.type), int(b.type), ta.size(), tb.size());
    std::vector<ExactPoint> pa, pb;
    pa.reserve(ta.size());
    pb.reserve(tb.size());
    for (const Vec& p : ta) pa.emplace_back(p[0], p[1], p[2], NT(1));
    for (const Vec& p : tb) pb.emplace_back(p[0], p[1], p[2], NT(1));
    const Distance distance(pa.begin(), pa.end(), pb.begin(), pb.end());
    num = distance.squared_distance_numerator();
    den = distance.squared_distance_denominator();
  }
  // sqrt(num / den) <= sqrt(ra2) + sqrt(rb2)  <=>  t <= 0 or t^2 <= 4 ra2 rb2 den^2.
  const NT t = num - den * (a.radius2 + b.radius2);
  const bool collides = !(t > NT(0)) || !(t * t > NT(4) * a.radius2 * b.radius2 * den * den);
  const double dist = std::sqrt(std::max(0.0, CGAL::to_double(num) / CGAL::to_double(den)));
  if (!collides) return {false, dist <= radius + 2.0 * delta};
  double depth = radius - dist;
  if (CGAL::is_zero(num)) {
    std::vector<glm::dvec3> diff;
    diff.reserve(a.approx.size() * b.approx.size());
    for (const glm::dvec3& p : a.approx) {
      for (const glm::dvec3& q : b.approx) diff.push_back(p - q);
    }
    depth = radius + depthInside(diff);
  }
  return {true, depth <= 2.0 * delta};
}

/// With ORACLE_CGAL_STATS set, prints at exit how often the QP was still reached.
struct StatsReporter {
  ~StatsReporter() {
    if (std::getenv("ORACLE_CGAL_STATS") == nullptr) return;
    std::fprintf(stderr, "oracle_cgal: %llu leaf pairs certified exactly, %llu reached the QP\n",
                 static_cast<unsigned long long>(gCertified.load()), static_cast<unsigned long long>(gQp.load()));
  }
} gStatsReporter;

}  // namespace

OracleStats oracleStats() { return {gCertified.load(), gQp.load()}; }

Verdict judge(const Collider& a, const Collider& b) { return judge(a, b, Method::Certified); }

Verdict judge(const Collider& a, const Collider& b, Method method) {
  fw::collision::validate(a);
  fw::collision::validate(b);
  std::vector<Leaf> leavesA, leavesB;
  collectLeaves(a, identity(), leavesA);
  collectLeaves(b, identity(), leavesB);

  double largest = 0.0, largestRadius = 0.0;
  for (const auto* leaves : {&leavesA, &leavesB}) {
    for (const Leaf& leaf : *leaves) {
      for (const glm::dvec3& p : leaf.approx) largest = std::max({largest, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
      largestRadius = std::max(largestRadius, leaf.radius);
    }
  }
  Verdict v;
  v.delta = 1e-5 * (largest + largestRadius + 1.0);
  const double scale = largest + largestRadius + 1.0;

  // BVH: the OR over leaf pairs; in band when the verdict rests only on in-band leaf pairs
  // (colliding: every colliding pair is in band; separated: some pair is within the band).
  bool anyBandSeparated = false, anySolidHit = false;
  for (const Leaf& la : leavesA) {
    for (const Leaf& lb : leavesB) {
      const PairResult r = judgeLeaves(la, lb, v.delta, scale, method);
      if (r.collides) {
        v.collides = true;
        anySolidHit = anySolidHit || !r.inBand;
        if (anySolidHit) break;
      } else {
        anyBandSeparated = anyBandSeparated || r.inBand;
      }
    }
    if (anySolidHit) break;
  }
  v.inBand = v.collides ? !anySolidHit : anyBandSeparated;
  return v;
}

}  // namespace oracle::cgal
