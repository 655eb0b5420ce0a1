// fw::gpu::Model: a mesh on the GPU — one device-local vertex buffer laid out by a VertexDescriptor
// and one 32-bit index buffer, uploaded once at construction.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

#include "fw/base/mesh_data.hpp"
#include "fw/core/buffer.hpp"
#include "fw/core/context.hpp"
#include "fw/gpu/vertex_descriptor.hpp"

namespace fw::gpu {

class Model {
 public:
  /// Uploads `mesh` interleaved by `vertex`; throws fw::Error for an empty mesh, a missing component
  /// or an index out of range.
  Model(const core::Context& context, const MeshData& mesh, const VertexDescriptor& vertex);

  /// Binds the buffers and records one indexed draw (instanceCount instances).
  void draw(VkCommandBuffer cmd, std::uint32_t instanceCount = 1) const;

  [[nodiscard]] std::uint32_t indexCount() const { return indexCount_; }        ///< indices (3 per triangle)
  [[nodiscard]] std::uint32_t vertexCount() const { return vertexCount_; }      ///< vertices
  [[nodiscard]] const core::Buffer& vertexBuffer() const { return vertices_; }  ///< interleaved vertices
  [[nodiscard]] const core::Buffer& indexBuffer() const { return indices_; }    ///< uint32 indices

 private:
  core::Buffer vertices_;
  core::Buffer indices_;
  std::uint32_t indexCount_ = 0;
  std::uint32_t vertexCount_ = 0;
};

}  // namespace fw::gpu
