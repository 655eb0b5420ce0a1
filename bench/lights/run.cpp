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
#include <optional>

#include "bench_scene.hpp"
#include "cull_stats.hpp"
#include "floor.hpp"
#include "fw/base/error.hpp"
#include "fw/core/context.hpp"
#include "fw/core/format.hpp"
#include "fw/core/offscreen_target.hpp"
#include "fw/core/pass_timer.hpp"
#include "fw/gpu/render_pass.hpp"
#include "fw/render/deferred_renderer.hpp"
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

constexpr double kOutputBytesPerPixel = 4.0;  // the R8G8B8A8_UNORM target, written once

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
  std::optional<DevicePeak> peak;  // the floor's figures, if known
  double gbufferBytesPerPixel = 0.0;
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

/// The bytes per pixel the lighting reads from the G-buffer: its colour attachments (position,
/// normal, albedo), in the formats the deferred renderers use on this device.
double gbufferBytesPerPixel(const fw::core::Context& context) {
  const fw::gpu::RenderPassDesc d =
      fw::gpu::presetDesc(context, fw::gpu::RenderPassPreset::GBuffer, VK_FORMAT_UNDEFINED, glm::vec4(0.0f));
  double bytes = 0.0;
  for (const std::uint32_t k : {fw::render::DeferredRenderer::kPosition, fw::render::DeferredRenderer::kNormal,
                                fw::render::DeferredRenderer::kAlbedo})
    bytes += fw::core::texelSize(d.attachments.at(k).format);
  return bytes;
}

/// The view of `size` for `sweep`: the depth-complexity scene or the floor scene.
View makeView(const Bench& bench, Size size, const std::string& sweep) {
  auto [scene, box] = sweep == "depth-complexity"
                          ? benchDeepScene(bench.options.seed, bench.options.assets)
                          : benchScene(double(size.width) / size.height, bench.options.seed, bench.options.assets);
  View view{std::move(scene), box, {}, {}, {}, nullptr};
  // The G-buffer of this view: the CPU reference's, as the GPU stores it.
  view.refOptions.width = size.width;
  view.refOptions.height = size.height;
  view.refOptions.fromGBuffer = true;
  view.refOptions.lighting = false;
  view.frame = ref::renderReference(view.scene, view.refOptions);
  view.covered = coveredPixels(view.frame.gbuffer);
  std::fprintf(stderr, "bench-lights: %s %s: %zu of %u pixels covered, light box %.1f x %.1f x %.1f m\n",
               sweep == "depth-complexity" ? "deep scene" : "floor scene", sizeName(size).c_str(), view.covered.size(),
               size.width * size.height, box.hi.x - box.lo.x, box.hi.y - box.lo.y, box.hi.z - box.lo.z);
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
  const CullCounts culls = cullCounts(view.frame.gbuffer, view.scene.camera, lights, radius);
  std::fprintf(stderr,
               "bench-lights: %s %s N=%u: candidate lights per covered pixel: tile %.3g, cluster %.3g, lit %.3g\n",
               sweep.c_str(), sizeName(size).c_str(), count, culls.tile, culls.cluster, perPixel);
  for (const std::string& mode : options.modes) {
    Row row{bench.device,        mode, sweep, size, count,      radius,       perPixel,
            view.covered.size(), {},   {},    {},   culls.tile, culls.cluster};
    if (mode == kKernel) {
      timeKernel(bench, view, row);
    } else {
      timeRenderer(bench, view, mode, row);
    }
    std::string passes;
    for (const auto& [name, ms] : row.timing.passes) passes += " " + name + " " + number(ms, 4) + " ms";
    if (bench.peak) {
      const double pixels = double(size.width) * size.height;
      row.floorMs = lightingFloor(*bench.peak, pixels, bench.gbufferBytesPerPixel, kOutputBytesPerPixel,
                                  double(view.covered.size()) * perPixel)
                        .ms();
      passes += "; floor " + number(*row.floorMs, 3) + " ms, lighting x" + number(*row.vsFloor(), 3);
    }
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

/// The floor of every point of this run and each mode's ratio to it, on stdout (or why there is none).
void printFloors(const Bench& bench) {
  if (!bench.peak) {
    std::printf("floor: no peak figures for this device: pass --bandwidth-gbs and --peak-gflops\n");
    return;
  }
  const DevicePeak& p = *bench.peak;
  std::printf(
      "floor: G-buffer %.4g B/px read once + %.4g B/px written once at %.4g GB/s, %.4g FP32 operations per "
      "lit light-pixel at %.4g GFLOPS (%s)\n",
      bench.gbufferBytesPerPixel, kOutputBytesPerPixel, p.bandwidthGBs, kFlopsPerPair, p.fp32Gflops, p.source.c_str());
  std::printf("%-18s %-16s %-9s %8s %10s %10s %10s %10s %9s\n", "mode", "sweep", "size", "lights", "lights/px",
              "memory ms", "arith ms", "lighting", "x floor");
  for (const Row& r : bench.rows) {
    const Floor f = lightingFloor(p, double(r.size.width) * r.size.height, bench.gbufferBytesPerPixel,
                                  kOutputBytesPerPixel, double(r.covered) * r.lightsPerPixel);
    std::printf("%-18s %-16s %-9s %8u %10.3g %10.4g %10.4g %10.4g %9.3g\n", r.mode.c_str(), r.sweep.c_str(),
                sizeName(r.size).c_str(), r.lights, r.lightsPerPixel, f.memoryMs, f.arithmeticMs, r.shadingMs(),
                r.vsFloor().value_or(0.0));
  }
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
  nlohmann::json withFloor = settings;
  withFloor["gbuffer_bytes_per_pixel"] = bench.gbufferBytesPerPixel;
  withFloor["output_bytes_per_pixel"] = kOutputBytesPerPixel;
  withFloor["flops_per_pair"] = kFlopsPerPair;
  if (bench.peak) {
    withFloor["bandwidth_gbs"] = bench.peak->bandwidthGBs;
    withFloor["peak_gflops"] = bench.peak->fp32Gflops;
    withFloor["peak_source"] = bench.peak->source;
  }
  const fs::path outDir = o.out;
  writeJson(outDir / "lights.json", bench.allRows(), withFloor);
  const std::size_t pngs = writeTablesAndPlots(outDir);
  std::printf("device: %s\n", bench.device.c_str());
  printFloors(bench);
  std::printf("wrote lights.csv, lights.json, lights.md and %zu plot(s) in %s\n", pngs, outDir.string().c_str());
}

}  // namespace

const std::vector<std::string>& sweepNames() {
  static const std::vector<std::string> names = {"fixed-radius", "fixed-coverage", "surface-coverage",
                                                 "depth-complexity"};
  return names;
}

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
  bench.peak = devicePeak(bench.device, options.bandwidthGBs, options.peakGflops);
  bench.gbufferBytesPerPixel = gbufferBytesPerPixel(context);
  std::fprintf(stderr, "bench-lights: device %s\n", bench.device.c_str());
  for (const Size size : options.sizes) {
    std::optional<View> floorView, deepView;  // made on first use: the sweeps' two scenes
    for (const std::string& sweep : options.sweeps) {
      std::optional<View>& view = sweep == "depth-complexity" ? deepView : floorView;
      if (!view) view.emplace(makeView(bench, size, sweep));
      for (const std::uint32_t count : options.counts) runPoint(bench, *view, size, sweep, count);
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
