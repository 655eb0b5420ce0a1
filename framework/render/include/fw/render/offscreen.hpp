// fw::render::renderOffscreen: one headless frame of a scene with the renderer of a render mode
// (makeRenderer), read back to host memory (`testbed render`, tests, the reference comparison).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/render_target.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/scene/image_file.hpp"
#include "fw/scene/scene.hpp"

namespace fw::render {

class Renderer;

/// What renderOffscreen records after the renderer's frame and before the readback, in the same
/// command buffer: a second pass over the finished frame (the collider debugger's Overlay pass over
/// target image 0 and renderer.depth()). Host writes it makes while recording precede the submit.
using AfterFrame = std::function<void(VkCommandBuffer cmd, const Renderer& renderer, const core::RenderTarget& target)>;

/// A second pass over renderOffscreen's frame, in two steps.
struct OverFrame {
  /// Once the target and the renderer exist, before the frame is recorded: makes what `record`
  /// needs (it may submit work of its own, e.g. a font upload, which `record` may not).
  std::function<void(const Renderer& renderer, const core::RenderTarget& target)> prepare;
  /// Records into the frame's command buffer after the renderer (see AfterFrame).
  AfterFrame record;
};

/// A read-back image: the scene's plain 8-bit RGBA image (rows top first) and the device that drew it.
struct RenderedImage : scene::Image8 {
  std::string device;  ///< the Vulkan device that rendered it (VkPhysicalDeviceProperties::deviceName)
};

/// Renders one frame on `context`'s device into an R8G8B8A8_UNORM offscreen target and reads it back
/// (composite and albedo sRGB-encoded by the shader, data views linear: shaders/include/lighting.glsl).
/// `mode` names the renderer (docs/render-modes.md; empty: the scene's render.mode); makeRenderer's
/// errors for unknown or unbuilt modes pass through. `over`, if set, prepares and records a pass over the frame.
[[nodiscard]] RenderedImage renderOffscreen(const core::Context& context, const scene::Scene& scene,
                                            std::uint32_t width, std::uint32_t height, DebugView view,
                                            std::string_view mode = {}, const OverFrame& over = {});
/// The same on a fresh Context: `deviceName` picks the device (empty: automatic, lavapipe on CI);
/// validation follows ContextOptions' rules (TESTBED_VALIDATION=1 or `validation`). With validation
/// on, any validation message makes it throw fw::Error after the frame.
[[nodiscard]] RenderedImage renderOffscreen(const scene::Scene& scene, std::uint32_t width, std::uint32_t height,
                                            DebugView view, const std::string& deviceName, bool validation = false,
                                            std::string_view mode = {}, const OverFrame& over = {});

}  // namespace fw::render
