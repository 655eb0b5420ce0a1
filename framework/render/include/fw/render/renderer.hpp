// fw::render::Renderer: what every render mode offers (docs/render-modes.md), and the one
// factory that picks a mode by name. A renderer draws a borrowed GpuScene into a borrowed
// core::RenderTarget; per frame:
//
//   renderer->update(frame.frameIndex, camera);                          // uniforms of this slot
//   renderer->record(frame.cmd, frame.imageIndex, frame.frameIndex);     // the whole frame
//
// After record(), the target image holds the finished frame (in target.finalLayout()) and depth()
// holds its depth (DEPTH_STENCIL_ATTACHMENT_OPTIMAL), so a second pass (gpu::RenderPassPreset::
// Overlay: the collider wireframes) can draw over it, depth-tested against the scene.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/image.hpp"
#include "fw/core/pass_timer.hpp"
#include "fw/core/render_target.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/scene/scene.hpp"

namespace fw::render {

/// Held through std::unique_ptr (makeRenderer); a renderer borrows its scene and target.
class Renderer {
 public:
  virtual ~Renderer() = default;

  /// (Re)creates what depends on the target's images (framebuffers, depth, G-buffer) if they
  /// changed; record() does it too, but a BaseProject calls it after a resize.
  virtual void prepareTarget() = 0;
  /// Writes frame slot `frameIndex`'s per-frame data: `camera` (aspect from the target's extent),
  /// ambient and lights of the scene.
  virtual void update(std::uint32_t frameIndex, const scene::Camera& camera) = 0;
  /// Records the whole frame into `cmd` for target image `imageIndex` with frame slot
  /// `frameIndex`'s data and the GpuScene's current instance transforms.
  virtual void record(VkCommandBuffer cmd, std::uint32_t imageIndex, std::uint32_t frameIndex) = 0;
  /// Selects what later record() calls write (the lit frame or a debug view).
  virtual void setView(DebugView view) = 0;
  /// The current view.
  [[nodiscard]] virtual DebugView view() const = 0;
  /// Replaces the lights that later update() calls write (moving lights: every frame, no pipeline is
  /// rebuilt). The deferred modes take any count; forward at most the scene's count it was built for
  /// (more: fw::Error; make a new renderer over a scene with that many).
  virtual void setLights(const scene::Lights& lights) = 0;
  /// The mode's name (docs/render-modes.md): "forward", "deferred", ...
  [[nodiscard]] virtual std::string_view mode() const = 0;
  /// The depth of the last recorded frame, D32 in DEPTH_STENCIL_ATTACHMENT_OPTIMAL (valid after
  /// prepareTarget() until the target's generation changes).
  [[nodiscard]] virtual const core::Image& depth() const = 0;

  /// Makes later record() calls mark the end of each of their passes on `timer` (e.g. "gbuffer",
  /// "lighting"; the caller calls timer->begin() before record()); nullptr stops it. The timer
  /// must outlive its use.
  void setPassTimer(core::PassTimer* timer) { timer_ = timer; }

 protected:
  /// For record(): ends pass `pass` on the timer, if one is set.
  void markPass(VkCommandBuffer cmd, std::string_view pass) const {
    if (timer_ != nullptr) timer_->mark(cmd, pass);
  }

 private:
  core::PassTimer* timer_ = nullptr;
};

/// Every mode name of docs/render-modes.md, in its order ("forward" first): fw::scene::renderModeNames().
[[nodiscard]] const std::vector<std::string>& renderModeNames();
/// The modes built so far (a subset of renderModeNames()).
[[nodiscard]] const std::vector<std::string>& builtRenderModes();

/// What makeRenderer needs besides the mode.
struct RendererOptions {
  std::uint32_t framesInFlight = 2;       ///< per-frame resource copies (FrameLoop's count)
  DebugView view = DebugView::Composite;  ///< the first view
  /// deferred-clustered's light-list entries; 0: ClusteredLighting's size for the image (a small
  /// one makes clusters fall back to every light, which the tests exercise)
  std::uint32_t clusterListCapacity = 0;
};

/// The renderer of `mode` (a docs/render-modes.md name, e.g. scene.render.mode) over `scene` into `target`
/// (both must outlive it). Throws fw::Error for an unknown name (listing them) and for a mode that
/// is not built yet ("render mode 'X' is not built yet; available: forward").
[[nodiscard]] std::unique_ptr<Renderer> makeRenderer(std::string_view mode, const core::Context& context,
                                                     const GpuScene& scene, core::RenderTarget& target,
                                                     const RendererOptions& options = {});

}  // namespace fw::render
