// fw::render::DebugView: what a renderer writes — the lit frame or one of the G-buffer-style debug
// views (the course framework's keys 1-4, plus depth). The same names are used by `testbed render --view`.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace fw::render {

/// Values match the kView* constants of shaders/include/forward_interface.glsl.
enum class DebugView : std::uint32_t {
  Composite = 0,  ///< the lit frame (shaders/include/lighting.glsl), sRGB-encoded for display
  Albedo = 1,     ///< albedo = texture * instance colour, unlit, sRGB-encoded like the composite
  Normal = 2,     ///< world normal as N * 0.5 + 0.5 (data: linear, not encoded)
  Position = 3,   ///< world position, clamped to [0, 1] (data: linear)
  Depth = 4,      ///< linear view depth (z_view - near) / (far - near), grey (data: linear)
  Specular = 5,   ///< specular intensity (the G-buffer albedo alpha), grey (data: linear)
};

/// "composite" | "albedo" | "normal" | "position" | "depth" | "specular"; throws fw::Error listing them otherwise.
[[nodiscard]] DebugView parseDebugView(std::string_view name);
/// The name parseDebugView accepts.
[[nodiscard]] std::string_view debugViewName(DebugView view);
/// All names, in enum order: fw::scene::viewNames().
[[nodiscard]] const std::vector<std::string>& debugViewNames();

}  // namespace fw::render
