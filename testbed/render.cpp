// `testbed render SCENE.json --out FILE.png [--view ...] [--width W --height H] [--device NAME]`:
// one headless frame of a scene with the forward renderer, written as a PNG. Defaults come from the
// scene's "render" block. Exit 0, or 2 on bad input (the scene's problems are printed).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "command.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/offscreen.hpp"
#include "fw/scene/png.hpp"
#include "fw/scene/scene.hpp"

namespace {

/// The command line of `testbed render`; absent optionals take the scene's "render" values.
struct RenderArgs {
  std::string scene;
  std::string out;
  std::optional<std::string> view;
  std::optional<std::uint32_t> width, height;
  std::string device;
  bool validation = false;
};

int runRender(const RenderArgs& args) {
  const fw::scene::Scene scene = fw::scene::loadScene(args.scene);
  const std::string viewName = args.view.value_or(scene.render.view);
  const fw::render::DebugView view = fw::render::parseDebugView(viewName);
  const auto width = args.width.value_or(scene.render.width);
  const auto height = args.height.value_or(scene.render.height);
  if (scene.render.mode != "forward") {
    std::fprintf(stderr, "testbed render: note: the scene asks for the '%s' renderer; this command renders forward\n",
                 scene.render.mode.c_str());
  }
  const fw::render::Image8 image = fw::render::renderOffscreen(scene, width, height, view,
                                                               args.device, args.validation);
  const std::string& out = args.out;
  fw::scene::writePng(out, static_cast<int>(image.width), static_cast<int>(image.height), image.rgba);
  std::printf("wrote %s (%ux%u, view %s)\n", out.c_str(), image.width, image.height, viewName.c_str());
  return testbed::kExitOk;
}

}  // namespace

void testbed::addRenderCommand(CLI::App& program, int& exitStatus) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = addCommand(
      program, "render", "headless render of one frame of a scene to a PNG (forward renderer)",
      "SCENE.json --out FILE.png [options]",
      "Renders one frame of SCENE.json headless on the Vulkan device (lavapipe by default) with the\n"
      "forward renderer and writes it as an 8-bit RGBA PNG: composite and albedo sRGB-encoded for\n"
      "display, the data views (normal, position, depth) as their linear values.");
  cmd->add_option("SCENE.json", args->scene, "the scene to render")->required();
  cmd->add_option("--out", args->out, "where the image goes")->type_name("FILE.png")->required();
  cmd->add_option("--view", args->view, "composite|albedo|normal|position|depth (default: the scene's render.view)")
      ->type_name("VIEW")
      ->check(CLI::IsMember(fw::render::debugViewNames()));
  cmd->add_option("--width", args->width, "image width in pixels (default: the scene's render.width)")
      ->type_name("W")
      ->check(CLI::Range(1, 16384));
  cmd->add_option("--height", args->height, "image height in pixels (default: the scene's render.height)")
      ->type_name("H")
      ->check(CLI::Range(1, 16384));
  cmd->add_option("--device", args->device,
                  "use the first Vulkan device whose name contains NAME (default: automatic)")
      ->type_name("NAME");
  cmd->add_flag("--validation", args->validation,
                "turn on the Khronos validation layer; any message fails the command");
  cmd->callback([args, &exitStatus] { exitStatus = runRender(*args); });
}
