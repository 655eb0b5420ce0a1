// WindowTarget + FrameLoop + BaseProject in a real GLFW window (Xvfb under CTest): render, resize
// five times; and, under a real window manager (jwm, started by the CTest entry), minimise and
// restore, all with validation on and zero messages. Without a display or a window manager the
// tests GTEST_SKIP, and CTest reports them as skipped (SKIP_REGULAR_EXPRESSION), never as passed.
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <string>

#include "clear_pass.hpp"
#include "fw/core/base_project.hpp"

namespace {

using namespace fw::core;

class WindowSample : public test::ClearPassSample {
 public:
  WindowSample() : ClearPassSample(320, 240, "core window test", {0.1f, 0.2f, 0.7f, 1.0f}) {}

  int resizes = 0;
  bool extentMismatch = false;

 protected:
  void onResize() override { ++resizes; }
  void populateCommandBuffer(VkCommandBuffer cmd, std::uint32_t imageIndex) override {
    const VkExtent2D e = target().extent();
    if (pass->extent().width != e.width || pass->extent().height != e.height) extentMismatch = true;
    ClearPassSample::populateCommandBuffer(cmd, imageIndex);
  }
  [[nodiscard]] std::array<float, 4> frameColor() const override {
    const float t = static_cast<float>(frameCount() % 60) / 60.0f;  // a changing colour
    return {clearColor.r, clearColor.g + 0.2f * t, clearColor.b, clearColor.a};
  }
};

RunOptions windowed() {
  RunOptions o;
  o.offscreen = false;
  o.validation = true;
  return o;
}

// Renders until `count` frames were drawn, giving up after `attempts` tries; returns frames drawn.
int drawFrames(WindowSample& app, int count, int attempts) {
  int drawn = 0;
  for (int i = 0; i < attempts && drawn < count; ++i)
    if (app.drawFrame()) ++drawn;
  return drawn;
}

TEST(CoreWindow, NoDisplayGivesAnActionableError) {
  const char* display = std::getenv("DISPLAY");
  const std::string saved = display ? display : "";
  ::unsetenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  const std::string savedWayland = wayland ? wayland : "";
  ::unsetenv("WAYLAND_DISPLAY");
  try {
    Window window;
    ADD_FAILURE() << "a window without a display must throw";
  } catch (const fw::Error& e) {
    EXPECT_NE(std::string(e.what()).find("xvfb-run"), std::string::npos) << e.what();
  }
  if (!saved.empty()) ::setenv("DISPLAY", saved.c_str(), 1);
  if (!savedWayland.empty()) ::setenv("WAYLAND_DISPLAY", savedWayland.c_str(), 1);
}

TEST(CoreWindow, RendersAndResizes) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no DISPLAY: run under xvfb-run -a";
  WindowSample app;
  app.init(windowed());
  ASSERT_NE(app.window(), nullptr);
  ASSERT_EQ(app.offscreenTarget(), nullptr);
  EXPECT_TRUE(app.target().isWindow());
  EXPECT_EQ(app.target().finalLayout(), VK_IMAGE_LAYOUT_PRESENT_SRC_KHR);
  EXPECT_EQ(app.pipelineInits, 1);

  EXPECT_EQ(drawFrames(app, 30, 90), 30);

  const VkExtent2D sizes[] = {{640, 480}, {200, 150}, {800, 600}, {256, 256}, {333, 222}};
  for (const VkExtent2D size : sizes) {
    const std::uint64_t generationBefore = app.target().generation();
    app.windowObject()->setSize(static_cast<int>(size.width), static_cast<int>(size.height));
    // The X server applies the size asynchronously: draw (which pumps events) until it arrives.
    for (int i = 0; i < 200; ++i) {
      const VkExtent2D e = app.extent();
      if (e.width == size.width && e.height == size.height) break;
      (void)app.drawFrame();
    }
    EXPECT_EQ(app.extent().width, size.width);
    EXPECT_EQ(app.extent().height, size.height);
    EXPECT_GT(app.target().generation(), generationBefore);
    EXPECT_EQ(drawFrames(app, 3, 20), 3) << "after resizing to " << size.width << "x" << size.height;
  }
  EXPECT_GE(app.resizes, 5);
  EXPECT_EQ(app.pipelineInits, app.pipelineCleanups + 1);  // every rebuild paired with a cleanup
  EXPECT_FALSE(app.extentMismatch) << "framebuffers were used with a stale extent";

