// fw::core::RenderTarget: what a renderer draws into, either a GLFW window's swapchain
// (WindowTarget) or a set of offscreen images (OffscreenTarget).
//
// CONTRACT (shared by core, gpu, render, debug; extend, do not break):
//  - A renderer builds its render pass with colorFormat() and leaves the colour attachment in
//    finalLayout(); it builds one framebuffer per imageView(i), i < imageCount(), of extent().
//  - Whenever generation() changes (swapchain recreated after a resize), every framebuffer and
//    every extent-dependent resource must be rebuilt; the format never changes for one target.
//  - Per frame: acquire(semaphore) -> image index (or nullopt: skip this frame), record and submit
//    work that waits on that semaphore, then present(image, renderFinished).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>

namespace fw::core {

class RenderTarget {
 public:
  virtual ~RenderTarget() = default;
  RenderTarget() = default;
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  /// Format of every colour image (e.g. B8G8R8A8_UNORM for a window, R8G8B8A8_UNORM offscreen).
  [[nodiscard]] virtual VkFormat colorFormat() const = 0;
  /// Size in pixels of every image; changes only together with generation().
  [[nodiscard]] virtual VkExtent2D extent() const = 0;
  /// Number of images (swapchain images, or offscreen images cycled in turn).
  [[nodiscard]] virtual std::uint32_t imageCount() const = 0;
  /// A 2D colour view of image i (i < imageCount()), valid until generation() changes.
  [[nodiscard]] virtual VkImageView imageView(std::uint32_t i) const = 0;
  /// The image itself (for copies and barriers), valid until generation() changes.
  [[nodiscard]] virtual VkImage image(std::uint32_t i) const = 0;
  /// Layout a render pass must leave the colour attachment in: PRESENT_SRC_KHR for a window,
  /// TRANSFER_SRC_OPTIMAL offscreen (ready for readback).
  [[nodiscard]] virtual VkImageLayout finalLayout() const = 0;
  /// Usage flags the colour images were created with (COLOR_ATTACHMENT at least).
  [[nodiscard]] virtual VkImageUsageFlags imageUsage() const = 0;

  /// Picks the next image to render into; `signalWhenReady` (may be VK_NULL_HANDLE) is signalled
  /// when the image may be written. nullopt means "not renderable now" (window out of date or
  /// minimised): skip the frame and try again; the target recreates its images itself.
  [[nodiscard]] virtual std::optional<std::uint32_t> acquire(VkSemaphore signalWhenReady) = 0;
  /// Shows `image` once `waitRenderFinished` (may be VK_NULL_HANDLE) is signalled. Returns false
  /// when the images must be recreated (call recreate(); generation() then changes).
  [[nodiscard]] virtual bool present(std::uint32_t image, VkSemaphore waitRenderFinished) = 0;
  /// Rebuilds the images for the current size (waits for the device first). No-op offscreen.
  virtual void recreate() = 0;
  /// Counter incremented every time the images are (re)created; starts at 1.
  [[nodiscard]] virtual std::uint64_t generation() const = 0;
  /// True for a window swapchain (present shows the image), false offscreen.
  [[nodiscard]] virtual bool isWindow() const = 0;
};

}  // namespace fw::core
