#include "fw/gpu/model.hpp"

#include <string>

namespace fw::gpu {

namespace {
const MeshData& validated(const MeshData& mesh) {
  if (mesh.positions.empty() || mesh.indices.empty()) {
    throw Error("fw::gpu::Model: the mesh is empty (" + std::to_string(mesh.positions.size()) + " vertices, " +
                std::to_string(mesh.indices.size()) + " indices)");
  }
  for (std::uint32_t index : mesh.indices) {
    if (index >= mesh.positions.size()) {
      throw Error("fw::gpu::Model: index " + std::to_string(index) + " is out of range for " +
                  std::to_string(mesh.positions.size()) + " vertices");
    }
  }
  return mesh;
}
}  // namespace

Model::Model(const core::Context& context, const MeshData& mesh, const VertexDescriptor& vertex)
    : vertices_(core::Buffer::withData(context, vertex.interleave(validated(mesh)), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                       core::MemoryKind::DeviceLocal)),
      indices_(core::Buffer::withData(context, std::as_bytes(std::span(mesh.indices)), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                      core::MemoryKind::DeviceLocal)),
      indexCount_(static_cast<std::uint32_t>(mesh.indices.size())),
      vertexCount_(static_cast<std::uint32_t>(mesh.positions.size())) {}

void Model::draw(VkCommandBuffer cmd, std::uint32_t instanceCount) const {
  const VkBuffer buffer = vertices_.handle();
  const VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &buffer, &offset);
  vkCmdBindIndexBuffer(cmd, indices_.handle(), 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, indexCount_, instanceCount, 0, 0, 0);
}

}  // namespace fw::gpu
