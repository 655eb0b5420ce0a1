// fw::render deferred building blocks shared by every deferred mode (DeferredRenderer and the
// modes built beside it):
//   - DeferredUniforms + deferredUniforms(): set 0, binding 0 of every deferred pass;
//   - DeferredFrame: per frame slot, that uniform buffer and the light storage buffer (binding 1),
//     sized for the scene's light count and re-allocated (never the pipelines) when it grows; the
//     lights live in device memory, copied there from a host-visible staging buffer only when they
//     changed (2^20 lights are 32 MiB, which a GPU would otherwise read over the bus every frame);
//   - the G-buffer pipeline and the full-screen-triangle pipeline descriptions.
// The GLSL side of all of it is shaders/include/deferred_interface.glsl.
#pragma once

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "fw/core/buffer.hpp"
#include "fw/core/context.hpp"
#include "fw/core/render_target.hpp"
#include "fw/gpu/descriptor.hpp"
#include "fw/gpu/pipeline.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/scene/scene.hpp"

namespace fw::render {

/// Set 0, binding 0 of every deferred pass (std140; mirrors FrameUniforms in deferred_interface.glsl).
struct DeferredUniforms {
  glm::mat4 viewMatrix{1.0f};                        ///< world -> view
  glm::mat4 proj{1.0f};                              ///< view -> clip
  glm::vec4 cameraPosition{0.0f, 0.0f, 0.0f, 1.0f};  ///< xyz camera position
  glm::vec4 ambient{0.0f};                           ///< rgb ambient colour
  glm::vec4 clearColor{0.0f};                        ///< rgb background as the target stores it
  float nearPlane = 0.1f;                            ///< camera near distance
  float farPlane = 100.0f;                           ///< camera far distance
  std::uint32_t lightCount = 0;                      ///< number of lights
  std::uint32_t encodeSrgb = 1;                      ///< 1: the shader sRGB-encodes colours (UNORM target)
  std::uint32_t view = 0;                            ///< DebugView
  std::uint32_t width = 0;                           ///< target width
  std::uint32_t height = 0;                          ///< target height
  std::uint32_t pad = 0;                             ///< std140 padding
  glm::vec4 boundsMin{0.0f};                         ///< xyz GpuScene::bounds().min (the position view)
  glm::vec4 boundsMax{0.0f};                         ///< xyz GpuScene::bounds().max
};
static_assert(sizeof(DeferredUniforms) == 240, "must match the std140 block");

/// The uniforms of one frame: `camera` with the aspect of `target`'s extent, `lights`' ambient and
/// count, the scene's clear colour as `target` stores it, `view`.
[[nodiscard]] DeferredUniforms deferredUniforms(const GpuScene& scene, const core::RenderTarget& target,
                                                const scene::Camera& camera, const scene::Lights& lights,
                                                DebugView view);

/// Set 0 of every deferred pass, one copy per frame slot: binding 0 DeferredUniforms, binding 1 the
/// lights (std430 header + PointLight[], packLights), visible to vertex, fragment and compute.
class DeferredFrame {
 public:
  static constexpr std::uint32_t kUniformBinding = 0;  ///< DeferredUniforms
  static constexpr std::uint32_t kLightsBinding = 1;   ///< the light storage buffer

  /// `framesInFlight` slots, each with a light buffer sized for `lights`.
  DeferredFrame(const core::Context& context, const scene::Lights& lights, std::uint32_t framesInFlight);

  /// The layout of set 0.
  [[nodiscard]] const gpu::DescriptorSetLayout& layout() const { return layout_; }
  /// Replaces the lights (any count); a slot's buffer grows at its next write() if needed.
  void setLights(const scene::Lights& lights);
  /// The current lights.
  [[nodiscard]] const scene::Lights& lights() const { return lights_; }
  /// Writes slot `frameIndex`'s uniforms, and its lights into its staging buffer if they changed since
  /// the slot last had them (the slot's previous frame must have finished, the Renderer::update
  /// contract); re-allocates its light buffers if the lights outgrew them.
  void write(std::uint32_t frameIndex, const DeferredUniforms& uniforms);
  /// Records, outside a render pass and before the frame's first pass, the copy of slot
  /// `frameIndex`'s staged lights into its device buffer where write() staged new ones, between two
  /// barriers (earlier shader reads of the buffer before the copy; the copy before this frame's
  /// vertex, fragment and compute reads). Nothing when the slot's lights are current.
  void recordUpload(VkCommandBuffer cmd, std::uint32_t frameIndex);
  /// Slot `frameIndex`'s set (bind it with frame index 0: each slot is a one-frame set).
  [[nodiscard]] const gpu::DescriptorSet& set(std::uint32_t frameIndex) const { return sets_.at(frameIndex); }
  /// Bytes of slot `frameIndex`'s light buffer (header + lights).
  [[nodiscard]] VkDeviceSize lightBufferSize(std::uint32_t frameIndex) const {
    return lightBuffers_.at(frameIndex)->size();
  }

 private:
  const core::Context& context_;
  scene::Lights lights_;
  std::vector<std::byte> lightBytes_;
  gpu::DescriptorSetLayout layout_;
  std::vector<gpu::DescriptorSet> sets_;                   // one single-frame set per slot
  std::vector<std::optional<core::Buffer>> lightBuffers_;  // per slot, device-local, attached to sets_[slot]
  std::vector<std::optional<core::Buffer>> lightStaging_;  // per slot, host-visible: what write() staged
  std::vector<std::uint64_t> slotVersion_;                 // per slot: the lights version it holds or stages
  std::vector<bool> uploadPending_;                        // per slot: staged, not yet copied
  std::uint64_t version_ = 1;                              // incremented by setLights
};

/// The G-buffer pipeline (shaders/deferred/gbuffer.*) for subpass `subpass` of a render pass whose
/// subpass writes the three G-buffer colours + depth: set 0 `frameLayout`, set 1 the scene's
/// material, InstancePush; `front` is the front face (clockwise for mirrored instances).
[[nodiscard]] gpu::PipelineDesc gbufferPipelineDesc(const GpuScene& scene, const gpu::DescriptorSetLayout& frameLayout,
                                                    VkFrontFace front, std::uint32_t subpass = 0);

/// Records the G-buffer draws into the current (sub)pass: binds `pipeline` with set 0 = `frameSet`
/// and draws every instance of `scene` (the mirrored ones with `mirroredPipeline`; set 1 = material).
void drawGBuffer(VkCommandBuffer cmd, const GpuScene& scene, const gpu::DescriptorSet& frameSet,
                 const gpu::Pipeline& pipeline, const gpu::Pipeline& mirroredPipeline, DebugView view);

/// Records one full-screen triangle into the current (sub)pass: `pipeline` with set 0 = `frameSet`
/// and set 1 = `inputs` (what the lighting pass reads of the G-buffer).
void drawFullscreen(VkCommandBuffer cmd, const gpu::Pipeline& pipeline, const gpu::DescriptorSet& frameSet,
                    const gpu::DescriptorSet& inputs);

/// A full-screen-triangle pipeline (shaders/deferred/fullscreen.vert + `fragment`), no depth, no culling.
[[nodiscard]] gpu::PipelineDesc fullscreenPipelineDesc(const char* fragment, std::vector<VkDescriptorSetLayout> sets,
                                                       std::uint32_t subpass = 0);

}  // namespace fw::render
