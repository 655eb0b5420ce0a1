// fw::ui::SampleOverlay: the collider debugger and its panel as one piece for a sample with a
// world (examples/colliders_test, examples/complete_example), so that its main.cpp shows what it
// does with them, not the plumbing: made once over the render target, fed from the world each
// frame, recorded as one Overlay pass over the renderer's finished frame. Header only.
//
//   overlay.emplace(context(), target(), framesInFlight(), windowObject());   // localInit
//   world.step(); overlay->debugger().sync(world);                              // onFrame
//   const PanelRequests asked = overlay->update(world, last, extent(), input());
//   renderer->record(cmd, image, frame);                                        // populateCommandBuffer
//   overlay->record(cmd, image, frame, renderer->depth(), camera, extent());
#pragma once

#include <vulkan/vulkan.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fw/base/error.hpp"
#include "fw/core/context.hpp"
#include "fw/core/image.hpp"
#include "fw/core/render_target.hpp"
#include "fw/core/window_target.hpp"
#include "fw/debug/debugger.hpp"
#include "fw/scene/scene.hpp"
#include "fw/ui/debugger_panel.hpp"
#include "fw/world/world.hpp"

namespace fw::ui {

/// A sample's Debugger and DebuggerPanel (hidden at first).
class SampleOverlay {
 public:
  /// The debugger over `target` (which must outlive this) and its panel, reading `window`'s input
  /// (nullptr offscreen: update() then gives the panel the frame's size and keys).
  SampleOverlay(const core::Context& context, const core::RenderTarget& target, std::uint32_t framesInFlight,
                core::Window* window)
      : debugger_(context, target, framesInFlight),
        panel_(context, debugger_, ImGuiLayerOptions{.framesInFlight = framesInFlight, .window = window}),
        offscreen_(window == nullptr) {}
  SampleOverlay(const SampleOverlay&) = delete;
  SampleOverlay& operator=(const SampleOverlay&) = delete;

  /// The debugger (sync, colours, toggles).
  [[nodiscard]] debug::Debugger& debugger() { return debugger_; }
  /// The debugger (its show holds the wireframes' colours).
  [[nodiscard]] const debug::Debugger& debugger() const { return debugger_; }
  /// The program's part of the panel's data (setChoices, paused, frame).
  [[nodiscard]] PanelData& app() { return panel_.app(); }
  /// True while the panel is drawn.
  [[nodiscard]] bool panelShown() const { return shown_; }
  /// Shows or hides the panel (a sample's F1).
  void togglePanel() { shown_ = !shown_; }

  /// While the panel is shown: starts its frame (offscreen: with a frame of `extent`, the fixed
  /// time step and the panel's keys that `input` has down or pressed, so a scripted tap reaches
  /// it), fills its rows from `world` and `last`, applies the debugger's requests and returns them
  /// all. Hidden: asks nothing.
  [[nodiscard]] PanelRequests update(const world::World& world, const world::StepResult& last, VkExtent2D extent,
                                     const core::InputState& input) {
    if (!shown_) return {};
    if (offscreen_) {
      ScriptedInput in{.displaySize = {float(extent.width), float(extent.height)}, .deltaSeconds = 1.0f / 60.0f};
      for (const int key : {keys::kPause, keys::kStep, keys::kDepthMode, keys::kTree, keys::kShallower, keys::kDeeper,
                            keys::kFewerLights, keys::kMoreLights, keys::kMode, keys::kView})
        if (input.keyDown(key) || input.keyPressed(key)) in.keysDown.push_back(key);
      panel_.setInput(in);
    }
    return panel_.update(world, last, debugger_);
  }

  /// Records the Overlay pass over target image `imageIndex`'s finished frame: the lines for
  /// `camera` on a target of `extent` uploaded to frame slot `frameIndex` (its last frame must have
  /// finished: the frame loop's fence), drawn against `depth` (the renderer's), the panel on top.
  void record(VkCommandBuffer cmd, std::uint32_t imageIndex, std::uint32_t frameIndex, const core::Image& depth,
              const scene::Camera& camera, VkExtent2D extent) {
    debugger_.setCamera(camera, extent);
    debugger_.upload(frameIndex);
    debugger_.beginOverlay(cmd, imageIndex, depth);
    debugger_.recordLines(cmd);
    if (shown_) panel_.record(cmd);
    debug::Debugger::endOverlay(cmd);
  }

 private:
  debug::Debugger debugger_;
  DebuggerPanel panel_;  // draws over debugger_'s pass: declared after it, destroyed first
  bool offscreen_ = false;
  bool shown_ = false;
};

/// The program's choices in the panel: `modes` with `mode` selected (the first when absent),
/// `views` with index `view`, the light count `lights`.
inline void setChoices(PanelData& app, std::vector<std::string> modes, std::string_view mode,
                       std::vector<std::string> views, std::size_t view, std::uint32_t lights) {
  const auto current = std::find(modes.begin(), modes.end(), mode);
  app.mode = current == modes.end() ? 0 : static_cast<std::size_t>(current - modes.begin());
  app.modes = std::move(modes);
  app.views = std::move(views);
  app.view = view;
  app.lightCount = lights;
}

/// The id of `world`'s instance `name`, which must have a collider; else fw::Error "`who`: the
/// scene needs an instance "NAME" with a collider (the player)".
[[nodiscard]] inline world::InstanceId requirePlayer(const world::World& world, std::string_view name,
                                                     std::string_view who) {
  const std::optional<world::InstanceId> id = world.find(name);
  if (!id || !world.hasCollider(*id))
    throw Error(std::string(who) + ": the scene needs an instance \"" + std::string(name) +
                "\" with a collider (the player)");
  return *id;
}

/// The scene instance with world id `id` (instances counted over every technique in order, as
/// fw::world::World and fw::render::GpuScene count them); fw::Error past the last.
[[nodiscard]] inline scene::Instance& instanceAt(scene::Scene& scene, world::InstanceId id) {
  const world::InstanceId asked = id;
  for (scene::Technique& t : scene.techniques) {
    if (id < t.instances.size()) return t.instances[id];
    id -= static_cast<world::InstanceId>(t.instances.size());
  }
  throw Error("no scene instance " + std::to_string(asked));
}

}  // namespace fw::ui
