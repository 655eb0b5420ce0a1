// fw::core::OffscreenTarget: N colour images on the device, no window; the headless path used by
// `testbed render`, the tests and CI. readback() copies an image to the host as RGBA8 rows.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/image.hpp"
#include "fw/core/render_target.hpp"

namespace fw::core {

class OffscreenTarget final : public RenderTarget {
 public:
  /// Creates `imageCount` images of `extent` in `format` with usage colour attachment + transfer
  /// src + sampled (+ storage where the format supports it, e.g. the mandatory R8G8B8A8_UNORM). Each starts cleared to
  /// (0,0,0,0) in finalLayout() (TRANSFER_SRC_OPTIMAL), so a render pass may use either UNDEFINED or finalLayout() as
  /// its initial layout.
  OffscreenTarget(const Context& context, VkExtent2D extent, std::uint32_t imageCount = 2,
                  VkFormat format = VK_FORMAT_R8G8B8A8_UNORM);
  ~OffscreenTarget() override;

  [[nodiscard]] VkFormat colorFormat() const override { return format_; }
  [[nodiscard]] VkExtent2D extent() const override { return extent_; }
  [[nodiscard]] std::uint32_t imageCount() const override { return static_cast<std::uint32_t>(images_.size()); }
  /// The colour image i itself (its Image object: format, extent, download).
  [[nodiscard]] const Image& colorImage(std::uint32_t i) const;
  [[nodiscard]] VkImageView imageView(std::uint32_t i) const override;
  [[nodiscard]] VkImage image(std::uint32_t i) const override;
  /// TRANSFER_SRC_OPTIMAL: ready for readback() or a copy.
  [[nodiscard]] VkImageLayout finalLayout() const override { return VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL; }
  [[nodiscard]] VkImageUsageFlags imageUsage() const override;

  /// Returns the next image in turn (0, 1, ..., N-1, 0, ...). A non-null semaphore is signalled
  /// at once by an empty queue submission (the frame loop passes VK_NULL_HANDLE offscreen).
  [[nodiscard]] std::optional<std::uint32_t> acquire(VkSemaphore signalWhenReady) override;
  /// Nothing to show: consumes a non-null semaphore with an empty submission, returns true.
  [[nodiscard]] bool present(std::uint32_t image, VkSemaphore waitRenderFinished) override;
  /// No-op (the images never go out of date); use resize() to change the extent.
  void recreate() override {}
  [[nodiscard]] std::uint64_t generation() const override { return generation_; }
  [[nodiscard]] bool isWindow() const override { return false; }

  /// Recreates every image at `extent` (waits for the device first); generation() increments.
  void resize(VkExtent2D extent);

  /// Copies image `i` to the host and returns tightly packed RGBA8 rows, top row first
  /// (width*height*4 bytes). The image must be in finalLayout(), which every render pass built
  /// for this target leaves it in. Works for R8G8B8A8_* and B8G8R8A8_* (swizzled to RGBA);
  /// other formats throw fw::Error. Waits for the device. (Image::download underneath.)
  [[nodiscard]] std::vector<std::uint8_t> readback(std::uint32_t i) const;

 private:
  void createImages();
  void emptySubmit(VkSemaphore wait, VkSemaphore signal) const;

  const Context& context_;
  VkExtent2D extent_;
  VkFormat format_;
  VkImageUsageFlags usage_ = 0;
  std::uint32_t count_;
  std::vector<Image> images_;
  std::uint32_t next_ = 0;
  std::uint64_t generation_ = 0;
};

}  // namespace fw::core
