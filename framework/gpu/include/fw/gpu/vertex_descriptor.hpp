// fw::gpu::VertexDescriptor: which vertex components a mesh carries and how they are laid out in one
// interleaved vertex buffer (binding 0), so nobody computes offsets and strides by hand.
//
// Layout (documented contract, the tests recompute it independently):
//   components are packed in the fixed order position (vec3, 12 bytes), normal (vec3, 12 bytes),
//   uv (vec2, 8 bytes), skipping absent ones; offset = sum of the sizes of the present components
//   before it; stride = sum of all present sizes. Formats: R32G32B32_SFLOAT, R32G32B32_SFLOAT, R32G32_SFLOAT.
//   Shader locations are fixed per component whatever else is present: position = 0, normal = 1, uv = 2
//   (so one shader interface works with every descriptor that provides what it reads).
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "fw/base/mesh_data.hpp"

namespace fw::gpu {

/// One vertex attribute the mesh may provide.
enum class VertexComponent : std::uint32_t { Position = 0, Normal = 1, Uv = 2 };

class VertexDescriptor {
 public:
  /// No vertex input at all (full-screen passes that generate their vertices in the shader).
  VertexDescriptor() = default;
  /// The listed components (order and duplicates do not matter; the layout order is fixed, see above).
  VertexDescriptor(std::initializer_list<VertexComponent> components);

  /// Position + normal + uv: what the forward and G-buffer shaders read.
  [[nodiscard]] static VertexDescriptor positionNormalUv() {
    return {VertexComponent::Position, VertexComponent::Normal, VertexComponent::Uv};
  }

  [[nodiscard]] bool has(VertexComponent component) const;              ///< is it present?
  [[nodiscard]] std::uint32_t offset(VertexComponent component) const;  ///< byte offset; throws if absent
  [[nodiscard]] std::uint32_t stride() const { return stride_; }        ///< bytes per vertex (0 if empty)
  [[nodiscard]] bool empty() const { return stride_ == 0; }             ///< no components at all
  /// Byte size of one component (12, 12, 8).
  [[nodiscard]] static std::uint32_t componentSize(VertexComponent component);
  /// Shader location of one component (0, 1, 2).
  [[nodiscard]] static std::uint32_t location(VertexComponent component) {
    return static_cast<std::uint32_t>(component);
  }

  /// Binding 0, per-vertex rate, this stride.
  [[nodiscard]] VkVertexInputBindingDescription binding() const;
  /// One attribute per present component, in layout order.
  [[nodiscard]] std::vector<VkVertexInputAttributeDescription> attributes() const;

  /// The mesh's vertices interleaved into this layout (stride() bytes each). Throws fw::Error when the
  /// mesh lacks a component this descriptor needs (normals/uvs must have one entry per position).
  [[nodiscard]] std::vector<std::byte> interleave(const MeshData& mesh) const;

 private:
  bool present_[3] = {false, false, false};
  std::uint32_t offsets_[3] = {0, 0, 0};
  std::uint32_t stride_ = 0;
};

}  // namespace fw::gpu
