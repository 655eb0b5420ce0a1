// `testbed reference SCENE.json --out FILE.png [--view VIEW] [--mode MODE] [--width W --height H]`:
// the same frame as `testbed render`, from the CPU shading reference (oracle/cpu_shading: double
// precision, Vulkan's rasterisation rules, lighting.glsl's formula). Defaults come from the scene's
// "render" block. Exit 0, or 2 on bad input.
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "fw/scene/png.hpp"
#include "fw/scene/scene.hpp"
#include "oracle/cpu_shading/reference.hpp"

namespace {

namespace ref = oracle::cpu_shading;

const std::vector<std::string> kModes = {"forward", "deferred", "deferred-subpass", "deferred-volumes", "deferred-tiled"};

/// The command line of `testbed reference`; absent optionals take the scene's "render" values.
struct ReferenceArgs {
  std::string scene;
  std::string out;
  std::optional<std::string> view, mode;
  std::optional<std::uint32_t> width, height;
};

int runReference(const ReferenceArgs& args) {
  const fw::scene::Scene scene = fw::scene::loadScene(args.scene);
  const std::string viewName = args.view.value_or(scene.render.view);
  const ref::View view = ref::parseView(viewName);
  const std::string mode = args.mode.value_or(scene.render.mode);
  ref::Options options;
  options.width = args.width.value_or(scene.render.width);
  options.height = args.height.value_or(scene.render.height);
  options.fromGBuffer = mode != "forward";
  options.lighting = view == ref::View::Composite;

  const auto start = std::chrono::steady_clock::now();
  const ref::Frame frame = ref::renderReference(scene, options);
  const ref::Image8 image = ref::viewImage(frame, view);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fw::scene::writePng(args.out, static_cast<int>(image.width), static_cast<int>(image.height), image.rgba);
  std::printf("wrote %s (%ux%u, view %s, mode %s, %llu triangles, %zu lights, %.2f s)\n", args.out.c_str(),
              image.width, image.height, viewName.c_str(), mode.c_str(),
              static_cast<unsigned long long>(frame.trianglesDrawn), scene.lights.points.size(), seconds);
  return testbed::kExitOk;
}

}  // namespace

void testbed::addReferenceCommand(CLI::App& program, int& exitStatus) {
  auto args = std::make_shared<ReferenceArgs>();
  CLI::App* cmd = addCommand(
      program, "reference", "the same frame from the CPU shading reference, as a PNG", "SCENE.json --out FILE.png [options]",
      "Renders one frame of SCENE.json with the CPU shading reference (double precision, every core)\n"
      "and writes it as an 8-bit RGBA PNG, with the same conventions as `testbed render`: composite\n"
      "and albedo sRGB-encoded, the data views linear. The deferred modes light the G-buffer's\n"
      "stored (half-float / 8-bit) values, forward the exact interpolated ones.");
  cmd->add_option("SCENE.json", args->scene, "the scene to render")->required();
  cmd->add_option("--out", args->out, "where the image goes")->type_name("FILE.png")->required();
  cmd->add_option("--view", args->view,
                  "composite|albedo|normal|position|depth|specular (default: the scene's render.view)")
      ->type_name("VIEW")
      ->check(CLI::IsMember(ref::viewNames()));
  cmd->add_option("--mode", args->mode,
                  "forward|deferred|deferred-subpass|deferred-volumes|deferred-tiled (default: the scene's)")
      ->type_name("MODE")
      ->check(CLI::IsMember(kModes));
  cmd->add_option("--width", args->width, "image width in pixels (default: the scene's render.width)")
      ->type_name("W")
      ->check(CLI::Range(1, 16384));
  cmd->add_option("--height", args->height, "image height in pixels (default: the scene's render.height)")
      ->type_name("H")
      ->check(CLI::Range(1, 16384));
  cmd->callback([args, &exitStatus] { exitStatus = runReference(*args); });
}
