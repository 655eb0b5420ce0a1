// deferred_shading::DifferenceHeatMap: the "difference from forward" view. One full-screen pass
// (shaders/deferred_shading/difference.frag) reads two finished frames of the same size, this
// frame as the current mode drew it and the forward renderer's, and writes their per-pixel
// difference as a heat map into the output target, with a legend strip along the bottom.
//
// The difference is the largest R, G, B difference in 8-bit steps (docs/rendering.md "Image
// comparison"), coloured as check-render's heat map: black 0, dark blue 1-2 (within the image
// tolerance), yellow (3) to red (32 and more). The legend maps x linearly to 0..kLegendSteps steps,
// with white ticks at 2, 8, 16 and 32.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

#include "fw/core/context.hpp"
#include "fw/core/handle.hpp"
#include "fw/core/image.hpp"
#include "fw/core/render_target.hpp"
#include "fw/gpu/descriptor.hpp"
#include "fw/gpu/pipeline.hpp"
#include "fw/gpu/render_pass.hpp"

namespace deferred_shading {

class DifferenceHeatMap {
 public:
  static constexpr std::uint32_t kLegendSteps = 40;  ///< steps at the legend's right end

  /// The pass and pipeline for `output` (which must outlive it).
  DifferenceHeatMap(const fw::core::Context& context, fw::core::RenderTarget& output);

  /// Rows of the legend strip at the bottom of an image `height` rows high (the rest is the heat map).
  [[nodiscard]] static std::uint32_t legendRows(std::uint32_t height) { return height < 64 ? 4 : height / 16; }

  /// Records the heat map of `frame` against `reference` into output image `imageIndex`. Both
  /// inputs are colour images of the output's extent in TRANSFER_SRC_OPTIMAL (as an OffscreenTarget's
  /// render passes leave them) and are left so again.
  void record(VkCommandBuffer cmd, std::uint32_t imageIndex, const fw::core::Image& frame,
              const fw::core::Image& reference);

 private:
  const fw::core::Context& context_;
  fw::core::RenderTarget& output_;
  fw::gpu::RenderPass pass_;
  fw::gpu::DescriptorSetLayout layout_;
  fw::gpu::Pipeline pipeline_;
  fw::gpu::DescriptorSet set_;
  fw::core::DeviceHandle<VkSampler> sampler_;
  VkImageView boundFrame_ = VK_NULL_HANDLE, boundReference_ = VK_NULL_HANDLE;
};

}  // namespace deferred_shading
