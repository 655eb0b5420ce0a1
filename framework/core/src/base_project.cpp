// fw::core::BaseProject: the course's lifecycle over Window, Context, RenderTarget and FrameLoop.
#include "fw/core/base_project.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <utility>

namespace fw::core {

namespace {
constexpr std::uint32_t kBenchmarkFrames = 100;  // --benchmark without --frames
constexpr std::uint32_t kMaxPassMarks = 32;      // PassTimer marks per frame
}  // namespace

namespace {
/// CLI11's check that a text option is not empty ("--device ''" is a mistake, not "automatic").
CLI::Validator nonEmpty(const char* what) {
  return CLI::Validator([what](const std::string& v) { return v.empty() ? std::string("expects ") + what : ""; }, "");
}
}  // namespace

std::optional<RunOptions> parseRunOptions(int argc, const char* const* argv, const RunOptionsHelp& help) {
  RunOptions options;
  CLI::App app(help.description.empty()
                   ? "A sample of the testbed framework: opens a window, or renders offscreen with --offscreen."
                   : help.description,
               argc > 0 && argv[0] != nullptr ? argv[0] : "sample");
  if (!help.keys.empty()) app.footer("keys:\n" + help.keys);
  CLI::Option* offscreen =
      app.add_flag("--offscreen", options.offscreen, "render without a window (offscreen images; CI, lavapipe)");
  app.add_option("--frames", options.frames,
                 "stop after N frames (default: until the window is closed; offscreen: 1; --benchmark: 100)")
      ->type_name("N")
      ->check(CLI::Range(1u, 1000000000u));
  app.add_option("--out", options.out, "offscreen: write the last frame to FILE (PNG)")
      ->type_name("FILE")
      ->needs(offscreen)
      ->check(nonEmpty("a file name"));
  app.add_option("--input", options.input,
                 "replay the input script FILE (JSON lines, docs/formats.md) instead of the keyboard and mouse")
      ->type_name("FILE")
      ->check(CLI::ExistingFile.description(""));
  CLI::Option* mode = app.add_option("--mode", options.mode, "the render mode to start in")->type_name("MODE");
  if (!help.modes.empty()) mode->check(CLI::IsMember(help.modes));
  app.add_option("--scene", options.scene, "the scene JSON (default: the sample's own)")
      ->type_name("FILE")
      ->check(CLI::ExistingFile.description(""));
  app.add_option("--width", options.width, "frame width in pixels (default: the sample's)")
      ->type_name("W")
      ->check(CLI::Range(1u, 16384u));
  app.add_option("--height", options.height, "frame height in pixels (default: the sample's)")
      ->type_name("H")
      ->check(CLI::Range(1u, 16384u));
  app.add_option("--device", options.deviceName, "use the Vulkan device whose name contains NAME (e.g. llvmpipe)")
      ->type_name("NAME")
      ->check(nonEmpty("a device name"));
  app.add_flag("--validation", options.validation, "turn on the Khronos validation layer (also TESTBED_VALIDATION=1)");
  CLI::Option* benchmark = app.add_flag(
      "--benchmark", options.benchmark,
      "time every frame: per-pass GPU times and the CPU frame time as median, p95, p99 (frames wait for the GPU)");
  app.add_option("--json", options.benchmarkJson, "with --benchmark: also write the report to FILE as JSON")
      ->type_name("FILE")
      ->needs(benchmark)
      ->check(nonEmpty("a file name"));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app.help().c_str());
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    throw Error(std::string(e.what()) + " (see --help)");
  }
  if (options.benchmark && options.frames == 0) options.frames = kBenchmarkFrames;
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
  if (options.width != 0) windowWidth = static_cast<int>(options.width);
  if (options.height != 0) windowHeight = static_cast<int>(options.height);
  if (!options.input.empty()) script_ = InputScript::load(options.input);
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
  if (options.benchmark) passTimer_ = std::make_unique<PassTimer>(*context_, kMaxPassMarks);
  generation_ = target_->generation();
  start_ = lastFrame_ = std::chrono::steady_clock::now();
  initialised_ = true;

  localInit();
  pipelinesAndDescriptorSetsInit();
  pipelinesAlive_ = true;
}

bool BaseProject::drawFrame() {
  if (!initialised_) throw Error("BaseProject::drawFrame before init");
  const auto now = std::chrono::steady_clock::now();
  if (window_) window_->pollInput();  // also with a script: the window still closes and resizes
  if (script_) script_->apply(framesDrawn_, scriptedInput_);
  const double wall = std::chrono::duration<double>(now - lastFrame_).count();
  deltaTime_ = framesDrawn_ == 0 ? 0.0 : (fixedTimeStep() ? kFixedFrameSeconds : wall);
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
  if (passTimer_) passTimer_->begin(frame->cmd);
  populateCommandBuffer(frame->cmd, frame->imageIndex);
  frameLoop_->endFrame(*frame);
  lastImage_ = frame->imageIndex;
  if (passTimer_) {
    // Note: the timestamps are read once the frame has finished, so benchmark frames do not overlap.
    frameLoop_->waitIdle();
    std::vector<PassTime> passes = passTimer_->read();
    lastPasses_ = passes;
    if (framesDrawn_ > 0) {  // frame 0 is a warm-up (first use of every pipeline)
      benchmarkCpuMs_.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - now).count());
      benchmarkPasses_.push_back(std::move(passes));
    }
  }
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
  if (script_) return scriptedInput_;
  return window_ ? window_->input() : idle;
}

BenchmarkReport BaseProject::benchmarkReport() const {
  if (!context_) throw Error("BaseProject::benchmarkReport before init");
  BenchmarkReport report =
      makeBenchmarkReport(context_->deviceName(), static_cast<std::uint32_t>(windowWidth),
                          static_cast<std::uint32_t>(windowHeight), benchmarkCpuMs_, benchmarkPasses_);
  report.settings = reportSettings();
  return report;
}

bool BaseProject::shouldClose() const { return window_ != nullptr && window_->shouldClose(); }

float BaseProject::aspectRatio() const {
  const VkExtent2D e = target_->extent();
  return e.height == 0 ? 1.0f : static_cast<float>(e.width) / static_cast<float>(e.height);
}

double BaseProject::time() const {
  if (fixedTimeStep()) return static_cast<double>(framesDrawn_) * kFixedFrameSeconds;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

}  // namespace fw::core
