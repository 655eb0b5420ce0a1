// The collider debugger in `testbed render` and `testbed view`: the scene's fw::world::World
// stepped per frame, its contacts written as JSONL (--dump-contacts, docs/formats.md), and the
// wireframes of fw::debug::Debugger drawn over the renderer's frame (--colliders, --depth-mode).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <fstream>
#include <optional>
#include <string>

#include "fw/core/context.hpp"
#include "fw/core/render_target.hpp"
#include "fw/core/window_target.hpp"
#include "fw/debug/debugger.hpp"
#include "fw/render/offscreen.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/scene.hpp"
#include "fw/world/world.hpp"
#include "options.hpp"

namespace testbed {

/// --dump-contacts: one JSON object per step (frame, begin / stay / end with instance names and
/// pair ids, the state hash), flushed per line.
class ContactLog {
 public:
  /// Opens `path` for writing (UsageError naming --dump-contacts when it cannot).
  explicit ContactLog(const std::string& path);
  /// Writes the line of the step `world` just took, whose events are `events`.
  void write(const fw::world::World& world, const fw::world::StepResult& events);

 private:
  std::string path_;
  std::ofstream out_;
};

/// `testbed render` with the debugger: one headless frame of `scene` as `frame` says, the world
/// built from the scene and stepped once, its wireframes drawn over the frame when
/// args.colliders, its events written to args.dumpContacts when given. Validation messages
/// throw fw::Error after the frame, as fw::render::renderOffscreen does.
[[nodiscard]] fw::render::RenderedImage renderWithColliders(const fw::scene::Scene& scene, const FrameSettings& frame,
                                                            const DeviceArgs& device, const ColliderArgs& args);

/// `testbed view`'s debugger: the world stepped every frame, the wireframes (toggled by a key,
/// the depth mode cycled by another) over every frame of the window.
class ViewColliders {
 public:
  /// The key that turns the wireframes on and off, and the one that cycles the depth mode.
  static constexpr int kToggleKey = 'C', kDepthModeKey = 'X';

  /// The world of `scene` (which must outlive this), the log if args.dumpContacts is set.
  ViewColliders(const fw::scene::Scene& scene, const ColliderArgs& args);

  /// Makes the debugger for `target` (after the Context exists: BaseProject::localInit).
  void init(const fw::core::Context& context, const fw::core::RenderTarget& target, std::uint32_t framesInFlight);
  /// Frees the debugger's Vulkan objects (BaseProject::localCleanup).
  void cleanup() { debugger_.reset(); }
  /// One collision step, its line in the log, and the debugger synced (once per frame).
  void step();
  /// The toggle and depth-mode keys of this frame; true when the title should change.
  bool handleInput(const fw::core::InputState& input);
  /// Draws the wireframes over the frame the renderer just recorded into `cmd`.
  void record(VkCommandBuffer cmd, std::uint32_t imageIndex, std::uint32_t frameIndex,
              const fw::render::Renderer& renderer, const fw::scene::Camera& camera,
              const fw::core::RenderTarget& target);
  /// " - colliders <depth mode>" or " - colliders off", for the window title.
  [[nodiscard]] std::string titlePart() const;

 private:
  fw::world::World world_;
  std::optional<ContactLog> log_;
  std::optional<fw::debug::Debugger> debugger_;
  fw::debug::DepthMode mode_;
  bool on_;
};

}  // namespace testbed
