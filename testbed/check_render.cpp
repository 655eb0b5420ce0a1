// `testbed check-render SCENE.json [--mode MODE] [--view VIEW] [--width W --height H] [--keep DIR]
// [--device NAME]`: renders the frame on the Vulkan device and with the CPU shading reference, then
// compares them pixel by pixel (oracle/cpu_shading/compare.hpp: pixels compared, coverage
// mismatches, share within 2 steps, largest difference, PSNR; DESIGN.md's tolerance, or a tighter one
// with --steps / --min-within / --max-mismatch). On failure,
// and always with --keep, writes <stem>-result.png, -reference.png and -diff.png (a heat-map).
// Exit 0 within tolerance, 1 over it, 2 on bad input.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "args.hpp"
#include "command.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/offscreen.hpp"
#include "fw/scene/scene.hpp"
#include "oracle/cpu_shading/compare.hpp"
#include "oracle/cpu_shading/reference.hpp"

namespace {

namespace ref = oracle::cpu_shading;

const std::vector<std::string> kModes = {"forward", "deferred", "deferred-subpass", "deferred-volumes", "deferred-tiled"};

int runCheckRender(std::span<const std::string> argv) {
  testbed::Args args("check-render", "SCENE.json [options]",
                     "Renders SCENE.json on the Vulkan device (lavapipe by default) and with the CPU shading reference,\n"
                     "then compares them: per pixel the largest channel difference in 8-bit steps. Passes when at\n"
                     "least 99.5% of covered pixels are within 2 steps and coverage mismatches (background in one\n"
                     "image only) are at most 0.2% of covered pixels. On failure, or always with --keep, writes the\n"
                     "result, the reference and a difference heat-map as PNGs.");
  args.positional("SCENE.json", "the scene to check");
  args.option("mode", "MODE", "forward|deferred|deferred-subpass|deferred-volumes|deferred-tiled (default: the scene's)");
  args.option("view", "VIEW", "composite|albedo|normal|position|depth (default: the scene's render.view)");
  args.option("width", "W", "image width in pixels (default: the scene's render.width)");
  args.option("height", "H", "image height in pixels (default: the scene's render.height)");
  args.option("keep", "DIR", "always write the three PNGs into DIR (default: only on failure, into ./check-render)");
  args.option("device", "NAME", "use the first Vulkan device whose name contains NAME (default: automatic)");
  args.flag("validation", "turn on the Khronos validation layer; any message fails the command");
  args.option("steps", "N", "a tighter tolerance: a covered pixel is within when its difference is <= N steps", "2");
  args.option("min-within", "PERCENT", "a tighter tolerance: required share of covered pixels within", "99.5");
  args.option("max-mismatch", "PERCENT", "a tighter tolerance: allowed coverage mismatches", "0.2");
  if (!args.parse(argv)) return testbed::kExitOk;
  ref::Tolerance tolerance;
  tolerance.steps = static_cast<int>(args.getInt("steps", 0, 2));
  tolerance.minWithinShare = args.getDouble("min-within", 99.5, 100.0) / 100.0;
  tolerance.maxMismatchShare = args.getDouble("max-mismatch", 0.0, 0.2) / 100.0;

  const std::filesystem::path file = args.positionalValue(0);
  const fw::scene::Scene scene = fw::scene::loadScene(file);
  const std::string viewName = args.has("view") ? args.getChoice("view", ref::viewNames()) : scene.render.view;
  const auto& gpuViews = fw::render::debugViewNames();
  if (std::find(gpuViews.begin(), gpuViews.end(), viewName) == gpuViews.end()) {
    throw testbed::UsageError("view '" + viewName + "' exists in the reference but not in this build's renderer");
  }
  std::string mode = args.has("mode") ? args.getChoice("mode", kModes) : scene.render.mode;
  if (mode != "forward") {
    if (args.has("mode")) throw testbed::UsageError("mode '" + mode + "': this build's renderer has only 'forward'");
    std::fprintf(stderr, "testbed check-render: note: the scene asks for '%s'; this build renders forward\n",
                 mode.c_str());
    mode = "forward";
  }
  ref::Options options;
  options.width = args.has("width") ? static_cast<std::uint32_t>(args.getInt("width", 1, 16384)) : scene.render.width;
  options.height = args.has("height") ? static_cast<std::uint32_t>(args.getInt("height", 1, 16384)) : scene.render.height;
  options.fromGBuffer = mode != "forward";
  const ref::View view = ref::parseView(viewName);
  options.lighting = view == ref::View::Composite;

  fw::render::Image8 gpu = fw::render::renderOffscreen(scene, options.width, options.height,
                                                       fw::render::parseDebugView(viewName),
                                                       args.getOptional("device").value_or(""), args.flagSet("validation"));
  const ref::Frame frame = ref::renderReference(scene, options);
  const ref::Image8 reference = ref::viewImage(frame, view);
  const ref::Image8 result{gpu.width, gpu.height, std::move(gpu.rgba)};
  const ref::Comparison comparison =
      ref::compareImages(result, reference, frame.coverage, ref::clearColor8(scene.render.clearColor), tolerance);
  std::printf("%s %s %s %ux%u: %s\n", file.filename().string().c_str(), mode.c_str(), viewName.c_str(), options.width,
              options.height, comparison.summary().c_str());
  if (!comparison.passes() || args.has("keep")) {
    const std::filesystem::path dir = args.getOptional("keep").value_or("check-render");
    const std::string stem = file.stem().string() + "-" + mode + "-" + viewName;
    const ref::ComparisonFiles files = ref::writeComparisonImages(dir, stem, result, reference, comparison);
    std::printf("wrote %s, %s, %s\n", files.result.string().c_str(), files.reference.string().c_str(),
                files.diff.string().c_str());
  }
  return comparison.passes() ? testbed::kExitOk : testbed::kExitCheckFailed;
}

}  // namespace

TESTBED_COMMAND("check-render", "renders on the GPU and with the CPU reference and compares them pixel by pixel",
                runCheckRender);
