// fw::render::GpuScene: a scene::Scene on the GPU, shared by every renderer (forward, the deferred
// modes, the wireframe overlay). It uploads once: every model (one vertex + index buffer each, laid
// out as positionNormalUv), every texture (plus a 1x1 white one for untextured instances) with its
// material descriptor set, and the per-instance draw data (model, material, world matrix, colour,
// specular, shininess). Renderers borrow it; samples move things with setWorld.
//
//   render::GpuScene gpuScene(context, scene);
//   const std::size_t ball = gpuScene.instanceIndex("ball");
//   gpuScene.setWorld(ball, glm::translate(glm::mat4(1.0f), position));   // every frame, no upload
//
// Instances are numbered in their order over all techniques (technique 0's instances first), the
// same order as scene::Scene::instanceCount() counts them.
#pragma once

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/gpu/descriptor.hpp"
#include "fw/gpu/model.hpp"
#include "fw/gpu/pipeline.hpp"
#include "fw/gpu/texture.hpp"
#include "fw/gpu/vertex_descriptor.hpp"
#include "fw/scene/scene.hpp"

namespace fw::render {

/// What a renderer needs to draw one instance.
struct GpuInstance {
  std::size_t model = 0;     ///< index into GpuScene::model()
  std::size_t material = 0;  ///< index into GpuScene::material() (its albedo texture, or the white one)
  glm::mat4 world{1.0f};     ///< object -> world
  glm::vec3 color{1.0f};     ///< albedo multiplier
  float specular = 0.5f;     ///< specular intensity
  float shininess = 32.0f;   ///< Blinn-Phong exponent
  /// det(world) < 0: a mirror, whose triangles wind the other way on screen; a renderer flips its
  /// front-face rule for it (docs/rendering.md).
  bool mirrored = false;
};

/// Per-instance push constants of every scene pipeline (mirrors Instance in forward_interface.glsl
/// and in shaders/deferred/gbuffer.frag).
struct InstancePush {
  glm::mat4 model{1.0f};
  glm::vec4 colorSpecular{1.0f, 1.0f, 1.0f, 0.5f};  ///< rgb colour, a specular intensity
  float shininess = 32.0f;
  std::uint32_t view = 0;  ///< DebugView
};
static_assert(sizeof(InstancePush) == 88);

class GpuScene {
 public:
  /// The vertex layout of every model: position, normal, uv (shaders/include/forward_interface.glsl).
  [[nodiscard]] static gpu::VertexDescriptor vertexLayout() { return gpu::VertexDescriptor::positionNormalUv(); }
  /// The material set's binding: 0 = the albedo texture (combined image sampler, fragment stage).
  static constexpr std::uint32_t kAlbedoBinding = 0;

  /// Uploads `scene` (which must outlive this object); throws fw::Error naming a missing model or
  /// texture, or a texture file that cannot be read.
  GpuScene(const core::Context& context, const scene::Scene& scene);
  GpuScene(const GpuScene&) = delete;
  GpuScene& operator=(const GpuScene&) = delete;

  /// The scene it was built from (camera, lights, render settings).
  [[nodiscard]] const scene::Scene& scene() const { return scene_; }
  /// scene::sceneBounds of the scene, computed once at upload (the position view's range; an
  /// instance moved by setWorld outside it shows clamped colours).
  [[nodiscard]] const scene::Bounds& bounds() const { return bounds_; }
  /// The context it lives on.
  [[nodiscard]] const core::Context& context() const { return context_; }

  /// Instances over all techniques, in order.
  [[nodiscard]] std::span<const GpuInstance> instances() const { return instances_; }
  /// Number of instances.
  [[nodiscard]] std::size_t instanceCount() const { return instances_.size(); }
  /// The index of the first instance with this id; throws fw::Error listing none if it is unknown.
  [[nodiscard]] std::size_t instanceIndex(std::string_view id) const;
  /// Moves instance `index` (also updates its mirrored flag); the next recorded frame draws it
  /// there. Nothing is uploaded: renderers read the world matrix when they record.
  void setWorld(std::size_t index, const glm::mat4& world);

  /// Model `index` (scene order).
  [[nodiscard]] const gpu::Model& model(std::size_t index) const { return models_.at(index); }
  /// The layout of every material set (set number chosen by the renderer).
  [[nodiscard]] const gpu::DescriptorSetLayout& materialLayout() const { return materialLayout_; }
  /// Material set `index`: textures in scene order, then the white fallback.
  [[nodiscard]] const gpu::DescriptorSet& material(std::size_t index) const { return materialSets_.at(index); }

  /// A pipeline description for drawing this scene's instances (draw()): `vertexShader` and
  /// `fragmentShader`, the models' vertex layout, set 0 `frameLayout`, set 1 the material layout,
  /// InstancePush constants, front face `front` (clockwise for the mirrored pipeline), `subpass`.
  [[nodiscard]] gpu::PipelineDesc pipelineDesc(const char* vertexShader, const char* fragmentShader,
                                               const gpu::DescriptorSetLayout& frameLayout, VkFrontFace front,
                                               std::uint32_t subpass = 0) const;

  /// Records every instance inside the current render pass: its material set at set
  /// `materialSet`, an InstancePush (with `view`), its model. `pipeline` draws the instances,
  /// `mirroredPipeline` (the same layout, clockwise front faces) the mirrored ones; the caller has
  /// bound the pipeline's other sets.
  void draw(VkCommandBuffer cmd, const gpu::Pipeline& pipeline, const gpu::Pipeline& mirroredPipeline,
            std::uint32_t materialSet, std::uint32_t view) const;

 private:
  const core::Context& context_;
  const scene::Scene& scene_;
  scene::Bounds bounds_;
  std::vector<gpu::Model> models_;
  std::vector<gpu::Texture> textures_;  // scene textures, then the white fallback last
  gpu::DescriptorSetLayout materialLayout_;
  std::vector<gpu::DescriptorSet> materialSets_;  // one per texture
  std::vector<GpuInstance> instances_;
  std::vector<std::string_view> instanceIds_;  // views into scene_, parallel to instances_
};

}  // namespace fw::render
