// fw::core::BaseProject: the application lifecycle of the course framework (its starter base class), so a sample is one
// readable file. It owns the window, the Context, the render target and the frame loop; the
// sample owns its pipelines, render passes, descriptors and draws.
//
//   class MySample : public fw::core::BaseProject {
//     void setWindowParameters() override { windowWidth = 800; windowHeight = 600; windowTitle = "My sample"; }
//     void localInit() override { /* models, textures, descriptor set layouts */ }
//     void pipelinesAndDescriptorSetsInit() override { /* render pass, framebuffers, pipelines, sets */ }
//     void pipelinesAndDescriptorSetsCleanup() override { /* what the above created */ }
//     void localCleanup() override { /* what localInit created */ }
//     void onFrame() override { /* input(), game logic, move instances: runs before each frame */ }
//     void populateCommandBuffer(VkCommandBuffer cmd, std::uint32_t imageIndex) override { ... }
//     void updateUniformBuffer(std::uint32_t frameIndex) override { ... }
//   };
//   int main(int argc, char** argv) {
//     auto options = fw::core::parseRunOptions(argc, argv);   // the flags of docs/samples.md
//     if (!options) return 0;                                 // --help was printed
//     MySample app; app.run(*options);                        // never copy run(): use onFrame()
//   }
//
// Call order: setWindowParameters, (window, Context, target, frame loop), localInit,
// pipelinesAndDescriptorSetsInit, then per frame onFrame (input already polled),
// updateUniformBuffer + populateCommandBuffer;
// when the target's images are recreated (window resized): pipelinesAndDescriptorSetsCleanup,
// onResize, pipelinesAndDescriptorSetsInit (the course's behaviour); at the end
// pipelinesAndDescriptorSetsCleanup, localCleanup. The Context lives until the BaseProject is
// destroyed, so RAII members of the sample (destroyed first) may still use it.
#pragma once

#include <vulkan/vulkan.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/vec4.hpp>

#include "fw/core/benchmark_report.hpp"
#include "fw/core/context.hpp"
#include "fw/core/frame_loop.hpp"
#include "fw/core/input_script.hpp"
#include "fw/core/offscreen_target.hpp"
#include "fw/core/render_target.hpp"
#include "fw/core/window_target.hpp"

namespace fw::core {

/// How a sample runs; parseRunOptions fills it from the command line (docs/samples.md "Flags").
struct RunOptions {
  bool offscreen = false;    ///< render into offscreen images, no window (CI, lavapipe)
  std::uint32_t frames = 0;  ///< frames to render; 0 = until the window is closed (offscreen: 1, benchmark: 100)
  std::string deviceName;    ///< substring of the Vulkan device name; empty = automatic choice
  bool validation = false;   ///< turn on the Khronos validation layer (also TESTBED_VALIDATION=1)
  /// Offscreen: keep the last frame for the sample to write there (lastFrame()); empty = none.
  std::filesystem::path out;
  /// Replay this input script (InputScript, docs/formats.md) instead of the window's input; empty = none.
  std::filesystem::path input;
  std::string mode;             ///< the render mode to start in (docs/render-modes.md); empty = the sample's
  std::filesystem::path scene;  ///< the scene JSON; empty = the sample's own
  std::uint32_t width = 0;      ///< frame width in pixels; 0 = the sample's windowWidth
  std::uint32_t height = 0;     ///< frame height in pixels; 0 = the sample's windowHeight
  /// Time every frame (PassTimer per pass, CPU frame time) for benchmarkReport(); frames wait for the GPU.
  bool benchmark = false;
  std::filesystem::path benchmarkJson;  ///< with benchmark: also write the report there as JSON; empty = none
};

/// What a sample's --help says besides the flags.
struct RunOptionsHelp {
  std::string description;         ///< what the sample teaches (first paragraph of --help)
  std::string keys;                ///< its keys, one per line (printed after the flags)
  std::vector<std::string> modes;  ///< the values --mode accepts; empty = any
};

/// Parses `--offscreen`, `--frames N`, `--out FILE`, `--input FILE`, `--mode M`, `--scene FILE`,
/// `--width W`, `--height H`, `--device NAME`, `--validation`, `--benchmark`, `--json FILE`, `--help`
/// with CLI11. Returns nullopt after printing the help for --help; throws fw::Error naming the flag
/// on an unknown option or a bad value (--out without --offscreen, --json without --benchmark).
[[nodiscard]] std::optional<RunOptions> parseRunOptions(int argc, const char* const* argv,
                                                        const RunOptionsHelp& help = {});

class BaseProject {
 public:
  BaseProject();
  virtual ~BaseProject();
  BaseProject(const BaseProject&) = delete;
  BaseProject& operator=(const BaseProject&) = delete;

