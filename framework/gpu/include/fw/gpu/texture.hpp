// fw::gpu::Texture: the course's bundle of VkImage + VkImageView + VkSampler, built from RGBA8
// pixels in memory (a file is decoded by fw::scene::decodeImage: gpu reads no file formats).
//
// Colour textures (albedo; the scene's "format": "C") hold sRGB-encoded bytes; they are decoded to
// linear once at load, by the exact sRGB curve, into R16G16B16A16_UNORM (round(65535 * linear);
// alpha b * 257), so sampling filters linear values and returns the same ones on every device (a
// device's R8G8B8A8_SRGB decode may be approximate: lavapipe's is a cubic polynomial). Data
// textures (normal maps, masks; "D") use R8G8B8A8_UNORM and are returned as stored.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/handle.hpp"
#include "fw/core/image.hpp"

namespace fw::gpu {

/// Colour (sRGB-encoded) or linear data.
enum class TextureKind { Color, Data };

class Texture {
 public:
  /// From `width*height` RGBA8 pixels (row-major, top row first); throws fw::Error on a size mismatch.
  [[nodiscard]] static Texture fromPixels(const core::Context& context, std::uint32_t width, std::uint32_t height,
                                          std::span<const std::uint8_t> rgba, TextureKind kind);
  /// A 1x1 opaque white texture (the albedo of an instance without one).
  [[nodiscard]] static Texture white(const core::Context& context);

  /// Reads the pixels back as the RGBA8 bytes they were made from (a colour texture's 16-bit
  /// values map back exactly; for tests).
  [[nodiscard]] std::vector<std::uint8_t> download() const;

  [[nodiscard]] const core::Image& image() const { return image_; }   ///< the image (SHADER_READ_ONLY layout)
  [[nodiscard]] VkSampler sampler() const { return sampler_.get(); }  ///< linear filter, repeat
  [[nodiscard]] TextureKind kind() const { return kind_; }            ///< colour or data
  /// Descriptor info for a combined image sampler binding.
  [[nodiscard]] VkDescriptorImageInfo descriptorInfo() const {
    return {sampler_.get(), image_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  }

 private:
  Texture(const core::Context& context, std::uint32_t width, std::uint32_t height, std::span<const std::uint8_t> rgba,
          TextureKind kind);
  core::Image image_;
  core::DeviceHandle<VkSampler> sampler_;
  TextureKind kind_;
};

/// Creates the framework's default sampler: linear min/mag filter, repeat addressing, no anisotropy.
[[nodiscard]] core::DeviceHandle<VkSampler> createSampler(const core::Context& context,
                                                          VkSamplerAddressMode address = VK_SAMPLER_ADDRESS_MODE_REPEAT,
                                                          VkFilter filter = VK_FILTER_LINEAR);

}  // namespace fw::gpu
