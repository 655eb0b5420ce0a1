// The options several subcommands share (see options.hpp).
#include "options.hpp"

#include <cstdio>
#include <vector>

#include "fw/debug/debugger.hpp"

namespace testbed {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : "|") + n;
  return out;
}

}  // namespace

FrameSettings resolveFrame(const FrameArgs& args, const fw::scene::RenderSettings& render) {
  return {args.mode.value_or(render.mode), args.view.value_or(render.view), args.width.value_or(render.width),
          args.height.value_or(render.height)};
}

void addFrameOptions(CLI::App& cmd, FrameArgs& args, const std::string& sceneHelp, const std::string& surface,
                     bool withView) {
  cmd.add_option("SCENE.json", args.scene, sceneHelp)->required();
  cmd.add_option("--mode", args.mode, joined(fw::scene::renderModeNames()) + " (default: the scene's render.mode)")
      ->type_name("MODE")
      ->check(CLI::IsMember(fw::scene::renderModeNames()));
  if (withView) {
    cmd.add_option("--view", args.view, joined(fw::scene::viewNames()) + " (default: the scene's render.view)")
        ->type_name("VIEW")
        ->check(CLI::IsMember(fw::scene::viewNames()));
  }
  cmd.add_option("--width", args.width, surface + " width in pixels (default: the scene's render.width)")
      ->type_name("W")
      ->check(CLI::Range(1, 16384));
  cmd.add_option("--height", args.height, surface + " height in pixels (default: the scene's render.height)")
      ->type_name("H")
      ->check(CLI::Range(1, 16384));
}

void addStrictOption(CLI::App& cmd, bool& strict) {
  cmd.add_flag("--strict", strict,
               "treat the scene's warnings (unknown keys, e.g. a misspelt \"eulerAngles\") as errors: exit 2");
}

fw::scene::Scene loadScene(const std::string& file, bool strict) {
  fw::scene::Scene scene = fw::scene::loadScene(file);
  if (strict && !scene.warnings.empty()) {
    const std::size_t n = scene.warnings.size();
    throw fw::scene::SceneError(
        file + ": " + std::to_string(n) + (n == 1 ? " warning" : " warnings") + ", errors under --strict",
        scene.warnings);
  }
  for (const std::string& w : scene.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  return scene;
}

void addImageOptions(CLI::App& cmd, FrameArgs& frame, std::string& out, const std::string& sceneHelp) {
  cmd.add_option("--out", out, "where the image goes")->type_name("FILE.png")->required();
  addFrameOptions(cmd, frame, sceneHelp);
}

void addDeviceOptions(CLI::App& cmd, DeviceArgs& args, const std::string& onMessage) {
  cmd.add_option("--device", args.device, "use the first Vulkan device whose name contains NAME (default: automatic)")
      ->type_name("NAME");
  cmd.add_flag("--validation", args.validation, "turn on the Khronos validation layer; any message " + onMessage);
}

void addColliderOptions(CLI::App& cmd, ColliderArgs& args, const std::string& collidersHelp,
                        const std::string& panelHelp) {
  cmd.add_flag("--colliders", args.colliders, collidersHelp);
  cmd.add_option("--depth-mode", args.depthMode,
                 joined(fw::debug::depthModeNames()) +
                     ": how the wireframes meet the frame's depth (default: tested; docs/debugger.md)")
      ->type_name("M")
      ->check(CLI::IsMember(fw::debug::depthModeNames()));
  cmd.add_option("--dump-contacts", args.dumpContacts,
                 "write each collision step's begin / stay / end contacts, one JSON object per line "
                 "(docs/formats.md)")
      ->type_name("FILE.jsonl");
  cmd.add_flag("--panel", args.panel, panelHelp);
  cmd.add_flag("--contact-lines", args.contactsOn,
               "with the wireframes: each colliding pair's witness points (orange on the first, blue on the second) "
               "and its normal as a white arrow as long as the depth (docs/debugger.md)");
}

void addShapesOption(CLI::App& cmd, std::string& shapes) {
  cmd.add_option("--shapes", shapes, "the shapes, one SHAPE JSON object per line")->type_name("FILE.jsonl")->required();
}

void addPluginTimeoutOption(CLI::App& cmd, std::int64_t& milliseconds, const std::string& unit) {
  cmd.add_option("--plugin-timeout-ms", milliseconds, "a plug-in's watchdog: the longest it may take on one " + unit)
      ->type_name("MS")
      ->capture_default_str()
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{3'600'000}));
}

}  // namespace testbed
