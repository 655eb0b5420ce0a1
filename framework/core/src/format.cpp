// fw::core format facts over vk::blockSize, vk::componentNumericFormat, vk::componentName (the
// Vulkan-Hpp format traits shipped with the headers).
#include "fw/core/format.hpp"

#include <cmath>

#include <vulkan/vulkan.hpp>
#include <vulkan/vulkan_format_traits.hpp>

#include <cstring>

#include "fw/base/error.hpp"

namespace fw::core {

namespace {
vk::Format cpp(VkFormat format) { return static_cast<vk::Format>(format); }
}  // namespace

std::string formatName(VkFormat format) { return vk::to_string(cpp(format)); }

std::uint32_t texelSize(VkFormat format) {
  const vk::Format f = cpp(format);
  if (format == VK_FORMAT_UNDEFINED || vk::isCompressed(f) || vk::planeCount(f) > 1 || vk::texelsPerBlock(f) != 1)
    throw Error("fw::core::texelSize: " + formatName(format) +
                " has no single texel size (compressed, planar or undefined)");
  return vk::blockSize(f);
}

double srgbDecode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

bool isSrgbFormat(VkFormat format) {
  const vk::Format f = cpp(format);
  return vk::componentCount(f) > 0 && std::strcmp(vk::componentNumericFormat(f, 0), "SRGB") == 0;
}

bool isRgba8Like(VkFormat format) {
  const vk::Format f = cpp(format);
  if (vk::isCompressed(f) || vk::componentCount(f) != 4 || vk::blockSize(f) != 4) return false;
  for (std::uint8_t c = 0; c < 4; ++c) {
    if (vk::componentBits(f, c) != 8) return false;
    const char* numeric = vk::componentNumericFormat(f, c);
    if (std::strcmp(numeric, "UNORM") != 0 && std::strcmp(numeric, "SRGB") != 0) return false;
  }
  // RGBA or BGRA in memory (not the packed A8B8G8R8 formats, whose order depends on endianness).
  return vk::packed(f) == 0;
}

bool isBgraOrder(VkFormat format) {
  const vk::Format f = cpp(format);
  return vk::componentCount(f) > 0 && std::strcmp(vk::componentName(f, 0), "B") == 0;
}

}  // namespace fw::core
