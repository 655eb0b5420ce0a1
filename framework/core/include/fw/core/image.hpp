// fw::core::Image: a 2-D VkImage with its memory and one VkImageView, plus the layout-transition
// helper every pass needs, and upload/download of whole images (textures, test readbacks).
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/format.hpp"
#include "fw/core/handle.hpp"

namespace fw::core {

/// What to create: size, format, usage and which aspect the view sees.
struct ImageDesc {
  std::uint32_t width = 1;
  std::uint32_t height = 1;
  VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
};

/// Records a full-image layout transition of `image` with the access masks and stages implied by
/// the two layouts (e.g. TRANSFER_DST -> SHADER_READ_ONLY waits for the copy before fragment reads).
void transitionImageLayout(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout oldLayout,
                           VkImageLayout newLayout);

class Image {
 public:
  /// Creates the image (optimal tiling, device-local memory, one mip level) and its 2-D view.
  Image(const Context& context, const ImageDesc& desc);

  /// Records a transition of this image (see transitionImageLayout).
  void transition(VkCommandBuffer cmd, VkImageLayout oldLayout, VkImageLayout newLayout) const;
  /// Fills the whole image with tightly packed texels (width*height*texelSize bytes) through a staging
  /// buffer; the image goes UNDEFINED -> TRANSFER_DST -> `finalLayout`. Needs TRANSFER_DST usage.
  void upload(std::span<const std::byte> texels, VkImageLayout finalLayout);
  /// Reads the whole image back as tightly packed texels; the image is in `currentLayout` before and
  /// after (every earlier write on the queue is waited for). Needs TRANSFER_SRC usage. For tests,
  /// tools and read-backs of finished frames, not per frame.
  [[nodiscard]] std::vector<std::byte> download(VkImageLayout currentLayout) const;

  [[nodiscard]] VkImage handle() const { return image_.get(); }                    ///< the VkImage
  [[nodiscard]] VkImageView view() const { return view_.get(); }                   ///< the 2-D view over all of it
  [[nodiscard]] VkFormat format() const { return desc_.format; }                   ///< its format
  [[nodiscard]] VkExtent2D extent() const { return {desc_.width, desc_.height}; }  ///< its size in pixels
  [[nodiscard]] const ImageDesc& desc() const { return desc_; }                    ///< how it was created

 private:
  const Context* context_;
  ImageDesc desc_;
  DeviceHandle<VkImage> image_;
  DeviceHandle<VkDeviceMemory> memory_;
  DeviceHandle<VkImageView> view_;
};

/// Creates a 2-D view of `image` (also for images the framework does not own: swapchain images).
[[nodiscard]] DeviceHandle<VkImageView> createImageView(const Context& context, VkImage image, VkFormat format,
                                                        VkImageAspectFlags aspect);

}  // namespace fw::core
