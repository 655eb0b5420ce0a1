// `testbed view SCENE.json [--frames N] [--width W --height H] [--device NAME] [--validation]`:
// the scene in a real GLFW window, drawn every frame by the ForwardRenderer through the window's
// swapchain, with an orbit camera around the scene camera's target.
//
// It is the smallest complete BaseProject sample: localInit uploads the scene once (ForwardRenderer),
// pipelinesAndDescriptorSetsInit rebuilds what depends on the swapchain images (framebuffers and
// depth) after every resize, updateUniformBuffer moves the camera, populateCommandBuffer records the
// pass. Exit 0; 1 when the validation layer reported anything; 2 on bad input or no display.
#include <GLFW/glfw3.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

#include "command.hpp"
#include "fw/core/base_project.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/forward_renderer.hpp"
#include "fw/scene/scene.hpp"

namespace {

// GLFW delivers scroll offsets only through a callback, and the window's user pointer belongs to
// fw::core::Window, so the callback adds to this counter and the viewer takes it once per frame.
// (One viewer window per process.)
double pendingScroll = 0.0;
void onScroll(GLFWwindow* /*window*/, double /*dx*/, double dy) { pendingScroll += dy; }

/// Spherical coordinates of the camera around its target, +Y up: the orbit the keys and mouse drive.
struct Orbit {
  glm::vec3 target{0.0f};
  float radius = 1.0f;
  float yawDegrees = 0.0f;    // about +Y, 0 = camera on +Z of the target
  float pitchDegrees = 0.0f;  // above the target's horizontal plane

  static Orbit around(const fw::scene::Camera& camera) {
    Orbit o;
    o.target = camera.target;
    const glm::vec3 offset = camera.position - camera.target;
    o.radius = std::max(glm::length(offset), 1e-3f);
    o.yawDegrees = glm::degrees(std::atan2(offset.x, offset.z));
    o.pitchDegrees = glm::degrees(std::asin(std::clamp(offset.y / o.radius, -1.0f, 1.0f)));
    return o;
  }
  [[nodiscard]] glm::vec3 position() const {
    const float yaw = glm::radians(yawDegrees), pitch = glm::radians(pitchDegrees);
    return target + radius * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
  }
};

constexpr float kKeyYawRate = 90.0f;     // degrees per second (left / right)
constexpr float kKeyPitchRate = 60.0f;   // degrees per second (up / down)
constexpr float kDragRate = 0.3f;        // degrees per pixel of mouse drag
constexpr float kZoomStep = 0.9f;        // radius factor per scroll notch
constexpr float kMaxPitch = 89.0f;       // keeps the look-at matrix away from the up vector

const char* const kKeysHelp =
    "keys: arrows or left-drag rotate around the target, scroll zooms, R resets the camera,\n"
    "      1-5 pick the view (composite, albedo, normal, position, depth), ESC closes\n";

class SceneViewer final : public fw::core::BaseProject {
 public:
  SceneViewer(const fw::scene::Scene& scene, int width, int height)
      : scene_(scene), width_(width), height_(height), home_(Orbit::around(scene.camera)), orbit_(home_) {}

  /// How many times the swapchain-dependent objects were built (1 + one per resize).
  [[nodiscard]] int targetBuilds() const { return targetBuilds_; }

 protected:
  void setWindowParameters() override {
    windowWidth = width_;
    windowHeight = height_;
    windowTitle = "testbed view: " + scene_.file.filename().string();
    clearColor = glm::vec4(scene_.render.clearColor, 1.0f);
  }

  void localInit() override {
    renderer_.emplace(context(), scene_, target(), framesInFlight(), fw::render::parseDebugView(scene_.render.view));
    glfwSetScrollCallback(window(), &onScroll);
    pendingScroll = 0.0;
  }
  // Note: the pipeline uses a dynamic viewport, so only the framebuffers and the depth image follow
  // the swapchain; prepareTarget() rebuilds them for the new images.
  void pipelinesAndDescriptorSetsInit() override {
    renderer_->prepareTarget();
    ++targetBuilds_;
  }
  void localCleanup() override {
    glfwSetScrollCallback(window(), nullptr);
    renderer_.reset();
  }

