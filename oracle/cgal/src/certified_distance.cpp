// The exact distance certificates of the collision oracle (see exact_collide.cpp for where they are
// used): the candidate simplex of the Minkowski difference D = A - B nearest the origin is chosen in
// double (all simplices for small D, the faces of CGAL's hull of D otherwise), then proved exactly
// (barycentrics >= 0 and the KKT condition x . (d - x) >= 0 for every point d of D); dist = 0 is
// proved by an exact separating-axis test over all cross products of edge directions (complete: D
// is a zonotope) or by an exact zero point of a flat D. Also the depth of the origin inside a hull.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include "exact_numbers.hpp"

namespace oracle::cgal {
namespace {

using fw::collision::ShapeType;
using E = CGAL::Exact_predicates_inexact_constructions_kernel;
using Hull = CGAL::Surface_mesh<E::Point_3>;

/// Whether the points span space (exact predicates): then CGAL's hull of them is a solid.
bool fullDimensional(const std::vector<E::Point_3>& p) {
  const std::size_t n = p.size();
  std::size_t i1 = 1, i2 = 0, i3 = 0;
  while (i1 < n && p[i1] == p[0]) ++i1;
  if (i1 >= n) return false;
  for (i2 = i1 + 1; i2 < n && CGAL::collinear(p[0], p[i1], p[i2]); ++i2) {
  }
  if (i2 >= n) return false;
  for (i3 = i2 + 1; i3 < n && CGAL::coplanar(p[0], p[i1], p[i2], p[i3]); ++i3) {
  }
  return i3 < n;
}

std::vector<E::Point_3> hullPoints(const std::vector<glm::dvec3>& points) {
  std::vector<E::Point_3> p;
  p.reserve(points.size());
  for (const glm::dvec3& q : points) p.emplace_back(q.x, q.y, q.z);
  return p;
}

/// A simplex of D = A - B (1 to 3 points), as index pairs (i into A, j into B).
struct Simplex {
  int n = 0;
  std::array<std::pair<int, int>, 3> v{};
  double norm2 = 0.0;
};

/// D = A - B in double, each point with the index pair it comes from.
struct Difference {
  std::vector<glm::dvec3> d;
  std::vector<std::pair<int, int>> idx;
};

Difference minkowskiDifference(const std::vector<Vec>& A, const std::vector<Vec>& B) {
  Difference D;
  D.d.reserve(A.size() * B.size());
  for (std::size_t i = 0; i < A.size(); ++i) {
    for (std::size_t j = 0; j < B.size(); ++j) {
      D.d.push_back(toDouble(A[i]) - toDouble(B[j]));
      D.idx.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  }
  return D;
}

/// Collects the candidate simplices of D whose min-norm point (in double) lies inside them.
class CandidateSearch {
 public:
  explicit CandidateSearch(const Difference& D) : d_(D.d), idx_(D.idx) {}

  void point(std::size_t i) { candidates.push_back({1, {idx_[i]}, glm::dot(d_[i], d_[i])}); }

  void segment(std::size_t i, std::size_t j) {
    const glm::dvec3 e = d_[j] - d_[i];
    const double den = glm::dot(e, e);
    if (!(den > 0.0)) return;
    const double t = -glm::dot(d_[i], e) / den;
    if (t < -kTolerance || t > 1.0 + kTolerance) return;
    const glm::dvec3 x = d_[i] + t * e;
    candidates.push_back({2, {idx_[i], idx_[j]}, glm::dot(x, x)});
  }

  void triangle(std::size_t i, std::size_t j, std::size_t k) {
    const glm::dvec3 e1 = d_[j] - d_[i], e2 = d_[k] - d_[i];
    const double g00 = glm::dot(e1, e1), g01 = glm::dot(e1, e2), g11 = glm::dot(e2, e2);
    const double det = g00 * g11 - g01 * g01;
    if (!(det > 1e-300)) return;
    const double r0 = -glm::dot(d_[i], e1), r1 = -glm::dot(d_[i], e2);
    const double l1 = (r0 * g11 - r1 * g01) / det, l2 = (g00 * r1 - g01 * r0) / det;
    if (l1 < -kTolerance || l2 < -kTolerance || l1 + l2 > 1.0 + kTolerance) return;
    const glm::dvec3 x = d_[i] + l1 * e1 + l2 * e2;
    candidates.push_back({3, {idx_[i], idx_[j], idx_[k]}, glm::dot(x, x)});
  }

  std::vector<Simplex> candidates;

 private:
  static constexpr double kTolerance = 1e-9;
  const std::vector<glm::dvec3>& d_;
  const std::vector<std::pair<int, int>>& idx_;
};

/// The faces and edges of CGAL's hull of D as candidates; false (none added) when D is flat.
bool hullCandidates(const Difference& D, CandidateSearch& search) {
  const std::size_t n = D.d.size();
  const std::vector<E::Point_3> p = hullPoints(D.d);
  if (!fullDimensional(p)) return false;
  Hull hull;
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
    search.triangle(v[0], v[1], v[2]);
    search.segment(v[0], v[1]);
    search.segment(v[1], v[2]);
    search.segment(v[2], v[0]);
  }
  return true;
}

/// Candidate simplices, nearest the origin first: all points, then pairs and triples (D has at
/// most 64 points; triples only when small, else from CGAL's hull of D).
std::vector<Simplex> candidateSimplices(const Difference& D) {
  const std::size_t n = D.d.size();
  CandidateSearch search(D);
  for (std::size_t i = 0; i < n; ++i) search.point(i);
  const bool hullDone = n > 16 && hullCandidates(D, search);
  if (!hullDone) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        search.segment(i, j);
        for (std::size_t k = j + 1; k < n; ++k) search.triangle(i, j, k);
      }
    }
  }
  std::vector<Simplex> cands = std::move(search.candidates);
  std::sort(cands.begin(), cands.end(), [](const Simplex& x, const Simplex& y) { return x.norm2 < y.norm2; });
  return cands;
}

