// fw::ui::DebugPanel: the collider debugger's control side, a Dear ImGui window over plain data
// (docs/debugger.md, "Panel"). The wireframes themselves are fw::debug's ColliderShow and
// ColliderLines; the panel only shows what the caller filled in (PanelData) and returns what the
// user asked for this frame (PanelRequests). It applies nothing itself: the caller pauses, steps,
// switches modes and toggles wireframes. Each control with a shortcut key shows it in its label
// ("Pause [P]"); a key press asks for the same as a click on its control.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fw/collision/aabb.hpp"
#include "fw/collision/collider.hpp"
#include "fw/core/pass_timer.hpp"
#include "fw/debug/collider_lines.hpp"
#include "fw/debug/tree_lines.hpp"
#include "fw/scene/scene.hpp"

namespace fw::ui {

/// One collider of the table.
struct ColliderRow {
  std::uint32_t id = 0;                                     ///< the collider's id (the world's instance id)
  std::string name;                                         ///< its instance's name
  collision::ShapeType type = collision::ShapeType::Point;  ///< its shape
  scene::InstanceRole role = scene::InstanceRole::Static;   ///< static, mover or trigger
  collision::Aabb bounds;                                   ///< its world bounds
  std::uint32_t contacts = 0;                               ///< contacts it is in now
  std::uint32_t rgba8 = 0xFFFFFFFFu;                        ///< its wireframe colour (red in the lowest byte)
  bool wireframe = true;                                    ///< its wireframe is drawn
};

/// One current contact.
struct ContactRow {
  std::uint64_t pair = 0;  ///< the contact's stable id
  std::uint32_t a = 0;     ///< the smaller collider id
  std::uint32_t b = 0;     ///< the larger collider id
  bool began = false;      ///< new this step (begin), else there before (stay)
  bool trigger = false;    ///< one of them is a trigger
};

/// Everything the panel shows, filled by the caller each frame.
struct PanelData {
  std::vector<ColliderRow> colliders;                     ///< the collider table, in order
  std::vector<ContactRow> contacts;                       ///< the current contacts, in order
  std::vector<std::string> modes;                         ///< render mode names to choose from
  std::size_t mode = 0;                                   ///< the current one (index into modes)
  std::vector<std::string> views;                         ///< view names to choose from
  std::size_t view = 0;                                   ///< the current one (index into views)
  std::uint32_t lightCount = 1;                           ///< lights in the scene now
  std::vector<core::PassTime> passTimes;                  ///< the last timed frame's passes (core::PassTimer::read)
  debug::DepthMode depthMode = debug::DepthMode::Tested;  ///< how the wireframes meet the frame's depth
  bool treeShown = false;                                 ///< the BVH node boxes are drawn
  debug::DepthRange treeDepths{0, 0};                     ///< the BVH depths drawn
  int treeDeepest = 0;                                    ///< the deepest depth of the tree (the range's limit)
  bool paused = false;                                    ///< the step is paused
  std::uint64_t frame = 0;                                ///< steps taken so far
  std::vector<std::string> messages;                      ///< problems to show first (scene-check's), in warning colour
};

/// A wireframe switched on or off in the table.
struct WireframeRequest {
  std::uint32_t id = 0;  ///< the collider's id
  bool shown = true;     ///< draw it from now on
  friend bool operator==(const WireframeRequest&, const WireframeRequest&) = default;
};

/// What the user changed this frame; empty members were left alone.
struct PanelRequests {
  std::optional<bool> paused;                   ///< pause (true) or run (false)
  bool step = false;                            ///< take one step (while paused)
  std::optional<debug::DepthMode> depthMode;    ///< a new depth mode
  std::optional<bool> treeShown;                ///< show or hide the BVH boxes
  std::optional<debug::DepthRange> treeDepths;  ///< a new BVH depth range
  std::vector<WireframeRequest> wireframes;     ///< per-collider switches, in the order made
  std::optional<std::uint32_t> lightCount;      ///< a new light count, 1 .. kMaxLights
  std::optional<std::size_t> mode;              ///< a new render mode (index into PanelData::modes)
  std::optional<std::size_t> view;              ///< a new view (index into PanelData::views)

  /// True when nothing was asked for.
  [[nodiscard]] bool empty() const;
};

/// The shortcut keys, GLFW key codes (printable ones: the code is the character).
namespace keys {
inline constexpr int kPause = 'P';        ///< pause / run
inline constexpr int kStep = 'N';         ///< one step
inline constexpr int kDepthMode = 'X';    ///< next depth mode (X, as in testbed view: D walks in the samples)
inline constexpr int kTree = 'B';         ///< BVH boxes on / off
inline constexpr int kShallower = '[';    ///< deepest BVH depth drawn one less
inline constexpr int kDeeper = ']';       ///< deepest BVH depth drawn one more
inline constexpr int kFewerLights = 'K';  ///< half the lights
inline constexpr int kMoreLights = 'L';   ///< twice the lights
inline constexpr int kMode = 'M';         ///< next render mode
inline constexpr int kView = 'V';         ///< next view
}  // namespace keys

/// The most lights the panel asks for.
inline constexpr std::uint32_t kMaxLights = 65536;

/// A control's rectangle on screen, in pixels (ImGui's item rectangle).
struct ControlRect {
  glm::vec2 min{0.0f};  ///< top left
  glm::vec2 max{0.0f};  ///< bottom right
  /// The middle (where a scripted click goes).
  [[nodiscard]] glm::vec2 centre() const { return (min + max) * 0.5f; }
};

class DebugPanel {
 public:
  /// The ImGui window's name (ImGui::FindWindowByName finds it).
  static constexpr const char* kWindowName = "Collider debugger";

  /// Draws the panel inside the current ImGui frame (between ImGuiLayer::newFrame and render) and
  /// returns what the user changed: clicks on its controls and its shortcut keys (ignored while an
  /// ImGui text field has the keyboard).
  [[nodiscard]] PanelRequests draw(const PanelData& data);

  /// Where the control labelled `label` was drawn in the last draw() ("Pause [P]"; a table row's
  /// switch is "wireframe <id>", an open selector's entry "Mode <name>"); nullopt if it was not
  /// drawn (scrolled away, a closed selector, or no such label).
  [[nodiscard]] std::optional<ControlRect> controlRect(std::string_view label) const;

 private:
  std::vector<std::pair<std::string, ControlRect>> rects_;  // the last draw()'s controls
};

}  // namespace fw::ui
