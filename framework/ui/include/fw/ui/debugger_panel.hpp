// fw::ui::DebuggerPanel: the collider debugger's panel wired to a fw::debug::Debugger, for every
// program that shows a world (testbed view and render --panel, the samples). It owns an ImGuiLayer
// over the Debugger's Overlay pass and a DebugPanel; each frame it fills the panel from the world,
// its last step and the debugger, applies what the user changed on the debugger's side (depth
// mode, BVH boxes and depths, per-collider wireframes) and hands the rest (pause, step, mode,
// view, light count) back to the program, which owns those.
//
//   DebuggerPanel panel(context, debugger, {.framesInFlight = n, .window = window});
//   per frame, after world.step() and debugger.sync(world):
//     panel.app().lightCount = ...;                       // the program's part of PanelData
//     const PanelRequests asked = panel.update(world, lastStep, debugger);
//     ... apply asked.paused / step / mode / view / lightCount ...
//   recording, after the renderer:
//     debugger.beginOverlay(cmd, image, renderer.depth());
//     debugger.recordLines(cmd);
//     panel.record(cmd);
//     fw::debug::Debugger::endOverlay(cmd);
#pragma once

#include <vulkan/vulkan.h>

#include "fw/core/context.hpp"
#include "fw/debug/debugger.hpp"
#include "fw/ui/debug_panel.hpp"
#include "fw/ui/imgui_layer.hpp"
#include "fw/world/world.hpp"

namespace fw::ui {

class DebuggerPanel {
 public:
  /// The layer over `debugger`'s Overlay pass (offscreen when options.window is null: then give
  /// the frame's size with setInput()).
  DebuggerPanel(const core::Context& context, const debug::Debugger& debugger, const ImGuiLayerOptions& options);

  /// The program's part of the panel's data (modes, views, light count, pass times, paused); the
  /// rows, the contacts and the debugger's state are filled by update().
  [[nodiscard]] PanelData& app() { return data_; }
  /// Offscreen: the next frame's input (ImGuiLayer::setInput).
  void setInput(const ScriptedInput& input) { layer_.setInput(input); }
  /// Starts the panel's frame and draws it: the rows from `world` and `last` (fillWorldRows), the
  /// depth mode and tree from `debugger`; applies the user's depth-mode, tree and wireframe
  /// requests to `debugger` and returns every request (the program applies the others).
  [[nodiscard]] PanelRequests update(const world::World& world, const world::StepResult& last,
                                     debug::Debugger& debugger);
  /// Records the panel inside the begun Overlay pass (after the wireframes, so it covers them).
  void record(VkCommandBuffer cmd) { layer_.render(cmd); }

  /// The layer (wantsMouse(): the cursor is over the panel, so the program's own drag should wait).
  [[nodiscard]] const ImGuiLayer& layer() const { return layer_; }
  /// The panel (controlRect() for scripted clicks).
  [[nodiscard]] const DebugPanel& panel() const { return panel_; }

 private:
  ImGuiLayer layer_;
  DebugPanel panel_;
  PanelData data_;
  bool treeMovers_ = false;  // the tree drawn is the movers' (else the statics' and triggers')
};

}  // namespace fw::ui
