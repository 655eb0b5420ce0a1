#include "fw/gpu/vertex_descriptor.hpp"

#include <cstring>
#include <string>

#include "fw/base/error.hpp"

namespace fw::gpu {

namespace {
constexpr VertexComponent kOrder[3] = {VertexComponent::Position, VertexComponent::Normal, VertexComponent::Uv};
constexpr const char* kNames[3] = {"position", "normal", "uv"};
std::size_t idx(VertexComponent c) { return static_cast<std::size_t>(c); }
}  // namespace

VertexDescriptor::VertexDescriptor(std::initializer_list<VertexComponent> components) {
  for (VertexComponent c : components) present_[idx(c)] = true;
  for (VertexComponent c : kOrder) {
    if (!present_[idx(c)]) continue;
    offsets_[idx(c)] = stride_;
    stride_ += componentSize(c);
  }
}

std::uint32_t VertexDescriptor::componentSize(VertexComponent component) {
  return component == VertexComponent::Uv ? 8u : 12u;
}

bool VertexDescriptor::has(VertexComponent component) const { return present_[idx(component)]; }

std::uint32_t VertexDescriptor::offset(VertexComponent component) const {
  if (!has(component)) throw Error(std::string("VertexDescriptor: no ") + kNames[idx(component)] + " component");
  return offsets_[idx(component)];
}

VkVertexInputBindingDescription VertexDescriptor::binding() const {
  return VkVertexInputBindingDescription{0, stride_, VK_VERTEX_INPUT_RATE_VERTEX};
}

std::vector<VkVertexInputAttributeDescription> VertexDescriptor::attributes() const {
  std::vector<VkVertexInputAttributeDescription> out;
  for (VertexComponent c : kOrder) {
    if (!has(c)) continue;
    const VkFormat format = c == VertexComponent::Uv ? VK_FORMAT_R32G32_SFLOAT : VK_FORMAT_R32G32B32_SFLOAT;
    out.push_back({location(c), 0, format, offsets_[idx(c)]});
  }
  return out;
}

std::vector<std::byte> VertexDescriptor::interleave(const MeshData& mesh) const {
  const std::size_t n = mesh.positions.size();
  if (has(VertexComponent::Normal) && mesh.normals.size() != n) {
    throw Error("VertexDescriptor::interleave: the descriptor needs normals but the mesh has " +
                std::to_string(mesh.normals.size()) + " for " + std::to_string(n) + " positions");
  }
  if (has(VertexComponent::Uv) && mesh.uvs.size() != n) {
    throw Error("VertexDescriptor::interleave: the descriptor needs uvs but the mesh has " +
                std::to_string(mesh.uvs.size()) + " for " + std::to_string(n) + " positions");
  }
  std::vector<std::byte> out(n * stride_);
  for (std::size_t i = 0; i < n; ++i) {
    std::byte* vertex = out.data() + i * stride_;
    if (has(VertexComponent::Position)) std::memcpy(vertex + offsets_[0], &mesh.positions[i], 12);
    if (has(VertexComponent::Normal)) std::memcpy(vertex + offsets_[1], &mesh.normals[i], 12);
    if (has(VertexComponent::Uv)) std::memcpy(vertex + offsets_[2], &mesh.uvs[i], 8);
  }
  return out;
}

}  // namespace fw::gpu