  /// init + frames until done (or window closed) + cleanup.
  void run(const RunOptions& options);

  // The steps of run(), public so tests and tools can drive frames one at a time.
  /// Creates window (unless offscreen), Context, target and frame loop, then calls localInit and
  /// pipelinesAndDescriptorSetsInit.
  void init(const RunOptions& options);
  /// Processes window events and renders one frame; false when the frame was skipped (minimised).
  bool drawFrame();
  /// Waits for the device, then calls pipelinesAndDescriptorSetsCleanup and localCleanup.
  void cleanup();
  /// True when the window was asked to close (never offscreen).
  [[nodiscard]] bool shouldClose() const;

  /// The Vulkan context (valid after init until destruction).
  [[nodiscard]] const Context& context() const { return *context_; }
  /// What populateCommandBuffer draws into (framebuffers: one per target().imageView(i)).
  [[nodiscard]] RenderTarget& target() const { return *target_; }
  /// The offscreen target, or nullptr in a window.
  [[nodiscard]] OffscreenTarget* offscreenTarget() const { return offscreen_; }
  /// The GLFW window, or nullptr offscreen.
  [[nodiscard]] GLFWwindow* window() const { return window_ ? window_->handle() : nullptr; }
  /// The Window wrapper (resize, iconify), or nullptr offscreen.
  [[nodiscard]] Window* windowObject() const { return window_.get(); }
  /// Current target size in pixels.
  [[nodiscard]] VkExtent2D extent() const { return target_->extent(); }
  /// width / height of the target (for projection matrices).
  [[nodiscard]] float aspectRatio() const;
  /// Seconds since init(); with a fixed time step, frameCount() * kFixedFrameSeconds instead.
  [[nodiscard]] double time() const;
  /// Seconds between the last two frames (0 on the first); kFixedFrameSeconds with a fixed time step.
  [[nodiscard]] double deltaTime() const { return deltaTime_; }
  /// The frame length of a fixed time step (offscreen or scripted runs).
  static constexpr double kFixedFrameSeconds = 1.0 / 60.0;
  /// True when time comes from the frame index, not the wall clock: offscreen or with an input
  /// script, so that two runs of the same script draw the same frames.
  [[nodiscard]] bool fixedTimeStep() const { return options_.offscreen || script_.has_value(); }
  /// Frames rendered so far.
  [[nodiscard]] std::uint64_t frameCount() const { return framesDrawn_; }
  /// Frames in flight (size of per-frame resources such as uniform buffers).
  [[nodiscard]] std::uint32_t framesInFlight() const { return frameLoop_->framesInFlight(); }
  /// The options init() was given.
  [[nodiscard]] const RunOptions& runOptions() const { return options_; }
  /// Keyboard, mouse and scroll of this frame: the input script's with --input, else the window's
  /// (all idle offscreen).
  [[nodiscard]] const InputState& input() const;
  /// With RunOptions::benchmark: the timer to hand to the renderers (Renderer::setPassTimer); BaseProject
  /// begins it before populateCommandBuffer and reads it after each frame. nullptr otherwise.
  [[nodiscard]] PassTimer* passTimer() const { return passTimer_.get(); }
  /// With RunOptions::benchmark: the passes of the last frame drawn (empty before it and without it).
  [[nodiscard]] const std::vector<PassTime>& lastPassTimes() const { return lastPasses_; }
  /// With RunOptions::benchmark, after run(): the timed frames' report (the first frame is a warm-up),
  /// with reportSettings() as its settings.
  [[nodiscard]] BenchmarkReport benchmarkReport() const;
  /// What the sample adds to its benchmark report (e.g. {"mode", "deferred-tiled"}, {"lights", "64"}).
  [[nodiscard]] virtual std::vector<std::pair<std::string, std::string>> reportSettings() const { return {}; }
  /// After run() offscreen with RunOptions::out set: the last frame as RGBA8 rows, top row first
  /// (empty otherwise). The sample writes it (e.g. fw::scene::writePng(options.out, ...)).
  [[nodiscard]] const std::vector<std::uint8_t>& lastFrame() const { return lastPixels_; }

