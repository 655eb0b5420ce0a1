// fw::render::SubpassRenderer: mode "deferred-subpass" over a borrowed GpuScene: one render pass,
// subpass 0 the G-buffer (as "deferred"), subpass 1 a full-screen triangle reading its own pixel of
// each G-buffer colour as an input attachment (shaders/deferred/subpass_lighting.frag), so a tiler
// can keep the G-buffer on chip (docs/render-modes.md).
//
// Attachments (render pass indices): 0..3 the G-buffer as in DeferredRenderer (kPosition, kNormal,
// kAlbedo, kDepth), 4 the target's colour image. Note: depth ends in
// DEPTH_STENCIL_ATTACHMENT_OPTIMAL (depth(), for the overlay pass); a target resize re-creates the
// framebuffers and G-buffer images and re-points the input attachment descriptors.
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
  void setLights(const scene::Lights& lights) override { frame_.setLights(lights); }
  /// The render pass (attachment(kPosition) ... attachment(kDepth) hold the G-buffer after a record()).
  [[nodiscard]] const gpu::RenderPass& renderPass() const { return pass_; }

 private:
  void bindInputs();  // points the input attachment set at the current G-buffer images

  core::RenderTarget& target_;
  const GpuScene& scene_;
  DebugView view_;
  DeferredFrame frame_;  // set 0: uniforms + lights, per frame slot
  gpu::RenderPass pass_;
  gpu::DescriptorSetLayout inputLayout_;  // set 1 of subpass 1: the three input attachments
  gpu::Pipeline gbufferPipeline_;
  gpu::Pipeline gbufferMirroredPipeline_;
  gpu::Pipeline lightingPipeline_;
  gpu::DescriptorSet inputSet_;
  VkImageView boundPosition_ = VK_NULL_HANDLE;  // the G-buffer image inputSet_ points at
};

}  // namespace fw::render
