// ColliderLines: the collider debugger's GPU half. It draws a ColliderShow's line buffer with one
// LINE_LIST pipeline and one draw call, from one host-visible buffer per frame in flight that grows
// as needed and receives only what changed (docs/debugger.md, "Drawing").
#pragma once

#include "fw/core/buffer.hpp"
#include "fw/core/context.hpp"
#include "fw/debug/collider_show.hpp"
#include "fw/debug/line_vertex.hpp"
#include "fw/gpu/descriptor.hpp"
#include "fw/gpu/pipeline.hpp"
#include "fw/gpu/render_pass.hpp"

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace fw::debug {

/// How lines meet the frame's depth.
enum class DepthMode : std::uint8_t {
  Tested,      ///< only where a line is in front of (or on) the frame's surfaces: one draw
  XRay,        ///< everywhere, on top of everything: one draw
  HiddenLine,  ///< visible lines in full colour, hidden ones dimmed (hiddenScale): two draws
};

/// Draws the lines of a ColliderShow inside a render pass (the Overlay preset: over a finished
/// frame, depth-tested against its depth without writing it).
class ColliderLines {
 public:
  /// The pipelines for `renderPass`'s subpass 0 (which must outlive this: record() reads its
  /// extent) and `framesInFlight` (>= 1) empty buffers.
  ColliderLines(const core::Context& context, const gpu::RenderPass& renderPass, std::uint32_t framesInFlight);

  /// Brings frame `frame`'s buffer up to `show`'s current lines: grows it (a new buffer, filled
  /// whole) when they no longer fit, else copies only what changed since that buffer was last
  /// written. Call once after every show.update() (each update's changed() is remembered for the
  /// other frames), when frame `frame`'s previous draw has finished; record() then draws this frame.
  void upload(const ColliderShow& show, std::uint32_t frame);
  /// Records the draw of the last uploaded frame's lines (one vkCmdDraw; nothing when there are none)
  /// inside a begun render pass: binds the pipeline and the frame's buffer, pushes `viewProj`.
  void record(VkCommandBuffer cmd, const glm::mat4& viewProj) const;

  /// How the next record() meets the depth (Tested at first).
  void setDepthMode(DepthMode mode) { mode_ = mode; }
  /// The colour factor of hidden lines in DepthMode::HiddenLine (0.35 at first; alpha stays 1).
  void setHiddenScale(float scale) { hiddenScale_ = scale; }
  /// Line width in pixels: 1 (at first) draws 1-pixel LINE_LIST lines; more draws each line as a
  /// screen-space quad that wide (thick_lines.vert), as wide lines are optional in Vulkan.
  void setLineWidth(float pixels) { widthPixels_ = pixels; }
  /// The current depth mode.
  [[nodiscard]] DepthMode depthMode() const { return mode_; }

  /// Frames in flight.
  [[nodiscard]] std::uint32_t frameCount() const { return static_cast<std::uint32_t>(frames_.size()); }
  /// Frame `frame`'s buffer (null before its first upload with lines); for tests and tools.
  [[nodiscard]] const core::Buffer* buffer(std::uint32_t frame) const;
  /// Vertices frame `frame` holds (drawn by record() after its upload).
  [[nodiscard]] std::uint32_t vertexCount(std::uint32_t frame) const { return frames_.at(frame).count; }

 private:
  struct Frame {
    std::optional<core::Buffer> buffer;       // host-visible storage buffer, capacity >= count
    std::unique_ptr<gpu::DescriptorSet> set;  // binding 0 -> buffer
    std::uint32_t count = 0;                  // vertices uploaded
    LineRange stale;                          // vertices changed since this buffer was written
  };

  const core::Context* context_;
  const gpu::RenderPass* renderPass_;
  gpu::DescriptorSetLayout layout_;
  std::vector<gpu::Pipeline> pipelines_;  // thin then thick, each LESS_OR_EQUAL, always, GREATER
  std::vector<Frame> frames_;
  std::uint32_t current_ = 0;  // the frame record() draws
  DepthMode mode_ = DepthMode::Tested;
  float hiddenScale_ = 0.35f;
  float widthPixels_ = 1.0f;

  /// One draw of the current frame's lines with pipeline `which`, colours scaled by `scale`.
  void draw(VkCommandBuffer cmd, std::size_t which, const glm::mat4& viewProj, float scale) const;
};

}  // namespace fw::debug
