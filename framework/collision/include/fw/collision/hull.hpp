// A convex hull collider: the hull of a set of points, built once by qhull (its vertices and
// triangular faces, in the local frame), and its world form.
//
// Semantics (docs/collision.md, "Hulls"): the set is exactly Wm * conv(points), a closed convex
// polytope (flat or a segment under a singular matrix). Degenerate point sets are rejected when the
// hull is built: fewer than 4 distinct points, collinear or coplanar points (fw::Error naming it);
// duplicate points are merged first.
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace fw::collision {

/// A convex polytope in its local frame, as qhull builds it.
struct HullShape {
  std::vector<glm::vec3> vertices;                      ///< the hull's vertices, each an input point, sorted (x, y, z)
  std::vector<std::array<std::uint32_t, 3>> faces;      ///< triangles, counter-clockwise seen from outside
  std::vector<std::array<std::uint32_t, 2>> edges;      ///< the triangles' edges, each once (lower index first)
  std::vector<std::array<std::uint32_t, 2>> edgeFaces;  ///< each edge's two triangles (~0u: none)
};

/// The convex hull of `points` (qhull, reentrant libqhull_r, triangulated output). Throws fw::Error
/// naming the problem for a NaN or infinite point, fewer than 4 distinct points, points on one
/// line or in one plane (also when qhull finds them flat within its precision).
[[nodiscard]] HullShape buildHull(std::span<const glm::vec3> points);

/// The world form: the local vertices placed by the world matrix (in double), and the local hull
/// whose faces and edges index them.
struct WorldHull {
  std::vector<glm::dvec3> vertices;        ///< Wm * vertex, in the order of shape->vertices
  std::shared_ptr<const HullShape> shape;  ///< the local hull (faces, edges)
  glm::dvec3 centroid{0.0};                ///< the mean of the vertices
  double magnitude = 0.0;                  ///< the largest |coordinate| of the vertices
};

/// A placed hull as a pair test takes it: the world form, shared (placing once, copying cheaply).
struct PlacedHull {
  std::shared_ptr<const WorldHull> hull;  ///< never null once placed
};

/// Places a hull by the affine world matrix `world`.
[[nodiscard]] PlacedHull toWorld(const std::shared_ptr<const HullShape>& shape, const glm::dmat4& world);

}  // namespace fw::collision
