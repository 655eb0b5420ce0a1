// The exact distance of a leaf pair with a hull collider (exact_leaves.hpp, hullSquaredDistance).
//
// A hull is no zonotope, so the candidate axes of certified_distance.cpp do not prove an overlap for
// it. Here D = core A - core B (every vertex difference exact in CGAL::Gmpzf) is hulled exactly
// (CGAL::convex_hull_3 over the homogeneous Gmpzf kernel, as exact_contact.cpp does for the depth):
//   - the origin is in conv(D) iff no facet has it strictly outside, decided by the exact sign of
//     n . (0 - v0) against that of n . (g - v0), g the vertices' centroid (inside the solid hull);
//   - otherwise the distance is the least exact distance from the origin to a facet it sees (a
//     closed triangle: the projection when its exact barycentrics are >= 0, else an edge or a
//     vertex), each a ratio num / den of Gmpzf compared by cross-multiplication.
// Nothing is rounded: the caller gets num / den exactly. A flat D (a hull under a singular matrix
// against a flat shape) is left to CGAL's QP.
//
// Speed: the hull is built over a filtered kernel (CGAL::Filtered_kernel over Cartesian Gmpzf: each
// orientation is first evaluated in interval arithmetic and only in exact Gmpzf when the interval
// does not decide its sign, so every predicate stays exact), and a caller that needs both the
// distance and the deepest facet builds it once (differenceHull).
#include <CGAL/Convex_hull_traits_3.h>
#include <CGAL/Filtered_kernel.h>
#include <CGAL/Lazy_exact_nt.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <array>
#include <optional>
#include <vector>

#include "exact_leaves.hpp"
#include "exact_numbers.hpp"
#include "fw/base/error.hpp"

// The filter's exact fallback: the points' own Gmpzf (every predicate the hull asks is a sign of a
// polynomial of the coordinates: no division, so CGAL's choice of a rational field is not needed,
// and a predicate that did divide would not compile, Gmpzf having no operator/).
template <>
struct CGAL::internal::Exact_field_selector<CGAL::Lazy_exact_nt<CGAL::Gmpzf>> {
  using Type = CGAL::Gmpzf;
};
template <>
struct CGAL::internal::Exact_ring_selector<CGAL::Lazy_exact_nt<CGAL::Gmpzf>> {
  using Type = CGAL::Gmpzf;
};
template <>
struct CGAL::NT_converter<CGAL::Lazy_exact_nt<CGAL::Gmpzf>, CGAL::Gmpzf> {
  const CGAL::Gmpzf& operator()(const CGAL::Lazy_exact_nt<CGAL::Gmpzf>& lazy) const { return lazy.exact(); }
};

