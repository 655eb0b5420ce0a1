#include "fw/render/deferred_renderer.hpp"

#include <span>
#include <string>
#include <utility>

#include "fw/base/error.hpp"
#include "fw/core/format.hpp"
#include "fw/gpu/texture.hpp"
#include "fw/render/forward_renderer.hpp"

namespace fw::render {

namespace {
constexpr std::uint32_t kUniformBinding = 0;
constexpr std::uint32_t kLightsBinding = 1;
constexpr VkShaderStageFlags kAllStages =
    VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;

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

gpu::PipelineDesc gbufferPipelineDesc(const GpuScene& scene, const gpu::DescriptorSetLayout& frameLayout,
                                      VkFrontFace front) {
  gpu::PipelineDesc d;
  d.vertexShader = "deferred/gbuffer.vert";
  d.fragmentShader = "deferred/gbuffer.frag";
  d.vertex = GpuScene::vertexLayout();
  d.setLayouts = {frameLayout.handle(), scene.materialLayout().handle()};
  d.pushConstantSize = sizeof(InstancePush);
  d.frontFace = front;
  return d;
}

gpu::PipelineDesc fullscreenPipelineDesc(const char* fragment, std::vector<VkDescriptorSetLayout> sets) {
  gpu::PipelineDesc d;
  d.vertexShader = "deferred/fullscreen.vert";
  d.fragmentShader = fragment;
  d.setLayouts = std::move(sets);
  d.cullMode = VK_CULL_MODE_NONE;
  d.depthTest = false;
  d.depthWrite = false;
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
      lights_(scene.scene().lights),
      lightBytes_(packLights(lights_)),
      gbuffer_(context, gbufferDesc(context)),
      lighting_(context, lightingDesc(target)),
      frameLayout_(context, {{kUniformBinding, gpu::DescriptorKind::UniformBuffer, kAllStages, sizeof(DeferredUniforms)},
                             {kLightsBinding, gpu::DescriptorKind::StorageBuffer, kAllStages, 0}}),
      gbufferLayout_(context, {{0, gpu::DescriptorKind::CombinedImageSampler, VK_SHADER_STAGE_FRAGMENT_BIT, 0},
                               {1, gpu::DescriptorKind::CombinedImageSampler, VK_SHADER_STAGE_FRAGMENT_BIT, 0},
                               {2, gpu::DescriptorKind::CombinedImageSampler, VK_SHADER_STAGE_FRAGMENT_BIT, 0}}),
      gbufferPipeline_(context, gbuffer_, gbufferPipelineDesc(scene, frameLayout_, VK_FRONT_FACE_COUNTER_CLOCKWISE)),
      gbufferMirroredPipeline_(context, gbuffer_, gbufferPipelineDesc(scene, frameLayout_, VK_FRONT_FACE_CLOCKWISE)),
      lightingPipeline_(context, lighting_,
                        fullscreenPipelineDesc("deferred/lighting.frag", {frameLayout_.handle(), gbufferLayout_.handle()})),
      gbufferSet_(context, gbufferLayout_, 1),
      sampler_(gpu::createSampler(context, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_FILTER_NEAREST)) {
  if (mode_ != "deferred") throw Error("DeferredRenderer: render mode '" + mode_ + "' is not built yet");
  if (framesInFlight == 0) throw Error("DeferredRenderer: framesInFlight must be at least 1");
  frameSets_.reserve(framesInFlight);
  for (std::uint32_t i = 0; i < framesInFlight; ++i) {
    frameSets_.emplace_back(context, frameLayout_, 1);
    lightBuffers_.emplace_back(std::in_place, context, lightBytes_.size(), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                               core::MemoryKind::HostVisible);
    frameSets_.back().setBuffer(kLightsBinding, lightBuffers_.back()->handle());
  }
  prepareTarget();
}

void DeferredRenderer::setLights(const scene::Lights& lights) {
  lights_ = lights;
  lightBytes_ = packLights(lights_);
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

void DeferredRenderer::update(std::uint32_t frameIndex, const scene::Camera& cam) {
  const VkExtent2D extent = target_.extent();
  const float aspect = extent.height == 0 ? 1.0f : static_cast<float>(extent.width) / static_cast<float>(extent.height);
  uniforms_.viewMatrix = cam.view();
  uniforms_.proj = cam.projection(aspect);
  uniforms_.cameraPosition = glm::vec4(cam.position, 1.0f);
  uniforms_.ambient = glm::vec4(lights_.ambient, 0.0f);
  uniforms_.clearColor = storedClearColor(scene_.scene(), target_);
  uniforms_.nearPlane = cam.nearPlane;
  uniforms_.farPlane = cam.farPlane;
  uniforms_.lightCount = static_cast<std::uint32_t>(lights_.points.size());
  uniforms_.encodeSrgb = core::isSrgbFormat(target_.colorFormat()) ? 0u : 1u;
  uniforms_.view = static_cast<std::uint32_t>(view_);
  uniforms_.width = extent.width;
  uniforms_.height = extent.height;
  gpu::DescriptorSet& set = frameSets_.at(frameIndex);
  set.update(0, kUniformBinding, std::as_bytes(std::span(&uniforms_, 1)));
  std::optional<core::Buffer>& buffer = lightBuffers_.at(frameIndex);
  if (buffer->size() < lightBytes_.size()) {
    // More lights than this slot's buffer holds: a new buffer (the slot's previous frame has
    // finished, the caller's contract for update()), the same pipelines and layouts.
    buffer.emplace(context_, lightBytes_.size(), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, core::MemoryKind::HostVisible);
    set.setBuffer(kLightsBinding, buffer->handle());
  }
  buffer->write(lightBytes_);
}

void DeferredRenderer::record(VkCommandBuffer cmd, std::uint32_t imageIndex, std::uint32_t frameIndex) {
  prepareTarget();
  const gpu::DescriptorSet& frameSet = frameSets_.at(frameIndex);

  // Pass 1: the G-buffer.
  gbuffer_.begin(cmd, 0);
  gbufferPipeline_.bind(cmd);
  frameSet.bind(cmd, gbufferPipeline_.layout(), 0, 0);
  std::size_t boundMaterial = SIZE_MAX;
  bool boundMirrored = false;
  for (const GpuInstance& inst : scene_.instances()) {
    if (inst.mirrored != boundMirrored) {
      (inst.mirrored ? gbufferMirroredPipeline_ : gbufferPipeline_).bind(cmd);  // compatible layouts
      boundMirrored = inst.mirrored;
    }
    if (inst.material != boundMaterial) {
      scene_.material(inst.material).bind(cmd, gbufferPipeline_.layout(), 1, 0);
      boundMaterial = inst.material;
    }
    InstancePush push;
    push.model = inst.world;
    push.colorSpecular = glm::vec4(inst.color, inst.specular);
    push.shininess = inst.shininess;
    gbufferPipeline_.push(cmd, &push, sizeof push);
    scene_.model(inst.model).draw(cmd);
  }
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
