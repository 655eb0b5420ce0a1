// fw::render::VolumeLighting: the lighting stage of mode "deferred-volumes": a light cull against
// the world boxes of 16x16-pixel G-buffer tiles (shaders/deferred/volume_tiles.comp,
// volume_cull.comp), then ambient * albedo and one back-facing sphere proxy per light added into a
// linear accumulation image (blend ONE, ONE) that DeferredRenderer's resolve pass encodes. Why each
// lit pixel gets each light exactly once: docs/render-modes.md.
#pragma once

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <vector>

#include "fw/core/buffer.hpp"
#include "fw/core/context.hpp"
#include "fw/core/image.hpp"
#include "fw/core/render_target.hpp"
#include "fw/gpu/descriptor.hpp"
#include "fw/gpu/pipeline.hpp"
#include "fw/gpu/render_pass.hpp"

namespace fw::render {

/// The light proxy: the icosahedron (12 vertices, 20 faces) as an indexed triangle list,
/// counter-clockwise seen from outside, scaled so that its inscribed radius (the smallest distance
/// from the centre to a face plane) is at least 1: scaled by a light's radius, it covers the light's sphere.
struct LightProxy {
  std::vector<glm::vec3> vertices;     ///< the corners
  std::vector<std::uint32_t> indices;  ///< three per triangle, into vertices
};

/// The proxy every light volume draws (see LightProxy).
[[nodiscard]] LightProxy lightProxy();

class VolumeLighting {
 public:
  /// Pixels per side of a G-buffer tile whose box the lights are tested against (kVolumeTileSize in
  /// shaders/include/volume_tiles.glsl).
  static constexpr std::uint32_t kTileSize = 16;

  /// The pass, its two pipelines and the two cull computes over set 0 `frameLayout` (DeferredFrame),
  /// set 1 `gbufferLayout` (the three G-buffer samplers) and set 2 the cull's buffers (one set and one
  /// per-light buffer per frame slot, like DeferredFrame's lights); the accumulation format is
  /// RGBA32F where the device blends it, else RGBA16F (whose blending Vulkan guarantees).
  VolumeLighting(const core::Context& context, const gpu::DescriptorSetLayout& frameLayout,
                 const gpu::DescriptorSetLayout& gbufferLayout, std::uint32_t framesInFlight);

  /// (Re)creates the accumulation image and the tile boxes for `target`'s extent if it changed, and
  /// points the pass at `depth` (the G-buffer's D32 depth, in DEPTH_STENCIL_ATTACHMENT_OPTIMAL before
  /// and after) where the proxies are depth-tested; returns true if it rebuilt.
  bool prepare(const core::RenderTarget& target, const core::Image& depth);
  /// True where the proxies are depth-tested against the G-buffer depth (the device has depthClamp).
  [[nodiscard]] bool depthTested() const { return depthTested_; }
  /// Records, for frame slot `frameIndex` (composite view with lights), the cull: a barrier (the
  /// G-buffer's writes and the previous frame's proxy reads before it), the tile pass, a barrier, the
  /// light pass (its per-light buffer grown first where `lightCount` outgrew it: the slot's previous
  /// frame has finished), a barrier (its answers before the proxies' vertex shaders); then the
  /// accumulation pass: clear to 0, then (composite view only: `lightCount` > 0 or not) the ambient
  /// triangle and `lightCount` proxies, lights 0 .. lightCount - 1 of frameSet's light buffer.
  void record(VkCommandBuffer cmd, std::uint32_t frameIndex, const gpu::DescriptorSet& frameSet,
              const gpu::DescriptorSet& gbufferSet, std::uint32_t lightCount, bool composite);

  /// The accumulation image (linear ambient + lights per pixel; composite view only).
  [[nodiscard]] const core::Image& litImage() const { return pass_.attachment(0); }
  /// The layout the accumulation image is in when the resolve reads it.
  [[nodiscard]] static VkImageLayout litLayout() { return VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL; }
  /// The accumulation image's format.
  [[nodiscard]] VkFormat format() const { return pass_.desc().attachments.at(0).format; }

 private:
  /// Per frame slot: set 2 (the shared tile boxes, the slot's per-light answers) and that buffer.
  struct Slot {
    gpu::DescriptorSet set;
    std::optional<core::Buffer> lightReaches;  // one uint per light (volume_tiles.glsl)
  };

  void recordCull(VkCommandBuffer cmd, Slot& slot, const gpu::DescriptorSet& frameSet,
                  const gpu::DescriptorSet& gbufferSet, std::uint32_t lightCount);

  const core::Context& context_;
  bool depthTested_;  // before the pass and the pipelines, which depend on it
  gpu::RenderPass pass_;
  gpu::Pipeline ambientPipeline_;
  gpu::DescriptorSetLayout cullLayout_;  // set 2 of the computes and the proxies (volume_tiles.glsl)
  gpu::ComputePipeline tilesPipeline_;
  gpu::ComputePipeline cullPipeline_;
  gpu::Pipeline volumePipeline_;
  std::optional<core::Buffer> tiles_;  // two vec4 per tile (volume_tiles.glsl), shared by the slots
  std::vector<Slot> slots_;
  LightProxy proxy_;
  core::Buffer proxyVertices_;
  core::Buffer proxyIndices_;
};

}  // namespace fw::render
