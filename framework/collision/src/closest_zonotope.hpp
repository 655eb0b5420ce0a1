// Internal: the closest points of two zonotope cores by the facets of their difference
// (src/closest_zonotope.cpp), the better-conditioned check of contact.cpp's separated answers.
#pragma once

#include "fw/collision/pair_tests.hpp"

#include <array>

namespace fw::collision::detail {

/// A zonotope c + sum_k [-1, 1] g_k (unused generators zero: a point, a segment, a box).
struct Zonotope {
  glm::dvec3 centre{0.0};                ///< its centre
  std::array<glm::dvec3, 3> generators;  ///< its half-edge generators
};

/// The closest points of two zonotopes that do not meet, as the nearest point to the origin of a
/// facet of their difference (each facet in the generators' own coordinates, so that every point
/// is a combination of the inputs' generators: no simplex of nearly equal points is solved).
/// overlap is set, and no point, where no facet was found (all generators parallel).
[[nodiscard]] CoreClosest closestZonotopes(const Zonotope& a, const Zonotope& b);

}  // namespace fw::collision::detail
