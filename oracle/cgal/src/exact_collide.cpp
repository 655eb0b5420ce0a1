// The exact collision oracle (see oracle.hpp for the definitions of the verdict and the band).
//
// Numbers: every float of the input is a dyadic rational; CGAL::Gmpzf (exact arbitrary-precision
// binary floating point, no division) holds sums and products of them exactly, so world points and
// composed matrices are exact. The squared distance between two cores is an exact quotient of two
// Gmpzf, found by certificates in that same number type (certified_distance.cpp).
// CGAL::Polytope_distance_d (an exact QP solver, practically endless on some far near-parallel
// inputs) is only the last resort; ORACLE_CGAL_STATS=1 prints how often it is reached,
// ORACLE_CGAL_DEBUG=1 the leaf types of each such pair.
//
// Speed: a leaf pair whose double bounding boxes (inflated by the radii and by a rounding margin)
// are further apart than 2 delta is certainly separated and outside the band: no QP is needed.
#include "oracle/cgal/oracle.hpp"

#include "fw/base/error.hpp"

#include <CGAL/Homogeneous.h>
#include <CGAL/Polytope_distance_d.h>
#include <CGAL/Polytope_distance_d_traits_3.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "exact_leaves.hpp"
#include "exact_numbers.hpp"

namespace oracle::cgal {
// The leaves, their exact distance and the leaf-pair verdict are shared with the contact oracle
// (exact_leaves.hpp, exact_contact.cpp).
namespace detail {

using fw::collision::Collider;
using fw::collision::ShapeType;
using K = CGAL::Homogeneous<NT>;
using ExactPoint = K::Point_3;
using Traits = CGAL::Polytope_distance_d_traits_3<K, NT, NT>;
using Distance = CGAL::Polytope_distance_d<Traits>;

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
      std::array<Vec, 8> corners;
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
        for (int k = 0; k < 8; ++k)
          leaf.points.push_back({(k & 1) ? hi[0] : lo[0], (k & 2) ? hi[1] : lo[1], (k & 4) ? hi[2] : lo[2]});
      }
      finish(leaf);
      const glm::dvec3 c0 = leaf.approx[0];
      leaf.centre = (leaf.approx[0] + leaf.approx[7]) * 0.5;
      leaf.halfEdges = {(leaf.approx[1] - c0) * 0.5, (leaf.approx[2] - c0) * 0.5, (leaf.approx[4] - c0) * 0.5};
      return leaf;
    }
    case ShapeType::Cylinder: cylinderLeaf(c, w, leaf); break;
    case ShapeType::Hull:
      for (const glm::vec3& v : c.asHull().vertices) leaf.points.push_back(at(v));
      break;
    case ShapeType::Bvh: break;
  }
  finish(leaf);
  return leaf;
}

/// Every non-bvh leaf of `root` in depth-first order, placed by the exactly composed matrices.
/// Explicit stack (a tree may nest 100,000 levels): one entry per level of the current path.
void collectLeaves(const Collider& root, const Affine& parent, std::vector<Leaf>& out) {
  struct Level {
    const Collider* node;
    Affine world;
    std::size_t next;
  };
  std::vector<Level> stack;
  const Affine w = compose(parent, toAffine(root.world));
  if (root.type != ShapeType::Bvh) {
    out.push_back(makeLeaf(root, w));
    return;
  }
  stack.push_back({&root, w, 0});
  while (!stack.empty()) {
    Level& top = stack.back();
    if (top.next == top.node->children.size()) {
      stack.pop_back();
      continue;
    }
    const Collider& child = top.node->children[top.next++];
    Affine cw = compose(top.world, toAffine(child.world));
    if (child.type == ShapeType::Bvh) {
      stack.push_back({&child, std::move(cw), 0});  // `top` is not used after this
    } else {
      out.push_back(makeLeaf(child, cw));
    }
  }
}

/// sqrt(num / den) in double for exact num >= 0, den > 0, without overflow or underflow of the
/// intermediate conversions: each is converted as mantissa * 2^exponent and the exponents are
/// combined before the root (a plain to_double(num) / to_double(den) overflows to inf / inf = NaN
/// once the world coordinates reach ~1e35, since num grows like the tenth power of a length).
double sqrtRatio(const NT& num, const NT& den) {
  if (CGAL::is_zero(num)) return 0.0;
  // The ratio in lowest terms first (the mantissas' gcd divided out), so that one value written
  // two ways (the distance to two triangles of one facet) gives one double.
  const CGAL::Gmpz n(num.man()), d(den.man());
  const CGAL::Gmpz g = CGAL::gcd(n, d);
  const CGAL::Gmpz mn = n / g, md = d / g;
  long en = 0, ed = 0;
  const double fn = mpz_get_d_2exp(&en, mn.mpz()), fd = mpz_get_d_2exp(&ed, md.mpz());
  double q = fn / fd;
  long e = en + num.exp() - ed - den.exp();
  if (e % 2 != 0) {
    q *= 2.0;
    e -= 1;
  }
  return std::ldexp(std::sqrt(q), static_cast<int>(std::clamp<long>(e / 2, -100000, 100000)));
}

