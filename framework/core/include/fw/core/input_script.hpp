// fw::core::InputScript: key presses, mouse moves, buttons and scroll per frame, read from a JSON
// lines file (`--input FILE`, docs/formats.md "Input script") and replayed into an InputState in
// place of the window's, so that a run is the same every time:
//
//   {"frame": 0, "key": "W", "action": "press"}     W goes down at frame 0 and stays down
//   {"frame": 30, "key": "W", "action": "release"}
//   {"frame": 12, "key": "2", "action": "tap"}      pressed during frame 12 only (a view switch)
//   {"frame": 40, "mouse": [320, 180]}              the cursor, in window coordinates
//   {"frame": 40, "button": "left", "action": "press"}
//   {"frame": 41, "scroll": -1}
//
// Frames count from 0: frame N is the N-th call of BaseProject::onFrame (frameCount() == N there).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec2.hpp>

#include "fw/core/window_target.hpp"

namespace fw::core {

/// One scripted event.
struct InputEvent {
  /// What the event changes.
  enum class Kind : std::uint8_t { Key, Button, Mouse, Scroll };
  /// What happens to a key or button.
  enum class Action : std::uint8_t { Press, Release, Tap };
  std::uint64_t frame = 0;        ///< the frame that sees it
  Kind kind = Kind::Key;          ///< key, mouse button, cursor position or scroll
  Action action = Action::Press;  ///< keys: press, release or tap (press + release); buttons: press, release
  int code = 0;                   ///< keys and buttons: the GLFW code (GLFW_KEY_*, GLFW_MOUSE_BUTTON_*)
  glm::dvec2 cursor{0.0};         ///< Mouse: the cursor position (window coordinates, origin top-left)
  double scroll = 0.0;            ///< Scroll: notches (positive: away from the user)
  std::size_t line = 0;           ///< the line of the file it came from (1-based)
};

class InputScript {
 public:
  /// An empty script: every frame idle.
  InputScript() = default;
  /// Reads `file`; throws fw::Error "FILE:LINE: /field: expected ..., got ..." for every problem
  /// found (one line per problem), or naming the file when it cannot be read.
  [[nodiscard]] static InputScript load(const std::filesystem::path& file);
  /// The same from text in memory; `label` names it in messages (a file name).
  [[nodiscard]] static InputScript parse(std::string_view text, const std::string& label);

  /// Starts input frame `frame` in `state` (presses and scroll cleared, the cursor's previous
  /// position kept for cursorDelta()), then applies that frame's events in file order.
  void apply(std::uint64_t frame, InputState& state) const;
  /// Every event, sorted by frame (file order within a frame).
  [[nodiscard]] const std::vector<InputEvent>& events() const { return events_; }
  /// The largest frame of any event (0 for an empty script).
  [[nodiscard]] std::uint64_t lastFrame() const { return events_.empty() ? 0 : events_.back().frame; }

 private:
  std::vector<InputEvent> events_;
};

/// The GLFW key code of a script key name: "A".."Z", "0".."9", "F1".."F12", "SPACE", "ESCAPE",
/// "ENTER", "TAB", "BACKSPACE", "LEFT", "RIGHT", "UP", "DOWN", "MINUS", "EQUAL", "LEFT_SHIFT",
/// "PAGE_UP", "PAGE_DOWN", ... (GLFW_KEY_<NAME>); nullopt if unknown.
[[nodiscard]] std::optional<int> keyCode(std::string_view name);
/// Every key name keyCode() accepts, for messages.
[[nodiscard]] std::string keyNames();

}  // namespace fw::core
