// bench::lights::run: per size the scene and its G-buffer, per sweep x count the lights, per mode
// one timed point; the rows written after every point and the tables and plots at the end.
#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "bench_scene.hpp"
#include "fw/base/error.hpp"
#include "fw/core/context.hpp"
#include "fw/core/offscreen_target.hpp"
#include "fw/core/pass_timer.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/renderer.hpp"
#include "lights_bench.hpp"
#include "rows.hpp"
#include "shade_kernel.hpp"

namespace bench::lights {

namespace {

namespace fs = std::filesystem;
namespace ref = oracle::cpu_shading;
using Clock = std::chrono::steady_clock;

/// One image size's view: the scene (its lights set per point), the light box, the CPU
/// reference's G-buffer (the lights do not change it) and its covered pixels.
struct View {
  fw::scene::Scene scene;
  LightBox box;
  ref::Options refOptions;
  ref::ReferenceImage frame;
  std::vector<std::uint32_t> covered;
  std::unique_ptr<ShadeKernel> kernel;  // when the modes name kKernel
};

/// The run's device, timer and rows (this run's and, with --append, an earlier run's).
struct Bench {
  const Options& options;
  fw::core::Context& context;
  fw::core::PassTimer& timer;
  std::string device;
  std::vector<Row> earlier, rows;
  bool kernelOk = true;
  Clock::time_point start = Clock::now();

