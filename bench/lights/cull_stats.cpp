#include "cull_stats.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace bench::lights {

namespace {

constexpr std::uint32_t kTile = 16, kSlices = 32;  // ClusteredLighting's tile side and slices
constexpr double kMaxTests = 2e8;                  // light tests per cull and point

/// The stored points' world box and view-depth range of a tile or a cluster, and how many they are.
struct Bounds {
  glm::dvec3 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
  double zMin = std::numeric_limits<double>::infinity(), zMax = -std::numeric_limits<double>::infinity();
  std::uint32_t pixels = 0;

  void add(const glm::dvec3& s, double z) {
    lo = glm::min(lo, s);
    hi = glm::max(hi, s);
    zMin = std::min(zMin, z);
    zMax = std::max(zMax, z);
    ++pixels;
  }
  /// True unless the sphere (c, r) of view depth zc misses the box or the depth range.
  [[nodiscard]] bool touches(const glm::dvec3& c, double zc, double r) const {
    return zc + r >= zMin && zc - r <= zMax && glm::length(c - glm::clamp(c, lo, hi)) <= r;
  }
};

/// cluster_cull.glsl's clusterSlice.
std::uint32_t slice(double z, double nearPlane, double farPlane) {
  const double t = std::log2(std::max(z, nearPlane) / nearPlane) / std::log2(farPlane / nearPlane);
  return static_cast<std::uint32_t>(std::clamp(std::floor(t * kSlices), 0.0, double(kSlices - 1)));
}

}  // namespace

CullCounts cullCounts(const oracle::cpu_shading::GBuffer& gbuffer, const fw::scene::Camera& camera,
                      const std::vector<fw::scene::PointLight>& lights, double radius) {
  const glm::dmat4 view(camera.view());
  const auto depth = [&](const glm::dvec3& p) { return -(view * glm::dvec4(p, 1.0)).z; };
  const std::uint32_t tilesX = (gbuffer.width + kTile - 1) / kTile, tilesY = (gbuffer.height + kTile - 1) / kTile;
  const double tests = double(tilesX) * tilesY * double(lights.size()) * 4.0;  // about 4 clusters a tile
  const std::uint32_t stride = std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::ceil(tests / kMaxTests)));
  std::vector<glm::dvec4> centres;  // xyz, w = view depth
  for (const fw::scene::PointLight& l : lights) centres.emplace_back(glm::dvec3(l.position), depth(l.position));

  double tileSum = 0.0, clusterSum = 0.0, covered = 0.0;
  for (std::uint32_t t = 0; t < tilesX * tilesY; t += stride) {
    const std::uint32_t x0 = (t % tilesX) * kTile, y0 = (t / tilesX) * kTile;
    Bounds tile;
    std::array<Bounds, kSlices> clusters;
    for (std::uint32_t y = y0; y < std::min(y0 + kTile, gbuffer.height); ++y) {
      for (std::uint32_t x = x0; x < std::min(x0 + kTile, gbuffer.width); ++x) {
        const glm::vec4 s = gbuffer.position[std::size_t{y} * gbuffer.width + x];
        if (s.w == 0.0f) continue;
        const double z = std::max(depth(glm::dvec3(s)), 0.0);
        tile.add(glm::dvec3(s), z);
        clusters[slice(z, camera.nearPlane, camera.farPlane)].add(glm::dvec3(s), z);
      }
    }
    if (tile.pixels == 0) continue;
    covered += tile.pixels;
    for (const glm::dvec4& c : centres) {
      if (!tile.touches(glm::dvec3(c), c.w, radius)) continue;
      tileSum += tile.pixels;
      for (const Bounds& b : clusters) {
        if (b.pixels != 0 && b.touches(glm::dvec3(c), c.w, radius)) clusterSum += b.pixels;
      }
    }
  }
  if (covered == 0.0) return {};
  return {tileSum / covered, clusterSum / covered};
}

}  // namespace bench::lights
