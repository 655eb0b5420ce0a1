#include "fw/render/subpass_renderer.hpp"

namespace fw::render {

namespace {
// The G-buffer preset (attachments 0..3, cleared to 0 so position.w = 0 marks the background) plus
// the target as attachment 4, in two subpasses: 0 writes the G-buffer, 1 reads it as input
// attachments and writes the target. gpu::RenderPass adds the BY_REGION dependency 0 -> 1 (colour
// attachment writes -> fragment shader input attachment reads).
gpu::RenderPassDesc subpassDesc(const core::Context& context, const core::RenderTarget& target) {
  gpu::RenderPassDesc d =
      gpu::presetDesc(context, gpu::RenderPassPreset::GBuffer, VK_FORMAT_UNDEFINED, glm::vec4(0.0f));
  // Depth stays an attachment after the pass: the overlay pass depth-tests against it.
  d.attachments.at(SubpassRenderer::kDepth).finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  gpu::AttachmentDesc color;
  color.source = gpu::AttachmentSource::Target;
  color.format = target.colorFormat();
  color.finalLayout = target.finalLayout();
  color.load = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // the full-screen triangle writes every pixel
  d.attachments.push_back(color);
  d.subpasses.clear();
  d.subpasses.push_back(
      {{SubpassRenderer::kPosition, SubpassRenderer::kNormal, SubpassRenderer::kAlbedo}, SubpassRenderer::kDepth, {}});
  d.subpasses.push_back({{SubpassRenderer::kTarget},
                         std::nullopt,
                         {SubpassRenderer::kPosition, SubpassRenderer::kNormal, SubpassRenderer::kAlbedo}});
  return d;
}

gpu::DescriptorBinding inputBinding(std::uint32_t binding) {
  return {binding, gpu::DescriptorKind::InputAttachment, VK_SHADER_STAGE_FRAGMENT_BIT, 0};
}
}  // namespace

SubpassRenderer::SubpassRenderer(const core::Context& context, const GpuScene& scene, core::RenderTarget& target,
                                 std::uint32_t framesInFlight, DebugView view)
    : target_(target),
      scene_(scene),
      view_(view),
      frame_(context, scene.scene().lights, framesInFlight),
      pass_(context, subpassDesc(context, target)),
      inputLayout_(context, {inputBinding(0), inputBinding(1), inputBinding(2)}),
      gbufferPipeline_(context, pass_, gbufferPipelineDesc(scene, frame_.layout(), VK_FRONT_FACE_COUNTER_CLOCKWISE, 0)),
      gbufferMirroredPipeline_(context, pass_, gbufferPipelineDesc(scene, frame_.layout(), VK_FRONT_FACE_CLOCKWISE, 0)),
      lightingPipeline_(context, pass_,
                        fullscreenPipelineDesc("deferred/subpass_lighting.frag",
                                               {frame_.layout().handle(), inputLayout_.handle()}, 1)),
      inputSet_(context, inputLayout_, 1) {
  prepareTarget();
}

void SubpassRenderer::prepareTarget() {
  pass_.prepare(target_);
  // A new generation (resize) gave new G-buffer images: the input attachments must follow.
  if (pass_.attachment(kPosition).view() != boundPosition_) bindInputs();
}

void SubpassRenderer::bindInputs() {
  // Input attachments take no sampler; they are read in the subpass's SHADER_READ_ONLY_OPTIMAL layout.
  for (const std::uint32_t a : {kPosition, kNormal, kAlbedo})
    inputSet_.setImage(a, pass_.attachment(a).view(), VK_NULL_HANDLE);
  boundPosition_ = pass_.attachment(kPosition).view();
}

void SubpassRenderer::update(std::uint32_t frameIndex, const scene::Camera& camera) {
  frame_.write(frameIndex, deferredUniforms(scene_, target_, camera, frame_.lights(), view_));
}

void SubpassRenderer::record(VkCommandBuffer cmd, std::uint32_t imageIndex, std::uint32_t frameIndex) {
  prepareTarget();
  frame_.recordUpload(cmd, frameIndex);  // the lights, where they changed
  pass_.begin(cmd, imageIndex);
  // Subpass 0 writes the G-buffer; subpass 1 lights (or views) each pixel from its own G-buffer values.
  drawGBuffer(cmd, scene_, frame_.set(frameIndex), gbufferPipeline_, gbufferMirroredPipeline_, view_);
  vkCmdNextSubpass(cmd, VK_SUBPASS_CONTENTS_INLINE);
  drawFullscreen(cmd, lightingPipeline_, frame_.set(frameIndex), inputSet_);
  gpu::RenderPass::end(cmd);
  markPass(cmd, "gbuffer+lighting");
}

}  // namespace fw::render
