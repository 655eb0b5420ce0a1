// `testbed view SCENE.json [--mode MODE] [--frames N] [--width W --height H] [--device NAME] [--validation]`:
// the scene in a real GLFW window, drawn every frame through the window's swapchain by the renderer
// of --mode (default: the scene's render.mode), with an orbit camera around the scene camera's
// target. M cycles through the built modes, 1-6 pick the view; the title names both. The scene's
// world steps every frame; C toggles its collider wireframes, X cycles their depth mode, F1 shows
// the debugger's panel (colliders.hpp; --colliders and --panel start with them on, --dump-contacts
// logs every step).
//
// It is the smallest complete BaseProject sample: localInit uploads the scene once (GpuScene) and
// makes its renderer (makeRenderer), pipelinesAndDescriptorSetsInit rebuilds what depends on the
// swapchain images (framebuffers and depth) after every resize, onFrame turns input into the orbit
// camera (fw::render::OrbitCamera over the Window's input state), updateUniformBuffer hands the
// camera to the renderer, populateCommandBuffer records the frame. BaseProject::run drives it.
// Exit 0; 1 when the validation layer reported anything; 2 on bad input or no display.
#include <GLFW/glfw3.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "colliders.hpp"
#include "command.hpp"
#include "fw/core/base_project.hpp"
#include "fw/render/camera_control.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/scene.hpp"
#include "options.hpp"

namespace {

constexpr float kKeyYawRate = 90.0f;    // degrees per second (left / right)
constexpr float kKeyPitchRate = 60.0f;  // degrees per second (up / down)
constexpr float kDragRate = 0.3f;       // degrees per pixel of mouse drag
constexpr float kZoomStep = 0.9f;       // radius factor per scroll notch

const char* const kKeysHelp =
    "keys: arrows or left-drag rotate around the target, scroll zooms, R resets the camera,\n"
    "      1-6 pick the view (composite, albedo, normal, position, depth, specular),\n"
    "      M cycles the render mode (forward, deferred, ...: the built ones), ESC closes,\n"
    "      C toggles the collider wireframes, X cycles their depth mode (tested, xray, hidden-line),\n"
    "      F1 shows or hides the debugger's panel (its own keys: P pause, N step, X depth mode,\n"
    "      B BVH boxes, [ ] BVH depths, M mode, V view; each shown in its label)\n";

class SceneViewer final : public fw::core::BaseProject {
 public:
  SceneViewer(const fw::scene::Scene& scene, std::string mode, int width, int height, std::uint64_t resizeEvery,
              std::uint64_t modeEvery, const testbed::ColliderArgs& colliders)
      : scene_(scene),
        mode_(std::move(mode)),
        width_(width),
        height_(height),
        resizeEvery_(resizeEvery),
        modeEvery_(modeEvery),
        home_(homeOrbit(scene)),
        orbit_(home_),
        colliders_(scene, colliders) {}

  /// The modes shown, in order (each one once per switch).
  [[nodiscard]] const std::vector<std::string>& modesShown() const { return modesShown_; }

  /// How many times the swapchain-dependent objects were built (1 + one per resize).
  [[nodiscard]] int targetBuilds() const { return targetBuilds_; }

 protected:
  void setWindowParameters() override {
    windowWidth = width_;
    windowHeight = height_;
    windowTitle = title();
    clearColor = glm::vec4(scene_.render.clearColor, 1.0f);
  }

  void localInit() override {
    gpuScene_.emplace(context(), scene_);
    colliders_.init(context(), target(), framesInFlight(), windowObject());
    makeRendererFor(mode_, fw::render::parseDebugView(scene_.render.view));
    std::printf("testbed view: %s on %s\n%s", scene_.file.string().c_str(), context().deviceName().c_str(), kKeysHelp);
    std::fflush(stdout);
  }
  // Note: the pipeline uses a dynamic viewport, so only the framebuffers and the depth image follow
  // the swapchain; prepareTarget() rebuilds them for the new images.
  void pipelinesAndDescriptorSetsInit() override {
    renderer_->prepareTarget();
    ++targetBuilds_;
  }
  void localCleanup() override {
    colliders_.cleanup();
    renderer_.reset();
    gpuScene_.reset();
  }

