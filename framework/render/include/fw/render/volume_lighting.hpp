// fw::render::VolumeLighting: the lighting stage of mode `deferred-volumes` (see
// deferred_renderer.hpp for the whole mode): a render pass into a linear floating-point
// accumulation image, first ambient * albedo per covered pixel (a full-screen triangle), then one
// instanced sphere proxy per light whose back faces add that light's contribution (blend ONE, ONE).
// DeferredRenderer's resolve pass encodes the result into the target.
#pragma once

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include <cstdint>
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

  /// The pass and its two pipelines over set 0 `frameLayout` (DeferredFrame) and set 1 `gbufferLayout`
  /// (the three G-buffer samplers); the accumulation format is RGBA32F where the device blends it,
  /// else RGBA16F (whose blending Vulkan guarantees).
  VolumeLighting(const core::Context& context, const gpu::DescriptorSetLayout& frameLayout,
                 const gpu::DescriptorSetLayout& gbufferLayout);

  /// (Re)creates the accumulation image for `target`'s extent if it changed, and points the pass at
  /// `depth` (the G-buffer's D32 depth, in DEPTH_STENCIL_ATTACHMENT_OPTIMAL before and after) where
  /// the proxies are depth-tested; returns true if it rebuilt.
  bool prepare(const core::RenderTarget& target, const core::Image& depth);
  /// True where the proxies are depth-tested against the G-buffer depth (the device has depthClamp).
  [[nodiscard]] bool depthTested() const { return depthTested_; }
  /// Records the pass: clear to 0, then (composite view only: `lightCount` > 0 or not) the ambient
  /// triangle and `lightCount` proxies, lights 0 .. lightCount - 1 of frameSet's light buffer.
  void record(VkCommandBuffer cmd, const gpu::DescriptorSet& frameSet, const gpu::DescriptorSet& gbufferSet,
              std::uint32_t lightCount, bool composite) const;

  /// The accumulation image (linear ambient + lights per pixel; composite view only).
  [[nodiscard]] const core::Image& litImage() const { return pass_.attachment(0); }
  /// The layout the accumulation image is in when the resolve reads it.
  [[nodiscard]] static VkImageLayout litLayout() { return VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL; }
  /// The accumulation image's format.
  [[nodiscard]] VkFormat format() const { return pass_.desc().attachments.at(0).format; }

 private:
  bool depthTested_;  // first: the pass and the pipeline depend on it
  gpu::RenderPass pass_;
  gpu::Pipeline ambientPipeline_;
  gpu::Pipeline volumePipeline_;
  LightProxy proxy_;
  core::Buffer proxyVertices_;
  core::Buffer proxyIndices_;
};

}  // namespace fw::render
