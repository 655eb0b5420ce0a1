// fw::core::InputScript: the JSON lines reader (fw::json's error dialect, the line number in the
// label) and the per-frame replay into an InputState.
#include "fw/core/input_script.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <utility>

#include "fw/base/error.hpp"
#include "fw/base/json_reader.hpp"

namespace fw::core {

namespace {

using fw::json::Json;

/// GLFW's named keys, spelt as GLFW_KEY_<NAME> is (letters, digits and F1-F12 are computed).
constexpr std::array<std::pair<std::string_view, int>, 22> kNamedKeys{{
    {"SPACE", GLFW_KEY_SPACE},
    {"ESCAPE", GLFW_KEY_ESCAPE},
    {"ENTER", GLFW_KEY_ENTER},
    {"TAB", GLFW_KEY_TAB},
    {"BACKSPACE", GLFW_KEY_BACKSPACE},
    {"LEFT", GLFW_KEY_LEFT},
    {"RIGHT", GLFW_KEY_RIGHT},
    {"UP", GLFW_KEY_UP},
    {"DOWN", GLFW_KEY_DOWN},
    {"PAGE_UP", GLFW_KEY_PAGE_UP},
    {"PAGE_DOWN", GLFW_KEY_PAGE_DOWN},
    {"HOME", GLFW_KEY_HOME},
    {"END", GLFW_KEY_END},
    {"MINUS", GLFW_KEY_MINUS},
    {"EQUAL", GLFW_KEY_EQUAL},
    {"COMMA", GLFW_KEY_COMMA},
    {"PERIOD", GLFW_KEY_PERIOD},
    {"LEFT_BRACKET", GLFW_KEY_LEFT_BRACKET},
    {"RIGHT_BRACKET", GLFW_KEY_RIGHT_BRACKET},
    {"LEFT_SHIFT", GLFW_KEY_LEFT_SHIFT},
    {"LEFT_CONTROL", GLFW_KEY_LEFT_CONTROL},
    {"LEFT_ALT", GLFW_KEY_LEFT_ALT},
}};

constexpr std::array<std::pair<std::string_view, int>, 3> kButtons{{
    {"left", GLFW_MOUSE_BUTTON_LEFT},
    {"right", GLFW_MOUSE_BUTTON_RIGHT},
    {"middle", GLFW_MOUSE_BUTTON_MIDDLE},
}};

constexpr std::array<std::pair<std::string_view, InputEvent::Action>, 3> kActions{{
    {"press", InputEvent::Action::Press},
    {"release", InputEvent::Action::Release},
    {"tap", InputEvent::Action::Tap},
}};

/// The largest frame a script may name (about 2 years at 60 frames per second).
constexpr double kMaxFrame = 4e9;

template <class Table>
auto lookup(const Table& table, std::string_view name) -> std::optional<decltype(table[0].second)> {
  for (const auto& [n, v] : table)
    if (n == name) return v;
  return std::nullopt;
}

template <class Table>
std::string namesOf(const Table& table) {
  std::string out;
  for (const auto& entry : table) {
    if (!out.empty()) out += '|';
    out += entry.first;
  }
  return out;
}

/// "press" | "release" | "tap" at obj["action"].
std::optional<InputEvent::Action> readAction(fw::json::Reader& reader, const Json& obj, const fw::json::Path& root) {
  const std::optional<std::string> name = reader.string(obj, "action", root, true);
  if (!name) return std::nullopt;
  const auto action = lookup(kActions, *name);
  if (!action) reader.problem(root / "action", "expected " + namesOf(kActions) + ", got \"" + *name + "\"");
  return action;
}

/// The event of one line: exactly one of "key", "button", "mouse", "scroll" besides "frame".
std::optional<InputEvent> readEvent(fw::json::Reader& reader, const Json& obj) {
  const fw::json::Path root;
  InputEvent event;
  const Json* frame = reader.member(obj, "frame", root, true, "a frame number (an integer >= 0)");
  if (frame != nullptr) {
    if (!frame->is_number_integer() && !frame->is_number_unsigned()) {
      reader.expected(root / "frame", "a frame number (an integer >= 0)", frame);
    } else if (const auto f = reader.number(*frame, root / "frame", {0.0, kMaxFrame})) {
      event.frame = static_cast<std::uint64_t>(*f);
    }
  }
  const int kinds = static_cast<int>(obj.contains("key")) + static_cast<int>(obj.contains("button")) +
                    static_cast<int>(obj.contains("mouse")) + static_cast<int>(obj.contains("scroll"));
  if (kinds != 1) {
    reader.problem(root,
                   "expected exactly one of \"key\", \"button\", \"mouse\", \"scroll\", got " + std::to_string(kinds));
    return std::nullopt;
  }
  if (obj.contains("key")) {
    event.kind = InputEvent::Kind::Key;
    if (const auto name = reader.string(obj, "key", root, true)) {
      const auto code = keyCode(*name);
      if (code)
        event.code = *code;
      else
        reader.problem(root / "key", "expected a key name (" + keyNames() + "), got \"" + *name + "\"");
    }
    if (const auto action = readAction(reader, obj, root)) event.action = *action;
  } else if (obj.contains("button")) {
    event.kind = InputEvent::Kind::Button;
    if (const auto name = reader.string(obj, "button", root, true)) {
      const auto code = lookup(kButtons, *name);
      if (code)
        event.code = *code;
      else
        reader.problem(root / "button", "expected " + namesOf(kButtons) + ", got \"" + *name + "\"");
    }
    if (const auto action = readAction(reader, obj, root)) {
      event.action = *action;
      if (*action == InputEvent::Action::Tap)
        reader.problem(root / "action", "expected press|release (a button is held or not), got \"tap\"");
    }
  } else if (obj.contains("mouse")) {
    event.kind = InputEvent::Kind::Mouse;
    if (const auto xy = reader.numbers(obj["mouse"], root / "mouse", 2, fw::json::kCoordinate))
      event.cursor = {(*xy)[0], (*xy)[1]};
  } else {
    event.kind = InputEvent::Kind::Scroll;
    if (const auto s = reader.number(obj["scroll"], root / "scroll", {-1000.0, 1000.0})) event.scroll = *s;
  }
  return event;
}

}  // namespace

std::optional<int> keyCode(std::string_view name) {
  if (name.size() == 1 && name[0] >= 'A' && name[0] <= 'Z') return GLFW_KEY_A + (name[0] - 'A');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  if (name.size() >= 2 && name.size() <= 3 && name[0] == 'F') {
    int n = 0;
    for (char c : name.substr(1)) n = c >= '0' && c <= '9' ? n * 10 + (c - '0') : -1000;
    if (n >= 1 && n <= 12 && name[1] != '0') return GLFW_KEY_F1 + (n - 1);
  }
  return lookup(kNamedKeys, name);
}

std::string keyNames() { return "A..Z|0..9|F1..F12|" + namesOf(kNamedKeys); }

InputScript InputScript::load(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string() + ": cannot read the input script");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), file.string());
}