  void onFrame() override {
    if (resizeEvery_ != 0 && frameCount() >= lastResize_ + resizeEvery_) {
      // Between frames, as a user's drag would: smaller, larger, back to the start.
      const int sizes[3][2] = {
          {width_ * 3 / 4 + 1, height_ * 3 / 4 + 1}, {width_ + 64, height_ + 48}, {width_, height_}};
      windowObject()->setSize(sizes[nextSize_][0], sizes[nextSize_][1]);
      nextSize_ = (nextSize_ + 1) % 3;
      lastResize_ = frameCount();
    }
    if (modeEvery_ != 0 && frameCount() >= lastModeSwitch_ + modeEvery_) {
      nextMode();
      lastModeSwitch_ = frameCount();
    }
    handleInput(static_cast<float>(deltaTime()));
    const testbed::ViewRequests asked = colliders_.step(mode_, renderer_->view());
    if (asked.mode) makeRendererFor(*asked.mode, renderer_->view());
    if (asked.view) {
      renderer_->setView(*asked.view);
      glfwSetWindowTitle(windowObject()->handle(), title().c_str());
    }
  }

  void updateUniformBuffer(std::uint32_t frameIndex) override {
    frameIndex_ = frameIndex;  // populateCommandBuffer, called next, records with this slot's uniforms
    camera_ = orbit_.camera(scene_.camera);
    renderer_->update(frameIndex, camera_);
  }

  void populateCommandBuffer(VkCommandBuffer cmd, std::uint32_t imageIndex) override {
    colliders_.beginFrame(cmd, frameIndex_, *renderer_);
    renderer_->record(cmd, imageIndex, frameIndex_);
    colliders_.record(cmd, imageIndex, frameIndex_, *renderer_, camera_, target());
  }

 private:
  // Zooming stays between the clip planes, so the target never leaves the view frustum.
  static fw::render::OrbitCamera homeOrbit(const fw::scene::Scene& scene) {
    fw::render::OrbitCamera o = fw::render::OrbitCamera::around(scene.camera);
    o.minRadius = 2.0f * scene.camera.nearPlane;
    o.maxRadius = std::max(o.minRadius, 0.9f * scene.camera.farPlane);
    o.zoom(1.0f);
    return o;
  }

  [[nodiscard]] std::string title() const {
    std::string t = "testbed view: " + scene_.file.filename().string() + " - " + mode_;
    if (renderer_) t += " - " + std::string(fw::render::debugViewName(renderer_->view()));
    return t + colliders_.titlePart() + "  [M: mode, 1-6: view, C: colliders, X: depth mode, F1: panel]";
  }

  void makeRendererFor(const std::string& mode, fw::render::DebugView view) {
    if (renderer_) context().waitIdle();  // the old renderer's resources may still be in flight
    renderer_.reset();
    renderer_ = fw::render::makeRenderer(mode, context(), *gpuScene_, target(), {framesInFlight(), view});
    mode_ = mode;
    modesShown_.push_back(mode);
    if (windowObject() != nullptr) glfwSetWindowTitle(windowObject()->handle(), title().c_str());
  }

  // The next built mode after the current one (wrapping), keeping the view.
  void nextMode() {
    const auto& modes = fw::render::builtRenderModes();
    auto it = std::find(modes.begin(), modes.end(), mode_);
    const std::size_t next = it == modes.end() ? 0 : (static_cast<std::size_t>(it - modes.begin()) + 1) % modes.size();
    makeRendererFor(modes[next], renderer_->view());
  }

  void handleInput(float dt) {
    const fw::core::InputState& in = input();
    if (in.keyDown(GLFW_KEY_ESCAPE)) windowObject()->requestClose();
    const float yaw = (in.keyDown(GLFW_KEY_RIGHT) ? 1.0f : 0.0f) - (in.keyDown(GLFW_KEY_LEFT) ? 1.0f : 0.0f);
    const float pitch = (in.keyDown(GLFW_KEY_UP) ? 1.0f : 0.0f) - (in.keyDown(GLFW_KEY_DOWN) ? 1.0f : 0.0f);
    orbit_.rotate(kKeyYawRate * dt * yaw, kKeyPitchRate * dt * pitch);
    if (in.keyDown(GLFW_KEY_R)) orbit_ = home_;
    const int views = static_cast<int>(fw::render::debugViewNames().size());
    for (int i = 0; i < views; ++i) {
      if (in.keyPressed(GLFW_KEY_1 + i)) {
        renderer_->setView(static_cast<fw::render::DebugView>(i));
        glfwSetWindowTitle(windowObject()->handle(), title().c_str());
      }
    }
    if (in.keyPressed(GLFW_KEY_M) && !colliders_.panelShown()) nextMode();  // the panel's own M key otherwise
    if (colliders_.handleInput(in)) glfwSetWindowTitle(windowObject()->handle(), title().c_str());
    if (in.mouseDown(GLFW_MOUSE_BUTTON_LEFT) && !colliders_.panelWantsMouse()) {
      const glm::dvec2 d = in.cursorDelta();
      orbit_.rotate(-kDragRate * static_cast<float>(d.x), kDragRate * static_cast<float>(d.y));
    }
    if (in.scroll() != 0.0) orbit_.zoom(std::pow(kZoomStep, static_cast<float>(in.scroll())));
  }

