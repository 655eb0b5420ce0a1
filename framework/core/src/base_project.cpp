// fw::core::BaseProject: the course's lifecycle over Window, Context, RenderTarget and FrameLoop.
#include "fw/core/base_project.hpp"

#include <charconv>
#include <cstdio>
#include <cstring>
#include <string_view>

namespace fw::core {

std::optional<RunOptions> parseRunOptions(int argc, const char* const* argv) {
  RunOptions options;
  const char* program = argc > 0 && argv[0] != nullptr ? argv[0] : "sample";
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    auto value = [&](const char* name) -> std::string_view {
      if (i + 1 >= argc) throw Error(std::string(name) + " needs a value (see --help)");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      std::printf(
          "usage: %s [--offscreen] [--frames N] [--device NAME] [--validation]\n"
          "  --offscreen      render without a window (offscreen images; CI, lavapipe)\n"
          "  --frames N       stop after N frames (default: until the window is closed; offscreen: 1)\n"
          "  --device NAME    use the Vulkan device whose name contains NAME (e.g. llvmpipe)\n"
          "  --validation     turn on the Khronos validation layer (also TESTBED_VALIDATION=1)\n"
          "  --help           this text\n",
          program);
      return std::nullopt;
    } else if (arg == "--offscreen") {
      options.offscreen = true;
    } else if (arg == "--validation") {
      options.validation = true;
    } else if (arg == "--frames") {
      const std::string_view v = value("--frames");
      std::uint32_t n = 0;
      const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
      if (ec != std::errc() || end != v.data() + v.size())
        throw Error("--frames expects a non-negative integer, got '" + std::string(v) + "'");
      options.frames = n;
    } else if (arg == "--device") {
      options.deviceName = std::string(value("--device"));
      if (options.deviceName.empty()) throw Error("--device expects a device name (part of it is enough)");
    } else {
      throw Error("unknown option '" + std::string(arg) + "' (see --help)");
    }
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
    while (frames == 0 ? !shouldClose() : framesDrawn_ < frames) drawFrame();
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
  if (windowWidth <= 0 || windowHeight <= 0) throw Error("setWindowParameters: windowWidth and windowHeight must be positive");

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
  if (window_) Window::pollEvents();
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

  const auto now = std::chrono::steady_clock::now();
  deltaTime_ = framesDrawn_ == 0 ? 0.0 : std::chrono::duration<double>(now - lastFrame_).count();
  lastFrame_ = now;
  updateUniformBuffer(frame->frameIndex);
  populateCommandBuffer(frame->cmd, frame->imageIndex);
  frameLoop_->endFrame(*frame);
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

bool BaseProject::shouldClose() const { return window_ != nullptr && window_->shouldClose(); }

float BaseProject::aspectRatio() const {
  const VkExtent2D e = target_->extent();
  return e.height == 0 ? 1.0f : static_cast<float>(e.width) / static_cast<float>(e.height);
}

double BaseProject::time() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace fw::core
