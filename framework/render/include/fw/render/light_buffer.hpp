// fw::render light buffer: the GPU point-light record that forward, every deferred mode and the
// lighting benchmark's kernel read (std430 `Lights` in shaders/include/forward_interface.glsl,
// deferred_interface.glsl and shaders/bench/shade_kernel.comp), its packing, and the background
// colour as a target stores it.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fw/core/render_target.hpp"
#include "fw/scene/scene.hpp"

namespace fw::render {

/// One light in the storage buffer (std430; mirrors PointLight in shaders/include/lighting.glsl).
struct GpuPointLight {
  glm::vec4 positionRadius{0.0f};  ///< bytes 0-15: xyz position (m), w radius (m)
  glm::vec4 colorIntensity{0.0f};  ///< bytes 16-31: rgb colour, a intensity
};
static_assert(sizeof(GpuPointLight) == 32);

/// The storage buffer's header: the count, padded to 16 bytes; GpuPointLight[count] follows.
struct GpuLightsHeader {
  std::uint32_t count = 0;           ///< bytes 0-3: the number of lights
  std::uint32_t pad[3] = {0, 0, 0};  ///< bytes 4-15: std430 padding before the array (zero)
};
static_assert(sizeof(GpuLightsHeader) == 16);

/// Bytes of a light buffer for `count` lights (header + at least one entry, so it is never empty).
[[nodiscard]] std::size_t lightBufferSize(std::size_t count);

/// The light buffer content for `lights` (header + one entry per light; at least one entry so the
/// buffer is never empty).
[[nodiscard]] std::vector<std::byte> packLights(const scene::Lights& lights);

/// The clear value that makes `target` store round(255 * the scene's clearColor) (lighting.glsl,
/// "Output"): the colour itself on a UNORM target, its sRGB decode on an *_SRGB one; alpha 1.
[[nodiscard]] glm::vec4 storedClearColor(const scene::Scene& scene, const core::RenderTarget& target);

}  // namespace fw::render
