// fw::render::ComputeOutput: where the last compute pass of deferred-tiled and deferred-clustered
// writes. Where the target is an R8G8B8A8_UNORM image with STORAGE usage (every offscreen target of
// that format), the compute writes the encoded frame into the target itself (viewOutput() in the
// shader) and no full-screen fragment pass follows; elsewhere (a window's swapchain, an *_SRGB
// target: no storage use) it writes the linear lit value into an RGBA32F image that
// DeferredRenderer's resolve pass encodes. Owns the output's descriptor set layout (binding 0, the
// storage image), its sets (one per target image, or one for the lit image) and the barriers around
// the compute. Why: docs/render-modes.md, "The output in compute".
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/image.hpp"
#include "fw/core/render_target.hpp"
#include "fw/gpu/descriptor.hpp"

namespace fw::render {

class ComputeOutput {
 public:
  /// The lit image's format where the compute cannot write the target (storage support is mandatory).
  static constexpr VkFormat kLitFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

  /// Decides writesTarget() from `target` (its format and usage never change); prepare() makes the sets.
  ComputeOutput(const core::Context& context, const core::RenderTarget& target);

  /// True where `target` can be written by a compute pass itself: R8G8B8A8_UNORM with STORAGE usage.
  [[nodiscard]] static bool canWriteTarget(const core::RenderTarget& target);
  /// True if the compute writes the target's encoded frame (no resolve pass needed).
  [[nodiscard]] bool writesTarget() const { return writesTarget_; }
  /// The layout of the output's set (binding 0: the storage image, compute only).
  [[nodiscard]] const gpu::DescriptorSetLayout& layout() const { return layout_; }

  /// (Re)creates the sets (and the lit image) when `target`'s extent or generation changed; returns true if it did.
  bool prepare(const core::RenderTarget& target);
  /// The output set for target image `imageIndex`.
  [[nodiscard]] VkDescriptorSet set(std::uint32_t imageIndex) const;
  /// Before the computes: the G-buffer pass's colour writes visible to them; the previous frame's
  /// computes and transfers (they reuse the mode's buffers), its resolve (the lit image) and its
  /// readback or overlay (the target) finished; the output moved to GENERAL, its old contents
  /// discarded. Transfers of this frame (zeroing a buffer) may follow it.
  void recordBefore(VkCommandBuffer cmd, std::uint32_t imageIndex) const;
  /// After the last compute: the target in its finalLayout() for the readback, the present or an
  /// overlay pass, or the lit image (GENERAL) for the resolve's fragment reads.
  void recordAfter(VkCommandBuffer cmd, std::uint32_t imageIndex) const;
  /// The lit image (only where !writesTarget()).
  [[nodiscard]] const core::Image& litImage() const;
  /// The layout the lit image is in when the resolve reads it.
  [[nodiscard]] static VkImageLayout litLayout() { return VK_IMAGE_LAYOUT_GENERAL; }

 private:
  [[nodiscard]] VkImage outputImage(std::uint32_t imageIndex) const;

  const core::Context& context_;
  const core::RenderTarget& target_;
  bool writesTarget_;
  gpu::DescriptorSetLayout layout_;
  std::vector<gpu::DescriptorSet> sets_;  // per target image (or one for the lit image)
  std::optional<core::Image> lit_;
  VkExtent2D extent_{0, 0};
  std::uint64_t generation_ = 0;  // of the target the sets point at
};

}  // namespace fw::render
