// fw::render::renderOffscreen: one headless frame of a scene with the renderer of a render mode
// (makeRenderer), read back to host memory (`testbed render`, tests, the reference comparison).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/scene/image_file.hpp"
#include "fw/scene/scene.hpp"

namespace fw::render {

/// A read-back image: the scene's plain 8-bit RGBA image (rows top first) and the device that drew it.
struct RenderedImage : scene::Image8 {
  std::string device;  ///< the Vulkan device that rendered it (VkPhysicalDeviceProperties::deviceName)
};

/// Renders one frame on `context`'s device into an R8G8B8A8_UNORM offscreen target and reads it back
/// (composite and albedo sRGB-encoded by the shader, data views linear: shaders/include/lighting.glsl).
/// `mode` names the renderer (docs/render-modes.md; empty: the scene's render.mode); makeRenderer's
/// errors for unknown or unbuilt modes pass through.
[[nodiscard]] RenderedImage renderOffscreen(const core::Context& context, const scene::Scene& scene,
                                            std::uint32_t width, std::uint32_t height, DebugView view,
                                            std::string_view mode = {});
/// The same on a fresh Context: `deviceName` picks the device (empty: automatic, lavapipe on CI);
/// validation follows ContextOptions' rules (TESTBED_VALIDATION=1 or `validation`). With validation
/// on, any validation message makes it throw fw::Error after the frame.
[[nodiscard]] RenderedImage renderOffscreen(const scene::Scene& scene, std::uint32_t width, std::uint32_t height,
                                            DebugView view, const std::string& deviceName, bool validation = false,
                                            std::string_view mode = {});

}  // namespace fw::render
