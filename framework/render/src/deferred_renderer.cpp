#include "fw/render/deferred_renderer.hpp"

#include <string>
#include <utility>

#include "fw/base/error.hpp"
#include "fw/gpu/texture.hpp"

namespace fw::render {

namespace {
// The G-buffer preset with every colour target cleared to 0 (position.w = 0 marks the background)
// and depth left as an attachment, so that the overlay pass can depth-test against it.
gpu::RenderPassDesc gbufferDesc(const core::Context& context) {
  gpu::RenderPassDesc d = gpu::presetDesc(context, gpu::RenderPassPreset::GBuffer, VK_FORMAT_UNDEFINED, glm::vec4(0.0f));
  d.attachments.at(DeferredRenderer::kDepth).finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  return d;
}

// The lighting pass: the target's colour image only; every pixel is written by the full-screen triangle.
gpu::RenderPassDesc lightingDesc(const core::RenderTarget& target) {
  gpu::AttachmentDesc color;
  color.source = gpu::AttachmentSource::Target;
  color.format = target.colorFormat();
  color.finalLayout = target.finalLayout();
  color.load = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  gpu::RenderPassDesc d;
  d.attachments.push_back(color);
  d.subpasses.push_back({{0}, std::nullopt, {}});
  return d;
}

}  // namespace

DeferredRenderer::DeferredRenderer(const core::Context& context, const GpuScene& scene, core::RenderTarget& target,
                                   std::string mode, std::uint32_t framesInFlight, DebugView view)
    : context_(context),
      scene_(scene),
      target_(target),
      mode_(std::move(mode)),
      view_(view),
      frame_(context, scene.scene().lights, framesInFlight),
      gbuffer_(context, gbufferDesc(context)),
      lighting_(context, lightingDesc(target)),
      gbufferLayout_(context, {{0, gpu::DescriptorKind::CombinedImageSampler, VK_SHADER_STAGE_FRAGMENT_BIT, 0},
                               {1, gpu::DescriptorKind::CombinedImageSampler, VK_SHADER_STAGE_FRAGMENT_BIT, 0},
                               {2, gpu::DescriptorKind::CombinedImageSampler, VK_SHADER_STAGE_FRAGMENT_BIT, 0}}),
      gbufferPipeline_(context, gbuffer_, gbufferPipelineDesc(scene, frame_.layout(), VK_FRONT_FACE_COUNTER_CLOCKWISE)),
      gbufferMirroredPipeline_(context, gbuffer_, gbufferPipelineDesc(scene, frame_.layout(), VK_FRONT_FACE_CLOCKWISE)),
      lightingPipeline_(context, lighting_,
                        fullscreenPipelineDesc("deferred/lighting.frag", {frame_.layout().handle(), gbufferLayout_.handle()})),
      gbufferSet_(context, gbufferLayout_, 1),
      sampler_(gpu::createSampler(context, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_FILTER_NEAREST)) {
  if (mode_ != "deferred") throw Error("DeferredRenderer: render mode '" + mode_ + "' is not built yet");
  prepareTarget();
}

void DeferredRenderer::prepareTarget() {
  gbuffer_.prepare(target_);
  lighting_.prepare(target_);
  if (gbuffer_.attachment(kPosition).view() != boundPosition_) bindGBuffer();
}

void DeferredRenderer::bindGBuffer() {
  gbufferSet_.setImage(0, gbuffer_.attachment(kPosition).view(), sampler_.get());
  gbufferSet_.setImage(1, gbuffer_.attachment(kNormal).view(), sampler_.get());
  gbufferSet_.setImage(2, gbuffer_.attachment(kAlbedo).view(), sampler_.get());
  boundPosition_ = gbuffer_.attachment(kPosition).view();
}

void DeferredRenderer::update(std::uint32_t frameIndex, const scene::Camera& camera) {
  frame_.write(frameIndex, deferredUniforms(scene_, target_, camera, frame_.lights(), view_));
}

void DeferredRenderer::record(VkCommandBuffer cmd, std::uint32_t imageIndex, std::uint32_t frameIndex) {
  prepareTarget();
  const gpu::DescriptorSet& frameSet = frame_.set(frameIndex);

  // Pass 1: the G-buffer.
  gbuffer_.begin(cmd, 0);
  gbufferPipeline_.bind(cmd);
  frameSet.bind(cmd, gbufferPipeline_.layout(), 0, 0);
  scene_.draw(cmd, gbufferPipeline_, gbufferMirroredPipeline_, 1, static_cast<std::uint32_t>(view_));
  gpu::RenderPass::end(cmd);
  markPass(cmd, "gbuffer");

  // Pass 2: lighting (or a view) per pixel from the G-buffer.
  lighting_.begin(cmd, imageIndex);
  lightingPipeline_.bind(cmd);
  frameSet.bind(cmd, lightingPipeline_.layout(), 0, 0);
  gbufferSet_.bind(cmd, lightingPipeline_.layout(), 1, 0);
  vkCmdDraw(cmd, 3, 1, 0, 0);
  gpu::RenderPass::end(cmd);
  markPass(cmd, "lighting");
}

}  // namespace fw::render
