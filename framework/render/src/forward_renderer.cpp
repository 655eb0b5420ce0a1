#include "fw/render/forward_renderer.hpp"

#include <cstdint>
#include <span>
#include <string>

#include "fw/render/frame_uniforms.hpp"

namespace fw::render {

namespace {
constexpr std::uint32_t kLightsBinding = 1;

gpu::RenderPassPreset presetFor(const core::RenderTarget& target) {
  return target.isWindow() ? gpu::RenderPassPreset::WindowColorDepth : gpu::RenderPassPreset::OffscreenColorDepth;
}
}  // namespace

ForwardRenderer::ForwardRenderer(const core::Context& context, const GpuScene& scene, core::RenderTarget& target,
                                 std::uint32_t framesInFlight, DebugView view)
    : context_(context),
      scene_(scene),
      target_(target),
      view_(view),
      pass_(context, presetFor(target), target, storedClearColor(scene.scene(), target)),
      frameLayout_(context, {{0, gpu::DescriptorKind::UniformBuffer,
                              VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, sizeof(FrameUniforms)},
                             {kLightsBinding, gpu::DescriptorKind::StorageBuffer, VK_SHADER_STAGE_FRAGMENT_BIT,
                              lightBufferSize(scene.scene().lights.points.size())}}),
      pipeline_(context, pass_,
                scene.pipelineDesc("forward/forward.vert", "forward/forward.frag", frameLayout_,
                                   VK_FRONT_FACE_COUNTER_CLOCKWISE)),
      mirroredPipeline_(
          context, pass_,
          scene.pipelineDesc("forward/forward.vert", "forward/forward.frag", frameLayout_, VK_FRONT_FACE_CLOCKWISE)),
      frameSets_(context, frameLayout_, framesInFlight),
      lights_(scene.scene().lights),
      lightCapacity_(lights_.points.size()),
      lightBytes_(packLights(lights_)) {
  pass_.prepare(target_);
}

void ForwardRenderer::update(std::uint32_t frameIndex, const scene::Camera& cam) {
  uniforms_ = frameUniforms<FrameUniforms>(scene_, target_, cam, lights_);
  frameSets_.update(frameIndex, 0, std::as_bytes(std::span(&uniforms_, 1)));
  frameSets_.update(frameIndex, kLightsBinding, lightBytes_);
}

void ForwardRenderer::setLights(const scene::Lights& lights) {
  if (lights.points.size() > lightCapacity_) {
    throw Error("ForwardRenderer::setLights: " + std::to_string(lights.points.size()) +
                " lights, but its light buffers hold " + std::to_string(lightCapacity_) +
                " (the scene's count when it was built): make a new renderer for more");
  }
  lights_ = lights;
  lightBytes_ = packLights(lights_);
}

void ForwardRenderer::record(VkCommandBuffer cmd, std::uint32_t imageIndex, std::uint32_t frameIndex) {
  pass_.prepare(target_);
  pass_.begin(cmd, imageIndex);
  pipeline_.bind(cmd);
  frameSets_.bind(cmd, pipeline_.layout(), 0, frameIndex);
  scene_.draw(cmd, pipeline_, mirroredPipeline_, 1, static_cast<std::uint32_t>(view_));
  gpu::RenderPass::end(cmd);
  markPass(cmd, "forward");
}

}  // namespace fw::render
