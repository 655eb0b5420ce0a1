// fw::render::ForwardRenderer: the baseline renderer ("forward" mode). One pass, one pipeline
// (shaders/forward/), every instance of a borrowed GpuScene lit by every point light of the scene
// (shaders/include/lighting.glsl). Mirrored instances (negative determinant) are drawn with a
// second pipeline whose front face is clockwise, so their outside faces stay visible.
//
//   GpuScene gpuScene(context, scene);
//   auto renderer = makeRenderer("forward", context, gpuScene, target);   // or ForwardRenderer(...)
//   per frame: renderer->update(frame.frameIndex, scene.camera);
//              renderer->record(frame.cmd, frame.imageIndex, frame.frameIndex);
//
// The GpuScene uploaded meshes and textures; a frame only memcpys uniforms and records commands
// (no allocation unless the target was recreated).
#pragma once

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/render_target.hpp"
#include "fw/gpu/descriptor.hpp"
#include "fw/gpu/pipeline.hpp"
#include "fw/gpu/render_pass.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/light_buffer.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/scene.hpp"

namespace fw::render {

/// Set 0, binding 0 (std140; mirrors FrameUniforms in shaders/include/forward_interface.glsl).
struct FrameUniforms {
  glm::mat4 viewMatrix{1.0f};
  glm::mat4 proj{1.0f};
  glm::vec4 cameraPosition{0.0f, 0.0f, 0.0f, 1.0f};
  glm::vec4 ambient{0.0f};
  float nearPlane = 0.1f;
  float farPlane = 100.0f;
  std::uint32_t lightCount = 0;
  std::uint32_t encodeSrgb = 1;  ///< 1: the shader sRGB-encodes colours (UNORM target); 0: *_SRGB target
  glm::vec4 boundsMin{0.0f};     ///< xyz GpuScene::bounds().min (the position view)
  glm::vec4 boundsMax{0.0f};     ///< xyz GpuScene::bounds().max
};
static_assert(sizeof(FrameUniforms) == 208, "must match the std140 block");

class ForwardRenderer final : public Renderer {
 public:
  /// Builds the pass and pipeline for `target` over `scene` (both must outlive the renderer).
  ForwardRenderer(const core::Context& context, const GpuScene& scene, core::RenderTarget& target,
                  std::uint32_t framesInFlight = 2, DebugView view = DebugView::Composite);

  void prepareTarget() override { pass_.prepare(target_); }
  void update(std::uint32_t frameIndex, const scene::Camera& camera) override;
  void record(VkCommandBuffer cmd, std::uint32_t imageIndex, std::uint32_t frameIndex) override;
  void setView(DebugView view) override { view_ = view; }
  [[nodiscard]] DebugView view() const override { return view_; }
  [[nodiscard]] std::string_view mode() const override { return "forward"; }
  /// Replaces the lights; at most as many as the scene had when the renderer was built (fw::Error otherwise).
  void setLights(const scene::Lights& lights) override;
  [[nodiscard]] const core::Image& depth() const override { return pass_.attachment(kDepthAttachment); }

  [[nodiscard]] const gpu::RenderPass& renderPass() const { return pass_; }      ///< its pass
  [[nodiscard]] const FrameUniforms& lastUniforms() const { return uniforms_; }  ///< last written
  /// Draws recorded per record() call (one per instance).
  [[nodiscard]] std::size_t drawCount() const { return scene_.instanceCount(); }

 private:
  static constexpr std::uint32_t kDepthAttachment = 1;
  const core::Context& context_;
  const GpuScene& scene_;
  core::RenderTarget& target_;
  DebugView view_;
  gpu::RenderPass pass_;
  gpu::DescriptorSetLayout frameLayout_;
  gpu::Pipeline pipeline_;
  gpu::Pipeline mirroredPipeline_;  // the same with VK_FRONT_FACE_CLOCKWISE
  gpu::DescriptorSet frameSets_;
  scene::Lights lights_;               // the scene's, until setLights()
  std::size_t lightCapacity_;          // lights the frame sets' buffers hold
  std::vector<std::byte> lightBytes_;  // packed at construction and by setLights(); written per frame
  FrameUniforms uniforms_;
};

}  // namespace fw::render
