// The exact collision oracle (see oracle.hpp for the definitions of the verdict and the band).
//
// Numbers: every float of the input is a dyadic rational; CGAL::Gmpzf (exact arbitrary-precision
// binary floating point, no division) holds sums and products of them exactly, so world points and
// composed matrices are exact. CGAL::Polytope_distance_d (an exact QP solver) gives the squared
// distance between the convex hulls as an exact quotient of two Gmpzf.
//
// Speed: a leaf pair whose double bounding boxes (inflated by the radii and by a rounding margin)
// are further apart than 2 delta is certainly separated and outside the band: no QP is needed.
#include "oracle/cgal/oracle.hpp"

#include "fw/core/error.hpp"

#include <CGAL/Gmpzf.h>
#include <CGAL/Homogeneous.h>
#include <CGAL/Polytope_distance_d.h>
#include <CGAL/Polytope_distance_d_traits_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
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
  const auto& p = c.params;
  switch (c.type) {
    case ShapeType::Point: leaf.points.push_back(apply(w, p[0], p[1], p[2])); break;
    case ShapeType::Sphere:
    case ShapeType::Capsule: {
      const bool sphere = c.type == ShapeType::Sphere;
      const double r = sphere ? p[3] : p[6];
      leaf.points.push_back(apply(w, p[0], p[1], p[2]));
      if (!sphere) leaf.points.push_back(apply(w, p[3], p[4], p[5]));
      leaf.radius2 = NT(r) * NT(r) * maxColumn2(w);
      leaf.radius = std::sqrt(CGAL::to_double(leaf.radius2));
      break;
    }
    case ShapeType::Aabb:
    case ShapeType::Obb: {
      std::array<std::array<NT, 3>, 8> corners;
      for (int k = 0; k < 8; ++k) corners[k] = apply(w, (k & 1) ? p[3] : p[0], (k & 2) ? p[4] : p[1], (k & 4) ? p[5] : p[2]);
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

struct PairResult {
  bool collides = false;
  bool inBand = false;
};

/// The exact verdict for two leaves and the band flag: with D = core A - core B swept by
/// R = rA + rB, the pair is in band iff the origin is within 2 delta of the boundary of D:
/// separated and dist <= R + 2 delta, or colliding with penetration depth <= 2 delta
/// (depth = R - dist when the cores are apart, R + depth of the origin inside conv(D) otherwise).
PairResult judgeLeaves(const Leaf& a, const Leaf& b, double delta, double scale) {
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

  std::vector<ExactPoint> pa, pb;
  pa.reserve(a.points.size());
  pb.reserve(b.points.size());
  // Translating both by the same exact point changes no distance and keeps the QP's numbers short.
  const std::array<NT, 3> origin = a.points[0];
  for (const auto& p : a.points) pa.emplace_back(p[0] - origin[0], p[1] - origin[1], p[2] - origin[2], NT(1));
  for (const auto& p : b.points) pb.emplace_back(p[0] - origin[0], p[1] - origin[1], p[2] - origin[2], NT(1));
  const Distance distance(pa.begin(), pa.end(), pb.begin(), pb.end());
  const NT num = distance.squared_distance_numerator();
  const NT den = distance.squared_distance_denominator();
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

}  // namespace

Verdict judge(const Collider& a, const Collider& b) {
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
      const PairResult r = judgeLeaves(la, lb, v.delta, scale);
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
