// fw::core format facts, read from the Vulkan headers' own tables (vulkan_format_traits.hpp) rather
// than a hand-written list that drifts: texel sizes, sRGB-ness, channel order, names.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

namespace fw::core {

/// Bytes per texel of an uncompressed format (e.g. 4 for R8G8B8A8_UNORM, 8 for R16G16B16A16_SFLOAT);
/// throws fw::Error for compressed, multi-planar or undefined formats.
[[nodiscard]] std::uint32_t texelSize(VkFormat format);
/// True for the *_SRGB colour formats, where the hardware encodes on store and decodes on sampling.
[[nodiscard]] bool isSrgbFormat(VkFormat format);
/// The exact sRGB decode (IEC 61966-2-1) of one encoded channel in [0, 1]: encoded -> linear (the
/// inverse of srgbEncode in shaders/include/lighting.glsl).
[[nodiscard]] double srgbDecode(double encoded);
/// True for 8-bit, four-channel colour formats (RGBA or BGRA order, UNORM or SRGB): what a PNG holds.
[[nodiscard]] bool isRgba8Like(VkFormat format);
/// True when the first channel in memory is blue (B8G8R8A8_*): read-backs swap it to RGBA.
[[nodiscard]] bool isBgraOrder(VkFormat format);
/// "R8G8B8A8Unorm" and the like (vk::to_string), for messages.
[[nodiscard]] std::string formatName(VkFormat format);

}  // namespace fw::core
