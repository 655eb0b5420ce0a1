// fw::render::DeferredRenderer: the modes "deferred", "deferred-tiled", "deferred-volumes" and
// "deferred-clustered" over a borrowed GpuScene: the same G-buffer pass (shaders/deferred/gbuffer.*),
// then the mode's lighting (a full-screen loop over all lights, TiledLighting, VolumeLighting or
// ClusteredLighting), then the view and encoding rules of viewOutput() (deferred_interface.glsl;
// TiledLighting and ClusteredLighting apply them in their compute pass where the target allows,
// ComputeOutput). Each mode's algorithm and its culling proof: docs/render-modes.md.
//
// G-buffer layout (also in shaders/include/deferred_interface.glsl; docs/rendering.md):
//   attachment 0  position RGBA32F  xyz = world position,    w = 1 where drawn, 0 = background
//   attachment 1  normal   RGBA32F  xyz = unit world normal,  w = shininess (Blinn-Phong exponent)
//   attachment 2  albedo   RGBA16F  rgb = linear albedo,      a = specular intensity (both rounded to half)
//   attachment 3  depth    D32      (left in DEPTH_STENCIL_ATTACHMENT_OPTIMAL for the overlay)
// Note: the depth view is computed from the stored position (as the CPU reference's fromGBuffer
// does); lights are re-allocated by setLights(), never the pipelines (docs/render-modes.md).
#pragma once

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/handle.hpp"
#include "fw/core/render_target.hpp"
#include "fw/gpu/descriptor.hpp"
#include "fw/gpu/pipeline.hpp"
#include "fw/gpu/render_pass.hpp"
#include "fw/render/clustered_lighting.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/deferred_frame.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/renderer.hpp"
#include "fw/render/tiled_lighting.hpp"
#include "fw/render/volume_lighting.hpp"
#include "fw/scene/scene.hpp"

namespace fw::render {

class DeferredRenderer final : public Renderer {
 public:
  /// The G-buffer attachments (render pass attachment indices).
  static constexpr std::uint32_t kPosition = 0, kNormal = 1, kAlbedo = 2, kDepth = 3;

  /// Builds the passes and pipelines of `mode` ("deferred", "deferred-tiled", "deferred-volumes",
  /// "deferred-clustered"; `clusterListCapacity` as RendererOptions') for `target` over
  /// `scene` (both must outlive the renderer); throws fw::Error for a mode it does not implement.
  DeferredRenderer(const core::Context& context, const GpuScene& scene, core::RenderTarget& target,
                   std::string mode = "deferred", std::uint32_t framesInFlight = 2,
                   DebugView view = DebugView::Composite, std::uint32_t clusterListCapacity = 0);

  void prepareTarget() override;
  void update(std::uint32_t frameIndex, const scene::Camera& camera) override;
  void record(VkCommandBuffer cmd, std::uint32_t imageIndex, std::uint32_t frameIndex) override;
  void setView(DebugView view) override { view_ = view; }
  [[nodiscard]] DebugView view() const override { return view_; }
  [[nodiscard]] std::string_view mode() const override { return mode_; }
  [[nodiscard]] const core::Image& depth() const override { return gbuffer_.attachment(kDepth); }

  /// Replaces the lights (any count); a frame slot's buffer grows at its next update() if needed.
  void setLights(const scene::Lights& lights) override { frame_.setLights(lights); }
  /// The G-buffer pass (attachment(kPosition) ... attachment(kDepth) after a record()).
  [[nodiscard]] const gpu::RenderPass& gbufferPass() const { return gbuffer_; }
  /// Bytes of frame slot `frameIndex`'s light buffer (header + lights).
  [[nodiscard]] VkDeviceSize lightBufferSize(std::uint32_t frameIndex) const {
    return frame_.lightBufferSize(frameIndex);
  }

 private:
  void bindGBuffer();  // points the lighting set at the current G-buffer images

  const core::Context& context_;
  const GpuScene& scene_;
  core::RenderTarget& target_;
  std::string mode_;
  DebugView view_;
  DeferredFrame frame_;  // set 0: uniforms + lights, per frame slot

  gpu::RenderPass gbuffer_;
  gpu::RenderPass lighting_;
  gpu::DescriptorSetLayout gbufferLayout_;  // set 1 of the lighting pass: the three G-buffer textures
  gpu::DescriptorSetLayout litLayout_;      // set 2 of the resolve (tiled, volumes): the lit image
  gpu::Pipeline gbufferPipeline_;
  gpu::Pipeline gbufferMirroredPipeline_;
  gpu::Pipeline lightingPipeline_;
  gpu::DescriptorSet gbufferSet_;
  gpu::DescriptorSet litSet_;
  core::DeviceHandle<VkSampler> sampler_;
  std::vector<std::uint32_t> lightCounts_;      // per frame slot: the lights its update() wrote
  std::optional<TiledLighting> tiled_;          // mode deferred-tiled
  std::optional<VolumeLighting> volumes_;       // mode deferred-volumes
  std::optional<ClusteredLighting> clustered_;  // mode deferred-clustered
  VkImageView boundPosition_ = VK_NULL_HANDLE;  // the G-buffer image gbufferSet_ points at
  VkImageView boundLit_ = VK_NULL_HANDLE;       // the lit image litSet_ points at
};

}  // namespace fw::render
