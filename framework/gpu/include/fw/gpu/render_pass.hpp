// fw::gpu::RenderPass: a VkRenderPass, its subpass dependencies, and the framebuffers (plus the
// images it owns: depth, G-buffer) for a core::RenderTarget, rebuilt when the target's generation()
// changes (window resize).
//
// Presets:
//  - WindowColorDepth:    target colour (final PRESENT_SRC_KHR) + owned depth (stored, so a later pass
//                         can test against it).
//  - OffscreenColorDepth: target colour (final TRANSFER_SRC_OPTIMAL, ready for readback) + owned depth.
//  - Overlay:             target colour and a borrowed depth (another pass's stored depth), both
//                         LOADed: draws over a finished frame, depth-tested against what it holds
//                         (the collider wireframes over any renderer's output).
//  - GBuffer (docs/rendering.md): owned position RGBA16F, normal RGBA16F, albedo RGBA8 UNORM (alpha = specular
//    intensity), depth D32; all end in SHADER_READ_ONLY_OPTIMAL and are created SAMPLED | INPUT_ATTACHMENT,
//    so a later lighting pass can read them as sampler2D (attachment(i)).
#pragma once

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/handle.hpp"
#include "fw/core/image.hpp"
#include "fw/core/render_target.hpp"

namespace fw::gpu {

/// Where an attachment's image comes from.
enum class AttachmentSource {
  Owned,     ///< created by the pass in prepare() (depth, G-buffer targets)
  Target,    ///< the RenderTarget's colour image i (format = the target's colorFormat())
  Borrowed,  ///< an image another object owns, handed to prepare() (e.g. a finished frame's depth)
};

/// One attachment of a render pass.
struct AttachmentDesc {
  AttachmentSource source = AttachmentSource::Owned;  ///< who owns the image
  VkFormat format = VK_FORMAT_UNDEFINED;              ///< its format (for Target: the expected target format)
  bool depth = false;                                 ///< a depth attachment
  VkImageLayout finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;  ///< layout after the pass
  VkImageUsageFlags extraUsage = 0;                       ///< owned images: usage besides the attachment bit
  bool store = true;                                      ///< keep the contents after the pass
  VkClearValue clear{};                                   ///< with load = CLEAR: the value the pass starts from
  VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_CLEAR;  ///< CLEAR, LOAD (keep what is there) or DONT_CARE
  /// Layout the image is in when the pass begins; UNDEFINED (contents discarded) only with CLEAR or
  /// DONT_CARE. With LOAD, the layout the previous pass left it in (its finalLayout).
  VkImageLayout initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
};

/// One subpass: indices into the attachment list.
struct SubpassDesc {
  std::vector<std::uint32_t> colors;
  std::optional<std::uint32_t> depth;
  std::vector<std::uint32_t> inputs;  ///< input attachments (read in SHADER_READ_ONLY layout)
};

struct RenderPassDesc {
  std::vector<AttachmentDesc> attachments;
  std::vector<SubpassDesc> subpasses;  ///< chained 0 -> 1 -> ... with by-region dependencies
};

enum class RenderPassPreset { WindowColorDepth, OffscreenColorDepth, GBuffer, Overlay };

/// The attachments of a preset (see header). `targetFormat` is the target's colour format (ignored
/// for GBuffer); `clearColor` clears every colour attachment, depth clears to 1. For Overlay the
/// target's final layout comes from `targetFinalLayout` (PRESENT_SRC_KHR or TRANSFER_SRC_OPTIMAL) and
/// attachment 1 is the borrowed depth, in DEPTH_STENCIL_ATTACHMENT_OPTIMAL before and after.
[[nodiscard]] RenderPassDesc presetDesc(const core::Context& context, RenderPassPreset preset, VkFormat targetFormat,
                                        glm::vec4 clearColor = glm::vec4(0.0f),
                                        VkImageLayout targetFinalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);

class RenderPass {
 public:
  /// Creates the VkRenderPass; framebuffers come with prepare().
  RenderPass(const core::Context& context, RenderPassDesc desc);
  /// A preset for `target`: its colour format (and, for the colour+depth presets, its final layout must
  /// match the preset: PRESENT_SRC for a window, TRANSFER_SRC offscreen; throws fw::Error otherwise).
  RenderPass(const core::Context& context, RenderPassPreset preset, const core::RenderTarget& target,
             glm::vec4 clearColor = glm::vec4(0.0f));

  /// (Re)creates framebuffers and owned images when `target` is new, its generation() changed or a
  /// borrowed image changed. `borrowed` supplies the Borrowed attachments in order (each of the
  /// target's extent; throws fw::Error otherwise). Cheap when nothing changed: call it once per
  /// frame before begin(). Returns true if it rebuilt.
  bool prepare(const core::RenderTarget& target, const std::vector<const core::Image*>& borrowed = {});
  /// Begins the pass on framebuffer `imageIndex` (0 when no attachment comes from the target), with
  /// the clear values, and sets the dynamic viewport and scissor to the whole extent.
  void begin(VkCommandBuffer cmd, std::uint32_t imageIndex) const;
  /// Ends the pass.
  static void end(VkCommandBuffer cmd) { vkCmdEndRenderPass(cmd); }

  /// Changes the clear colour of attachment `index` (takes effect at the next begin()).
  void setClearValue(std::uint32_t index, VkClearValue value) {
    desc_.attachments.at(index).clear = value;
    clears_.at(index) = value;
  }

  [[nodiscard]] VkRenderPass handle() const { return pass_.get(); }  ///< the VkRenderPass
  [[nodiscard]] std::uint32_t colorAttachmentCount(std::uint32_t subpass = 0) const {
    return static_cast<std::uint32_t>(desc_.subpasses.at(subpass).colors.size());
  }  ///< colour attachments of a subpass (one blend state each)
  [[nodiscard]] std::uint32_t subpassCount() const {
    return static_cast<std::uint32_t>(desc_.subpasses.size());
  }                                                                   ///< subpasses
  [[nodiscard]] VkExtent2D extent() const { return extent_; }         ///< framebuffer size (after prepare)
  [[nodiscard]] const RenderPassDesc& desc() const { return desc_; }  ///< the attachments and subpasses
  /// The owned image of attachment `index` (G-buffer targets, depth); throws for a target attachment.
  [[nodiscard]] const core::Image& attachment(std::uint32_t index) const;
  /// Index of the first depth attachment of subpass 0, if any.
  [[nodiscard]] std::optional<std::uint32_t> depthAttachment() const { return desc_.subpasses.at(0).depth; }
  /// Framebuffer for `imageIndex`.
  [[nodiscard]] VkFramebuffer framebuffer(std::uint32_t imageIndex) const;

 private:
  const core::Context* context_;
  RenderPassDesc desc_;
  core::DeviceHandle<VkRenderPass> pass_;
  std::vector<VkClearValue> clears_;               // one per attachment, kept so begin() allocates nothing
  std::vector<std::optional<core::Image>> owned_;  // per attachment; nullopt for target attachments
  std::vector<core::DeviceHandle<VkFramebuffer>> framebuffers_;
  VkExtent2D extent_{0, 0};
  const core::RenderTarget* target_ = nullptr;
  std::uint64_t generation_ = 0;
  std::vector<VkImageView> borrowedViews_;  // what the framebuffers were built with
};

}  // namespace fw::gpu
