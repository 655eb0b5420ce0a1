// A texture as the GPU sampler of fw::gpu::createSampler sees it (oracle::cpu_shading internal).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <vector>

namespace oracle::cpu_shading {

/// Level 0 of a texture, decoded to linear values once, sampled like a VkSampler with linear
/// min/mag filter, VK_SAMPLER_ADDRESS_MODE_REPEAT and maxLod 0 (so no other level is ever chosen).
class LinearTexture {
 public:
  /// Loads an image file (fw::scene::decodeImage, the decoder whose bytes the GPU is given);
  /// `srgb`: an R8G8B8A8_SRGB texture (texels decoded by the exact sRGB curve), else UNORM (byte/255).
  /// Throws fw::Error naming the file.
  [[nodiscard]] static LinearTexture load(const std::filesystem::path& file, bool srgb);
  /// The 1x1 white texture the renderers bind for an instance without a texture.
  [[nodiscard]] static LinearTexture white();

  /// The filtered RGB at texture coordinate `uv` (Vulkan's rule for VK_FILTER_LINEAR: u = s W - 0.5,
  /// i0 = floor(u), weights frac(u), texel indices wrapped by repeat: i mod W).
  [[nodiscard]] glm::dvec3 sample(glm::dvec2 uv) const;

  [[nodiscard]] std::uint32_t width() const { return width_; }    ///< texels per row
  [[nodiscard]] std::uint32_t height() const { return height_; }  ///< rows

 private:
  std::uint32_t width_ = 0;
  std::uint32_t height_ = 0;
  std::vector<glm::dvec3> texels_;  // linear RGB, rows top first
};

}  // namespace oracle::cpu_shading
