// The CPU shading reference's internal stages shared by its files: the screen triangles that
// geometry.cpp makes (steps 1-5 of reference.hpp) and reference.cpp rasterises and shades (steps
// 6-11).
#pragma once

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <vector>

#include "fw/base/mesh_data.hpp"
#include "oracle/cpu_shading/reference.hpp"

namespace oracle::cpu_shading {

/// What is interpolated across a triangle.
struct Attributes {
  glm::dvec3 position{0.0};  ///< world position
  glm::dvec3 normal{0.0};    ///< world normal, not normalised
  glm::dvec2 uv{0.0};        ///< texture coordinates
};

/// A triangle after clipping, snapping and culling, oriented so that its doubled area is positive.
struct ScreenTriangle {
  std::int64_t x[3], y[3];  ///< framebuffer coordinates in 1/256 pixel (coverage)
  double fx[3], fy[3];      ///< the same, unsnapped (attribute interpolation)
  double z[3];              ///< z_f
  double invW[3];           ///< 1 / w_c
  Attributes attributes[3];
  std::int64_t area2;          ///< edge function of the third vertex against the first edge, > 0
  std::uint32_t material;      ///< index into the material table
  int minX, minY, maxX, maxY;  ///< covered pixel range (inclusive), inside the framebuffer
};

/// The edge function of p against the edge a -> b (twice the signed area of a, b, p).
inline std::int64_t edge(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by, std::int64_t px,
                         std::int64_t py) {
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

/// Transforms, clips, snaps and culls one instance's triangles (appended to `out` in index order).
void instanceTriangles(const fw::MeshData& mesh, const glm::dmat4& world, const ReferenceCamera& cam,
                       std::uint32_t material, std::vector<ScreenTriangle>& out);

}  // namespace oracle::cpu_shading