Affine identity() {
  Affine a;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) a.m[r][c] = NT(r == c ? 1 : 0);
  }
  return a;
}

/// How often the certificates settled a leaf pair, and how often the QP was still needed.
std::atomic<std::uint64_t> gCertified{0}, gQp{0};

/// Certified quick rejection: the double bounding boxes of the cores, inflated by the radii, 2 delta
/// and a rounding margin, are apart, which bounds the distance from below.
bool boxesFarApart(const Leaf& a, const Leaf& b, double delta, double scale) {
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
  return boxGap - margin > radius + 2.0 * delta + margin;
}

/// Translating both by the same exact point changes no distance; a short (integer) origin keeps
/// the exact numbers short. Then both are scaled by one exact power of two s that brings the
/// largest translated coordinate or radius to [1, 2): the verdict is invariant, and every double
/// taken from the exact numbers (candidate search, distance, depth) stays in range for any finite
/// float input (world coordinates reach ~1e77 and ~1e-76).
ScaledPair scaleToUnit(const Leaf& a, const Leaf& b) {
  ScaledPair pair;
  const Vec origin = {NT(std::round(a.approx[0].x)), NT(std::round(a.approx[0].y)), NT(std::round(a.approx[0].z))};
  std::vector<Vec>&ta = pair.ta, &tb = pair.tb;
  ta.reserve(a.points.size());
  tb.reserve(b.points.size());
  for (const auto& p : a.points) ta.push_back(sub(p, origin));
  for (const auto& p : b.points) tb.push_back(sub(p, origin));
  double magnitude = a.radius + b.radius;
  for (const auto* pts : {&ta, &tb}) {
    for (const Vec& p : *pts) {
      const glm::dvec3 q = toDouble(p);
      magnitude = std::max({magnitude, std::abs(q.x), std::abs(q.y), std::abs(q.z)});
    }
  }
  const int exponent = magnitude > 0.0 ? std::ilogb(magnitude) : 0;
  pair.s = std::ldexp(1.0, -exponent);
  const NT exactS(pair.s), exactS2(pair.s * pair.s);  // s^2 = 2^-2e is a double too: |e| <= ~260
  for (auto* pts : {&ta, &tb}) {
    for (Vec& p : *pts) {
      for (NT& x : p) x = x * exactS;
    }
  }
  pair.ra2 = a.radius2 * exactS2;
  pair.rb2 = b.radius2 * exactS2;
  return pair;
}

/// The exact squared distance num / den (den > 0) between the scaled cores: from a certificate, or
/// from CGAL's exact QP as the last resort (slow, and very slow on some near-degenerate inputs).
ExactDistance squaredDistance(const ScaledPair& pair, ShapeType typeA, ShapeType typeB, Method method) {
  std::optional<ExactDistance> cd;
  // A hull is no zonotope, so the edge-axis proof of certifiedDistance is not complete for it: the
  // exact hull of the difference decides (exact_hull.cpp).
  const bool hull = typeA == ShapeType::Hull || typeB == ShapeType::Hull;
  if (method == Method::Certified)
    cd = hull ? hullSquaredDistance(pair) : certifiedDistance(pair.ta, typeA, pair.tb, typeB);
  ExactDistance d;
  if (cd) {
    ++gCertified;
    d = *cd;
  } else {
    ++gQp;
    if (std::getenv("ORACLE_CGAL_DEBUG")) {
      std::fprintf(stderr, "QP %d %d %zu %zu\n", int(typeA), int(typeB), pair.ta.size(), pair.tb.size());
    }
    std::vector<ExactPoint> pa, pb;
    pa.reserve(pair.ta.size());
    pb.reserve(pair.tb.size());
    for (const Vec& p : pair.ta) pa.emplace_back(p[0], p[1], p[2], NT(1));
    for (const Vec& p : pair.tb) pb.emplace_back(p[0], p[1], p[2], NT(1));
    const Distance distance(pa.begin(), pa.end(), pb.begin(), pb.end());
    d.num = distance.squared_distance_numerator();
    d.den = distance.squared_distance_denominator();
  }
  if (d.den < NT(0)) {
    d.num = -d.num;
    d.den = -d.den;
  }
  return d;
}

