// The lighting benchmark's scene (lights_bench.hpp): a textured floor under a seeded grid of the
// shapes of scenes/assets, its camera, the box the lights are drawn in, and the measured number
// of lights that reach a covered pixel, with the coverage sweeps' radius calibration.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "fw/scene/scene.hpp"
#include "oracle/cpu_shading/reference.hpp"

namespace bench::lights {

/// The box the lights are drawn in: the visible floor's bounds, y in [0.1, 3].
struct LightBox {
  glm::vec3 lo{0.0f}, hi{0.0f};
  [[nodiscard]] double volume() const { return double(hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z); }
  [[nodiscard]] double diagonal() const { return glm::length(glm::dvec3(hi - lo)); }
};

/// The benchmark scene for image aspect `aspect` (no lights; the meshes and texture from `assets`)
/// and the light box over its visible floor.
[[nodiscard]] std::pair<fw::scene::Scene, LightBox> benchScene(double aspect, std::uint64_t seed,
                                                               const std::filesystem::path& assets);

/// The depth-complexity scene (any aspect): a long floor seen from eye height along -z,
/// a seeded field of tall thin pillars from 3 m to 70 m away and a back wall at 80 m, so that many
/// tiles hold a near pillar's edge and the far floor at once; the light box spans the whole visible
/// volume between them (x in [-16, 16], y in [0.1, 4], z in [-72, -3]).
[[nodiscard]] std::pair<fw::scene::Scene, LightBox> benchDeepScene(std::uint64_t seed,
                                                                   const std::filesystem::path& assets);

/// `count` lights drawn uniformly in `box` (seeded), radius not set yet.
[[nodiscard]] std::vector<fw::scene::PointLight> drawLights(const LightBox& box, std::uint32_t count,
                                                            std::uint64_t seed);

/// The indices of a G-buffer's covered pixels.
[[nodiscard]] std::vector<std::uint32_t> coveredPixels(const oracle::cpu_shading::GBuffer& gbuffer);

/// The mean number of `lights` (of radius `radius`) whose sphere holds a covered pixel's stored
/// world position, over every covered pixel or an even subsample (at most 1e8 light tests).
[[nodiscard]] double lightsPerPixel(const oracle::cpu_shading::GBuffer& gbuffer,
                                    const std::vector<std::uint32_t>& covered,
                                    const std::vector<fw::scene::PointLight>& lights, double radius);

/// What a sweep's radius is chosen by.
struct SweepTarget {
  double radius = 2.0;    ///< fixed-radius' radius
  double coverage = 8.0;  ///< the coverage sweeps' lights per covered pixel
};

/// The radius of `sweep` for `lights`: fixed, or calibrated to about target.coverage lights per
/// pixel. For surface-coverage it also sets the lights' heights for that radius (from the heights
/// drawLights gave them, read as fractions of the box's height).
[[nodiscard]] double sweepRadius(const SweepTarget& target, const std::string& sweep, const LightBox& box,
                                 std::vector<fw::scene::PointLight>& lights,
                                 const oracle::cpu_shading::GBuffer& gbuffer,
                                 const std::vector<std::uint32_t>& covered);

}  // namespace bench::lights