  app.cleanup();
  EXPECT_EQ(app.pipelineInits, app.pipelineCleanups);
  EXPECT_EQ(app.context().validationMessageCount(), 0u);
}

// Polls window events until `done()` holds or about `seconds` pass; returns done().
template <typename Done>
bool waitFor(Done done, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds * 100) && !done(); ++i) glfwWaitEventsTimeout(0.01);
  return done();
}

// A real minimise: the window manager iconifies the window and GLFW reports it (nothing in the
// wrapper pretends), frames are skipped while it is, and they resume after the restore.
TEST(CoreWindow, MinimisedByTheWindowManagerSkipsFramesAndResumesWhenRestored) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no DISPLAY: run under xvfb-run -a";
  const char* manager = std::getenv("TESTBED_WINDOW_MANAGER");
  if (manager == nullptr || *manager == '\0')
    GTEST_SKIP() << "no window manager (TESTBED_WINDOW_MANAGER unset): X11 windows are only iconified by one";
  WindowSample app;
  app.init(windowed());
  struct Cleanup {  // also on a failed ASSERT: finish the frames before the objects go
    WindowSample& app;
    ~Cleanup() { app.cleanup(); }
  } cleanup{app};
  EXPECT_EQ(drawFrames(app, 5, 50), 5);
  Window& window = *app.windowObject();
  EXPECT_FALSE(window.minimised());

  window.iconify();
  ASSERT_TRUE(waitFor([&] { return glfwGetWindowAttrib(app.window(), GLFW_ICONIFIED) == GLFW_TRUE; }, 5.0))
      << manager << " did not iconify the window within 5 s";
  EXPECT_TRUE(window.minimised());
  const std::uint64_t framesBefore = app.frameCount();
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(app.drawFrame()) << "a minimised window draws nothing";
  EXPECT_EQ(app.frameCount(), framesBefore);

  window.restore();
  ASSERT_TRUE(waitFor([&] { return glfwGetWindowAttrib(app.window(), GLFW_ICONIFIED) == GLFW_FALSE; }, 5.0))
      << manager << " did not restore the window within 5 s";
  EXPECT_EQ(drawFrames(app, 10, 200), 10) << "frames resume after the restore";
  EXPECT_FALSE(window.minimised());
  app.cleanup();
  EXPECT_EQ(app.pipelineInits, app.pipelineCleanups);
  EXPECT_EQ(app.context().validationMessageCount(), 0u);
}

TEST(CoreWindow, RunWithFrameCountStops) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no DISPLAY: run under xvfb-run -a";
  WindowSample app;
  RunOptions options = windowed();
  options.frames = 5;
  app.run(options);
  EXPECT_EQ(app.frameCount(), 5u);
  EXPECT_EQ(app.context().validationMessageCount(), 0u);
}

// The per-frame hook runs in a window too, and closing the window from it ends run() (a sample's
// Esc key): the frame of the request is still drawn, then the loop stops.
class ClosingSample : public WindowSample {
 public:
  bool sawInputIdle = true;

 protected:
  void onFrame() override {
    // Nobody types on the private Xvfb display: no key is down or pressed, no scroll.
    for (int key = GLFW_KEY_SPACE; key <= GLFW_KEY_LAST; ++key)
      if (input().keyDown(key) || input().keyPressed(key)) sawInputIdle = false;
    if (input().scroll() != 0.0 || input().mouseDown(GLFW_MOUSE_BUTTON_LEFT)) sawInputIdle = false;
    if (frameCount() == 3) windowObject()->requestClose();
  }
};

TEST(CoreWindow, CloseRequestedFromTheFrameHookEndsRun) {
  if (std::getenv("DISPLAY") == nullptr) GTEST_SKIP() << "no DISPLAY: run under xvfb-run -a";
  ClosingSample app;
  app.run(windowed());  // frames = 0: until the window is closed
  EXPECT_EQ(app.frameCount(), 4u);
  EXPECT_TRUE(app.shouldClose());
  EXPECT_TRUE(app.sawInputIdle);
  EXPECT_EQ(app.context().validationMessageCount(), 0u);
}

}  // namespace
