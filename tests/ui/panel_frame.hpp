// The offscreen frame the panel tests draw into: a first pass (whatever the test records, over a
// clear colour) and the Overlay pass over its colour and depth, where the ImGui layer draws; plus
// scripted ImGui frames and ImGui's own record of the panel window's rectangle.
#pragma once

#include <imgui.h>
#include <imgui_internal.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "fw/core/offscreen_target.hpp"
#include "fw/gpu/render_pass.hpp"
#include "fw/ui/debug_panel.hpp"
#include "fw/ui/imgui_layer.hpp"

namespace ui_test {

/// A grey clear colour: the panel's dark, translucent background changes every pixel it covers.
inline constexpr glm::vec4 kClear{0.5f, 0.5f, 0.5f, 1.0f};

/// Frame size in pixels.
struct Size {
  std::uint32_t width = 0;   ///< pixels
  std::uint32_t height = 0;  ///< pixels
};

/// First pass and Overlay over one offscreen image.
struct PanelFrame {
  fw::core::OffscreenTarget target;
  fw::gpu::RenderPass first, overlay;

  PanelFrame(const fw::core::Context& context, Size size)
      : target(context, VkExtent2D{size.width, size.height}, 1),
        first(context, fw::gpu::RenderPassPreset::OffscreenColorDepth, target, kClear),
        overlay(context, fw::gpu::RenderPassPreset::Overlay, target) {
    first.prepare(target);
    overlay.prepare(target, {&first.attachment(*first.depthAttachment())});
  }

  /// Records `scene` in the first pass and, when `layer` is given, its frame in the overlay; reads
  /// the image back (RGBA8 rows, top first).
  std::vector<std::uint8_t> draw(const fw::core::Context& context, fw::ui::ImGuiLayer* layer,
                                 const std::function<void(VkCommandBuffer)>& scene = {}) {
    context.submitImmediate([&](VkCommandBuffer cmd) {
      first.begin(cmd, 0);
      if (scene) scene(cmd);
      fw::gpu::RenderPass::end(cmd);
      overlay.begin(cmd, 0);
      if (layer != nullptr) layer->render(cmd);
      fw::gpu::RenderPass::end(cmd);
    });
    return target.readback(0);
  }
};

/// Scripted input over the whole frame: the cursor at `mouse` (negative: none), the left button
/// and `keys` held.
inline fw::ui::ScriptedInput input(Size size, glm::vec2 mouse = {-1.0f, -1.0f}, bool leftDown = false,
                                   std::vector<int> keys = {}) {
  fw::ui::ScriptedInput in;
  in.displaySize = {float(size.width), float(size.height)};
  in.mouse = mouse;
  in.mouseButtons[0] = leftDown;
  in.keysDown = std::move(keys);
  return in;
}

/// The panel window's rectangle as ImGui itself keeps it (position and size of its ImGuiWindow).
inline fw::ui::ControlRect panelWindowRect(const fw::ui::ImGuiLayer& layer) {
  ImGui::SetCurrentContext(layer.imguiContext());
  const ImGuiWindow* window = ImGui::FindWindowByName(fw::ui::DebugPanel::kWindowName);
  if (window == nullptr) return {};
  return {{window->Pos.x, window->Pos.y}, {window->Pos.x + window->Size.x, window->Pos.y + window->Size.y}};
}

}  // namespace ui_test