  void updateUniformBuffer(std::uint32_t frameIndex) override {
    frameIndex_ = frameIndex;  // populateCommandBuffer, called next, records with this slot's uniforms
    handleInput(static_cast<float>(deltaTime()));
    fw::scene::Camera camera = scene_.camera;
    camera.position = orbit_.position();
    camera.target = orbit_.target;
    camera.up = glm::vec3(0.0f, 1.0f, 0.0f);  // the orbit is about +Y (DESIGN.md: +Y up)
    renderer_->updateUniforms(frameIndex, camera);
  }

  void populateCommandBuffer(VkCommandBuffer cmd, std::uint32_t imageIndex) override {
    renderer_->record(cmd, imageIndex, frameIndex_);
  }

 private:
  void handleInput(float dt) {
    GLFWwindow* w = window();
    if (glfwGetKey(w, GLFW_KEY_ESCAPE) == GLFW_PRESS) glfwSetWindowShouldClose(w, GLFW_TRUE);
    if (glfwGetKey(w, GLFW_KEY_LEFT) == GLFW_PRESS) orbit_.yawDegrees -= kKeyYawRate * dt;
    if (glfwGetKey(w, GLFW_KEY_RIGHT) == GLFW_PRESS) orbit_.yawDegrees += kKeyYawRate * dt;
    if (glfwGetKey(w, GLFW_KEY_UP) == GLFW_PRESS) orbit_.pitchDegrees += kKeyPitchRate * dt;
    if (glfwGetKey(w, GLFW_KEY_DOWN) == GLFW_PRESS) orbit_.pitchDegrees -= kKeyPitchRate * dt;
    if (glfwGetKey(w, GLFW_KEY_R) == GLFW_PRESS) orbit_ = home_;
    for (int i = 0; i < 5; ++i) {
      if (glfwGetKey(w, GLFW_KEY_1 + i) == GLFW_PRESS) renderer_->setView(static_cast<fw::render::DebugView>(i));
    }

    double x = 0.0, y = 0.0;
    glfwGetCursorPos(w, &x, &y);
    if (glfwGetMouseButton(w, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
      if (dragging_) {
        orbit_.yawDegrees -= kDragRate * static_cast<float>(x - lastX_);
        orbit_.pitchDegrees += kDragRate * static_cast<float>(y - lastY_);
      }
      dragging_ = true;
    } else {
      dragging_ = false;
    }
    lastX_ = x;
    lastY_ = y;

    if (pendingScroll != 0.0) {
      orbit_.radius *= std::pow(kZoomStep, static_cast<float>(pendingScroll));
      pendingScroll = 0.0;
    }
    // Stay between the clip planes, so the target never leaves the view frustum by zooming.
    const float nearest = 2.0f * scene_.camera.nearPlane, farthest = 0.9f * scene_.camera.farPlane;
    orbit_.radius = std::clamp(orbit_.radius, nearest, std::max(nearest, farthest));
    orbit_.pitchDegrees = std::clamp(orbit_.pitchDegrees, -kMaxPitch, kMaxPitch);
  }

  const fw::scene::Scene& scene_;
  int width_, height_;
  Orbit home_, orbit_;
  std::optional<fw::render::ForwardRenderer> renderer_;
  std::uint32_t frameIndex_ = 0;
  int targetBuilds_ = 0;
  bool dragging_ = false;
  double lastX_ = 0.0, lastY_ = 0.0;
};

/// The command line of `testbed view`; absent optionals take the scene's "render" values.
struct ViewArgs {
  std::string scene;
  std::uint32_t frames = 0;
  std::optional<int> width, height;
  std::string device;
  std::uint64_t resizeEvery = 0;
  bool validation = false;
};

int runView(const ViewArgs& args) {
  const auto frames = args.frames;
  const auto resizeEvery = args.resizeEvery;
  const fw::scene::Scene scene = fw::scene::loadScene(args.scene);
  const int width = args.width.value_or(static_cast<int>(scene.render.width));
  const int height = args.height.value_or(static_cast<int>(scene.render.height));
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0')) {
    throw testbed::UsageError(
        "no display (neither DISPLAY nor WAYLAND_DISPLAY is set): this command opens a window; on a machine "
        "without a screen run it under a virtual X server: xvfb-run -a testbed view " +
        args.scene + " ...");
  }
  if (scene.render.mode != "forward") {
    std::fprintf(stderr, "testbed view: note: the scene asks for the '%s' renderer; this command renders forward\n",
                 scene.render.mode.c_str());
  }

