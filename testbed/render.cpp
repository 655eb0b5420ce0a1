// `testbed render SCENE.json --out FILE.png [--view ...] [--width W --height H] [--device NAME]
// [--colliders [--depth-mode M]] [--panel] [--dump-contacts FILE.jsonl]`:
// one headless frame of a scene with the renderer of the scene's render.mode (fw::render::makeRenderer),
// written as a PNG; with --colliders the collider wireframes over it (colliders.hpp). Defaults come from the scene's
// "render" block. Exit 0, or 2 on bad input (the scene's problems are printed).
#include <cstdio>
#include <string>

#include "colliders.hpp"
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
  testbed::ColliderArgs colliders;
};

/// The frame: the renderer's alone, or with the world and its wireframes when asked for.
fw::render::RenderedImage renderFrame(const RenderArgs& args, const fw::scene::Scene& scene,
                                      const testbed::FrameSettings& frame) {
  if (args.colliders.colliders || args.colliders.panel || !args.colliders.dumpContacts.empty()) {
    return testbed::renderWithColliders(scene, frame, args.device, args.colliders);
  }
  return fw::render::renderOffscreen(scene, frame.width, frame.height, fw::render::parseDebugView(frame.view),
                                     args.device.device, args.device.validation, frame.mode);
}

int runRender(const RenderArgs& args) {
  const fw::scene::Scene scene = testbed::loadScene(args.frame.scene, args.frame.strict);
  const testbed::FrameSettings frame = testbed::resolveFrame(args.frame, scene.render);
  const fw::render::RenderedImage image = renderFrame(args, scene, frame);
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
specular) as their linear values. With --colliders, the scene's colliders (fw::world, stepped
once) are drawn over it as wireframes, red on the colliders in contact, green elsewhere, against
the frame's depth as --depth-mode says (docs/debugger.md). With --panel, the debugger's panel
(the collider table, the contacts, the mode, view and light count) is drawn over it too.)"};

}  // namespace

void testbed::addRenderCommand(CLI::App& program, int& exitStatus) {
  const auto [cmd, args] = addCommand(program, kHelp, exitStatus, &runRender);
  addImageOptions(*cmd, args->frame, args->out, "the scene to render");
  addDeviceOptions(*cmd, args->device, "fails the command");
  addColliderOptions(*cmd, args->colliders, "draw the colliders' wireframes over the frame",
                     "draw the collider debugger's panel (Dear ImGui) over the frame (docs/debugger.md)");
  addStrictOption(*cmd, args->frame.strict);
}
