// The wireframe generators: one free function per world shape, each appending LINE_LIST vertices
// (two per line) to a buffer. How each shape is drawn, and why: docs/debugger.md.
//
// They take the collision module's world forms (fw/collision/*.hpp, made by
// PlacedCollider::placeForm), so a line lies exactly where the module places the shape, up to the
// rounding of double to float.
#pragma once

#include "fw/collision/aabb.hpp"
#include "fw/collision/capsule.hpp"
#include "fw/collision/obb.hpp"
#include "fw/collision/placed.hpp"
#include "fw/collision/point.hpp"
#include "fw/collision/sphere.hpp"
#include "fw/debug/line_vertex.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace fw::debug {

/// What every generator needs besides the shape: the colour, the tag, and the view.
struct LineStyle {
  std::uint32_t rgba8 = packRgba8(0, 255, 0);  ///< colour of every line
  std::uint32_t tag = 0;                       ///< tag of every vertex
  glm::dvec3 eye{0.0};                         ///< camera position (silhouettes, point size)
  int segments = 16;                           ///< lines per full circle (made even, 4 .. 1024; half circles: half)
  double pointPixels = 6.0;                    ///< half arm of a point's cross, in pixels
  double pixelsPerRadian = 1000.0;             ///< viewport height / vertical field of view
};

/// The 12 edges of a parallelepiped: corner k (WorldObb::corners) joined to corner k | (1 << i)
/// for every axis i whose bit k lacks.
void appendBox(std::vector<LineVertex>& out, const collision::WorldObb& box, const LineStyle& style);
/// The 12 edges of an axis-aligned box (the world bounds of an aabb collider's rotated box).
void appendAabb(std::vector<LineVertex>& out, const collision::WorldAabb& box, const LineStyle& style);

/// Three great circles (in the world XY, YZ and ZX planes) and the silhouette.
void appendSphere(std::vector<LineVertex>& out, const collision::WorldSphere& sphere, const LineStyle& style);
/// The circle where view rays from style.eye graze the sphere (nothing when the eye is inside).
void appendSphereSilhouette(std::vector<LineVertex>& out, const collision::WorldSphere& sphere, const LineStyle& style);

/// Two hemispheres (the end rings and two half meridians each), four side lines and the
/// silhouette; a capsule of zero length is drawn as its sphere.
void appendCapsule(std::vector<LineVertex>& out, const collision::WorldCapsule& capsule, const LineStyle& style);
/// The capsule's outline from style.eye: the two side lines where view rays graze the cylinder and
/// the arcs of the end spheres' silhouettes that lie on the caps.
void appendCapsuleSilhouette(std::vector<LineVertex>& out, const collision::WorldCapsule& capsule,
                             const LineStyle& style);

/// A cylinder's two rim ellipses and the two side lines where view rays from style.eye graze its
/// lateral surface (none when the eye is inside it, or the cylinder is flat).
void appendCylinder(std::vector<LineVertex>& out, const collision::WorldCylinder& cylinder, const LineStyle& style);

/// A three-axis cross whose half arm subtends style.pointPixels / style.pixelsPerRadian radians
/// at the eye, so that it keeps its screen size: half arm = that angle * |eye - point|.
void appendPoint(std::vector<LineVertex>& out, const collision::WorldPoint& point, const LineStyle& style);
/// The half arm appendPoint draws for a point at `distance` from the eye.
[[nodiscard]] double pointHalfArm(double distance, const LineStyle& style);

/// The shape of one placed non-bvh form (the dispatcher over the functions above).
void appendForm(std::vector<LineVertex>& out, const collision::PlacedCollider::Form& form, const LineStyle& style);

/// A placed collider: its form, or for a bvh each of its placed leaves (placed.leaves()).
void appendPlaced(std::vector<LineVertex>& out, const collision::PlacedCollider& placed, const LineStyle& style);

}  // namespace fw::debug
