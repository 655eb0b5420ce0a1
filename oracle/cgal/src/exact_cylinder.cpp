// The exact bracket of a cylinder leaf (exact_leaves.hpp, cylinderLeaf and judgeBracket;
// docs/collision.md, "Cylinders").
//
// A cylinder is no polytope, so it is bracketed between two exact prisms over kPrismSides-gons:
//   inscribed:     vertices r (c_i lambda1 e1 + s_i lambda2 e2) with (c_i, s_i) the doubles nearest
//                  (cos, sin) of 2 pi i / N, e1 = a x k and e2 = a x e1 (a the axis, k a coordinate
//                  axis: exact and orthogonal), lambda_j just below 1 / |e_j|; every vertex is checked
//                  exactly to lie in the disk (c^2 lambda1^2 |e1|^2 + s^2 lambda2^2 |e2|^2 <= 1);
//   circumscribed: vertices rho r (c_i mu1 e1 + s_i mu2 e2), rho just above 1 / cos(pi / N), mu_j just
//                  above 1 / |e_j|; checked exactly: mu_j^2 |e_j|^2 >= 1, and every edge of the polygon
//                  (rho c_i, rho s_i) is at least 1 from its centre (cross^2 >= |edge|^2), so that it
//                  holds the unit disk and its image holds the disk.
// Both prisms (the polygon at each cap centre) are placed by the exact world matrix: inscribed
// inside Wm * cylinder inside circumscribed, for any affine Wm. Verdict: the inscribed pair
// colliding outside the band means colliding; the circumscribed pair separated outside the band
// means separated; anything else is in band.
#include <cmath>
#include <numbers>

#include "exact_leaves.hpp"
#include "exact_numbers.hpp"
#include "fw/base/error.hpp"

namespace oracle::cgal::detail {
namespace {

using fw::collision::ShapeType;

constexpr int kPrismSides = 32;
constexpr double kMargin = 0x1p-30;  // the factors' distance from the exact bounds

Vec scaled(const Vec& p, const NT& s) { return {p[0] * s, p[1] * s, p[2] * s}; }
Vec add(const Vec& p, const Vec& q) { return {p[0] + q[0], p[1] + q[1], p[2] + q[2]}; }

Vec applyExact(const Affine& w, const Vec& p) {
  Vec out;
  for (int r = 0; r < 3; ++r) out[r] = w.m[r][0] * p[0] + w.m[r][1] * p[1] + w.m[r][2] * p[2] + w.m[r][3];
  return out;
}

/// The polygon's unit-circle points (doubles, not exactly on the circle).
std::array<std::array<double, 2>, kPrismSides> circlePoints() {
  std::array<std::array<double, 2>, kPrismSides> out{};
  for (int i = 0; i < kPrismSides; ++i) {
    const double t = 2.0 * std::numbers::pi * i / kPrismSides;
    out[static_cast<std::size_t>(i)] = {std::cos(t), std::sin(t)};
  }
  return out;
}

/// Both prisms' points (cap 1's polygon, then cap 2's), placed by w.
void prisms(const fw::collision::Cylinder& cyl, const Affine& w, std::vector<Vec>& inner, std::vector<Vec>& outer) {
  const Vec p1{NT(double(cyl.p1.x)), NT(double(cyl.p1.y)), NT(double(cyl.p1.z))};
  const Vec p2{NT(double(cyl.p2.x)), NT(double(cyl.p2.y)), NT(double(cyl.p2.z))};
  const Vec a = sub(p2, p1);
  const glm::dvec3 ad = glm::abs(toDouble(a));
  const int kAxis = ad.x <= ad.y && ad.x <= ad.z ? 0 : (ad.y <= ad.z ? 1 : 2);
  Vec k{NT(0), NT(0), NT(0)};
  k[kAxis] = NT(1);
  const Vec e1 = cross(a, k), e2 = cross(a, e1);
  const NT n1 = dot(e1, e1), n2 = dot(e2, e2);
  const double inv1 = 1.0 / std::sqrt(CGAL::to_double(n1)), inv2 = 1.0 / std::sqrt(CGAL::to_double(n2));
  const NT lambda1(inv1 * (1.0 - kMargin)), lambda2(inv2 * (1.0 - kMargin));
  const NT mu1(inv1 * (1.0 + kMargin)), mu2(inv2 * (1.0 + kMargin));
  const NT rho(1.0 / std::cos(std::numbers::pi / kPrismSides) * (1.0 + kMargin));
  const NT r(double(cyl.radius));
  if (!(mu1 * mu1 * n1 >= NT(1)) || !(mu2 * mu2 * n2 >= NT(1)))
    throw fw::Error("oracle::cgal cylinder: the circumscribed prism's scale is not above 1 / |e| (internal)");
  const auto circle = circlePoints();
  for (std::size_t i = 0; i < circle.size(); ++i) {
    const NT c(circle[i][0]), s(circle[i][1]);
    if (c * c * lambda1 * lambda1 * n1 + s * s * lambda2 * lambda2 * n2 > NT(1))
      throw fw::Error("oracle::cgal cylinder: an inscribed prism vertex is outside the disk (internal)");
    const std::array<NT, 2> q{c * rho, s * rho},
        next{NT(circle[(i + 1) % circle.size()][0]) * rho, NT(circle[(i + 1) % circle.size()][1]) * rho};
    const NT crossQ = q[0] * next[1] - q[1] * next[0];
    const NT dx = next[0] - q[0], dy = next[1] - q[1];
    if (!(crossQ > NT(0)) || crossQ * crossQ < dx * dx + dy * dy)
      throw fw::Error("oracle::cgal cylinder: a circumscribed prism edge cuts the disk (internal)");
  }
  for (const Vec* cap : {&p1, &p2}) {
    for (const auto& cs : circle) {
      const NT c(cs[0]), s(cs[1]);
      const Vec in = add(scaled(e1, r * c * lambda1), scaled(e2, r * s * lambda2));
      const Vec out = add(scaled(e1, r * rho * c * mu1), scaled(e2, r * rho * s * mu2));
      inner.push_back(applyExact(w, add(*cap, in)));
      outer.push_back(applyExact(w, add(*cap, out)));
    }
  }
}

}  // namespace

void cylinderLeaf(const fw::collision::Collider& c, const Affine& w, Leaf& leaf) {
  leaf.type = ShapeType::Hull;  // both prisms are exact polytopes: the hull machinery decides
  leaf.points.clear();
  leaf.outer.clear();
  prisms(c.asCylinder(), w, leaf.points, leaf.outer);
}

Leaf bracketSide(const Leaf& leaf, bool outer) {
  Leaf out = leaf;
  out.outer.clear();
  if (outer && !leaf.outer.empty()) {
    out.points = leaf.outer;
    out.approx.clear();
    for (const Vec& p : out.points) out.approx.push_back(toDouble(p));
  }
  return out;
}

PairResult bracketVerdict(const PairResult& inner, const PairResult& outer) {
  if (inner.collides && !inner.inBand) return {true, false};
  if (!outer.collides && !outer.inBand) return {false, false};
  return {outer.collides, true};
}

PairResult judgeBracket(const Leaf& a, const Leaf& b, double delta, double scale, Method method) {
  const PairResult inner = judgeLeaves(bracketSide(a, false), bracketSide(b, false), delta, scale, method);
  if (inner.collides && !inner.inBand) return {true, false};
  return bracketVerdict(inner, judgeLeaves(bracketSide(a, true), bracketSide(b, true), delta, scale, method));
}

}  // namespace oracle::cgal::detail
