// fw::gpu::Pipeline: a graphics VkPipeline (and fw::gpu::ComputePipeline: a compute one) and its VkPipelineLayout, from
// SPIR-V files, a VertexDescriptor, descriptor set layouts and one push-constant range. Viewport and scissor are
// dynamic (set by RenderPass::begin), so a resize never rebuilds pipelines.
//
// Note (the multiple-render-target fix of the course framework): the colour blend state gets one attachment state per
// colour attachment of the render pass's subpass, so a G-buffer pipeline writes all its targets.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <filesystem>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/handle.hpp"
#include "fw/gpu/render_pass.hpp"
#include "fw/gpu/vertex_descriptor.hpp"

namespace fw::gpu {

enum class Topology { Triangles, Lines };

struct PipelineDesc {
  std::filesystem::path
      vertexShader;  ///< e.g. "forward/forward.vert": the path under shaders/ (resolved by shaderPath())
  std::filesystem::path fragmentShader;           ///< e.g. "forward/forward.frag"
  VertexDescriptor vertex;                        ///< vertex input (empty: no vertex buffers)
  std::vector<VkDescriptorSetLayout> setLayouts;  ///< set 0, 1, ...
  std::uint32_t pushConstantSize = 0;             ///< bytes at offset 0 (0: none); at most 128 is portable
  VkShaderStageFlags pushConstantStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  Topology topology = Topology::Triangles;
  VkCullModeFlags cullMode = VK_CULL_MODE_BACK_BIT;  ///< which faces to drop
  /// Counter-clockwise (docs/rendering.md); CLOCKWISE for mirrored instances (negative determinant).
  VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  bool depthTest = true;
  bool depthWrite = true;
  VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
  bool depthClamp = false;     ///< clamp depth instead of clipping at near/far (needs the depthClamp feature)
  bool alphaBlend = false;     ///< src-alpha blending on every colour attachment
  bool additiveBlend = false;  ///< ONE, ONE blending (dst += src) on every colour attachment
  float lineWidth = 1.0f;      ///< only 1.0 is portable
  std::uint32_t subpass = 0;   ///< subpass of the render pass it runs in
};

class Pipeline {
 public:
  /// Builds the pipeline for `renderPass`'s subpass desc.subpass; throws fw::Error naming a missing shader.
  Pipeline(const core::Context& context, const RenderPass& renderPass, const PipelineDesc& desc);

  /// Binds the pipeline.
  void bind(VkCommandBuffer cmd) const { vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.get()); }
  /// Pushes `size` bytes of constants at offset 0 for the declared stages.
  void push(VkCommandBuffer cmd, const void* data, std::uint32_t size) const;

  [[nodiscard]] VkPipeline handle() const { return pipeline_.get(); }                     ///< the VkPipeline
  [[nodiscard]] VkPipelineLayout layout() const { return layout_.get(); }                 ///< its layout
  [[nodiscard]] std::uint32_t colorAttachmentCount() const { return colorAttachments_; }  ///< blend states made

 private:
  core::DeviceHandle<VkPipelineLayout> layout_;
  core::DeviceHandle<VkPipeline> pipeline_;
  VkShaderStageFlags pushStages_ = 0;
  std::uint32_t colorAttachments_ = 0;
};

/// A compute VkPipeline and its VkPipelineLayout from one SPIR-V file (e.g. "deferred/tiled.comp").
class ComputePipeline {
 public:
  /// Builds the pipeline over `setLayouts` (set 0, 1, ...) and `pushConstantSize` bytes of push
  /// constants at offset 0 (0: none); throws fw::Error naming a missing shader.
  ComputePipeline(const core::Context& context, const std::filesystem::path& shader,
                  const std::vector<VkDescriptorSetLayout>& setLayouts, std::uint32_t pushConstantSize = 0);

  /// Binds the pipeline at the compute bind point.
  void bind(VkCommandBuffer cmd) const { vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.get()); }
  /// Pushes `size` bytes of constants at offset 0 for the compute stage.
  void push(VkCommandBuffer cmd, const void* data, std::uint32_t size) const;

  [[nodiscard]] VkPipeline handle() const { return pipeline_.get(); }      ///< the VkPipeline
  [[nodiscard]] VkPipelineLayout layout() const { return layout_.get(); }  ///< its layout

 private:
  core::DeviceHandle<VkPipelineLayout> layout_;
  core::DeviceHandle<VkPipeline> pipeline_;
};

}  // namespace fw::gpu
