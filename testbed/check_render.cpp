// `testbed check-render SCENE.json [--mode MODE] [--view VIEW] [--width W --height H] [--keep DIR]
// [--device NAME] [--result PNG]`: renders the frame on the Vulkan device (or reads --result) and
// with the CPU shading reference, then compares them pixel by pixel (oracle/cpu_shading/compare.hpp:
// pixels compared, coverage mismatches, share within 2 steps, largest difference, PSNR; the tolerance
// of docs/rendering.md, printed on its own line, or a tighter one with --steps / --min-within /
// --max-mismatch). On failure, and always with --keep, writes <stem>-result.png, -reference.png and
// -diff.png (a heat-map). Exit 0 within tolerance, 1 over it, 2 on bad input.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>

#include "command.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/offscreen.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/image_file.hpp"
#include "fw/scene/scene.hpp"
#include "options.hpp"
#include "oracle/cpu_shading/compare.hpp"
#include "oracle/cpu_shading/reference.hpp"

namespace {

namespace ref = oracle::cpu_shading;

/// The command line of `testbed check-render`.
struct CheckRenderArgs {
  testbed::FrameArgs frame;
  std::optional<std::string> keep;
  std::optional<std::string> result;  // --result: an image to check instead of the GPU's frame
  testbed::DeviceArgs device;
  // The defaults are the documented tolerance (docs/rendering.md), the one ref::Tolerance holds.
  int steps = ref::Tolerance{}.steps;
  double minWithin = 100.0 * ref::Tolerance{}.minWithinShare;      // percent
  double maxMismatch = 100.0 * ref::Tolerance{}.maxMismatchShare;  // percent
};

// The image to check: the frame rendered on the device, or the --result file (which must have the
// frame's size); `device` receives the device's name ("--result FILE" for a file).
fw::scene::Image8 resultImage(const CheckRenderArgs& args, const fw::scene::Scene& scene,
                              const testbed::FrameSettings& settings, std::string& device) {
  if (args.result) {
    fw::scene::DecodedImage file = fw::scene::decodeImage(*args.result);
    if (!file.failure.empty()) throw fw::Error("--result: cannot read '" + *args.result + "': " + file.failure);
    if (file.width != settings.width || file.height != settings.height) {
      throw fw::Error("--result: '" + *args.result + "' is " + std::to_string(file.width) + "x" +
                      std::to_string(file.height) + ", the frame " + std::to_string(settings.width) + "x" +
                      std::to_string(settings.height) + " (expected the same size; set --width/--height)");
    }
    device = "--result " + *args.result;
    return fw::scene::Image8{file.width, file.height, std::move(file.rgba)};
  }
  fw::render::RenderedImage gpu =
      fw::render::renderOffscreen(scene, settings.width, settings.height, fw::render::parseDebugView(settings.view),
                                  args.device.device, args.device.validation, settings.mode);
  device = gpu.device;
  return fw::scene::Image8{gpu.width, gpu.height, std::move(gpu.rgba)};
}

int runCheckRender(const CheckRenderArgs& args) {
  const std::filesystem::path file = args.frame.scene;
  const fw::scene::Scene scene = testbed::loadScene(file.string(), args.frame.strict);
  // A mode that is not built yet is refused by makeRenderer (fw::Error: exit 2, naming the built ones).
  const testbed::FrameSettings settings = testbed::resolveFrame(args.frame, scene.render);
  const std::string& viewName = settings.view;
  const std::string& mode = settings.mode;
  ref::Options options;
  options.width = settings.width;
  options.height = settings.height;
  options.fromGBuffer = mode != "forward";  // the deferred modes light their G-buffer's rounded values
  const ref::View view = ref::parseView(viewName);
  options.lighting = view == ref::View::Composite;
  const ref::Tolerance tolerance{args.steps, args.minWithin / 100.0, args.maxMismatch / 100.0};

  std::string device;
  const fw::scene::Image8 result = resultImage(args, scene, settings, device);
  const ref::ReferenceImage frame = ref::renderReference(scene, options);
  const fw::scene::Image8 reference = ref::viewImage(frame, view);
  const glm::u8vec3 clear = ref::clearColor8(scene.render.clearColor);
  ref::Comparison comparison = ref::compareImages(result, reference, frame.coverage, clear, tolerance);
  const char* interpolation = "unsnapped positions";
  if (!comparison.passes()) {  // the implementation may interpolate from the snapped positions (NVIDIA does)
    options.snappedInterpolation = true;
    const fw::scene::Image8 alternative = ref::viewImage(ref::renderReference(scene, options), view);
    comparison = ref::compareImages(result, reference, frame.coverage, clear, tolerance, &alternative);
    interpolation = "unsnapped or snapped positions (either, per channel)";
  }
  std::printf("device: %s\n", device.c_str());
  std::printf("tolerance: %s\n", tolerance.describe().c_str());
  std::printf("reference: attributes interpolated from the %s\n", interpolation);
  std::printf("%s %s %s %ux%u: %s\n", file.filename().string().c_str(), mode.c_str(), viewName.c_str(), options.width,
              options.height, comparison.summary().c_str());
  if (!comparison.passes() || args.keep) {
    const std::filesystem::path dir = args.keep.value_or("check-render");
    const std::string stem = file.stem().string() + "-" + mode + "-" + viewName;
    const ref::ComparisonFiles files = ref::writeComparisonImages(dir, stem, result, reference, comparison);
    std::printf("wrote %s, %s, %s\n", files.result.string().c_str(), files.reference.string().c_str(),
                files.diff.string().c_str());
  }
  return comparison.passes() ? testbed::kExitOk : testbed::kExitCheckFailed;
}

/// `testbed check-render`: its line in `testbed --help` and its own --help.
const testbed::CommandText kHelp{
    "check-render", "renders on the GPU and with the CPU reference and compares them pixel by pixel",
    "SCENE.json [options]",
    R"(Renders SCENE.json on the Vulkan device (lavapipe by default) and with the CPU shading reference,
then compares them: per pixel the largest channel difference in 8-bit steps. Passes when at
most max(0.5% of covered pixels, 1 pixel) are beyond 2 steps and coverage mismatches
(background in one image only) are at most max(0.2% of covered pixels, 1 pixel); prints that
tolerance on a line "tolerance: ...". With --result PNG it checks that image (of the frame's
size, e.g. another program's) instead of rendering. A deferred mode is compared with the
reference lit from the G-buffer's stored values (docs/rendering.md, "G-buffer"). On failure, or always
with --keep, writes the result, the reference and a difference heat-map as PNGs. Exit 0 within
tolerance, 1 over it.)"};

}  // namespace

void testbed::addCheckRenderCommand(CLI::App& program, int& exitStatus) {
  const auto [cmd, args] = addCommand(program, kHelp, exitStatus, &runCheckRender);
  addFrameOptions(*cmd, args->frame, "the scene to check");
  cmd->add_option("--keep", args->keep,
                  "always write the three PNGs into DIR (default: only on failure, into ./check-render)")
      ->type_name("DIR");
  addDeviceOptions(*cmd, args->device, "fails the command");
  cmd->add_option("--result", args->result,
                  "check this image (a PNG of the frame's size) instead of rendering the frame on the device")
      ->type_name("PNG");
  addStrictOption(*cmd, args->frame.strict);
  const CheckRenderArgs defaults;
  cmd->add_option("--steps", args->steps,
                  "a tighter tolerance: a covered pixel is within when its difference is <= N steps")
      ->type_name("N")
      ->check(CLI::Range(0, defaults.steps))
      ->capture_default_str();
  cmd->add_option("--min-within", args->minWithin,
                  "a tighter tolerance: required percentage of covered pixels within (100 allows none beyond)")
      ->type_name("PERCENT")
      ->check(CLI::Range(defaults.minWithin, 100.0))
      ->capture_default_str();
  cmd->add_option("--max-mismatch", args->maxMismatch,
                  "a tighter tolerance: allowed percentage of coverage mismatches (0 allows none)")
      ->type_name("PERCENT")
      ->check(CLI::Range(0.0, defaults.maxMismatch))
      ->capture_default_str();
}
