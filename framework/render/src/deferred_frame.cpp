#include "fw/render/deferred_frame.hpp"

#include <span>
#include <utility>

#include "fw/base/error.hpp"
#include "fw/core/barrier.hpp"
#include "fw/render/frame_uniforms.hpp"
#include "fw/render/light_buffer.hpp"

namespace fw::render {

namespace {
constexpr VkShaderStageFlags kAllStages =
    VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
}  // namespace

DeferredUniforms deferredUniforms(const GpuScene& scene, const core::RenderTarget& target, const scene::Camera& cam,
                                  const scene::Lights& lights, DebugView view) {
  DeferredUniforms u = frameUniforms<DeferredUniforms>(scene, target, cam, lights);
  const VkExtent2D extent = target.extent();
  u.clearColor = storedClearColor(scene.scene(), target);
  u.view = static_cast<std::uint32_t>(view);
  u.width = extent.width;
  u.height = extent.height;
  return u;
}

DeferredFrame::DeferredFrame(const core::Context& context, const scene::Lights& lights, std::uint32_t framesInFlight)
    : context_(context),
      lights_(lights),
      lightBytes_(packLights(lights_)),
      layout_(context, {{kUniformBinding, gpu::DescriptorKind::UniformBuffer, kAllStages, sizeof(DeferredUniforms)},
                        {kLightsBinding, gpu::DescriptorKind::StorageBuffer, kAllStages, 0}}) {
  if (framesInFlight == 0) throw Error("DeferredFrame: framesInFlight must be at least 1");
  sets_.reserve(framesInFlight);
  for (std::uint32_t i = 0; i < framesInFlight; ++i) {
    sets_.emplace_back(context, layout_, 1);
    lightBuffers_.emplace_back(std::in_place, context, lightBytes_.size(), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                               core::MemoryKind::DeviceLocal);
    lightStaging_.emplace_back(std::in_place, context, lightBytes_.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                               core::MemoryKind::HostVisible);
    sets_.back().setBuffer(kLightsBinding, lightBuffers_.back()->handle());
  }
  slotVersion_.assign(framesInFlight, 0);
  uploadPending_.assign(framesInFlight, false);
}

void DeferredFrame::setLights(const scene::Lights& lights) {
  lights_ = lights;
  lightBytes_ = packLights(lights_);
  ++version_;
}

void DeferredFrame::write(std::uint32_t frameIndex, const DeferredUniforms& uniforms) {
  gpu::DescriptorSet& set = sets_.at(frameIndex);
  set.update(0, kUniformBinding, std::as_bytes(std::span(&uniforms, 1)));
  if (slotVersion_.at(frameIndex) == version_) return;  // the slot has these lights (or stages them)
  std::optional<core::Buffer>& buffer = lightBuffers_.at(frameIndex);
  std::optional<core::Buffer>& staging = lightStaging_.at(frameIndex);
  if (buffer->size() < lightBytes_.size()) {
    // More lights than this slot's buffers hold: new buffers (the slot's previous frame has
    // finished), the same pipelines and layouts.
    buffer.emplace(context_, lightBytes_.size(), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, core::MemoryKind::DeviceLocal);
    staging.emplace(context_, lightBytes_.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, core::MemoryKind::HostVisible);
    set.setBuffer(kLightsBinding, buffer->handle());
  }
  staging->write(lightBytes_);
  slotVersion_.at(frameIndex) = version_;
  uploadPending_.at(frameIndex) = true;
}

void DeferredFrame::recordUpload(VkCommandBuffer cmd, std::uint32_t frameIndex) {
  if (!uploadPending_.at(frameIndex)) return;
  constexpr VkPipelineStageFlags kReaders = VK_PIPELINE_STAGE_VERTEX_SHADER_BIT |
                                            VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
                                            VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT;
  core::memoryBarrier(cmd, kReaders, 0, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT);
  const VkBufferCopy region{0, 0, lightBytes_.size()};
  vkCmdCopyBuffer(cmd, lightStaging_.at(frameIndex)->handle(), lightBuffers_.at(frameIndex)->handle(), 1, &region);
  core::memoryBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, kReaders,
                      VK_ACCESS_SHADER_READ_BIT);
  uploadPending_.at(frameIndex) = false;
}

gpu::PipelineDesc gbufferPipelineDesc(const GpuScene& scene, const gpu::DescriptorSetLayout& frameLayout,
                                      VkFrontFace front, std::uint32_t subpass) {
  return scene.pipelineDesc("deferred/gbuffer.vert", "deferred/gbuffer.frag", frameLayout, front, subpass);
}

void drawGBuffer(VkCommandBuffer cmd, const GpuScene& scene, const gpu::DescriptorSet& frameSet,
                 const gpu::Pipeline& pipeline, const gpu::Pipeline& mirroredPipeline, DebugView view) {
  pipeline.bind(cmd);
  frameSet.bind(cmd, pipeline.layout(), 0, 0);  // a one-frame set per slot (DeferredFrame)
  scene.draw(cmd, pipeline, mirroredPipeline, 1, static_cast<std::uint32_t>(view));
}

void drawFullscreen(VkCommandBuffer cmd, const gpu::Pipeline& pipeline, const gpu::DescriptorSet& frameSet,
                    const gpu::DescriptorSet& inputs) {
  pipeline.bind(cmd);
  frameSet.bind(cmd, pipeline.layout(), 0, 0);
  inputs.bind(cmd, pipeline.layout(), 1, 0);
  vkCmdDraw(cmd, 3, 1, 0, 0);  // fullscreen.vert makes the triangle from gl_VertexIndex
}

gpu::PipelineDesc fullscreenPipelineDesc(const char* fragment, std::vector<VkDescriptorSetLayout> sets,
                                         std::uint32_t subpass) {
  gpu::PipelineDesc d;
  d.vertexShader = "deferred/fullscreen.vert";
  d.fragmentShader = fragment;
  d.setLayouts = std::move(sets);
  d.cullMode = VK_CULL_MODE_NONE;
  d.depthTest = false;
  d.depthWrite = false;
  d.subpass = subpass;
  return d;
}

}  // namespace fw::render
