// The debugger's colours: free and in-contact colliders, the depth ramp of tree boxes, the
// highlight of the nodes a query visited, and the contacts' witness points and normals.
#pragma once

#include "fw/debug/line_vertex.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace fw::debug {

/// Every colour ColliderShow draws with (RGBA8, packRgba8).
struct Palette {
  std::uint32_t free = packRgba8(0, 255, 0);        ///< a collider in no contact
  std::uint32_t contact = packRgba8(255, 0, 0);     ///< a collider in contact
  std::uint32_t visited = packRgba8(255, 255, 0);   ///< a tree node the last query visited
  std::uint32_t witnessA = packRgba8(255, 140, 0);  ///< a contact's witness point on collider a
  std::uint32_t witnessB = packRgba8(0, 160, 255);  ///< a contact's witness point on collider b
  std::uint32_t normal = packRgba8(255, 255, 255);  ///< a contact's normal arrow
  /// Tree boxes from the shallowest shown depth (first stop) to the deepest (last stop).
  std::vector<std::uint32_t> depthRamp = {packRgba8(40, 80, 255), packRgba8(0, 220, 220), packRgba8(255, 0, 255)};
};

/// The colour a fraction t in [0, 1] of the way along the stops (channels interpolated linearly,
/// rounded; t clamped; one stop: that colour; none: opaque white).
[[nodiscard]] std::uint32_t rampColour(std::span<const std::uint32_t> stops, double t);

}  // namespace fw::debug