  /// The earlier rows of points this run did not measure, then this run's.
  [[nodiscard]] std::vector<Row> allRows() const {
    std::vector<Row> all;
    for (const Row& old : earlier) {
      if (std::none_of(rows.begin(), rows.end(), [&](const Row& r) { return samePoint(r, old); })) all.push_back(old);
    }
    all.insert(all.end(), rows.begin(), rows.end());
    return all;
  }
};

View makeView(const Bench& bench, Size size) {
  auto [scene, box] = benchScene(double(size.width) / size.height, bench.options.seed, bench.options.assets);
  View view{std::move(scene), box, {}, {}, {}, nullptr};
  // The G-buffer of this view: the CPU reference's, as the GPU stores it.
  view.refOptions.width = size.width;
  view.refOptions.height = size.height;
  view.refOptions.fromGBuffer = true;
  view.refOptions.lighting = false;
  view.frame = ref::renderReference(view.scene, view.refOptions);
  view.covered = coveredPixels(view.frame.gbuffer);
  std::fprintf(stderr, "bench-lights: %s: %zu of %u pixels covered, light box %.1f x %.1f x %.1f m\n",
               sizeName(size).c_str(), view.covered.size(), size.width * size.height, box.hi.x - box.lo.x,
               box.hi.y - box.lo.y, box.hi.z - box.lo.z);
  const auto& modes = bench.options.modes;
  if (std::find(modes.begin(), modes.end(), kKernel) != modes.end()) {
    view.kernel = std::make_unique<ShadeKernel>(bench.context, view.frame.gbuffer, view.scene.camera.position,
                                                view.scene.lights.ambient);
  }
  return view;
}

/// Times the kernel at `view`'s current lights into `row`, and checks its sums against the CPU
/// reference lighting the same G-buffer in double (up to --check-budget light-pixels).
void timeKernel(Bench& bench, View& view, Row& row) {
  view.kernel->setLights(view.scene.lights.points);
  row.timing = fw::core::timeFrames(bench.options.frames, [&] {
    bench.context.submitImmediate([&](VkCommandBuffer cmd) {
      bench.timer.begin(cmd);
      view.kernel->record(cmd, bench.timer);
    });
    return bench.timer.read();
  });
  const std::size_t count = view.scene.lights.points.size();
  if (double(view.covered.size()) * double(count) > bench.options.checkBudget) return;
  ref::Options lit = view.refOptions;
  lit.lighting = true;
  const ref::ReferenceImage expected = ref::renderReference(view.scene, lit);
  const std::vector<glm::vec4> sums = view.kernel->sums();
  double worst = 0.0;
  for (const std::uint32_t i : view.covered) {
    const glm::dvec3 e = expected.linear[i];
    const double d = glm::length(glm::dvec3(glm::vec3(sums[i])) - e) / std::max(1.0, glm::length(e));
    worst = std::max(worst, d);
  }
  row.kernelMaxError = worst;
  if (worst > 1e-4 * (1.0 + std::sqrt(double(count)))) {
    std::fprintf(stderr, "bench-lights: the kernel's sums differ from the CPU reference by %.3g (relative)\n", worst);
    bench.kernelOk = false;
  }
}

/// Times render mode `mode` on `view`'s scene (with its current lights) into `row`.
void timeRenderer(Bench& bench, const View& view, const std::string& mode, Row& row) {
  const fw::render::GpuScene gpuScene(bench.context, view.scene);
  fw::core::OffscreenTarget target(bench.context, VkExtent2D{row.size.width, row.size.height}, 1,
                                   VK_FORMAT_R8G8B8A8_UNORM);
  const std::unique_ptr<fw::render::Renderer> renderer =
      fw::render::makeRenderer(mode, bench.context, gpuScene, target, {1, fw::render::DebugView::Composite});
  renderer->setPassTimer(&bench.timer);
  renderer->update(0, view.scene.camera);
  row.timing = fw::core::timeFrames(bench.options.frames, [&] {
    bench.context.submitImmediate([&](VkCommandBuffer cmd) {
      bench.timer.begin(cmd);
      renderer->record(cmd, 0, 0);
    });
    return bench.timer.read();
  });
  bench.context.waitIdle();
}

/// Every mode at one point (`sweep`, `count` lights) of `view`; the CSV rewritten after it.
void runPoint(Bench& bench, View& view, Size size, const std::string& sweep, std::uint32_t count) {
  const Options& options = bench.options;
  std::vector<fw::scene::PointLight> lights = drawLights(view.box, count, options.seed + count);
  const double radius =
      sweepRadius({options.radius, options.coverage}, sweep, view.box, lights, view.frame.gbuffer, view.covered);
  for (fw::scene::PointLight& light : lights) light.radius = static_cast<float>(radius);
  const double perPixel = lightsPerPixel(view.frame.gbuffer, view.covered, lights, radius);
  view.scene.lights.points = lights;
  for (const std::string& mode : options.modes) {
    Row row{bench.device, mode, sweep, size, count, radius, perPixel, view.covered.size(), {}, {}};
    if (mode == kKernel) {
      timeKernel(bench, view, row);
    } else {
      timeRenderer(bench, view, mode, row);
    }
    std::string passes;
    for (const auto& [name, ms] : row.timing.passes) passes += " " + name + " " + number(ms, 4) + " ms";
    std::fprintf(stderr, "bench-lights [%5.0f s] %-16s %-14s %s N=%-6u r=%-7.3g %6.3g lights/px: %u frames,%s\n",
                 std::chrono::duration<double>(Clock::now() - bench.start).count(), mode.c_str(), sweep.c_str(),
                 sizeName(size).c_str(), count, radius, perPixel, row.timing.frames, passes.c_str());
    bench.rows.push_back(std::move(row));
  }
  // Written after every point, so a run cut short keeps what it measured.
  writeCsv(fs::path(options.out) / "lights.csv", bench.allRows());
}

/// The tables and plots of `outDir`'s lights.json by bench/report.py (`--lights`); the number of
/// PNGs it wrote. Without python3, none: the CSV and JSON hold every figure.
std::size_t writeTablesAndPlots(const fs::path& outDir) {
  if (std::system("command -v python3 >/dev/null 2>&1") != 0) {
    std::fprintf(stderr,
                 "bench-lights: python3 not found: wrote lights.csv and lights.json; bench/report.py --lights %s "
                 "writes the tables and plots\n",
                 outDir.string().c_str());
    return 0;
  }
  const std::string command =
      "python3 '" + std::string(TESTBED_SOURCE_DIR) + "/bench/report.py' --lights '" + outDir.string() + "'";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw fw::Error("bench-lights: could not run " + command);
  unsigned long pngs = 0;
  const bool counted = std::fscanf(pipe, "%lu", &pngs) == 1;
  if (pclose(pipe) != 0 || !counted)
    throw fw::Error("bench-lights: bench/report.py --lights failed on " + outDir.string());
  return pngs;
}

/// lights.json over every row, then its tables and plots; the summary on stdout.
void writeResults(const Bench& bench) {
  const Options& o = bench.options;
  const fw::core::FramePolicy& f = o.frames;
  const nlohmann::json settings = {{"device", bench.device},      {"counts", o.countsText},
                                   {"sweeps", o.sweepsText},      {"radius", o.radius},
                                   {"coverage", o.coverage},      {"seed", o.seed},
                                   {"warmup", f.warmup},          {"min_frames", f.minFrames},
                                   {"slow_frames", f.slowFrames}, {"slow_frame_ms", f.slowFrameMs},
                                   {"max_seconds", f.maxSeconds}};
  const fs::path outDir = o.out;
  writeJson(outDir / "lights.json", bench.allRows(), settings);
  const std::size_t pngs = writeTablesAndPlots(outDir);
  std::printf("device: %s\nwrote lights.csv, lights.json, lights.md and %zu plot(s) in %s\n", bench.device.c_str(),
              pngs, outDir.string().c_str());
}

}  // namespace

std::vector<std::string> benchModes() {
  std::vector<std::string> modes = fw::render::builtRenderModes();
  modes.emplace_back(kKernel);
  return modes;
}

int run(const Options& options) {
  const fs::path outDir = options.out;
  std::vector<Row> earlier;  // --append: an earlier run's rows, less the points this run measures again
  if (options.append && fs::exists(outDir / "lights.csv")) earlier = readCsv(outDir / "lights.csv");
  fs::create_directories(outDir);

  fw::core::ContextOptions contextOptions;
  contextOptions.applicationName = "testbed bench-lights";
  contextOptions.deviceName = options.device;
  contextOptions.validation = options.validation;
  fw::core::Context context(contextOptions);
  fw::core::PassTimer timer(context);
  Bench bench{options, context, timer, context.deviceName(), std::move(earlier), {}};
  std::fprintf(stderr, "bench-lights: device %s\n", bench.device.c_str());
  for (const Size size : options.sizes) {
    View view = makeView(bench, size);
    for (const std::string& sweep : options.sweeps) {
      for (const std::uint32_t count : options.counts) runPoint(bench, view, size, sweep, count);
    }
  }
  writeResults(bench);
  context.waitIdle();
  if (context.validationMessageCount() > 0) {
    throw fw::Error("the validation layer reported " + std::to_string(context.validationMessageCount()) +
                    " message(s) (printed above)");
  }
  return bench.kernelOk ? 0 : 1;
}

}  // namespace bench::lights
