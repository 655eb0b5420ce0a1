#include "fw/render/deferred_renderer.hpp"

#include <string>
#include <utility>

#include "fw/base/error.hpp"
#include "fw/gpu/texture.hpp"

namespace fw::render {

namespace {
// The G-buffer textures are read by fragment shaders (lighting, resolve, volumes) and by the tiled,
// volume and clustered computes.
constexpr VkShaderStageFlags kGBufferReaders = VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;

// The G-buffer preset with every colour target cleared to 0 (position.w = 0 marks the background)
// and depth left as an attachment, so that the overlay pass can depth-test against it.
gpu::RenderPassDesc gbufferDesc(const core::Context& context) {
  gpu::RenderPassDesc d =
      gpu::presetDesc(context, gpu::RenderPassPreset::GBuffer, VK_FORMAT_UNDEFINED, glm::vec4(0.0f));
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

// The last pass's full-screen pipeline: `deferred` loops over the lights itself (lighting.frag);
// the tiled and volume modes only encode the lit image their stage left (resolve.frag, set 2).
gpu::PipelineDesc lastPassDesc(const std::string& mode, const gpu::DescriptorSetLayout& frame,
                               const gpu::DescriptorSetLayout& gbuffer, const gpu::DescriptorSetLayout& lit) {
  if (mode == "deferred") return fullscreenPipelineDesc("deferred/lighting.frag", {frame.handle(), gbuffer.handle()});
  return fullscreenPipelineDesc("deferred/resolve.frag", {frame.handle(), gbuffer.handle(), lit.handle()});
}

std::string checkedMode(std::string mode) {
  if (mode != "deferred" && mode != "deferred-tiled" && mode != "deferred-volumes" && mode != "deferred-clustered") {
    throw Error("DeferredRenderer: render mode '" + mode + "' is not built yet");
  }
  return mode;
}

}  // namespace

DeferredRenderer::DeferredRenderer(const core::Context& context, const GpuScene& scene, core::RenderTarget& target,
                                   std::string mode, std::uint32_t framesInFlight, DebugView view,
                                   std::uint32_t clusterListCapacity)
    : context_(context),
      scene_(scene),
      target_(target),
      mode_(checkedMode(std::move(mode))),
      view_(view),
      frame_(context, scene.scene().lights, framesInFlight),
      gbuffer_(context, gbufferDesc(context)),
      lighting_(context, lightingDesc(target)),
      gbufferLayout_(context, {{0, gpu::DescriptorKind::CombinedImageSampler, kGBufferReaders, 0},
                               {1, gpu::DescriptorKind::CombinedImageSampler, kGBufferReaders, 0},
                               {2, gpu::DescriptorKind::CombinedImageSampler, kGBufferReaders, 0}}),
      litLayout_(context, {{0, gpu::DescriptorKind::CombinedImageSampler, VK_SHADER_STAGE_FRAGMENT_BIT, 0}}),
      gbufferPipeline_(context, gbuffer_, gbufferPipelineDesc(scene, frame_.layout(), VK_FRONT_FACE_COUNTER_CLOCKWISE)),
      gbufferMirroredPipeline_(context, gbuffer_, gbufferPipelineDesc(scene, frame_.layout(), VK_FRONT_FACE_CLOCKWISE)),
      lightingPipeline_(context, lighting_, lastPassDesc(mode_, frame_.layout(), gbufferLayout_, litLayout_)),
      gbufferSet_(context, gbufferLayout_, 1),
      litSet_(context, litLayout_, 1),
      sampler_(gpu::createSampler(context, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_FILTER_NEAREST)),
      lightCounts_(framesInFlight, 0) {
  if (mode_ == "deferred-tiled") tiled_.emplace(context, frame_.layout(), gbufferLayout_, target);
  if (mode_ == "deferred-volumes") volumes_.emplace(context, frame_.layout(), gbufferLayout_, framesInFlight);
  if (mode_ == "deferred-clustered")
    clustered_.emplace(context, frame_.layout(), gbufferLayout_, target, clusterListCapacity);
  prepareTarget();
}

void DeferredRenderer::prepareTarget() {
  gbuffer_.prepare(target_);
  lighting_.prepare(target_);
  if (gbuffer_.attachment(kPosition).view() != boundPosition_) bindGBuffer();
  if (tiled_) tiled_->prepare(target_);
  if (volumes_) volumes_->prepare(target_, gbuffer_.attachment(kDepth));
  if (clustered_) clustered_->prepare(target_);
  const core::Image* lit = tiled_ && !tiled_->writesTarget()           ? &tiled_->litImage()
                           : volumes_                                  ? &volumes_->litImage()
                           : clustered_ && !clustered_->writesTarget() ? &clustered_->litImage()
                                                                       : nullptr;
  if (lit != nullptr && lit->view() != boundLit_) {
    // Tiled and clustered leave their lit image in GENERAL (a storage image), volumes theirs sampled.
    litSet_.setImage(0, lit->view(), sampler_.get(),
                     volumes_ ? VolumeLighting::litLayout() : ComputeOutput::litLayout());
    boundLit_ = lit->view();
  }
}

void DeferredRenderer::bindGBuffer() {
  gbufferSet_.setImage(0, gbuffer_.attachment(kPosition).view(), sampler_.get());
  gbufferSet_.setImage(1, gbuffer_.attachment(kNormal).view(), sampler_.get());
  gbufferSet_.setImage(2, gbuffer_.attachment(kAlbedo).view(), sampler_.get());
  boundPosition_ = gbuffer_.attachment(kPosition).view();
}

void DeferredRenderer::update(std::uint32_t frameIndex, const scene::Camera& camera) {
  frame_.write(frameIndex, deferredUniforms(scene_, target_, camera, frame_.lights(), view_));
  lightCounts_.at(frameIndex) = static_cast<std::uint32_t>(frame_.lights().points.size());
}

void DeferredRenderer::record(VkCommandBuffer cmd, std::uint32_t imageIndex, std::uint32_t frameIndex) {
  prepareTarget();
  frame_.recordUpload(cmd, frameIndex);  // the lights, where they changed
  const gpu::DescriptorSet& frameSet = frame_.set(frameIndex);

  // Pass 1: the G-buffer.
  gbuffer_.begin(cmd, 0);
  drawGBuffer(cmd, scene_, frameSet, gbufferPipeline_, gbufferMirroredPipeline_, view_);
  gpu::RenderPass::end(cmd);
  markPass(cmd, "gbuffer");

  // Tiled, volumes and clustered: the lighting stage writes the frame or sums the linear lit value
  // into its lit image.
  if (tiled_) tiled_->record(cmd, frameSet, gbufferSet_, imageIndex);
  if (volumes_)
    volumes_->record(cmd, frameIndex, frameSet, gbufferSet_, lightCounts_.at(frameIndex),
                     view_ == DebugView::Composite);
  if (clustered_) {
    clustered_->record(cmd, frameSet, gbufferSet_, imageIndex, lightCounts_.at(frameIndex),
                       view_ == DebugView::Composite, [&](std::string_view pass) { markPass(cmd, pass); });
  }
  const bool resolved = tiled_ || volumes_ || clustered_;  // a lighting stage left a lit value
  if (resolved) markPass(cmd, "lighting");
  // deferred-tiled and deferred-clustered wrote the encoded frame themselves where the target is a
  // storage image.
  if ((tiled_ && tiled_->writesTarget()) || (clustered_ && clustered_->writesTarget())) return;

  // Last pass, per pixel from the G-buffer: `deferred` lights (or writes a view) here; the other
  // modes encode their lit image (or write the view) with the same viewOutput().
  lighting_.begin(cmd, imageIndex);
  lightingPipeline_.bind(cmd);
  frameSet.bind(cmd, lightingPipeline_.layout(), 0, 0);
  gbufferSet_.bind(cmd, lightingPipeline_.layout(), 1, 0);
  if (resolved) litSet_.bind(cmd, lightingPipeline_.layout(), 2, 0);
  vkCmdDraw(cmd, 3, 1, 0, 0);
  gpu::RenderPass::end(cmd);
  markPass(cmd, resolved ? "resolve" : "lighting");
}

}  // namespace fw::render