 protected:
  // ---- set in setWindowParameters() ----
  int windowWidth = 800;                         ///< window / offscreen width in pixels
  int windowHeight = 600;                        ///< window / offscreen height in pixels
  std::string windowTitle = "testbed";           ///< window title
  glm::vec4 clearColor{0.0f, 0.0f, 0.0f, 1.0f};  ///< background colour for the sample's render pass

  /// Sets windowWidth, windowHeight, windowTitle and clearColor. Called first.
  virtual void setWindowParameters() {}
  /// Creates what lives for the whole run (models, textures, descriptor set layouts).
  virtual void localInit() {}
  /// Creates what depends on the target's images (render passes, framebuffers, pipelines, sets).
  virtual void pipelinesAndDescriptorSetsInit() {}
  /// Destroys what pipelinesAndDescriptorSetsInit created.
  virtual void pipelinesAndDescriptorSetsCleanup() {}
  /// Destroys what localInit created.
  virtual void localCleanup() {}
  /// Records the frame's commands for target image `imageIndex` (the buffer is already begun).
  virtual void populateCommandBuffer(VkCommandBuffer cmd, std::uint32_t imageIndex) = 0;
  /// The per-frame hook: runs once per drawFrame() after input was polled, before a target image is
  /// acquired (also while minimised): read input(), run game logic, move instances, resize or close
  /// the window. deltaTime() is already this frame's.
  virtual void onFrame() {}
  /// Updates per-frame data of frame slot `frameIndex` (uniform buffers), once an image is acquired.
  virtual void updateUniformBuffer(std::uint32_t /*frameIndex*/) {}
  /// Called after the target's images were recreated, between cleanup and init of the pipelines.
  virtual void onResize() {}

 private:
  RunOptions options_;
  // Declaration order is destruction order reversed: frame loop, target, context, window.
  std::unique_ptr<Window> window_;
  std::unique_ptr<Context> context_;
  std::unique_ptr<RenderTarget> target_;
  OffscreenTarget* offscreen_ = nullptr;
  std::unique_ptr<FrameLoop> frameLoop_;
  std::uint64_t generation_ = 0;
  std::uint64_t framesDrawn_ = 0;
  std::uint32_t lastImage_ = 0;
  std::vector<std::uint8_t> lastPixels_;
  bool initialised_ = false;
  bool pipelinesAlive_ = false;
  std::chrono::steady_clock::time_point start_{};
  std::chrono::steady_clock::time_point lastFrame_{};
  double deltaTime_ = 0.0;
  std::optional<InputScript> script_;  // --input
  InputState scriptedInput_;           // what the script says this frame
  std::unique_ptr<PassTimer> passTimer_;
  std::vector<double> benchmarkCpuMs_;                  // per timed frame
  std::vector<std::vector<PassTime>> benchmarkPasses_;  // per timed frame
  std::vector<PassTime> lastPasses_;                    // the last frame's (lastPassTimes)
};

}  // namespace fw::core