  const fw::scene::Scene& scene_;
  std::string mode_;
  int width_, height_;
  std::uint64_t resizeEvery_, modeEvery_;
  std::uint64_t lastModeSwitch_ = 0;
  std::vector<std::string> modesShown_;
  fw::render::OrbitCamera home_, orbit_;
  std::optional<fw::render::GpuScene> gpuScene_;
  std::unique_ptr<fw::render::Renderer> renderer_;
  testbed::ViewColliders colliders_;
  fw::scene::Camera camera_;
  std::uint32_t frameIndex_ = 0;
  int targetBuilds_ = 0;
  std::uint64_t lastResize_ = 0;
  int nextSize_ = 0;
};

/// The command line of `testbed view` (its frame has no --view: the keys pick it).
struct ViewArgs {
  testbed::FrameArgs frame;
  std::uint32_t frames = 0;
  std::uint64_t resizeEvery = 0, modeEvery = 0;
  testbed::DeviceArgs device;
  testbed::ColliderArgs colliders;
};

int runView(const ViewArgs& args) {
  const auto frames = args.frames;
  const auto resizeEvery = args.resizeEvery;
  const fw::scene::Scene scene = testbed::loadScene(args.frame.scene, args.frame.strict);
  const testbed::FrameSettings frame = testbed::resolveFrame(args.frame, scene.render);
  const int width = static_cast<int>(frame.width);
  const int height = static_cast<int>(frame.height);
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0')) {
    throw testbed::UsageError(
        "no display (neither DISPLAY nor WAYLAND_DISPLAY is set): this command opens a window; on a machine "
        "without a screen run it under a virtual X server: xvfb-run -a testbed view " +
        args.frame.scene + " ...");
  }
  fw::core::RunOptions options;
  options.frames = frames;
  options.deviceName = args.device.device;
  options.validation = args.device.validation;

  SceneViewer viewer(scene, frame.mode, width, height, resizeEvery, args.modeEvery, args.colliders);
  viewer.run(options);
  std::string shown;
  for (const std::string& m : viewer.modesShown()) shown += (shown.empty() ? "" : " ") + m;
  std::printf("testbed view: modes shown: %s\n", shown.c_str());
  const std::uint32_t messages = viewer.context().validationMessageCount();
  std::printf("testbed view: %llu frames, swapchain objects built %d time(s), %u validation message(s)\n",
              static_cast<unsigned long long>(viewer.frameCount()), viewer.targetBuilds(), messages);
  return messages > 0 ? testbed::kExitCheckFailed : testbed::kExitOk;
}

/// `testbed view`: its line in `testbed --help` and its own --help.
const testbed::CommandText kHelp{
    "view", "the scene in a window (any render mode, orbit camera); --frames N for tests", "SCENE.json [options]",
    "Opens a window and draws SCENE.json every frame with the renderer of --mode through the\n"
    "window's swapchain (resizable); the title names the mode, the view and the collider\n"
    "wireframes' state (C: on or off, X: depth mode). The scene's world steps every frame.\n"
    "Needs a display: on a machine without one, run it under\n"
    "`xvfb-run -a testbed view ...`.\n\n" +
        std::string(kKeysHelp) +
        "\nexit: 0; 1 if the validation layer reported any message (--validation or\n"
        "TESTBED_VALIDATION=1); 2 on bad input or when no display is available."};

}  // namespace

void testbed::addViewCommand(CLI::App& program, int& exitStatus) {
  const auto [cmd, args] = addCommand(program, kHelp, exitStatus, &runView);
  addFrameOptions(*cmd, args->frame, "the scene to show", "window", /*withView=*/false);
  cmd->add_option("--mode-every", args->modeEvery,
                  "switch to the next built mode every K frames, as the M key does (tests every mode in a window)")
      ->type_name("K")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000000));
  cmd->add_option("--frames", args->frames, "stop after N frames (for tests; default: until the window is closed)")
      ->type_name("N")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000000));
  cmd->add_option("--resize-every", args->resizeEvery,
                  "resize the window every K frames, cycling through three sizes (tests swapchain rebuilds)")
      ->type_name("K")
      ->capture_default_str()
      ->check(CLI::Range(0, 1000000000));
  addDeviceOptions(*cmd, args->device, "makes the exit status 1");
  addColliderOptions(*cmd, args->colliders, "start with the collider wireframes on (the C key toggles them)",
                     "start with the debugger's panel shown (the F1 key toggles it)");
  addStrictOption(*cmd, args->frame.strict);
}
