#include "fw/render/forward_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

#include "fw/core/format.hpp"

namespace fw::render {

namespace {
constexpr std::uint32_t kLightsBinding = 1;

std::size_t lightBufferSize(std::size_t count) {
  return sizeof(GpuLightsHeader) + sizeof(GpuPointLight) * (count == 0 ? 1 : count);
}

gpu::RenderPassPreset presetFor(const core::RenderTarget& target) {
  return target.isWindow() ? gpu::RenderPassPreset::WindowColorDepth : gpu::RenderPassPreset::OffscreenColorDepth;
}
}  // namespace


// The background is stored as round(255 * clearColor) (lighting.glsl, "Output"). The value handed
// to the device is that byte k as k / 255, not clearColor itself: a colour such as 0.1 lies on a tie
// (25.5) that conforming devices round either way (NVIDIA and lavapipe differ), while k / 255
// converts to k on every device. On an *_SRGB target, which encodes on store, it is decoded first.
glm::vec4 storedClearColor(const scene::Scene& scene, const core::RenderTarget& target) {
  const bool srgb = core::isSrgbFormat(target.colorFormat());
  glm::vec4 c(1.0f);
  for (int i = 0; i < 3; ++i) {
    const double byte = std::round(std::clamp(static_cast<double>(scene.render.clearColor[i]), 0.0, 1.0) * 255.0);
    c[i] = static_cast<float>(srgb ? core::srgbDecode(byte / 255.0) : byte / 255.0);
  }
  return c;
}

std::vector<std::byte> packLights(const scene::Lights& lights) {
  std::vector<std::byte> out(lightBufferSize(lights.points.size()));
  GpuLightsHeader header;
  header.count = static_cast<std::uint32_t>(lights.points.size());
  std::memcpy(out.data(), &header, sizeof header);
  for (std::size_t i = 0; i < lights.points.size(); ++i) {
    const scene::PointLight& p = lights.points[i];
    const GpuPointLight g{glm::vec4(p.position, p.radius), glm::vec4(p.color, p.intensity)};
    std::memcpy(out.data() + sizeof header + i * sizeof g, &g, sizeof g);
  }
  return out;
}

ForwardRenderer::ForwardRenderer(const core::Context& context, const GpuScene& scene, core::RenderTarget& target,
                                 std::uint32_t framesInFlight, DebugView view)
    : context_(context),
      scene_(scene),
      target_(target),
      view_(view),
      pass_(context, presetFor(target), target, storedClearColor(scene.scene(), target)),
      frameLayout_(context,
                   {{0, gpu::DescriptorKind::UniformBuffer, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                     sizeof(FrameUniforms)},
                    {kLightsBinding, gpu::DescriptorKind::StorageBuffer, VK_SHADER_STAGE_FRAGMENT_BIT,
                     lightBufferSize(scene.scene().lights.points.size())}}),
      pipeline_(context, pass_, scene.pipelineDesc("forward/forward.vert", "forward/forward.frag", frameLayout_, VK_FRONT_FACE_COUNTER_CLOCKWISE)),
      mirroredPipeline_(context, pass_, scene.pipelineDesc("forward/forward.vert", "forward/forward.frag", frameLayout_, VK_FRONT_FACE_CLOCKWISE)),
      frameSets_(context, frameLayout_, framesInFlight),
      lightBytes_(packLights(scene.scene().lights)) {
  pass_.prepare(target_);
}

void ForwardRenderer::update(std::uint32_t frameIndex, const scene::Camera& cam) {
  const VkExtent2D extent = target_.extent();
  const float aspect = extent.height == 0 ? 1.0f : static_cast<float>(extent.width) / static_cast<float>(extent.height);
  const scene::Scene& s = scene_.scene();
  uniforms_.view = cam.view();
  uniforms_.proj = cam.projection(aspect);
  uniforms_.cameraPosition = glm::vec4(cam.position, 1.0f);
  uniforms_.ambient = glm::vec4(s.lights.ambient, 0.0f);
  uniforms_.nearPlane = cam.nearPlane;
  uniforms_.farPlane = cam.farPlane;
  uniforms_.lightCount = static_cast<std::uint32_t>(s.lights.points.size());
  uniforms_.encodeSrgb = core::isSrgbFormat(target_.colorFormat()) ? 0u : 1u;
  uniforms_.boundsMin = glm::vec4(scene_.bounds().min, 0.0f);
  uniforms_.boundsMax = glm::vec4(scene_.bounds().max, 0.0f);
  frameSets_.update(frameIndex, 0, std::as_bytes(std::span(&uniforms_, 1)));
  frameSets_.update(frameIndex, kLightsBinding, lightBytes_);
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
