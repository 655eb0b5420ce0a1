// fw::ui::ImGuiLayer: Dear ImGui drawn inside one subpass of a gpu::RenderPass, normally the
// Overlay preset (over a finished frame). It owns its ImGui context, its descriptor pool (the
// font's one set), the font image (uploaded once through Context::submitImmediate) and the Vulkan
// backend's per-frame vertex buffers (one set per frame in flight).
//
//   ImGuiLayer layer(context, overlayPass, {.framesInFlight = 2, .window = &window});
//   per frame: layer.newFrame(); ... ImGui / DebugPanel::draw ...;
//              overlayPass.begin(cmd, image); layer.render(cmd); RenderPass::end(cmd);
//
// Two ways of feeding it input:
//  - with a Window: Dear ImGui's GLFW backend reads size, time, mouse and keys; it installs its
//    callbacks in front of the Window's, which it calls in turn (Window::input() keeps working),
//    and puts the Window's back when the layer dies;
//  - offscreen (no window): the caller sets the display size, the time step and the input of
//    each frame with setInput() (scripted input, tests, `testbed render --panel`).
// Note: ImGui's backends keep their state in the current ImGui context; every member makes the
// layer's own context current first, so several layers may live at once (one per window).
#pragma once

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/handle.hpp"
#include "fw/core/window_target.hpp"
#include "fw/gpu/render_pass.hpp"

struct ImGuiContext;

namespace fw::ui {

/// How a layer is set up.
struct ImGuiLayerOptions {
  std::uint32_t framesInFlight = 2;  ///< frames recorded before the first is known finished (FrameLoop's count)
  std::uint32_t subpass = 0;         ///< the subpass of the render pass that draws ImGui
  core::Window* window = nullptr;    ///< GLFW input and size from this window; nullptr: offscreen (setInput)
};

/// One offscreen frame's input, as a window would give it (positions in pixels, origin top left).
struct ScriptedInput {
  glm::vec2 displaySize{0.0f};         ///< the frame's size in pixels (the render pass's extent)
  float deltaSeconds = 1.0f / 60.0f;   ///< time since the previous frame, > 0
  glm::vec2 mouse{-1.0f, -1.0f};       ///< the cursor; negative: no cursor over the frame
  std::array<bool, 3> mouseButtons{};  ///< left, right, middle held
  std::vector<int> keysDown;           ///< GLFW key codes held this frame (GLFW_KEY_P, ...)
};

class ImGuiLayer {
 public:
  /// Creates the ImGui context (no imgui.ini written), the backends for `pass`'s subpass
  /// `options.subpass` and uploads the font. fw::Error for a subpass the pass lacks, zero frames in
  /// flight, or a failing Vulkan call. The window must outlive the layer; render() may run inside
  /// `pass` or any render pass compatible with it (same formats and subpasses: another mode's
  /// Overlay), and framebuffers may be rebuilt (RenderPass::prepare after a resize) at will.
  ImGuiLayer(const core::Context& context, const gpu::RenderPass& pass, const ImGuiLayerOptions& options = {});
  /// Waits for the device, shuts the backends down (the window gets its callbacks back).
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  /// Offscreen only: the input of the next newFrame() (kept for later frames until set again).
  /// fw::Error with a window, or for a non-positive display size or time step.
  void setInput(const ScriptedInput& input);
  /// Starts an ImGui frame (window: GLFW's size, time and input; offscreen: setInput's). Widgets
  /// may be issued until render(); a frame never rendered is dropped here. fw::Error offscreen
  /// before any setInput().
  void newFrame();
  /// Ends the frame and records its draws into `cmd`, inside the begun render pass, at the
  /// subpass given at construction. Call once per frame, with the frame in flight's command buffer;
  /// fw::Error without a newFrame() since the last render().
  void render(VkCommandBuffer cmd);

  /// The layer's ImGui context (for ImGui::SetCurrentContext, e.g. to query ImGui's own state).
  [[nodiscard]] ImGuiContext* imguiContext() const { return imgui_.get(); }
  /// True when ImGui wants the mouse this frame (over a window): a sample should not orbit then.
  [[nodiscard]] bool wantsMouse() const;
  /// True when ImGui wants the keyboard (a text field is active): shortcut keys should wait.
  [[nodiscard]] bool wantsKeyboard() const;
  /// True with a window (the GLFW backend), false offscreen.
  [[nodiscard]] bool windowed() const { return window_ != nullptr; }

 private:
  /// Destroys an ImGui context (ImGui::DestroyContext).
  struct ContextDeleter {
    void operator()(ImGuiContext* imgui) const;
  };
  void makeCurrent() const;
  void initImGui(const gpu::RenderPass& pass, const ImGuiLayerOptions& options);
  void shutdown();
  void initVulkan(const gpu::RenderPass& pass, std::uint32_t subpass, std::uint32_t framesInFlight);
  void applyScriptedInput();

  const core::Context& context_;
  core::Window* window_;
  std::unique_ptr<ImGuiContext, ContextDeleter> imgui_;
  core::DeviceHandle<VkDescriptorPool> pool_;
  ScriptedInput input_;
  bool haveInput_ = false;
  bool frameOpen_ = false;  // newFrame() ran, render() not yet
  bool glfwBackend_ = false;
  bool vulkanBackend_ = false;
};

}  // namespace fw::ui
