// `testbed render SCENE.json --out FILE.png [--view ...] [--width W --height H] [--device NAME]`:
// one headless frame of a scene with the renderer of the scene's render.mode (fw::render::makeRenderer),
// written as a PNG. Defaults come from the scene's "render" block. Exit 0, or 2 on bad input (the scene's problems are printed).
#include <cstdio>
#include <string>

#include "args.hpp"
#include "command.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/offscreen.hpp"
#include "fw/scene/png.hpp"
#include "fw/scene/scene.hpp"

namespace {

int runRender(std::span<const std::string> argv) {
  testbed::Args args("render", "SCENE.json --out FILE.png [options]",
                     "Renders one frame of SCENE.json headless on the Vulkan device (lavapipe by default) with the\n"
                     "forward renderer and writes it as an 8-bit RGBA PNG: composite and albedo sRGB-encoded for\n"
                     "display, the data views (normal, position, depth) as their linear values.");
  args.positional("SCENE.json", "the scene to render");
  args.option("out", "FILE.png", "where the image goes").required();
  args.option("view", "VIEW", "composite|albedo|normal|position|depth (default: the scene's render.view)");
  args.option("width", "W", "image width in pixels (default: the scene's render.width)");
  args.option("height", "H", "image height in pixels (default: the scene's render.height)");
  args.option("device", "NAME", "use the first Vulkan device whose name contains NAME (default: automatic)");
  args.flag("validation", "turn on the Khronos validation layer; any message fails the command");
  if (!args.parse(argv)) return testbed::kExitOk;

  const fw::scene::Scene scene = fw::scene::loadScene(args.positionalValue(0));
  const std::string viewName = args.has("view") ? args.getChoice("view", fw::render::debugViewNames()) : scene.render.view;
  const fw::render::DebugView view = fw::render::parseDebugView(viewName);
  const auto width = args.has("width") ? static_cast<std::uint32_t>(args.getInt("width", 1, 16384)) : scene.render.width;
  const auto height =
      args.has("height") ? static_cast<std::uint32_t>(args.getInt("height", 1, 16384)) : scene.render.height;
  const fw::render::Image8 image = fw::render::renderOffscreen(scene, width, height, view,
                                                               args.getOptional("device").value_or(""),
                                                               args.flagSet("validation"));
  const std::string out = args.get("out");
  fw::scene::writePng(out, static_cast<int>(image.width), static_cast<int>(image.height), image.rgba);
  std::printf("wrote %s (%ux%u, view %s)\n", out.c_str(), image.width, image.height, viewName.c_str());
  return testbed::kExitOk;
}

}  // namespace

TESTBED_COMMAND("render", "headless render of one frame of a scene to a PNG (forward renderer)", runRender);
