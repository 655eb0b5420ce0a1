#include "fw/render/light_buffer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "fw/core/format.hpp"

namespace fw::render {

std::size_t lightBufferSize(std::size_t count) {
  return sizeof(GpuLightsHeader) + sizeof(GpuPointLight) * (count == 0 ? 1 : count);
}

// The background is stored as round(255 * clearColor) (lighting.glsl, "Output"). The value handed
// to the device is that byte k as k / 255, not clearColor itself: a colour such as 0.1 lies on a tie
// (25.5) that conforming devices round either way (NVIDIA and lavapipe differ), while k / 255
// converts to k on every device. On an *_SRGB target, which encodes on store, it is decoded first.
glm::vec4 storedClearColor(const scene::Scene& scene, const core::RenderTarget& target) {
  const bool srgb = core::isSrgbFormat(target.colorFormat());
  glm::vec4 c(1.0f);
  for (int i = 0; i < 3; ++i) {
    const double byte = std::round(std::clamp(static_cast<double>(scene.render.clearColor[i]), 0.0, 1.0) * 255.0);
    c[i] = static_cast<float>(srgb ? core::srgbDecode(byte / 255.0) : byte / 255.0);
  }
  return c;
}

std::vector<std::byte> packLights(const scene::Lights& lights) {
  std::vector<std::byte> out(lightBufferSize(lights.points.size()));
  GpuLightsHeader header;
  header.count = static_cast<std::uint32_t>(lights.points.size());
  std::memcpy(out.data(), &header, sizeof header);
  for (std::size_t i = 0; i < lights.points.size(); ++i) {
    const scene::PointLight& p = lights.points[i];
    const GpuPointLight g{glm::vec4(p.position, p.radius), glm::vec4(p.color, p.intensity)};
    std::memcpy(out.data() + sizeof header + i * sizeof g, &g, sizeof g);
  }
  return out;
}

}  // namespace fw::render
