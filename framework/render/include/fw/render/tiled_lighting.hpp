// fw::render::TiledLighting: the lighting stage of mode "deferred-tiled": lights culled per
// 128x128-pixel coarse tile (shaders/deferred/tiled_coarse.comp), then per 16x16 tile against its
// frustum, depth range and world box (tiled.comp, tile_cull.glsl), each pixel's linear lit value
// written into an RGBA32F storage image that DeferredRenderer's resolve pass encodes. The culling
// test and why it drops no light: docs/render-modes.md.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>

#include "fw/core/buffer.hpp"
#include "fw/core/context.hpp"
#include "fw/core/image.hpp"
#include "fw/gpu/descriptor.hpp"
#include "fw/gpu/pipeline.hpp"

namespace fw::render {

class TiledLighting {
 public:
  /// Pixels per tile side (one workgroup of kTileSize x kTileSize threads per tile).
  static constexpr std::uint32_t kTileSize = 16;
  /// Pixels per coarse tile side (8 x 8 tiles; kCoarseSize in shaders/include/tile_cull.glsl).
  static constexpr std::uint32_t kCoarseSize = 128;
  /// Entries of a coarse tile's light list (kCoarseCapacity in tile_cull.glsl); a coarse tile with
  /// more lights makes its fine tiles test all lights instead.
  static constexpr std::uint32_t kCoarseCapacity = 8192;
  /// The lit image's format (storage support for it is mandatory in Vulkan).
  static constexpr VkFormat kLitFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

  /// The compute pipeline over set 0 `frameLayout` (DeferredFrame), set 1 `gbufferLayout` (the three
  /// G-buffer samplers, visible to compute) and set 2 the lit image.
  TiledLighting(const core::Context& context, const gpu::DescriptorSetLayout& frameLayout,
                const gpu::DescriptorSetLayout& gbufferLayout);

  /// (Re)creates the lit image and the coarse lists when `extent` differs from its size; returns true if it did.
  bool prepare(VkExtent2D extent);
  /// Records the passes: a barrier (G-buffer writes, the previous resolve's reads and the previous
  /// frame's compute before the compute), the coarse dispatch over ceil(width / 128) x ceil(height / 128)
  /// coarse tiles, a barrier (its lists before the fine pass reads them), the fine dispatch over
  /// ceil(width / 16) x ceil(height / 16) tiles, and a barrier (the compute's writes before the
  /// resolve's fragment reads). Needs prepare() for this extent.
  void record(VkCommandBuffer cmd, const gpu::DescriptorSet& frameSet, const gpu::DescriptorSet& gbufferSet) const;

  /// The lit image (linear ambient + lights per pixel; composite view only).
  [[nodiscard]] const core::Image& litImage() const { return *lit_; }
  /// The layout the lit image is in when the resolve reads it.
  [[nodiscard]] static VkImageLayout litLayout() { return VK_IMAGE_LAYOUT_GENERAL; }

 private:
  const core::Context& context_;
  gpu::DescriptorSetLayout outputLayout_;  // set 2: the lit image as a storage image, the coarse lists
  gpu::ComputePipeline coarsePipeline_;
  gpu::ComputePipeline pipeline_;
  gpu::DescriptorSet outputSet_;
  std::optional<core::Image> lit_;
  std::optional<core::Buffer> coarseLists_;  // per coarse tile: its count, then (after all counts) its list
};

}  // namespace fw::render
