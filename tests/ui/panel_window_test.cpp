// The panel in a real GLFW window (Xvfb under CTest), validation layer on: frames with the GLFW
// backend through a resize, zero validation messages; ImGui's callbacks sit in front of the
// Window's, which still receive every event, and the Window's come back when the layer dies.
// Without a display the test GTEST_SKIPs (CTest reports it skipped, never passed).
#include "vulkan_fixture.hpp"

#include "fw/core/frame_loop.hpp"
#include "fw/core/window_target.hpp"
#include "fw/gpu/render_pass.hpp"
#include "fw/ui/debug_panel.hpp"
#include "fw/ui/imgui_layer.hpp"

#include <imgui.h>

#include <gtest/gtest.h>

#include <cstdlib>

namespace {

using namespace fw;

/// The key callback installed on `window` now (swapped out and back in).
GLFWkeyfun keyCallback(GLFWwindow* window) {
  const GLFWkeyfun current = glfwSetKeyCallback(window, nullptr);
  glfwSetKeyCallback(window, current);
  return current;
}

/// Records a frame: the first pass clears, the overlay draws the layer's ImGui frame.
void record(const core::Frame& frame, gpu::RenderPass& first, gpu::RenderPass& overlay, ui::ImGuiLayer& layer) {
  first.begin(frame.cmd, frame.imageIndex);
  gpu::RenderPass::end(frame.cmd);
  overlay.begin(frame.cmd, frame.imageIndex);
  layer.render(frame.cmd);
  gpu::RenderPass::end(frame.cmd);
}

TEST(PanelWindow, FramesThroughAResizeWithoutValidationMessagesAndCallbacksChained) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no DISPLAY: run under xvfb-run -a";
  core::Window window({480, 320, "panel window test"});
  core::ContextOptions options = test_vulkan::validatedOptions();
  options.instanceExtensions = core::Window::requiredInstanceExtensions();
  options.presentation = true;
  options.presentationSupport = core::Window::presentationSupport;
  core::Context context(options);
  ASSERT_TRUE(context.validationEnabled());
  const GLFWkeyfun windowsOwn = keyCallback(window.handle());
  ASSERT_NE(windowsOwn, nullptr);
  {
    core::WindowTarget target(context, window);
    core::FrameLoop loop(context, target, 2);
    gpu::RenderPass first(context, gpu::RenderPassPreset::WindowColorDepth, target, {0.3f, 0.3f, 0.35f, 1.0f});
    gpu::RenderPass overlay(context, gpu::RenderPassPreset::Overlay, target);
    ui::ImGuiLayer layer(context, overlay, {.framesInFlight = loop.framesInFlight(), .window = &window});
    EXPECT_TRUE(layer.windowed());
    EXPECT_THROW(layer.setInput({}), Error) << "a windowed layer reads its window";
    const GLFWkeyfun imguis = keyCallback(window.handle());
    EXPECT_NE(imguis, windowsOwn) << "ImGui's callback goes in front";

    // An event through ImGui's callback reaches the Window's input too.
    window.pollInput();
    imguis(window.handle(), GLFW_KEY_P, 0, GLFW_PRESS, 0);
    EXPECT_TRUE(window.input().keyDown(GLFW_KEY_P));
    ImGui::SetCurrentContext(layer.imguiContext());
    EXPECT_TRUE(ImGui::GetIO().KeysDown[GLFW_KEY_P]);
    imguis(window.handle(), GLFW_KEY_P, 0, GLFW_RELEASE, 0);
    EXPECT_FALSE(window.input().keyDown(GLFW_KEY_P));

    ui::DebugPanel panel;
    ui::PanelData data;
    data.modes = {"forward"};
    data.colliders = {{0, "box", collision::ShapeType::Obb, scene::InstanceRole::Static, {}, 0, 0xFF00FF00u, true}};
    int drawn = 0;
    for (int attempt = 0; attempt < 90 && drawn < 20; ++attempt) {
      if (drawn == 8) window.setSize(560, 400);
      window.pollInput();
      const std::optional<core::Frame> frame = loop.beginFrame();
      if (!frame) continue;
      first.prepare(target);
      overlay.prepare(target, {&first.attachment(*first.depthAttachment())});
      layer.newFrame();
      (void)panel.draw(data);
      record(*frame, first, overlay, layer);
      loop.endFrame(*frame);
      ++drawn;
    }
    EXPECT_EQ(drawn, 20);
    ImGui::SetCurrentContext(layer.imguiContext());
    EXPECT_EQ(ImGui::GetIO().DisplaySize.x, 560.0f) << "ImGui follows the resized window";
    EXPECT_EQ(ImGui::GetIO().DisplaySize.y, 400.0f);
    EXPECT_EQ(overlay.extent().width, 560u);
    loop.waitIdle();
  }
  EXPECT_EQ(keyCallback(window.handle()), windowsOwn) << "the Window gets its callback back";
  context.waitIdle();
  EXPECT_EQ(context.validationMessageCount(), 0u) << "validation messages were printed above";
}

}  // namespace