PairResult verdictOf(const ExactDistance& d, const NT& ra2, const NT& rb2, double radiusS, double deltaS,
                     const std::function<double()>& insideDepth) {
  const NT& num = d.num;
  const NT& den = d.den;
  // sqrt(num / den) <= sqrt(ra2) + sqrt(rb2)  <=>  t <= 0 or t^2 <= 4 ra2 rb2 den^2.
  const NT t = num - den * (ra2 + rb2);
  const bool collides = !(t > NT(0)) || !(t * t > NT(4) * ra2 * rb2 * den * den);
  const double dist = sqrtRatio(num, den);
  if (!collides) return {false, dist <= radiusS + 2.0 * deltaS};
  const double depth = CGAL::is_zero(num) ? radiusS + insideDepth() : radiusS - dist;
  return {true, depth <= 2.0 * deltaS};
}

/// The exact verdict for two leaves and the band flag: with D = core A - core B swept by
/// R = rA + rB, the pair is in band iff the origin is within 2 delta of the boundary of D:
/// separated and dist <= R + 2 delta, or colliding with penetration depth <= 2 delta
/// (depth = R - dist when the cores are apart, R + depth of the origin inside conv(D) otherwise).
/// A pair with a hull takes its exact difference hull once, for the distance and the depth.
PairResult judgeLeaves(const Leaf& a, const Leaf& b, double delta, double scale, Method method) {
  if (!a.outer.empty() || !b.outer.empty()) return judgeBracket(a, b, delta, scale, method);
  if (boxesFarApart(a, b, delta, scale)) return {false, false};
  const ScaledPair pair = scaleToUnit(a, b);
  // Everything below is in the scaled frame (distances times s).
  const double radiusS = (a.radius + b.radius) * pair.s, deltaS = delta * pair.s;
  if (method == Method::Certified && (a.type == ShapeType::Hull || b.type == ShapeType::Hull)) {
    const DifferenceHull hull = differenceHull(pair);
    if (hull.solid) {
      ++gCertified;
      return verdictOf(hullDistance(hull), pair.ra2, pair.rb2, radiusS, deltaS, [&] {
        const NearestFacet f = nearestFacet(hull);
        return sqrtRatio(f.num2, f.nn);
      });
    }
  }
  const ExactDistance d = squaredDistance(pair, a.type, b.type, method);
  return verdictOf(d, pair.ra2, pair.rb2, radiusS, deltaS, [&] {
    std::vector<glm::dvec3> diff;
    diff.reserve(pair.ta.size() * pair.tb.size());
    for (const Vec& p : pair.ta) {
      for (const Vec& q : pair.tb) diff.push_back(toDouble(sub(p, q)));
    }
    return depthInside(diff);
  });
}

/// With ORACLE_CGAL_STATS set, prints at exit how often the QP was still reached.
struct StatsReporter {
  ~StatsReporter() {
    if (std::getenv("ORACLE_CGAL_STATS") == nullptr) return;
    std::fprintf(stderr, "oracle_cgal: %llu leaf pairs certified exactly, %llu reached the QP\n",
                 static_cast<unsigned long long>(gCertified.load()), static_cast<unsigned long long>(gQp.load()));
  }
} gStatsReporter;

Band bandOf(const std::vector<Leaf>& leavesA, const std::vector<Leaf>& leavesB) {
  double largest = 0.0, largestRadius = 0.0;
  for (const auto* leaves : {&leavesA, &leavesB}) {
    for (const Leaf& leaf : *leaves) {
      for (const glm::dvec3& p : leaf.approx)
        largest = std::max({largest, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
      largestRadius = std::max(largestRadius, leaf.radius);
    }
  }
  return {1e-5 * (largest + largestRadius + 1.0), largest + largestRadius + 1.0};
}

}  // namespace detail

using detail::Leaf;
using fw::collision::Collider;

OracleStats oracleStats() { return {detail::gCertified.load(), detail::gQp.load()}; }

Verdict judge(const Collider& a, const Collider& b) { return judge(a, b, Method::Certified); }

Verdict judge(const Collider& a, const Collider& b, Method method) {
  fw::collision::validate(a);
  fw::collision::validate(b);
  std::vector<Leaf> leavesA, leavesB;
  detail::collectLeaves(a, detail::identity(), leavesA);
  detail::collectLeaves(b, detail::identity(), leavesB);
  const detail::Band band = detail::bandOf(leavesA, leavesB);
  Verdict v;
  v.delta = band.delta;
  const double scale = band.scale;

  // BVH: the OR over leaf pairs; in band when the verdict rests only on in-band leaf pairs
  // (colliding: every colliding pair is in band; separated: some pair is within the band).
  bool anyBandSeparated = false, anySolidHit = false;
  for (const Leaf& la : leavesA) {
    for (const Leaf& lb : leavesB) {
      const detail::PairResult r = detail::judgeLeaves(la, lb, v.delta, scale, method);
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
