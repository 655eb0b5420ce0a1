// ColliderLines: the LINE_LIST pipeline over a storage buffer of LineVertex (vertex pulling:
// shaders/debug/lines.vert) and the per-frame buffers that receive only what changed.
#include "fw/debug/collider_lines.hpp"

#include "fw/base/error.hpp"

#include <algorithm>
#include <cstddef>
#include <span>
#include <string>

namespace fw::debug {

namespace {

/// The three pipelines' depth tests: visible lines (LESS_OR_EQUAL, so a line on a surface shows),
/// every line (no test), hidden lines (GREATER). None writes depth.
enum Depth : std::size_t { kVisible = 0, kAlways = 1, kHidden = 2 };

/// Push constants of shaders/debug/lines.vert (the first two members) and thick_lines.vert (all).
struct LinesPush {
  glm::mat4 clipFromWorld{1.0f};
  glm::vec4 colourScale{1.0f};
  glm::vec2 viewport{1.0f};
  float widthPixels = 1.0f;
  float unused = 0.0f;
};

/// A pipeline of the lines (thin: LINE_LIST; thick: six vertices of two triangles per line). No
/// vertex input: the shaders read the storage buffer by gl_VertexIndex.
gpu::PipelineDesc linesDesc(VkDescriptorSetLayout layout, Depth depth, bool thick) {
  gpu::PipelineDesc desc;
  desc.vertexShader = thick ? "debug/thick_lines.vert" : "debug/lines.vert";
  desc.fragmentShader = "debug/lines.frag";
  desc.setLayouts = {layout};
  desc.pushConstantSize = sizeof(LinesPush);
  desc.pushConstantStages = VK_SHADER_STAGE_VERTEX_BIT;
  desc.topology = thick ? gpu::Topology::Triangles : gpu::Topology::Lines;
  desc.cullMode = VK_CULL_MODE_NONE;
  desc.depthTest = depth != kAlways;
  desc.depthWrite = false;
  desc.depthCompare = depth == kHidden ? VK_COMPARE_OP_GREATER : VK_COMPARE_OP_LESS_OR_EQUAL;
  return desc;
}

}  // namespace

ColliderLines::ColliderLines(const core::Context& context, const gpu::RenderPass& renderPass,
                             std::uint32_t framesInFlight)
    : context_(&context),
      renderPass_(&renderPass),
      layout_(context, {gpu::DescriptorBinding{0, gpu::DescriptorKind::StorageBuffer, VK_SHADER_STAGE_VERTEX_BIT, 0}}),
      frames_(std::max<std::uint32_t>(framesInFlight, 1)) {
  for (const bool thick : {false, true}) {
    for (const Depth depth : {kVisible, kAlways, kHidden}) {
      pipelines_.emplace_back(context, renderPass, linesDesc(layout_.handle(), depth, thick));
    }
  }
}

const core::Buffer* ColliderLines::buffer(std::uint32_t frame) const {
  const Frame& f = frames_.at(frame);
  return f.buffer ? &*f.buffer : nullptr;
}

void ColliderLines::upload(const ColliderShow& show, std::uint32_t frame) {
  if (frame >= frames_.size()) {
    throw fw::Error("ColliderLines::upload: frame " + std::to_string(frame) + " of " + std::to_string(frames_.size()) +
                    " frames in flight");
  }
  for (Frame& f : frames_) f.stale = f.stale.unite(show.changed());
  Frame& f = frames_[frame];
  const std::span<const LineVertex> lines = show.vertices();
  const VkDeviceSize bytes = lines.size_bytes();
  if (bytes > 0 && (!f.buffer || f.buffer->size() < bytes)) {
    // Grow by half again, so that a slowly growing scene does not reallocate every frame.
    const VkDeviceSize capacity = std::max<VkDeviceSize>(bytes + bytes / 2, 64 * sizeof(LineVertex));
    f.buffer.emplace(*context_, capacity, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, core::MemoryKind::HostVisible);
    if (!f.set) f.set = std::make_unique<gpu::DescriptorSet>(*context_, layout_, 1);
    f.set->setBuffer(0, f.buffer->handle());
    f.stale = {0, static_cast<std::uint32_t>(lines.size())};
  }
  // Only what changed and still exists (a shrunk buffer draws fewer vertices).
  const std::uint32_t end = std::min<std::uint32_t>(f.stale.end(), static_cast<std::uint32_t>(lines.size()));
  if (f.buffer && f.stale.first < end) {
    const auto changed = lines.subspan(f.stale.first, end - f.stale.first);
    f.buffer->write(std::as_bytes(changed), VkDeviceSize{f.stale.first} * sizeof(LineVertex));
  }
  f.stale = {};
  f.count = static_cast<std::uint32_t>(lines.size());
  current_ = frame;
}

void ColliderLines::record(VkCommandBuffer cmd, const glm::mat4& viewProj) const {
  switch (mode_) {
    case DepthMode::Tested: draw(cmd, kVisible, viewProj, 1.0f); break;
    case DepthMode::XRay: draw(cmd, kAlways, viewProj, 1.0f); break;
    case DepthMode::HiddenLine:
      draw(cmd, kHidden, viewProj, hiddenScale_);
      draw(cmd, kVisible, viewProj, 1.0f);
      break;
  }
}

void ColliderLines::draw(VkCommandBuffer cmd, std::size_t which, const glm::mat4& viewProj, float scale) const {
  const Frame& f = frames_[current_];
  if (f.count == 0 || !f.buffer) return;
  const bool thick = widthPixels_ > 1.0f;
  const gpu::Pipeline& pipeline = pipelines_[which + (thick ? 3 : 0)];
  pipeline.bind(cmd);
  f.set->bind(cmd, pipeline.layout(), 0, 0);
  const VkExtent2D extent = renderPass_->extent();
  const LinesPush push{viewProj, glm::vec4(scale, scale, scale, 1.0f),
                       glm::vec2(static_cast<float>(extent.width), static_cast<float>(extent.height)), widthPixels_};
  pipeline.push(cmd, &push, sizeof push);
  vkCmdDraw(cmd, thick ? f.count / 2 * 6 : f.count, 1, 0, 0);  // six vertices per thick line
}

}  // namespace fw::debug
