#include "fw/gpu/texture.hpp"

#include <string>

namespace fw::gpu {

namespace {
VkFormat formatFor(TextureKind kind) {
  return kind == TextureKind::Color ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
}
}  // namespace

core::DeviceHandle<VkSampler> createSampler(const core::Context& context, VkSamplerAddressMode address, VkFilter filter) {
  // One level (maxLod 0), the same filter both ways and the same address mode on every axis.
  const VkSamplerCreateInfo info{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                                 .magFilter = filter, .minFilter = filter,
                                 .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                 .addressModeU = address, .addressModeV = address, .addressModeW = address,
                                 .maxLod = 0.0f,
                                 .borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK};
  VkSampler sampler = VK_NULL_HANDLE;
  core::check(vkCreateSampler(context.device(), &info, nullptr, &sampler), "vkCreateSampler");
  return {context.device(), sampler, vkDestroySampler};
}

Texture::Texture(const core::Context& context, std::uint32_t width, std::uint32_t height,
                 std::span<const std::uint8_t> rgba, TextureKind kind)
    : image_(context, core::ImageDesc{width, height, formatFor(kind),
                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                    VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                VK_IMAGE_ASPECT_COLOR_BIT}),
      sampler_(createSampler(context)),
      kind_(kind) {
  image_.upload(std::as_bytes(rgba), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
}

Texture Texture::fromPixels(const core::Context& context, std::uint32_t width, std::uint32_t height,
                            std::span<const std::uint8_t> rgba, TextureKind kind) {
  if (width == 0 || height == 0 || rgba.size() != std::size_t{width} * height * 4) {
    throw Error("fw::gpu::Texture::fromPixels: expected " + std::to_string(std::size_t{width} * height * 4) +
                " bytes of RGBA8 for " + std::to_string(width) + "x" + std::to_string(height) + ", got " +
                std::to_string(rgba.size()));
  }
  return Texture(context, width, height, rgba, kind);
}

Texture Texture::white(const core::Context& context) {
  const std::uint8_t pixel[4] = {255, 255, 255, 255};
  return Texture(context, 1, 1, pixel, TextureKind::Color);
}

std::vector<std::uint8_t> Texture::download() const {
  const std::vector<std::byte> bytes = image_.download(VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  std::vector<std::uint8_t> out(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) out[i] = static_cast<std::uint8_t>(bytes[i]);
  return out;
}

}  // namespace fw::gpu
