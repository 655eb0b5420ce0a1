// `testbed reference SCENE.json --out FILE.png [--view VIEW] [--mode MODE] [--width W --height H] [--snapped]`:
// the same frame as `testbed render`, from the CPU shading reference (oracle/cpu_shading: double
// precision, Vulkan's rasterisation rules, lighting.glsl's formula). Defaults come from the scene's
// "render" block. Exit 0, or 2 on bad input.
#include <chrono>
#include <cstdio>
#include <string>

#include "command.hpp"
#include "fw/scene/png.hpp"
#include "fw/scene/scene.hpp"
#include "options.hpp"
#include "oracle/cpu_shading/reference.hpp"

namespace {

namespace ref = oracle::cpu_shading;

/// The command line of `testbed reference`.
struct ReferenceArgs {
  testbed::FrameArgs frame;
  std::string out;
  bool snapped = false;
};

int runReference(const ReferenceArgs& args) {
  const fw::scene::Scene scene = fw::scene::loadScene(args.frame.scene);
  const testbed::FrameSettings frame = testbed::resolveFrame(args.frame, scene.render);
  const ref::View view = ref::parseView(frame.view);
  ref::Options options;
  options.width = frame.width;
  options.height = frame.height;
  options.fromGBuffer = frame.mode != "forward";
  options.lighting = view == ref::View::Composite;
  options.snappedInterpolation = args.snapped;

  const auto start = std::chrono::steady_clock::now();
  const ref::ReferenceImage rendered = ref::renderReference(scene, options);
  const fw::scene::Image8 image = ref::viewImage(rendered, view);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fw::scene::writePng(args.out, static_cast<int>(image.width), static_cast<int>(image.height), image.rgba);
  std::printf("wrote %s (%ux%u, view %s, mode %s, %llu triangles, %zu lights, %.2f s)\n", args.out.c_str(), image.width,
              image.height, frame.view.c_str(), frame.mode.c_str(),
              static_cast<unsigned long long>(rendered.trianglesDrawn), scene.lights.points.size(), seconds);
  return testbed::kExitOk;
}

/// `testbed reference`: its line in `testbed --help` and its own --help.
const testbed::CommandText kHelp{
    "reference", "the same frame from the CPU shading reference, as a PNG", "SCENE.json --out FILE.png [options]",
    R"(Renders one frame of SCENE.json with the CPU shading reference (double precision, every core)
and writes it as an 8-bit RGBA PNG, with the same conventions as `testbed render`: composite
and albedo sRGB-encoded, the data views linear. The deferred modes light the G-buffer's
stored values (RGBA32F position and normal, RGBA16F albedo), forward the exact interpolated ones.
Attributes are interpolated from the unsnapped vertex positions, as lavapipe does; --snapped
renders the alternative check-render also accepts: from the positions snapped to 1/256 pixel,
as NVIDIA does.)"};

}  // namespace

void testbed::addReferenceCommand(CLI::App& program, int& exitStatus) {
  const auto [cmd, args] = addCommand(program, kHelp, exitStatus, &runReference);
  addImageOptions(*cmd, args->frame, args->out, "the scene to render");
  cmd->add_flag("--snapped", args->snapped,
                "interpolate from the snapped vertex positions (the alternative reference)");
}
