// fw::render::TiledLighting: the lighting stage of mode "deferred-tiled": lights culled per
// 128x128-pixel coarse tile (shaders/deferred/tiled_coarse.comp), then per 16x16 tile against its
// frustum, depth range and world box (tiled.comp, tile_cull.glsl, tiled_shade.glsl). Where the
// target is an R8G8B8A8_UNORM image with STORAGE usage (every offscreen target), the compute writes
// the encoded frame itself and no full-screen fragment pass follows; elsewhere it writes each
// pixel's linear lit value into an RGBA32F storage image that DeferredRenderer's resolve pass
// encodes (tiled_lit.comp; fw::render::ComputeOutput). The culling test and why it drops no light:
// docs/render-modes.md.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>

#include "fw/core/buffer.hpp"
#include "fw/core/context.hpp"
#include "fw/core/image.hpp"
#include "fw/core/render_target.hpp"
#include "fw/gpu/descriptor.hpp"
#include "fw/gpu/pipeline.hpp"
#include "fw/render/compute_output.hpp"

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
  /// The compute pipelines over set 0 `frameLayout` (DeferredFrame), set 1 `gbufferLayout` (the
  /// three G-buffer samplers, visible to compute), set 2 the coarse lists and set 3 the output;
  /// writesTarget() is decided here from `target` (its format and usage never change).
  TiledLighting(const core::Context& context, const gpu::DescriptorSetLayout& frameLayout,
                const gpu::DescriptorSetLayout& gbufferLayout, const core::RenderTarget& target);

  /// True if the compute writes the target's encoded frame (no resolve pass needed).
  [[nodiscard]] bool writesTarget() const { return output_.writesTarget(); }
  /// (Re)creates the output sets or lit image and the coarse lists when `target`'s extent or
  /// generation changed; returns true if it did.
  bool prepare(const core::RenderTarget& target);
  /// Records the passes for target image `imageIndex`: ComputeOutput's barrier before, the coarse
  /// dispatch over ceil(width / 128) x ceil(height / 128) coarse tiles, a barrier (its lists before
  /// the fine pass reads them), the fine dispatch over ceil(width / 16) x ceil(height / 16) tiles,
  /// and ComputeOutput's barrier after. Needs prepare() for this target.
  void record(VkCommandBuffer cmd, const gpu::DescriptorSet& frameSet, const gpu::DescriptorSet& gbufferSet,
              std::uint32_t imageIndex) const;

  /// The lit image (only where !writesTarget(): linear ambient + lights per pixel, composite view).
  [[nodiscard]] const core::Image& litImage() const { return output_.litImage(); }

 private:
  const core::Context& context_;
  ComputeOutput output_;                  // set 3: the target or the lit image
  gpu::DescriptorSetLayout listsLayout_;  // set 2: the coarse lists
  gpu::ComputePipeline coarsePipeline_;
  gpu::ComputePipeline pipeline_;
  gpu::DescriptorSet listsSet_;
  VkExtent2D extent_{0, 0};
  std::optional<core::Buffer> coarseLists_;  // per coarse tile: its count, then (after all counts) its list
};

}  // namespace fw::render