  fw::core::RunOptions options;
  options.frames = frames;
  options.deviceName = args.device;
  options.validation = args.validation;

  SceneViewer viewer(scene, width, height);
  viewer.init(options);
  std::printf("testbed view: %s on %s\n%s", scene.file.string().c_str(), viewer.context().deviceName().c_str(),
              kKeysHelp);
  std::fflush(stdout);
  try {
    std::uint64_t lastResize = 0;
    int nextSize = 0;
    while (!viewer.shouldClose() && (frames == 0 || viewer.frameCount() < frames)) {
      if (resizeEvery != 0 && viewer.frameCount() >= lastResize + resizeEvery) {
        // Between frames, as a user's drag would: smaller, larger, back to the start.
        const int sizes[3][2] = {{width * 3 / 4 + 1, height * 3 / 4 + 1}, {width + 64, height + 48}, {width, height}};
        viewer.windowObject()->setSize(sizes[nextSize][0], sizes[nextSize][1]);
        nextSize = (nextSize + 1) % 3;
        lastResize = viewer.frameCount();
      }
      viewer.drawFrame();
    }
  } catch (...) {
    try {
      viewer.cleanup();  // release the renderer before the Context goes
    } catch (...) {
    }
    throw;
  }
  viewer.cleanup();
  const std::uint32_t messages = viewer.context().validationMessageCount();
  std::printf("testbed view: %llu frames, swapchain objects built %d time(s), %u validation message(s)\n",
              static_cast<unsigned long long>(viewer.frameCount()), viewer.targetBuilds(), messages);
  return messages > 0 ? testbed::kExitCheckFailed : testbed::kExitOk;
}

}  // namespace

void testbed::addViewCommand(CLI::App& program, int& exitStatus) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = addCommand(program, "view",
                             "the scene in a window (forward renderer, orbit camera); --frames N for tests",
                             "SCENE.json [options]",
                             "Opens a window and draws SCENE.json every frame with the forward renderer through the\n"
                             "window's swapchain (resizable). Needs a display: on a machine without one, run it under\n"
                             "`xvfb-run -a testbed view ...`.\n\n" +
                                 std::string(kKeysHelp) +
                                 "\nexit: 0; 1 if the validation layer reported any message (--validation or\n"
                                 "TESTBED_VALIDATION=1); 2 on bad input or when no display is available.");
  cmd->add_option("SCENE.json", args->scene, "the scene to show")->required();
  cmd->add_option("--frames", args->frames, "stop after N frames (for tests; default: until the window is closed)")
      ->type_name("N")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000000));
  cmd->add_option("--width", args->width, "window width (default: the scene's render.width)")
      ->type_name("W")
      ->check(CLI::Range(1, 16384));
  cmd->add_option("--height", args->height, "window height (default: the scene's render.height)")
      ->type_name("H")
      ->check(CLI::Range(1, 16384));
  cmd->add_option("--device", args->device,
                  "use the first Vulkan device whose name contains NAME (default: automatic)")
      ->type_name("NAME");
  cmd->add_option("--resize-every", args->resizeEvery,
                  "resize the window every K frames, cycling through three sizes (tests swapchain rebuilds)")
      ->type_name("K")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000000));
  cmd->add_flag("--validation", args->validation,
                "turn on the Khronos validation layer; any message makes the exit status 1");
  cmd->callback([args, &exitStatus] { exitStatus = runView(*args); });
}