InputScript InputScript::parse(std::string_view text, const std::string& label) {
  InputScript script;
  std::vector<std::string> problems;
  std::size_t lineNumber = 0;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++lineNumber;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;  // blank lines are allowed
    fw::json::Reader reader(label + ":" + std::to_string(lineNumber));
    const Json obj = Json::parse(line, nullptr, false);
    if (obj.is_discarded() || !obj.is_object()) {
      reader.problem({}, obj.is_discarded() ? "expected one JSON object per line, got text that is not JSON"
                                            : "expected one JSON object per line, got " + fw::json::describe(&obj));
    } else if (std::optional<InputEvent> event = readEvent(reader, obj); event && reader.ok()) {
      event->line = lineNumber;
      script.events_.push_back(*event);
    }
    problems.insert(problems.end(), reader.problems.begin(), reader.problems.end());
  }
  if (!problems.empty()) {
    std::string message;
    for (const std::string& p : problems) {
      if (!message.empty()) message += '\n';
      message += p;
    }
    throw Error(message);
  }
  std::stable_sort(script.events_.begin(), script.events_.end(),
                   [](const InputEvent& a, const InputEvent& b) { return a.frame < b.frame; });
  return script;
}

void InputScript::apply(std::uint64_t frame, InputState& state) const {
  state.keysPressed_.fill(false);
  state.scroll_ = 0.0;
  state.previousCursor_ = state.cursor_;
  auto it = std::lower_bound(events_.begin(), events_.end(), frame,
                             [](const InputEvent& e, std::uint64_t f) { return e.frame < f; });
  for (; it != events_.end() && it->frame == frame; ++it) {
    const auto code = static_cast<std::size_t>(it->code);
    switch (it->kind) {
      case InputEvent::Kind::Key:
        if (it->action != InputEvent::Action::Release) state.keysPressed_.at(code) = true;
        state.keysDown_.at(code) = it->action == InputEvent::Action::Press;
        break;
      case InputEvent::Kind::Button: state.buttonsDown_.at(code) = it->action == InputEvent::Action::Press; break;
      case InputEvent::Kind::Mouse: state.cursor_ = it->cursor; break;
      case InputEvent::Kind::Scroll: state.scroll_ += it->scroll; break;
    }
  }
}

}  // namespace fw::core
