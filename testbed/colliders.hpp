// The collider debugger in `testbed render` and `testbed view`: the scene's fw::world::World
// stepped per frame, its contacts written as JSONL (--dump-contacts, docs/formats.md), and the
// wireframes of fw::debug::Debugger drawn over the renderer's frame (--colliders, --depth-mode).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/pass_timer.hpp"
#include "fw/core/render_target.hpp"
#include "fw/core/window_target.hpp"
#include "fw/debug/debugger.hpp"
#include "fw/render/offscreen.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/scene.hpp"
#include "fw/ui/debugger_panel.hpp"
#include "fw/world/world.hpp"
#include "options.hpp"

namespace testbed {

/// --dump-contacts: one JSON object per step (frame, begin / stay / end with instance names and
/// pair ids, the state hash), flushed per line.
class ContactLog {
 public:
  /// Opens `path` for writing (UsageError naming --dump-contacts when it cannot).
  explicit ContactLog(const std::string& path);
  /// Writes the line of the step `world` just took, whose events are `events`.
  void write(const fw::world::World& world, const fw::world::StepResult& events);

 private:
  std::string path_;
  std::ofstream out_;
};

/// `testbed render` with the debugger: one headless frame of `scene` as `frame` says, the world
/// built from the scene and stepped once, its wireframes drawn over the frame when
/// args.colliders, its events written to args.dumpContacts when given. Validation messages
/// throw fw::Error after the frame, as fw::render::renderOffscreen does.
[[nodiscard]] fw::render::RenderedImage renderWithColliders(const fw::scene::Scene& scene, const FrameSettings& frame,
                                                            const DeviceArgs& device, const ColliderArgs& args);
/// The same on an existing context (the report renders many frames on one: NVIDIA's driver refused
/// a new instance after a few dozen in one process). Validation messages counted from the call on.
[[nodiscard]] fw::render::RenderedImage renderWithColliders(const fw::core::Context& context,
                                                            const fw::scene::Scene& scene, const FrameSettings& frame,
                                                            const ColliderArgs& args);

/// What the panel asked `testbed view` for this frame (the viewer owns the mode and the view).
struct ViewRequests {
  std::optional<std::string> mode;            ///< switch to this render mode
  std::optional<fw::render::DebugView> view;  ///< show this view
};

/// `testbed view`'s debugger: the world stepped every frame (unless paused from the panel), the
/// wireframes (toggled by a key, the depth mode cycled by another) and the panel (toggled by a
/// third) over every frame of the window.
class ViewColliders {
 public:
  /// The keys that turn the wireframes on and off, cycle the depth mode, and show or hide the panel.
  static constexpr int kToggleKey = 'C', kDepthModeKey = 'X', kPanelKey = 290;  // 290: GLFW_KEY_F1

  /// The world of `scene` (which must outlive this), the log if args.dumpContacts is set.
  ViewColliders(const fw::scene::Scene& scene, const ColliderArgs& args);

  /// Makes the debugger and the panel for `target` in `window` (after the Context exists:
  /// BaseProject::localInit).
  void init(const fw::core::Context& context, const fw::core::RenderTarget& target, std::uint32_t framesInFlight,
            fw::core::Window* window);
  /// Frees the debugger's and the panel's Vulkan objects (BaseProject::localCleanup).
  void cleanup();
  /// One collision step (none while paused, unless the panel asked for a single step), its line in
  /// the log, the debugger synced, and the panel drawn for the renderer's `mode` and `view`. Returns
  /// the panel's requests for the viewer.
  ViewRequests step(std::string_view mode, fw::render::DebugView view);
  /// The toggle, depth-mode and panel keys of this frame; true when the title should change.
  bool handleInput(const fw::core::InputState& input);
  /// True when the panel is shown (its keys, e.g. M, are then the panel's).
  [[nodiscard]] bool panelShown() const { return panelOn_; }
  /// True when the panel is shown and the cursor is over it (the viewer's drag should wait).
  [[nodiscard]] bool panelWantsMouse() const;
  /// Before the renderer records frame slot `frameIndex`: with the panel shown, reads the pass
  /// times that slot measured last time and times this frame's passes (renderer.setPassTimer).
  void beginFrame(VkCommandBuffer cmd, std::uint32_t frameIndex, fw::render::Renderer& renderer);
  /// Draws the wireframes and the panel over the frame the renderer just recorded into `cmd`.
  void record(VkCommandBuffer cmd, std::uint32_t imageIndex, std::uint32_t frameIndex,
              const fw::render::Renderer& renderer, const fw::scene::Camera& camera,
              const fw::core::RenderTarget& target);
  /// " - colliders <depth mode>" or " - colliders off", and " - panel" when shown, for the title.
  [[nodiscard]] std::string titlePart() const;

 private:
  const fw::scene::Scene& scene_;
  fw::world::World world_;
  fw::world::StepResult last_;
  std::optional<ContactLog> log_;
  std::optional<fw::debug::Debugger> debugger_;
  std::optional<fw::ui::DebuggerPanel> panel_;
  std::vector<std::unique_ptr<fw::core::PassTimer>> timers_;  // one per frame slot (panel shown)
  std::vector<bool> timed_;                                   // the slot's timer holds a frame
  fw::debug::DepthMode mode_;
  bool on_;
  bool panelOn_;
  bool contactLines_ = false;  // --contact-lines: the contacts drawn too
  bool paused_ = false;
  bool stepOnce_ = false;
};

}  // namespace testbed
