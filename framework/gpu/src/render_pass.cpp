#include "fw/gpu/render_pass.hpp"

#include <algorithm>
#include <string>

#include "fw/core/format.hpp"

namespace fw::gpu {

namespace {
VkClearValue colorClear(glm::vec4 c) {
  VkClearValue v{};
  v.color = {{c.r, c.g, c.b, c.a}};
  return v;
}
VkClearValue depthClear() {
  VkClearValue v{};
  v.depthStencil = {1.0f, 0};
  return v;
}
const char* presetName(RenderPassPreset preset) {
  switch (preset) {
    case RenderPassPreset::WindowColorDepth: return "WindowColorDepth";
    case RenderPassPreset::OffscreenColorDepth: return "OffscreenColorDepth";
    case RenderPassPreset::GBuffer: return "GBuffer";
    case RenderPassPreset::Overlay: return "Overlay";
  }
  return "?";
}
}  // namespace

RenderPassDesc presetDesc(const core::Context& context, RenderPassPreset preset, VkFormat targetFormat,
                          glm::vec4 clearColor, VkImageLayout targetFinalLayout) {
  RenderPassDesc d;
  const VkImageUsageFlags readable =
      VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  if (preset == RenderPassPreset::GBuffer) {
    // position, normal (w = shininess), albedo (a = specular): 40 bytes per pixel, the smallest
    // storage whose deferred image equals forward's within the image tolerance (docs/rendering.md, "G-buffer").
    const VkFormat formats[3] = {VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT,
                                 VK_FORMAT_R16G16B16A16_SFLOAT};
    for (VkFormat f : formats) {
      d.attachments.push_back({AttachmentSource::Owned, f, false, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, readable,
                               true, colorClear(clearColor)});
    }
    d.attachments.push_back({AttachmentSource::Owned, context.depthFormat(), true,
                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                             VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, true, depthClear()});
    d.subpasses.push_back({{0, 1, 2}, 3, {}});
    return d;
  }
  constexpr VkImageLayout kDepthLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  if (preset == RenderPassPreset::Overlay) {
    // Note: LOAD keeps the finished frame; the initial layouts are what the first pass left.
    d.attachments.push_back({AttachmentSource::Target,
                             targetFormat,
                             false,
                             targetFinalLayout,
                             0,
                             true,
                             {},
                             VK_ATTACHMENT_LOAD_OP_LOAD,
                             targetFinalLayout});
    d.attachments.push_back({AttachmentSource::Borrowed,
                             context.depthFormat(),
                             true,
                             kDepthLayout,
                             0,
                             true,
                             {},
                             VK_ATTACHMENT_LOAD_OP_LOAD,
                             kDepthLayout});
    d.subpasses.push_back({{0}, 1, {}});
    return d;
  }
  const VkImageLayout final = preset == RenderPassPreset::WindowColorDepth ? VK_IMAGE_LAYOUT_PRESENT_SRC_KHR
                                                                           : VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  d.attachments.push_back({AttachmentSource::Target, targetFormat, false, final, 0, true, colorClear(clearColor)});
  // Depth is stored (and readable) so that an Overlay pass can draw over the frame depth-tested
  // against it, and tests can read it back.
  d.attachments.push_back({AttachmentSource::Owned, context.depthFormat(), true, kDepthLayout,
                           VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT, true, depthClear()});
  d.subpasses.push_back({{0}, 1, {}});
  return d;
}

RenderPass::RenderPass(const core::Context& context, RenderPassPreset preset, const core::RenderTarget& target,
                       glm::vec4 clearColor)
    : RenderPass(context, presetDesc(context, preset, target.colorFormat(), clearColor, target.finalLayout())) {
  if (preset != RenderPassPreset::GBuffer && preset != RenderPassPreset::Overlay &&
      desc_.attachments[0].finalLayout != target.finalLayout()) {
    throw Error(std::string("RenderPass preset ") + presetName(preset) + " does not fit this render target (" +
                (target.isWindow() ? "a window" : "offscreen") + "); use " +
                (target.isWindow() ? "WindowColorDepth" : "OffscreenColorDepth"));
  }
}

RenderPass::RenderPass(const core::Context& context, RenderPassDesc desc) : context_(&context), desc_(std::move(desc)) {
  if (desc_.subpasses.empty()) throw Error("RenderPass: at least one subpass is needed");
  std::vector<VkAttachmentDescription> attachments;
  for (std::size_t i = 0; i < desc_.attachments.size(); ++i) {
    const AttachmentDesc& a = desc_.attachments[i];
    if (a.load == VK_ATTACHMENT_LOAD_OP_LOAD && a.initialLayout == VK_IMAGE_LAYOUT_UNDEFINED) {
      throw Error("RenderPass: attachment " + std::to_string(i) +
                  " loads its contents (LOAD_OP_LOAD) but its initialLayout is UNDEFINED, which discards them; "
                  "give the layout the previous pass left it in");
    }
    clears_.push_back(a.clear);
    VkAttachmentDescription v{};
    v.format = a.format;
    v.samples = VK_SAMPLE_COUNT_1_BIT;
    v.loadOp = a.load;
    v.storeOp = a.store ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
    v.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    v.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    v.initialLayout = a.initialLayout;
    v.finalLayout = a.finalLayout;
    attachments.push_back(v);
  }
  // Attachment references must outlive vkCreateRenderPass: keep them per subpass.
  std::vector<std::vector<VkAttachmentReference>> colorRefs(desc_.subpasses.size()), inputRefs(desc_.subpasses.size());
  std::vector<VkAttachmentReference> depthRefs(desc_.subpasses.size());
  std::vector<VkSubpassDescription> subpasses;
  for (std::size_t s = 0; s < desc_.subpasses.size(); ++s) {
    const SubpassDesc& sd = desc_.subpasses[s];
    for (std::uint32_t c : sd.colors) colorRefs[s].push_back({c, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL});
    for (std::uint32_t i : sd.inputs) inputRefs[s].push_back({i, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL});
    VkSubpassDescription v{};
    v.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    v.colorAttachmentCount = static_cast<std::uint32_t>(colorRefs[s].size());
    v.pColorAttachments = colorRefs[s].data();
    v.inputAttachmentCount = static_cast<std::uint32_t>(inputRefs[s].size());
    v.pInputAttachments = inputRefs[s].data();
    if (sd.depth) {
      depthRefs[s] = {*sd.depth, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
      v.pDepthStencilAttachment = &depthRefs[s];
    }
    subpasses.push_back(v);
  }

  // Note: these dependencies order this pass against the previous and next use of the same images
  // (the previous frame's pass, a lighting pass sampling the G-buffer, a readback copy).
  const VkPipelineStageFlags attachmentStages = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                                VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                                VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  const VkAccessFlags attachmentWrites =
      VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  const VkAccessFlags attachmentAccess =
      attachmentWrites | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
  std::vector<VkSubpassDependency> deps;
  deps.push_back({VK_SUBPASS_EXTERNAL, 0,
                  attachmentStages | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                  attachmentStages, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT | attachmentWrites,
                  attachmentAccess, 0});
  for (std::uint32_t s = 0; s + 1 < desc_.subpasses.size(); ++s) {
    deps.push_back({s, s + 1, attachmentStages, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | attachmentStages,
                    attachmentWrites,
                    VK_ACCESS_INPUT_ATTACHMENT_READ_BIT | VK_ACCESS_SHADER_READ_BIT | attachmentAccess,
                    VK_DEPENDENCY_BY_REGION_BIT});
  }
  deps.push_back({static_cast<std::uint32_t>(desc_.subpasses.size() - 1), VK_SUBPASS_EXTERNAL, attachmentStages,
                  VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, attachmentWrites,
                  VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT, 0});

  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = static_cast<std::uint32_t>(attachments.size());
  info.pAttachments = attachments.data();
  info.subpassCount = static_cast<std::uint32_t>(subpasses.size());
  info.pSubpasses = subpasses.data();
  info.dependencyCount = static_cast<std::uint32_t>(deps.size());
  info.pDependencies = deps.data();
  VkRenderPass pass = VK_NULL_HANDLE;
  core::check(vkCreateRenderPass(context.device(), &info, nullptr, &pass), "vkCreateRenderPass");
  pass_ = {context.device(), pass, vkDestroyRenderPass};
}

bool RenderPass::prepare(const core::RenderTarget& target, const std::vector<const core::Image*>& borrowed) {
  const VkExtent2D extent = target.extent();
  std::vector<VkImageView> borrowedViews;
  for (const core::Image* image : borrowed) {
    if (image == nullptr) throw Error("RenderPass::prepare: a borrowed image is null");
    if (image->extent().width != extent.width || image->extent().height != extent.height) {
      throw Error("RenderPass::prepare: a borrowed image is " + std::to_string(image->extent().width) + "x" +
                  std::to_string(image->extent().height) + " but the target is " + std::to_string(extent.width) + "x" +
                  std::to_string(extent.height) + "; prepare the pass that owns it first");
    }
    borrowedViews.push_back(image->view());
  }
  const auto borrowedCount = static_cast<std::size_t>(
      std::count_if(desc_.attachments.begin(), desc_.attachments.end(),
                    [](const AttachmentDesc& a) { return a.source == AttachmentSource::Borrowed; }));
  if (borrowedViews.size() != borrowedCount) {
    throw Error("RenderPass::prepare: the pass has " + std::to_string(borrowedCount) + " borrowed attachment(s), " +
                std::to_string(borrowedViews.size()) + " image(s) were given");
  }
  if (target_ == &target && generation_ == target.generation() && !framebuffers_.empty() &&
      borrowedViews == borrowedViews_)
    return false;
  const bool usesTarget = std::any_of(desc_.attachments.begin(), desc_.attachments.end(),
                                      [](const AttachmentDesc& a) { return a.source == AttachmentSource::Target; });
  for (const AttachmentDesc& a : desc_.attachments) {
    if (a.source == AttachmentSource::Target && a.format != target.colorFormat()) {
      throw Error("RenderPass: the render target's colour format changed (" + core::formatName(target.colorFormat()) +
                  " vs " + core::formatName(a.format) + "); build the pass for this target");
    }
  }
  framebuffers_.clear();
  owned_.clear();
  for (const AttachmentDesc& a : desc_.attachments) {
    if (a.source != AttachmentSource::Owned) {
      owned_.emplace_back(std::nullopt);
      continue;
    }
    const VkImageUsageFlags usage =
        (a.depth ? VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT : VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT) | a.extraUsage;
    owned_.emplace_back(
        core::Image(*context_, core::ImageDesc{extent.width, extent.height, a.format, usage,
                                               a.depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT}));
  }
  const std::uint32_t count = usesTarget ? target.imageCount() : 1;
  for (std::uint32_t i = 0; i < count; ++i) {
    std::vector<VkImageView> views;
    std::size_t nextBorrowed = 0;
    for (std::size_t a = 0; a < desc_.attachments.size(); ++a) {
      switch (desc_.attachments[a].source) {
        case AttachmentSource::Target: views.push_back(target.imageView(i)); break;
        case AttachmentSource::Borrowed: views.push_back(borrowedViews[nextBorrowed++]); break;
        case AttachmentSource::Owned: views.push_back(owned_[a]->view()); break;
      }
    }
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = pass_.get();
    info.attachmentCount = static_cast<std::uint32_t>(views.size());
    info.pAttachments = views.data();
    info.width = extent.width;
    info.height = extent.height;
    info.layers = 1;
    VkFramebuffer fb = VK_NULL_HANDLE;
    core::check(vkCreateFramebuffer(context_->device(), &info, nullptr, &fb), "vkCreateFramebuffer");
    framebuffers_.emplace_back(context_->device(), fb, vkDestroyFramebuffer);
  }
  extent_ = extent;
  target_ = &target;
  generation_ = target.generation();
  borrowedViews_ = std::move(borrowedViews);
  return true;
}

VkFramebuffer RenderPass::framebuffer(std::uint32_t imageIndex) const {
  if (framebuffers_.empty()) throw Error("RenderPass: call prepare(target) before using framebuffers");
  return framebuffers_.size() == 1 ? framebuffers_[0].get() : framebuffers_.at(imageIndex).get();
}

const core::Image& RenderPass::attachment(std::uint32_t index) const {
  if (index >= owned_.size() || !owned_[index]) {
    throw Error("RenderPass::attachment: attachment " + std::to_string(index) +
                " is not owned by the pass (it is the target's or a borrowed image, or prepare() was not called)");
  }
  return *owned_[index];
}

void RenderPass::begin(VkCommandBuffer cmd, std::uint32_t imageIndex) const {
  VkRenderPassBeginInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  info.renderPass = pass_.get();
  info.framebuffer = framebuffer(imageIndex);
  info.renderArea = {{0, 0}, extent_};
  info.clearValueCount = static_cast<std::uint32_t>(clears_.size());
  info.pClearValues = clears_.data();
  vkCmdBeginRenderPass(cmd, &info, VK_SUBPASS_CONTENTS_INLINE);
  const VkViewport viewport{0.0f, 0.0f, static_cast<float>(extent_.width), static_cast<float>(extent_.height),
                            0.0f, 1.0f};
  const VkRect2D scissor{{0, 0}, extent_};
  vkCmdSetViewport(cmd, 0, 1, &viewport);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

}  // namespace fw::gpu
