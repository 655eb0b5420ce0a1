#include "fw/gpu/texture.hpp"

#include "fw/core/format.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace fw::gpu {

namespace {
// The image format of `kind`; throws fw::Error naming the device if it cannot filter it linearly
// (every desktop driver and lavapipe can; Vulkan does not require it of R16G16B16A16_UNORM).
VkFormat formatFor(const core::Context& context, TextureKind kind) {
  if (kind == TextureKind::Data) return VK_FORMAT_R8G8B8A8_UNORM;
  return context.findSupportedFormat(
      {VK_FORMAT_R16G16B16A16_UNORM},
      VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT);
}

// The 16-bit linear value a colour texture stores for sRGB byte b: round(65535 * decode(b / 255))
// with the exact IEC 61966-2-1 curve. Note: not R8G8B8A8_SRGB, whose decode a device may
// approximate (Mesa 22's lavapipe uses a cubic polynomial, up to 12% off near byte 11, which moved
// a third of the textured albedo bytes of the deferred G-buffer one step away from the exact
// value); decoding once here makes every device filter the same linear texels. Distinct bytes map
// to values at least 19 apart, so the mapping inverts exactly (download()).
const std::array<std::uint16_t, 256>& linearFromSrgb() {
  static const std::array<std::uint16_t, 256> table = [] {
    std::array<std::uint16_t, 256> t{};
    for (int b = 0; b < 256; ++b) {
      const double linear = core::srgbDecode(b / 255.0);
      t[b] = static_cast<std::uint16_t>(std::lround(linear * 65535.0));
    }
    return t;
  }();
  return table;
}

// The texels as the image stores them: RGBA8 as given (Data), or per channel 16-bit, rgb decoded
// and alpha (linear) widened as b * 257 = round(65535 * b / 255) (Color).
std::vector<std::byte> storedTexels(std::span<const std::uint8_t> rgba, TextureKind kind) {
  if (kind == TextureKind::Data) {
    const auto bytes = std::as_bytes(rgba);
    return {bytes.begin(), bytes.end()};
  }
  std::vector<std::uint16_t> wide(rgba.size());
  for (std::size_t i = 0; i < rgba.size(); ++i) {
    wide[i] = i % 4 == 3 ? static_cast<std::uint16_t>(rgba[i] * 257u) : linearFromSrgb()[rgba[i]];
  }
  const auto bytes = std::as_bytes(std::span(wide));
  return {bytes.begin(), bytes.end()};
}
}  // namespace

core::DeviceHandle<VkSampler> createSampler(const core::Context& context, VkSamplerAddressMode address,
                                            VkFilter filter) {
  // One level (maxLod 0), the same filter both ways and the same address mode on every axis.
  const VkSamplerCreateInfo info{.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
                                 .magFilter = filter,
                                 .minFilter = filter,
                                 .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                 .addressModeU = address,
                                 .addressModeV = address,
                                 .addressModeW = address,
                                 .maxLod = 0.0f,
                                 .borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK};
  VkSampler sampler = VK_NULL_HANDLE;
  core::check(vkCreateSampler(context.device(), &info, nullptr, &sampler), "vkCreateSampler");
  return {context.device(), sampler, vkDestroySampler};
}

Texture::Texture(const core::Context& context, std::uint32_t width, std::uint32_t height,
                 std::span<const std::uint8_t> rgba, TextureKind kind)
    : image_(context, core::ImageDesc{width, height, formatFor(context, kind),
                                      VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                          VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                      VK_IMAGE_ASPECT_COLOR_BIT}),
      sampler_(createSampler(context)),
      kind_(kind) {
  image_.upload(storedTexels(rgba, kind), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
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
  if (kind_ == TextureKind::Data) {
    std::vector<std::uint8_t> out(bytes.size());
    for (std::size_t i = 0; i < bytes.size(); ++i) out[i] = static_cast<std::uint8_t>(bytes[i]);
    return out;
  }
  // Colour: back from the 16-bit values to the bytes they were made from (storedTexels inverted).
  std::vector<std::uint16_t> wide(bytes.size() / 2);
  std::memcpy(wide.data(), bytes.data(), wide.size() * 2);
  const auto& table = linearFromSrgb();
  std::vector<std::uint8_t> out(wide.size());
  for (std::size_t i = 0; i < wide.size(); ++i) {
    out[i] = i % 4 == 3
                 ? static_cast<std::uint8_t>(wide[i] / 257u)
                 : static_cast<std::uint8_t>(std::lower_bound(table.begin(), table.end(), wide[i]) - table.begin());
  }
  return out;
}

}  // namespace fw::gpu
