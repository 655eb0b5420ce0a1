// fw::core::BaseProject: the course's lifecycle over Window, Context, RenderTarget and FrameLoop.
#include "fw/core/base_project.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>

namespace fw::core {

std::optional<RunOptions> parseRunOptions(int argc, const char* const* argv) {
  RunOptions options;
  CLI::App app("A sample of the testbed framework: opens a window, or renders offscreen with --offscreen.",
               argc > 0 && argv[0] != nullptr ? argv[0] : "sample");
  app.add_flag("--offscreen", options.offscreen, "render without a window (offscreen images; CI, lavapipe)");
  app.add_option("--frames", options.frames, "stop after N frames (default: until the window is closed; offscreen: 1)")
      ->type_name("N");
  app.add_option("--out", options.out, "offscreen: keep the last frame for the sample to write as FILE (PNG)")
      ->type_name("FILE");
  app.add_option("--device", options.deviceName, "use the Vulkan device whose name contains NAME (e.g. llvmpipe)")
      ->type_name("NAME")
      ->check(CLI::Validator(
          [](const std::string& v) { return v.empty() ? std::string("expects a device name") : std::string(); },
          "NAME"));
  app.add_flag("--validation", options.validation, "turn on the Khronos validation layer (also TESTBED_VALIDATION=1)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    throw Error(std::string(e.what()) + " (see --help)");
  }
  return options;
}

BaseProject::BaseProject() = default;

// Nothing to call here: by now the sample's overrides are gone (virtual calls in a destructor
// reach the base), so run() does the cleanup, also when a hook throws. Members then go in
// reverse order: frame loop, target, Context, window.
BaseProject::~BaseProject() = default;

void BaseProject::run(const RunOptions& options) {
  init(options);
  const std::uint64_t frames = options.frames != 0 ? options.frames : (options.offscreen ? 1 : 0);
  try {
    // Until N frames are drawn or the window is closed (Esc, the close button), whichever comes first.
    while (!shouldClose() && (frames == 0 || framesDrawn_ < frames)) drawFrame();
    if (offscreen_ != nullptr && !options.out.empty() && framesDrawn_ > 0)
      lastPixels_ = offscreen_->readback(lastImage_);
  } catch (...) {
    try {
      cleanup();  // release the sample's objects before the Context goes
    } catch (...) {
    }
    throw;
  }
  cleanup();
}

void BaseProject::init(const RunOptions& options) {
  if (initialised_) throw Error("BaseProject::init called twice");
  options_ = options;
  setWindowParameters();
  if (windowWidth <= 0 || windowHeight <= 0)
    throw Error("setWindowParameters: windowWidth and windowHeight must be positive");

  ContextOptions contextOptions;
  contextOptions.applicationName = windowTitle;
  contextOptions.validation = options.validation;
  contextOptions.deviceName = options.deviceName;
  if (!options.offscreen) {
    window_ = std::make_unique<Window>(WindowOptions{windowWidth, windowHeight, windowTitle, true});
    contextOptions.instanceExtensions = Window::requiredInstanceExtensions();
    contextOptions.presentation = true;
    contextOptions.presentationSupport = &Window::presentationSupport;
  }
  context_ = std::make_unique<Context>(contextOptions);
  if (options.offscreen) {
    auto target = std::make_unique<OffscreenTarget>(
        *context_, VkExtent2D{static_cast<std::uint32_t>(windowWidth), static_cast<std::uint32_t>(windowHeight)});
    offscreen_ = target.get();
    target_ = std::move(target);
  } else {
    target_ = std::make_unique<WindowTarget>(*context_, *window_);
  }
  frameLoop_ = std::make_unique<FrameLoop>(*context_, *target_);
  generation_ = target_->generation();
  start_ = lastFrame_ = std::chrono::steady_clock::now();
  initialised_ = true;

  localInit();
  pipelinesAndDescriptorSetsInit();
  pipelinesAlive_ = true;
}

bool BaseProject::drawFrame() {
  if (!initialised_) throw Error("BaseProject::drawFrame before init");
  if (window_) window_->pollInput();
  const auto now = std::chrono::steady_clock::now();
  deltaTime_ = framesDrawn_ == 0 ? 0.0 : std::chrono::duration<double>(now - lastFrame_).count();
  lastFrame_ = now;
  onFrame();
  std::optional<Frame> frame = frameLoop_->beginFrame();

  if (target_->generation() != generation_) {
    // The course's behaviour on a resize: rebuild everything that depends on the images.
    context_->waitIdle();
    if (pipelinesAlive_) pipelinesAndDescriptorSetsCleanup();
    pipelinesAlive_ = false;
    onResize();
    pipelinesAndDescriptorSetsInit();
    pipelinesAlive_ = true;
    generation_ = target_->generation();
  }
  if (!frame) return false;

  updateUniformBuffer(frame->frameIndex);
  populateCommandBuffer(frame->cmd, frame->imageIndex);
  frameLoop_->endFrame(*frame);
  lastImage_ = frame->imageIndex;
  ++framesDrawn_;
  return true;
}

void BaseProject::cleanup() {
  if (!initialised_) return;
  initialised_ = false;
  context_->waitIdle();
  if (pipelinesAlive_) pipelinesAndDescriptorSetsCleanup();
  pipelinesAlive_ = false;
  localCleanup();
}

const InputState& BaseProject::input() const {
  static const InputState idle;  // offscreen: nothing is ever pressed
  return window_ ? window_->input() : idle;
}

bool BaseProject::shouldClose() const { return window_ != nullptr && window_->shouldClose(); }

float BaseProject::aspectRatio() const {
  const VkExtent2D e = target_->extent();
  return e.height == 0 ? 1.0f : static_cast<float>(e.width) / static_cast<float>(e.height);
}

double BaseProject::time() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace fw::core