namespace oracle::cgal::detail {
namespace {

using LazyNT = CGAL::Lazy_exact_nt<NT>;
using FK = CGAL::Filtered_kernel<CGAL::Simple_cartesian<LazyNT>>;
using HullMesh = CGAL::Surface_mesh<FK::Point_3>;
using HullTraits = CGAL::Convex_hull_traits_3<FK, HullMesh, CGAL::Tag_false>;

Vec scaled(const Vec& p, const NT& s) { return {p[0] * s, p[1] * s, p[2] * s}; }
Vec add(const Vec& p, const Vec& q) { return {p[0] + q[0], p[1] + q[1], p[2] + q[2]}; }

/// Whether the points span space, exactly.
bool solid(const std::vector<Vec>& d) {
  std::size_t i1 = 1;
  while (i1 < d.size() && isZero(sub(d[i1], d[0]))) ++i1;
  if (i1 >= d.size()) return false;
  const Vec e1 = sub(d[i1], d[0]);
  Vec normal{};
  std::size_t i2 = i1 + 1;
  for (; i2 < d.size(); ++i2) {
    normal = cross(e1, sub(d[i2], d[0]));
    if (!isZero(normal)) break;
  }
  if (i2 >= d.size()) return false;
  for (std::size_t i3 = i2 + 1; i3 < d.size(); ++i3) {
    if (!CGAL::is_zero(dot(normal, sub(d[i3], d[0])))) return true;
  }
  return false;
}

/// An exact ratio num / den, den > 0.
struct Ratio {
  NT num{0};
  NT den{1};
  [[nodiscard]] bool less(const Ratio& o) const { return num * o.den < o.num * den; }
};

/// The exact squared distance from the origin to the segment p-q.
Ratio segmentDistance(const Vec& p, const Vec& q) {
  const Vec e = sub(q, p);
  const NT den = dot(e, e);
  const NT t = -dot(p, e);
  if (!(den > NT(0)) || !(t > NT(0))) return {dot(p, p), NT(1)};
  if (!(t < den)) return {dot(q, q), NT(1)};
  const Vec x = add(scaled(p, den), scaled(e, t));  // den * (p + t / den * e)
  return {dot(x, x), den * den};
}

/// The exact squared distance from the origin to the closed triangle abc.
Ratio triangleDistance(const Vec& a, const Vec& b, const Vec& c) {
  const Vec e1 = sub(b, a), e2 = sub(c, a);
  const NT g00 = dot(e1, e1), g01 = dot(e1, e2), g11 = dot(e2, e2);
  const NT det = g00 * g11 - g01 * g01;
  const NT r0 = -dot(a, e1), r1 = -dot(a, e2);
  const NT l1 = r0 * g11 - r1 * g01, l2 = g00 * r1 - g01 * r0;
  if (det > NT(0) && !(l1 < NT(0)) && !(l2 < NT(0)) && !(l1 + l2 > det)) {
    const Vec x = add(add(scaled(a, det), scaled(e1, l1)), scaled(e2, l2));  // det * the projection
    return {dot(x, x), det * det};
  }
  Ratio best = segmentDistance(a, b);
  for (const Ratio& r : {segmentDistance(b, c), segmentDistance(c, a)}) {
    if (r.less(best)) best = r;
  }
  return best;
}

Vec exactPoint(const FK::Point_3& p) { return {p.x().exact(), p.y().exact(), p.z().exact()}; }

}  // namespace

DifferenceHull differenceHull(const ScaledPair& pair) {
  DifferenceHull out;
  std::vector<Vec> d;
  d.reserve(pair.ta.size() * pair.tb.size());
  for (const Vec& p : pair.ta) {
    for (const Vec& q : pair.tb) d.push_back(sub(p, q));
  }
  if (!solid(d)) return out;
  out.solid = true;
  std::vector<FK::Point_3> points;
  points.reserve(d.size());
  for (const Vec& p : d) points.emplace_back(LazyNT(p[0]), LazyNT(p[1]), LazyNT(p[2]));
  HullMesh hull;
  CGAL::convex_hull_3(points.begin(), points.end(), hull, HullTraits());
  for (const auto v : hull.vertices()) {
    out.centroidK = add(out.centroidK, exactPoint(hull.point(v)));
    out.count = out.count + NT(1);
  }
  out.facets.reserve(hull.number_of_faces());
  for (const auto f : hull.faces()) {
    std::array<Vec, 3> v{};
    int n = 0;
    for (const auto vd : CGAL::vertices_around_face(hull.halfedge(f), hull)) {
      if (n < 3) v[static_cast<std::size_t>(n)] = exactPoint(hull.point(vd));
      ++n;
    }
    if (!isZero(cross(sub(v[1], v[0]), sub(v[2], v[0])))) out.facets.push_back(v);
  }
  return out;
}

ExactDistance hullDistance(const DifferenceHull& hull) {
  bool inside = true, found = false;
  Ratio best;
  for (const std::array<Vec, 3>& v : hull.facets) {
    const Vec normal = cross(sub(v[1], v[0]), sub(v[2], v[0]));
    const NT origin = -dot(normal, v[0]);
    const NT centre = dot(normal, hull.centroidK) - hull.count * dot(normal, v[0]);
    if (!(origin * centre < NT(0))) continue;  // the origin is on the inner side of this facet (or on it)
    inside = false;
    const Ratio r = triangleDistance(v[0], v[1], v[2]);
    if (!found || r.less(best)) best = r;
    found = true;
  }
  if (inside) return ExactDistance{NT(0), NT(1)};
  return ExactDistance{best.num, best.den};
}

NearestFacet nearestFacet(const DifferenceHull& hull) {
  NearestFacet best;
  bool found = false;
  for (const std::array<Vec, 3>& v : hull.facets) {
    Vec n = cross(sub(v[1], v[0]), sub(v[2], v[0]));
    NT along = dot(n, v[0]);
    if (along < NT(0)) {  // outward: the origin is on the inner side
      n = {-n[0], -n[1], -n[2]};
      along = -along;
    }
    const NT num2 = along * along, nn = dot(n, n);
    if (!found || num2 * best.nn < best.num2 * nn) best = {num2, nn, n};
    found = true;
  }
  return best;
}

std::optional<ExactDistance> hullSquaredDistance(const ScaledPair& pair) {
  const DifferenceHull hull = differenceHull(pair);
  if (!hull.solid) return std::nullopt;
  return hullDistance(hull);
}

}  // namespace oracle::cgal::detail
