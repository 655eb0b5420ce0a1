// `testbed render SCENE.json --out FILE.png [--view ...] [--width W --height H] [--device NAME]`:
// one headless frame of a scene with the renderer of the scene's render.mode (fw::render::makeRenderer),
// written as a PNG. Defaults come from the scene's "render" block. Exit 0, or 2 on bad input (the scene's problems are
// printed).
#include <cstdio>
#include <string>

#include "command.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/offscreen.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/png.hpp"
#include "fw/scene/scene.hpp"
#include "options.hpp"

namespace {

/// The command line of `testbed render`.
struct RenderArgs {
  testbed::FrameArgs frame;
  std::string out;
  testbed::DeviceArgs device;
};

int runRender(const RenderArgs& args) {
  const fw::scene::Scene scene = testbed::loadScene(args.frame.scene, args.frame.strict);
  const testbed::FrameSettings frame = testbed::resolveFrame(args.frame, scene.render);
  const fw::render::RenderedImage image =
      fw::render::renderOffscreen(scene, frame.width, frame.height, fw::render::parseDebugView(frame.view),
                                  args.device.device, args.device.validation, frame.mode);
  const std::string& out = args.out;
  fw::scene::writePng(out, static_cast<int>(image.width), static_cast<int>(image.height), image.rgba);
  std::printf("wrote %s (%ux%u, mode %s, view %s, device %s)\n", out.c_str(), image.width, image.height,
              frame.mode.c_str(), frame.view.c_str(), image.device.c_str());
  return testbed::kExitOk;
}

/// `testbed render`: its line in `testbed --help` and its own --help.
const testbed::CommandText kHelp{
    "render", "headless render of one frame of a scene to a PNG", "SCENE.json --out FILE.png [options]",
    R"(Renders one frame of SCENE.json headless on the Vulkan device (lavapipe by default) with the
renderer of --mode (default: the scene's render.mode) and writes it as an 8-bit RGBA PNG:
composite and albedo sRGB-encoded for display, the data views (normal, position, depth,
specular) as their linear values.)"};

}  // namespace

void testbed::addRenderCommand(CLI::App& program, int& exitStatus) {
  const auto [cmd, args] = addCommand(program, kHelp, exitStatus, &runRender);
  addImageOptions(*cmd, args->frame, args->out, "the scene to render");
  addDeviceOptions(*cmd, args->device, "fails the command");
  addStrictOption(*cmd, args->frame.strict);
}
