// fw::debug::Debugger: the collider debugger as one piece, for every sample and command. It is fed
// from a fw::world::World each frame (sync: colliders set once, re-placed when they move, removed
// when the world removes them, red exactly on the colliders of the last step's contacts, green
// elsewhere) and draws their wireframes with the Overlay render pass over a finished frame of any
// render mode, depth-tested against that mode's depth (Renderer::depth()), in a window or
// offscreen, with frames in flight (docs/debugger.md, "The debugger").
//
// Per frame, after the renderer recorded its frame:
//
//   debugger.sync(world);                               // after world.step()
//   debugger.setCamera(camera, target.extent());
//   debugger.upload(frameIndex);                        // when that slot's last draw has finished
//   debugger.record(cmd, imageIndex, renderer.depth()); // or, to draw more in the same pass:
//   debugger.beginOverlay(cmd, imageIndex, renderer.depth());
//   debugger.recordLines(cmd);  /* e.g. a Dear ImGui panel */
//   Debugger::endOverlay(cmd);
#pragma once

#include "fw/collision/collider.hpp"
#include "fw/core/context.hpp"
#include "fw/core/image.hpp"
#include "fw/core/render_target.hpp"
#include "fw/debug/collider_lines.hpp"
#include "fw/debug/collider_show.hpp"
#include "fw/debug/palette.hpp"
#include "fw/debug/tree_lines.hpp"
#include "fw/gpu/render_pass.hpp"
#include "fw/scene/scene.hpp"
#include "fw/world/world.hpp"

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fw::debug {

/// The command-line names of the depth modes, in enum order: "tested", "xray", "hidden-line".
[[nodiscard]] const std::vector<std::string>& depthModeNames();
/// The name of `mode` (depthModeNames()).
[[nodiscard]] std::string_view depthModeName(DepthMode mode);
/// The mode named `name`; fw::Error "unknown depth mode 'X': expected tested|xray|hidden-line".
[[nodiscard]] DepthMode parseDepthMode(std::string_view name);
/// The mode after `mode` (wrapping): what a "cycle the depth mode" key does.
[[nodiscard]] DepthMode nextDepthMode(DepthMode mode);

/// Which of the world's two broad-phase trees the debugger draws as node boxes.
enum class TreeShown : std::uint8_t {
  None,    ///< no tree (at first)
  Others,  ///< the statics' and triggers' tree
  Movers,  ///< the movers' tree
};

/// A World's colliders drawn as wireframes over a finished frame (see the top of this header).
class Debugger {
 public:
  /// The Overlay render pass for `target` (which must outlive this; a window's target keeps its
  /// format across resizes), ColliderLines with `framesInFlight` (>= 1) buffers, an empty show.
  Debugger(const core::Context& context, const core::RenderTarget& target, std::uint32_t framesInFlight,
           Palette palette = {});

  /// Brings the show up to `world`: adds the colliders it does not hold yet, re-places those whose
  /// world matrix changed, removes those the world no longer has, colours red exactly the
  /// colliders in world.contacts() (the last step's), green the others, redraws the tree chosen by
  /// setTree() and, with setContactsShown(), each of those contacts' witness points and normal
  /// (fw::collision::contact of the two placed colliders). Ids are the world's instance ids.
  void sync(const world::World& world);
  /// The camera the next upload() and record() draw with: its clip-from-world matrix for a
  /// target of `extent`, and its eye and pixels per radian for silhouettes and point crosses.
  void setCamera(const scene::Camera& camera, VkExtent2D extent);

  /// Rewrites the lines that changed (ColliderShow::update) and copies them into frame slot
  /// `frameIndex`'s buffer, which the next record() draws. Call when that slot's previous frame
  /// has finished (FrameLoop's fence), before recording.
  void upload(std::uint32_t frameIndex);
  /// Begins the Overlay pass on target image `imageIndex` over `depth` (the renderer's depth(),
  /// D32 in DEPTH_STENCIL_ATTACHMENT_OPTIMAL), first rebuilding the framebuffers if the target's
  /// images or `depth` changed.
  void beginOverlay(VkCommandBuffer cmd, std::uint32_t imageIndex, const core::Image& depth);
  /// Records the lines of the last upload() inside the begun Overlay pass (nothing when disabled).
  void recordLines(VkCommandBuffer cmd) const;
  /// Ends the Overlay pass.
  static void endOverlay(VkCommandBuffer cmd) { gpu::RenderPass::end(cmd); }
  /// beginOverlay, recordLines, endOverlay; records nothing at all when disabled.
  void record(VkCommandBuffer cmd, std::uint32_t imageIndex, const core::Image& depth);

  /// Turns the wireframes on or off (on at first).
  void setEnabled(bool enabled) { enabled_ = enabled; }
  /// True when record() draws.
  [[nodiscard]] bool enabled() const { return enabled_; }
  /// How lines meet the frame's depth (Tested at first).
  void setDepthMode(DepthMode mode) { lines_.setDepthMode(mode); }
  /// The current depth mode.
  [[nodiscard]] DepthMode depthMode() const { return lines_.depthMode(); }
  /// Shows or hides the collider of instance `id` (fw::Error unless sync() added it).
  void setColliderVisible(world::InstanceId id, bool visible) { show_.setVisible(id, visible); }
  /// Draws the collider of instance `id` in `rgba8` over what sync() gives it (e.g. the live
  /// check's disagreements), or (nullopt) in its contact / free colour again (fw::Error unless
  /// sync() added it; kept through later syncs until the world removes it).
  void setColour(world::InstanceId id, std::optional<std::uint32_t> rgba8) { show_.setColour(id, rgba8); }
  /// Forgets every collider, so that the next sync() adds the world's anew (a world rebuilt with
  /// other shapes under the same ids, where sync() alone would follow only the matrices).
  void clear();
  /// Shows or hides every collider of one shape type.
  void setKindVisible(collision::ShapeType kind, bool visible) { show_.setKindVisible(kind, visible); }
  /// Draws the node boxes of one of the world's trees whose depth is in `depths` (at the next sync()).
  void setTree(TreeShown tree, const DepthRange& depths = {});
  /// Draws the contacts of the world's colliding pairs at the next sync() (off at first): both
  /// witness points (palette.witnessA, witnessB) and the normal as an arrow as long as the depth.
  void setContactsShown(bool shown, const ContactStyle& style = {});
  /// True when sync() draws the contacts.
  [[nodiscard]] bool contactsShown() const { return contactsShown_; }
  /// Lines per full circle of spheres and capsules (ColliderShow::setSegments).
  void setSegments(int segments) { show_.setSegments(segments); }
  /// Line width in pixels (ColliderLines::setLineWidth; 1 at first).
  void setLineWidth(float pixels) { lines_.setLineWidth(pixels); }

  /// The tree drawn as node boxes (setTree()).
  [[nodiscard]] TreeShown tree() const { return tree_; }
  /// The node depths drawn of that tree (setTree()).
  [[nodiscard]] const DepthRange& treeDepths() const { return treeDepths_; }
  /// The line buffer and its per-collider state (for panels and tests).
  [[nodiscard]] const ColliderShow& show() const { return show_; }
  /// The Overlay render pass (a panel drawn inside it builds its pipelines for it).
  [[nodiscard]] const gpu::RenderPass& overlayPass() const { return pass_; }
  /// The clip-from-world matrix of the last setCamera().
  [[nodiscard]] const glm::mat4& clipFromWorld() const { return clipFromWorld_; }

 private:
  const core::RenderTarget* target_;
  gpu::RenderPass pass_;
  ColliderShow show_;
  ColliderLines lines_;
  glm::mat4 clipFromWorld_{1.0f};
  TreeShown tree_ = TreeShown::None;
  DepthRange treeDepths_;
  bool treeDrawn_ = false;
  bool contactsShown_ = false, contactsDrawn_ = false;
  ContactStyle contactStyle_;
  bool enabled_ = true;
  std::vector<char> contact_;  // by instance id: in the last step's contacts
};

}  // namespace fw::debug
