#include "fw/render/debug_view.hpp"

#include "fw/base/error.hpp"

namespace fw::render {

const std::vector<std::string>& debugViewNames() {
  static const std::vector<std::string> names = {"composite", "albedo", "normal", "position", "depth", "specular"};
  return names;
}

DebugView parseDebugView(std::string_view name) {
  const auto& names = debugViewNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<DebugView>(i);
  }
  throw Error("unknown view '" + std::string(name) + "': expected composite|albedo|normal|position|depth|specular");
}

std::string_view debugViewName(DebugView view) { return debugViewNames().at(static_cast<std::size_t>(view)); }

}  // namespace fw::render
