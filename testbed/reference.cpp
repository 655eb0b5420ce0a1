// `testbed reference SCENE.json --out FILE.png [--view VIEW] [--mode MODE] [--width W --height H]`:
// the same frame as `testbed render`, from the CPU shading reference (oracle/cpu_shading: double
// precision, Vulkan's rasterisation rules, lighting.glsl's formula). Defaults come from the scene's
// "render" block. Exit 0, or 2 on bad input.
#include <chrono>
#include <cstdio>
#include <string>

#include "args.hpp"
#include "command.hpp"
#include "fw/scene/png.hpp"
#include "fw/scene/scene.hpp"
#include "oracle/cpu_shading/reference.hpp"

namespace {

namespace ref = oracle::cpu_shading;

const std::vector<std::string> kModes = {"forward", "deferred", "deferred-subpass", "deferred-volumes", "deferred-tiled"};

int runReference(std::span<const std::string> argv) {
  testbed::Args args("reference", "SCENE.json --out FILE.png [options]",
                     "Renders one frame of SCENE.json with the CPU shading reference (double precision, every core)\n"
                     "and writes it as an 8-bit RGBA PNG, with the same conventions as `testbed render`: composite\n"
                     "and albedo sRGB-encoded, the data views linear. The deferred modes light the G-buffer's\n"
                     "stored (half-float / 8-bit) values, forward the exact interpolated ones.");
  args.positional("SCENE.json", "the scene to render");
  args.option("out", "FILE.png", "where the image goes").required();
  args.option("view", "VIEW", "composite|albedo|normal|position|depth|specular (default: the scene's render.view)");
  args.option("mode", "MODE", "forward|deferred|deferred-subpass|deferred-volumes|deferred-tiled (default: the scene's)");
  args.option("width", "W", "image width in pixels (default: the scene's render.width)");
  args.option("height", "H", "image height in pixels (default: the scene's render.height)");
  if (!args.parse(argv)) return testbed::kExitOk;

  const fw::scene::Scene scene = fw::scene::loadScene(args.positionalValue(0));
  const std::string viewName = args.has("view") ? args.getChoice("view", ref::viewNames()) : scene.render.view;
  const ref::View view = ref::parseView(viewName);
  const std::string mode = args.has("mode") ? args.getChoice("mode", kModes) : scene.render.mode;
  ref::Options options;
  options.width = args.has("width") ? static_cast<std::uint32_t>(args.getInt("width", 1, 16384)) : scene.render.width;
  options.height = args.has("height") ? static_cast<std::uint32_t>(args.getInt("height", 1, 16384)) : scene.render.height;
  options.fromGBuffer = mode != "forward";
  options.lighting = view == ref::View::Composite;

  const auto start = std::chrono::steady_clock::now();
  const ref::Frame frame = ref::renderReference(scene, options);
  const ref::Image8 image = ref::viewImage(frame, view);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string out = args.get("out");
  fw::scene::writePng(out, static_cast<int>(image.width), static_cast<int>(image.height), image.rgba);
  std::printf("wrote %s (%ux%u, view %s, mode %s, %llu triangles, %zu lights, %.2f s)\n", out.c_str(), image.width,
              image.height, viewName.c_str(), mode.c_str(), static_cast<unsigned long long>(frame.trianglesDrawn),
              scene.lights.points.size(), seconds);
  return testbed::kExitOk;
}

}  // namespace

TESTBED_COMMAND("reference", "the same frame from the CPU shading reference, as a PNG", runReference);
