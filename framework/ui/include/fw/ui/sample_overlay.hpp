// fw::ui sample overlay: the few calls every sample with a world makes around its fw::debug::Debugger
// and fw::ui::DebuggerPanel each frame (examples/colliders_test, examples/complete_example), so
// that its main.cpp shows what it does with them, not the plumbing. Header only.
#pragma once

#include <vulkan/vulkan.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fw/core/image.hpp"
#include "fw/core/window_target.hpp"
#include "fw/debug/debugger.hpp"
#include "fw/scene/scene.hpp"
#include "fw/ui/debugger_panel.hpp"

namespace fw::ui {

/// Records the Overlay pass over target image `imageIndex`'s finished frame: `debugger`'s lines for
/// `camera` on a target of `extent` uploaded to frame slot `frameIndex` (its last frame must have
/// finished: the frame loop's fence), drawn against `depth` (the renderer's), then `panel` on top
/// unless it is null.
inline void recordOverlay(VkCommandBuffer cmd, std::uint32_t imageIndex, std::uint32_t frameIndex,
                          debug::Debugger& debugger, DebuggerPanel* panel, const core::Image& depth,
                          const scene::Camera& camera, VkExtent2D extent) {
  debugger.setCamera(camera, extent);
  debugger.upload(frameIndex);
  debugger.beginOverlay(cmd, imageIndex, depth);
  debugger.recordLines(cmd);
  if (panel != nullptr) panel->record(cmd);
  debug::Debugger::endOverlay(cmd);
}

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

/// Offscreen (no window), the panel's input for one frame: a frame of `extent`, `seconds` long, no
/// cursor, and the panel's keys (fw::ui::keys) held where `input` (the sample's, e.g. an input
/// script's) has them down or pressed this frame, so that a scripted tap reaches the panel.
inline void feedOffscreen(DebuggerPanel& panel, VkExtent2D extent, double seconds, const core::InputState& input) {
  ScriptedInput in{.displaySize = {float(extent.width), float(extent.height)}, .deltaSeconds = float(seconds)};
  for (const int key : {keys::kPause, keys::kStep, keys::kDepthMode, keys::kTree, keys::kShallower, keys::kDeeper,
                        keys::kFewerLights, keys::kMoreLights, keys::kMode, keys::kView})
    if (input.keyDown(key) || input.keyPressed(key)) in.keysDown.push_back(key);
  panel.setInput(in);
}

}  // namespace fw::ui
