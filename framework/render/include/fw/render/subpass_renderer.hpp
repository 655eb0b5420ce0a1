// fw::render::SubpassRenderer: DESIGN.md's mode "deferred-subpass" over a borrowed GpuScene.
//
// One render pass, two subpasses, so a tiler can keep the G-buffer on chip between them:
//   subpass 0  the G-buffer (shaders/deferred/gbuffer.*, the same pipelines and formats as
//              "deferred"): position RGBA16F, normal RGBA16F, albedo, depth D32;
//   subpass 1  a full-screen triangle (shaders/deferred/subpass_lighting.frag) that reads its own
//              pixel of each G-buffer colour as an input attachment (subpassLoad) and writes the
//              target with exactly the lighting and view rules of "deferred" (shadeAll and
//              viewOutput of shaders/include/deferred_interface.glsl).
// The dependency between them (gpu::RenderPass chains subpasses so) makes subpass 0's colour
// attachment writes (COLOR_ATTACHMENT_OUTPUT) visible to subpass 1's input attachment reads
// (FRAGMENT_SHADER, INPUT_ATTACHMENT_READ) BY_REGION: a fragment only ever reads its own pixel,
// which is what allows per-tile execution.
//
// Attachments (render pass indices): 0..3 the G-buffer as in DeferredRenderer (kPosition, kNormal,
// kAlbedo, kDepth), 4 the target's colour image. Depth ends in DEPTH_STENCIL_ATTACHMENT_OPTIMAL
// (depth(), for the overlay pass). When the target's generation changes (a window resize), the
// pass re-creates its framebuffers and G-buffer images and the input attachment descriptors are
// pointed at the new images.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string_view>

#include "fw/core/context.hpp"
#include "fw/core/render_target.hpp"
#include "fw/gpu/descriptor.hpp"
#include "fw/gpu/pipeline.hpp"
#include "fw/gpu/render_pass.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/deferred_frame.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/scene.hpp"

namespace fw::render {

class SubpassRenderer final : public Renderer {
 public:
  /// Render pass attachment indices: the G-buffer (as DeferredRenderer's), then the target.
  static constexpr std::uint32_t kPosition = 0, kNormal = 1, kAlbedo = 2, kDepth = 3, kTarget = 4;

  /// Builds the two-subpass pass and its pipelines for `target` over `scene` (both must outlive it).
  SubpassRenderer(const core::Context& context, const GpuScene& scene, core::RenderTarget& target,
                  std::uint32_t framesInFlight = 2, DebugView view = DebugView::Composite);

  [[nodiscard]] std::string_view mode() const override { return "deferred-subpass"; }
  void prepareTarget() override;
  void update(std::uint32_t frameIndex, const scene::Camera& camera) override;
  void record(VkCommandBuffer cmd, std::uint32_t imageIndex, std::uint32_t frameIndex) override;
  [[nodiscard]] const core::Image& depth() const override { return pass_.attachment(kDepth); }
  void setView(DebugView view) override { view_ = view; }
  [[nodiscard]] DebugView view() const override { return view_; }

  /// Replaces the lights (any count); a frame slot's buffer grows at its next update() if needed.
  void setLights(const scene::Lights& lights) { frame_.setLights(lights); }
  /// The render pass (attachment(kPosition) ... attachment(kDepth) hold the G-buffer after a record()).
  [[nodiscard]] const gpu::RenderPass& renderPass() const { return pass_; }

 private:
  void bindInputs();  // points the input attachment set at the current G-buffer images

  core::RenderTarget& target_;
  const GpuScene& scene_;
  DebugView view_;
  DeferredFrame frame_;                  // set 0: uniforms + lights, per frame slot
  gpu::RenderPass pass_;
  gpu::DescriptorSetLayout inputLayout_;  // set 1 of subpass 1: the three input attachments
  gpu::Pipeline gbufferPipeline_;
  gpu::Pipeline gbufferMirroredPipeline_;
  gpu::Pipeline lightingPipeline_;
  gpu::DescriptorSet inputSet_;
  VkImageView boundPosition_ = VK_NULL_HANDLE;  // the G-buffer image inputSet_ points at
};

}  // namespace fw::render
