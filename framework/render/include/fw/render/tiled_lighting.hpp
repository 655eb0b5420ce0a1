// fw::render::TiledLighting: the lighting stage of mode `deferred-tiled` (see deferred_renderer.hpp
// for the whole mode): a compute pass (shaders/deferred/tiled.comp) that culls the lights per 16x16
// tile against the tile's frustum and depth range and writes each pixel's linear lit value into an
// RGBA32F storage image, the lit image that DeferredRenderer's resolve pass encodes into the target.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>

#include "fw/core/context.hpp"
#include "fw/core/image.hpp"
#include "fw/gpu/descriptor.hpp"
#include "fw/gpu/pipeline.hpp"

namespace fw::render {

class TiledLighting {
 public:
  /// Pixels per tile side (one workgroup of kTileSize x kTileSize threads per tile).
  static constexpr std::uint32_t kTileSize = 16;
  /// The lit image's format (storage support for it is mandatory in Vulkan).
  static constexpr VkFormat kLitFormat = VK_FORMAT_R32G32B32A32_SFLOAT;

  /// The compute pipeline over set 0 `frameLayout` (DeferredFrame), set 1 `gbufferLayout` (the three
  /// G-buffer samplers, visible to compute) and set 2 the lit image.
  TiledLighting(const core::Context& context, const gpu::DescriptorSetLayout& frameLayout,
                const gpu::DescriptorSetLayout& gbufferLayout);

  /// (Re)creates the lit image when `extent` differs from its size; returns true if it did.
  bool prepare(VkExtent2D extent);
  /// Records the pass: a barrier (G-buffer writes and the previous resolve's reads before the
  /// compute), one dispatch over ceil(width / 16) x ceil(height / 16) tiles, and a barrier (the
  /// compute's writes before the resolve's fragment reads). Needs prepare() for this extent.
  void record(VkCommandBuffer cmd, const gpu::DescriptorSet& frameSet, const gpu::DescriptorSet& gbufferSet) const;

  /// The lit image (linear ambient + lights per pixel; composite view only).
  [[nodiscard]] const core::Image& litImage() const { return *lit_; }
  /// The layout the lit image is in when the resolve reads it.
  [[nodiscard]] static VkImageLayout litLayout() { return VK_IMAGE_LAYOUT_GENERAL; }

 private:
  const core::Context& context_;
  gpu::DescriptorSetLayout outputLayout_;  // set 2: the lit image as a storage image
  gpu::ComputePipeline pipeline_;
  gpu::DescriptorSet outputSet_;
  std::optional<core::Image> lit_;
};

}  // namespace fw::render