/// The exact point X / det of a candidate simplex, when its exact barycentrics are all >= 0.
std::optional<std::pair<Vec, NT>> exactPoint(const std::vector<Vec>& A, const std::vector<Vec>& B, const Simplex& s) {
  auto dpoint = [&](std::pair<int, int> ij) {
    return sub(A[static_cast<std::size_t>(ij.first)], B[static_cast<std::size_t>(ij.second)]);
  };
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
}

/// The first of the `tries` nearest candidates whose exact point is proved the min-norm point of
/// conv(D): det (X . d) >= X . X for every d in D.
std::optional<ExactDistance> nearestPointCertificate(const std::vector<Vec>& A, const std::vector<Vec>& B,
                                                     const std::vector<Simplex>& cands, std::size_t tries) {
  for (std::size_t c = 0; c < tries; ++c) {
    const std::optional<std::pair<Vec, NT>> point = exactPoint(A, B, cands[c]);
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
  return std::nullopt;
}

/// The edge directions of a core (a box: its 3 edges; a segment: its direction; a point: none).
std::vector<Vec> edgeDirections(const std::vector<Vec>& pts, ShapeType type) {
  if ((type == ShapeType::Obb || type == ShapeType::Aabb) && pts.size() == 8) {
    return {sub(pts[1], pts[0]), sub(pts[2], pts[0]), sub(pts[4], pts[0])};
  }
  if (pts.size() == 2) return {sub(pts[1], pts[0])};
  return {};
}

/// Whether the edge directions span space (then D is full-dimensional).
bool spanSpace(const std::vector<Vec>& edges) {
  for (std::size_t i = 0; i < edges.size(); ++i) {
    for (std::size_t j = i + 1; j < edges.size(); ++j) {
      const Vec c = cross(edges[i], edges[j]);
      for (std::size_t k = j + 1; k < edges.size(); ++k) {
        if (!CGAL::is_zero(dot(c, edges[k]))) return true;
      }
    }
  }
  return false;
}

/// Whether some cross product of two edge directions strictly separates conv(A) and conv(B).
bool separatedOnEdgeAxis(const std::vector<Vec>& A, const std::vector<Vec>& B, const std::vector<Vec>& edges) {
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
      if (hiA < loB || hiB < loA) return true;
    }
  }
  return false;
}

}  // namespace

std::optional<ExactDistance> certifiedDistance(const std::vector<Vec>& A, ShapeType ta, const std::vector<Vec>& B,
                                               ShapeType tb) {
  const std::vector<Simplex> cands = candidateSimplices(minkowskiDifference(A, B));
  const std::size_t tries = std::min<std::size_t>(cands.size(), 8);
  if (const std::optional<ExactDistance> nearest = nearestPointCertificate(A, B, cands, tries)) return nearest;
  // Origin inside D? When D is full-dimensional (the edge directions of both cores span space), the
  // cross products of all pairs of edge directions include every facet normal of D, so an exact
  // separating-axis test over them is complete: no strict separation means dist = 0.
  std::vector<Vec> edges = edgeDirections(A, ta);
  const std::vector<Vec> eb = edgeDirections(B, tb);
  edges.insert(edges.end(), eb.begin(), eb.end());
  if (!spanSpace(edges)) {
    // D is flat: the origin in D lies in a triangle (or segment, point) of D's points; the exact
    // candidates near the origin were tried above, try the rest of the near-zero ones.
    for (std::size_t c = tries; c < cands.size() && c < 256; ++c) {
      if (cands[c].norm2 > 1e-20 * (1.0 + cands[0].norm2)) break;
      if (const auto X = exactPoint(A, B, cands[c]); X && isZero(X->first)) return ExactDistance{NT(0), NT(1)};
    }
    return std::nullopt;
  }
  if (separatedOnEdgeAxis(A, B, edges)) return std::nullopt;  // separated: the candidates above were wrong
  return ExactDistance{NT(0), NT(1)};
}

double depthInside(const std::vector<glm::dvec3>& pts) {
  const std::vector<E::Point_3> p = hullPoints(pts);
  if (!fullDimensional(p)) return 0.0;
  Hull hull;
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

}  // namespace oracle::cgal
