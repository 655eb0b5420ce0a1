// Internal: the exact leaves of the collision oracle and the leaf-pair steps that the verdict
// (exact_collide.cpp, which defines them) and the contact oracle (exact_contact.cpp) share.
#pragma once

#include "exact_numbers.hpp"
#include "oracle/cgal/oracle.hpp"

#include "fw/collision/collider.hpp"

#include <glm/glm.hpp>

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

namespace oracle::cgal::detail {

/// An exact affine matrix: rows 0..2, columns 0..3 (column 3 is the translation).
struct Affine {
  std::array<std::array<NT, 4>, 3> m;
};

/// One convex leaf: exact core points, exact squared radius, and double copies for the filters.
struct Leaf {
  std::vector<std::array<NT, 3>> points;
  NT radius2{0};
  double radius = 0.0;
  std::vector<glm::dvec3> approx;  // the points in double (rounded)
  // A cylinder: `points` is its inscribed prism, `outer` its circumscribed one (empty otherwise).
  std::vector<std::array<NT, 3>> outer;
  fw::collision::ShapeType type = fw::collision::ShapeType::Point;
  // For the erosion (double): obb centre and half edges; aabb bounds.
  glm::dvec3 centre{0.0};
  std::array<glm::dvec3, 3> halfEdges{};
};

/// Two leaves' cores and squared radii, translated by one exact point and scaled by one exact power
/// of two s.
struct ScaledPair {
  std::vector<Vec> ta, tb;  // the translated, scaled cores
  NT ra2, rb2;              // the scaled squared radii
  double s = 1.0;           // the scale
};

/// A leaf pair's exact verdict and band flag.
struct PairResult {
  bool collides = false;
  bool inBand = false;
};

/// The band of a pair of leaf lists (docs/collision.md): delta = 1e-5 * scale, scale = M + 1.
struct Band {
  double delta = 0.0;
  double scale = 1.0;
};

/// The identity matrix.
[[nodiscard]] Affine identity();
/// Every non-bvh leaf of `root` placed by the exactly composed matrices (explicit stack).
void collectLeaves(const fw::collision::Collider& root, const Affine& parent, std::vector<Leaf>& out);
/// The band of the pair whose leaves these are.
[[nodiscard]] Band bandOf(const std::vector<Leaf>& leavesA, const std::vector<Leaf>& leavesB);
/// sqrt(num / den) in double for exact num >= 0, den > 0, without overflow at any magnitude.
[[nodiscard]] double sqrtRatio(const NT& num, const NT& den);
/// The pair translated by one exact point and scaled by one exact power of two to unit magnitude.
[[nodiscard]] ScaledPair scaleToUnit(const Leaf& a, const Leaf& b);
/// The exact squared distance num / den (den > 0) of the scaled cores.
[[nodiscard]] ExactDistance squaredDistance(const ScaledPair& pair, fw::collision::ShapeType typeA,
                                            fw::collision::ShapeType typeB, Method method);
/// The exact squared distance num / den of two scaled cores of which one at least is a hull
/// (exact_hull.cpp): 0 when the origin is in the exact convex hull of their difference, else the
/// least exact distance to its facets; nullopt when that difference is not solid (the caller asks
/// CGAL's QP, which takes any points).
[[nodiscard]] std::optional<ExactDistance> hullSquaredDistance(const ScaledPair& pair);
/// The exact convex hull of D = core A - core B of a scaled pair (exact_hull.cpp): its facets as
/// exact triangles (one per face of CGAL's hull, degenerate ones dropped) and count * the centroid
/// of its vertices; solid false (and no facets) when D spans no volume.
struct DifferenceHull {
  bool solid = false;
  std::vector<std::array<Vec, 3>> facets;
  Vec centroidK{NT(0), NT(0), NT(0)};
  NT count{0};
};
/// The exact hull of the pair's difference (filtered exact predicates).
[[nodiscard]] DifferenceHull differenceHull(const ScaledPair& pair);
/// The exact squared distance from the origin to a solid difference hull (0 when inside or on it).
[[nodiscard]] ExactDistance hullDistance(const DifferenceHull& hull);
/// The facet of a difference hull nearest the origin: its exact squared distance num2 / nn and its
/// outward normal (for an origin inside or on the hull).
struct NearestFacet {
  NT num2{0};
  NT nn{1};
  Vec normal{NT(0), NT(0), NT(0)};
};
/// The facet of a solid difference hull nearest the origin (which lies inside or on it).
[[nodiscard]] NearestFacet nearestFacet(const DifferenceHull& hull);
/// A cylinder's leaf (exact_cylinder.cpp): its inscribed prism in `points`, its circumscribed one in
/// `outer`, both placed by w exactly; typed as a hull (both are exact polytopes).
void cylinderLeaf(const fw::collision::Collider& c, const Affine& w, Leaf& leaf);
/// One side of a leaf's bracket as a plain leaf: the inscribed (outer false) or the circumscribed
/// prism of a cylinder; any other leaf unchanged.
[[nodiscard]] Leaf bracketSide(const Leaf& leaf, bool outer);
/// The bracket's verdict from the inscribed and the circumscribed pairs' (exact_cylinder.cpp).
[[nodiscard]] PairResult bracketVerdict(const PairResult& inner, const PairResult& outer);
/// The verdict of a pair with a cylinder leaf (exact_cylinder.cpp): colliding when the inscribed
/// pair collides outside the band, separated when the circumscribed pair is apart outside it, else
/// in band.
[[nodiscard]] PairResult judgeBracket(const Leaf& a, const Leaf& b, double delta, double scale, Method method);
/// The verdict and band flag of a scaled pair from its exact squared core distance d, its scaled
/// squared radii, radius sum and delta; insideDepth() gives the (scaled) depth of the origin inside
/// conv(D), asked only when the cores meet.
[[nodiscard]] PairResult verdictOf(const ExactDistance& d, const NT& ra2, const NT& rb2, double radiusS, double deltaS,
                                   const std::function<double()>& insideDepth);
/// The exact verdict and band flag of two leaves.
[[nodiscard]] PairResult judgeLeaves(const Leaf& a, const Leaf& b, double delta, double scale, Method method);

}  // namespace oracle::cgal::detail
