// Closest points of two zonotopes by the facets of their difference (see closest_zonotope.hpp).
//
// D = A - B = (cA - cB) + sum_k [-1, 1] h_k with the six generators h = (a_0..a_2, -b_0..-b_2). Its
// facets lie in the planes spanned by pairs h_i, h_j: with L = h_i x h_j, the facet on side
// sigma = +-1 is F + [-1, 1] h_i + [-1, 1] h_j, F = (cA - cB) + sum_{k != i, j} sigma sign(h_k . L) h_k.
// When the origin lies outside D its nearest point lies on a facet, so the least over the facets'
// nearest points is the distance. A facet's nearest point is the origin's projection on its plane
// when its coordinates lie in [-1, 1] (solved from cross products with L, as the GJK barycentric
// coordinates: the error grows as 1 / sin of the angle between h_i and h_j, not its square), else
// the nearest point of one of its four edges. A generator in the facet's plane (h_k . L zero to
// within rounding: a flat box, three coplanar edges) takes both signs, so that facets made of more
// than two generators are covered by their parallelograms. Every candidate is a combination
// x_k in [-1, 1] of the generators, and pointA = cA + sum x_k a_k, pointB = cB + sum x_k b_k.
#include "closest_zonotope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fw::collision::detail {
namespace {

constexpr double kInPlane = 1e-12;  // |h_k . L| below it (relative to |h_k| |L|) takes both signs

/// The generators of D with the nearest combination found so far.
struct Search {
  std::array<glm::dvec3, 6> h{};
  glm::dvec3 origin{0.0};  // cA - cB
  double best = std::numeric_limits<double>::infinity();
  std::array<double, 6> x{};
  bool found = false;

  /// Keeps the combination x if its point of D is nearer the origin than the best so far.
  void offer(const std::array<double, 6>& c) {
    glm::dvec3 p = origin;
    for (int k = 0; k < 6; ++k) p += c[k] * h[k];
    const double d2 = glm::dot(p, p);
    if (d2 < best) {
      best = d2;
      x = c;
      found = true;
    }
  }

  /// The nearest point of the segment (c with coordinate k free in [-1, 1]).
  void offerEdge(std::array<double, 6> c, int k) {
    c[k] = 0.0;
    glm::dvec3 base = origin;
    for (int m = 0; m < 6; ++m) base += c[m] * h[m];
    const double hh = glm::dot(h[k], h[k]);
    c[k] = hh > 0.0 ? std::clamp(-glm::dot(base, h[k]) / hh, -1.0, 1.0) : 0.0;
    offer(c);
  }

  /// The nearest point of the parallelogram c (coordinates i, j free), given L = h_i x h_j.
  void offerFacet(std::array<double, 6> c, int i, int j, const glm::dvec3& L, double l2) {
    c[i] = c[j] = 0.0;
    glm::dvec3 f = origin;
    for (int m = 0; m < 6; ++m) f += c[m] * h[m];
    // -f = x h_i + y h_j + (a multiple of L): x, y from the cross products with h_j and h_i.
    const double x = glm::dot(glm::cross(-f, h[j]), L) / l2, y = glm::dot(glm::cross(h[i], -f), L) / l2;
    if (std::abs(x) <= 1.0 && std::abs(y) <= 1.0) {
      c[i] = x;
      c[j] = y;
      offer(c);
      return;
    }
    for (const double side : {-1.0, 1.0}) {
      c[i] = side;
      offerEdge(c, j);
      c[i] = 0.0;
      c[j] = side;
      offerEdge(c, i);
      c[j] = 0.0;
    }
  }
};

/// Every facet of the plane pair (i, j): both sides, and both signs of the in-plane generators.
void searchPair(Search& s, int i, int j) {
  const glm::dvec3 L = glm::cross(s.h[i], s.h[j]);
  const double l2 = glm::dot(L, L);
  if (!(l2 > 0.0)) return;
  const double length = std::sqrt(l2);
  std::array<double, 6> sign{};
  std::array<int, 6> flat{};
  int nFlat = 0;
  for (int k = 0; k < 6; ++k) {
    if (k == i || k == j || s.h[k] == glm::dvec3(0.0)) continue;  // free, or unused (sign 0)
    const double along = glm::dot(s.h[k], L);
    sign[k] = std::copysign(1.0, along);
    if (std::abs(along) <= kInPlane * std::sqrt(glm::dot(s.h[k], s.h[k])) * length) flat[nFlat++] = k;
  }
  for (const double side : {-1.0, 1.0}) {
    for (int mask = 0; mask < (1 << nFlat); ++mask) {
      std::array<double, 6> c{};
      for (int k = 0; k < 6; ++k) c[k] = side * sign[k];
      for (int f = 0; f < nFlat; ++f) c[flat[f]] = (mask >> f) & 1 ? 1.0 : -1.0;
      s.offerFacet(c, i, j, L, l2);
    }
  }
}

}  // namespace

CoreClosest closestZonotopes(const Zonotope& a, const Zonotope& b) {
  Search s;
  s.origin = a.centre - b.centre;
  for (int k = 0; k < 3; ++k) {
    s.h[k] = a.generators[k];
    s.h[3 + k] = -b.generators[k];
  }
  for (int i = 0; i < 6; ++i) {
    for (int j = i + 1; j < 6; ++j) searchPair(s, i, j);
  }
  CoreClosest out;
  if (!s.found) {
    out.overlap = true;
    return out;
  }
  out.pointA = a.centre;
  out.pointB = b.centre;
  for (int k = 0; k < 3; ++k) {
    out.pointA += s.x[k] * a.generators[k];
    out.pointB += s.x[3 + k] * b.generators[k];
  }
  out.distance = glm::length(out.pointB - out.pointA);
  return out;
}

}  // namespace fw::collision::detail
