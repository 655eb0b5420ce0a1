// The panel's drawing stages (debug_panel.cpp: the controls; panel_tables.cpp: the tables) and the
// small helpers they share. Inside an ImGui frame only.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fw/ui/debug_panel.hpp"

namespace fw::ui::detail {

/// The controls drawn by one draw(), by label.
using Rects = std::vector<std::pair<std::string, ControlRect>>;

/// A label showing its shortcut key: "Pause [P]" (the key a printable GLFW code).
[[nodiscard]] std::string keyed(std::string_view name, int key);
/// Records the last ImGui item's rectangle under `label`.
void remember(Rects& rects, std::string label);

/// The collider table (a switch per row, clipped to the visible rows), its requests and rects.
void drawColliderTable(const PanelData& data, PanelRequests& requests, Rects& rects);
/// The current contacts: pair, the two colliders, begin or stay.
void drawContactTable(const PanelData& data);
/// The last timed frame's passes and their sum.
void drawPassTimes(const PanelData& data);

}  // namespace fw::ui::detail
