#include "fw/render/debug_view.hpp"

#include "fw/scene/scene.hpp"

namespace fw::render {

// The names are the scene's (fw::scene::viewNames), in the enum's order.
const std::vector<std::string>& debugViewNames() { return scene::viewNames(); }

DebugView parseDebugView(std::string_view name) { return static_cast<DebugView>(scene::viewIndex(name)); }

std::string_view debugViewName(DebugView view) { return debugViewNames().at(static_cast<std::size_t>(view)); }

}  // namespace fw::render
