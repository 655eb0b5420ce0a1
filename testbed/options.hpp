// The options several subcommands share, declared once: the frame of a scene (render, reference,
// check-render, view), --strict and the loading of a scene with its warnings (render, check-render,
// view, scene-check), the Vulkan device (render, check-render, view), and the collision commands'
// shapes file, seed and plug-in watchdog (pairs, raycast, collide, bvh-check).
#pragma once

#include <CLI/CLI.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "fw/scene/scene.hpp"

namespace testbed {

/// The frame a scene command makes, as the command line gives it.
struct FrameArgs {
  std::string scene;                           ///< SCENE.json
  std::optional<std::string> mode, view;       ///< --mode, --view
  std::optional<std::uint32_t> width, height;  ///< --width, --height
  bool strict = false;                         ///< --strict (declared by addStrictOption)
};

/// The frame settings (mode, view, size): every option left out taken from the scene's "render" block.
struct FrameSettings {
  std::string mode, view;
  std::uint32_t width = 0, height = 0;
};

/// `args` completed by `render` (the scene's "render" values).
[[nodiscard]] FrameSettings resolveFrame(const FrameArgs& args, const fw::scene::RenderSettings& render);

/// Declares SCENE.json (`sceneHelp`: what the command does with it), --mode, --view (unless
/// `withView` is false) and the --width / --height of the `surface` ("image" or "window"), bound to
/// `args`. Modes and views are checked against fw::scene's names.
void addFrameOptions(CLI::App& cmd, FrameArgs& args, const std::string& sceneHelp, const std::string& surface = "image",
                     bool withView = true);

/// Declares --strict, bound to `strict`: the scene loader's warnings (unknown keys) fail the command.
void addStrictOption(CLI::App& cmd, bool& strict);

/// Loads the scene `file` and prints each of its warnings to stderr ("warning: FILE: /path: what");
/// with `strict`, throws fw::scene::SceneError listing them as problems instead (exit 2).
[[nodiscard]] fw::scene::Scene loadScene(const std::string& file, bool strict);

/// Declares --out FILE.png (required: where the frame goes as a PNG), then addFrameOptions: the
/// options of the commands that write one frame (render, reference).
void addImageOptions(CLI::App& cmd, FrameArgs& frame, std::string& out, const std::string& sceneHelp);

/// The Vulkan device of a command that draws on one.
struct DeviceArgs {
  std::string device;       ///< --device: a part of the device name; empty = automatic
  bool validation = false;  ///< --validation
};

/// Declares --device and --validation, bound to `args`; `onMessage` says what a validation
/// message does to the command ("fails the command").
void addDeviceOptions(CLI::App& cmd, DeviceArgs& args, const std::string& onMessage);

/// The collider debugger's options of render and view.
struct ColliderArgs {
  bool colliders = false;    ///< --colliders: draw the wireframes (in view: start with them on)
  std::string depthMode;     ///< --depth-mode: tested|xray|hidden-line (empty: tested)
  std::string dumpContacts;  ///< --dump-contacts FILE.jsonl: each step's events (empty: none)
  bool panel = false;        ///< --panel: the debugger's Dear ImGui panel over the frame (view: start with it on)
  bool contactsOn = false;   ///< --contact-lines: each contact's witness points and normal arrow too
};

/// Declares --colliders (`collidersHelp` says what it does in this command), --depth-mode,
/// --dump-contacts, --panel (`panelHelp`) and --contact-lines, bound to `args`.
void addColliderOptions(CLI::App& cmd, ColliderArgs& args, const std::string& collidersHelp,
                        const std::string& panelHelp);

/// Declares --shapes FILE.jsonl (required), one SHAPE per line.
void addShapesOption(CLI::App& cmd, std::string& shapes);

/// Declares --seed S (0 to INT64_MAX, default shown) for an integer `seed`; `help` says what it seeds.
template <class Int>
void addSeedOption(CLI::App& cmd, Int& seed, const std::string& help) {
  cmd.add_option("--seed", seed, help)
      ->type_name("S")
      ->capture_default_str()
      ->check(CLI::Range(std::int64_t{0}, INT64_MAX));
}

/// Declares --plugin-timeout-ms MS (1 ms to 1 hour, default shown): a plug-in's watchdog for one
/// `unit` of work ("pair", "case").
void addPluginTimeoutOption(CLI::App& cmd, std::int64_t& milliseconds, const std::string& unit);

}  // namespace testbed
