// A minimal raw-Vulkan clear pass for the core tests: one render pass that clears the target's
// colour image and leaves it in target.finalLayout(), plus one framebuffer per target image; and
// ClearPassSample, the BaseProject sample the tests run that draws nothing but it.
// Deliberately independent of fw::gpu so that core is tested on its own.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fw/core/base_project.hpp"
#include "fw/core/context.hpp"
#include "fw/core/render_target.hpp"

namespace fw::core::test {

class ClearPass {
 public:
  ClearPass(const Context& context, const RenderTarget& target) : context_(context) { create(target); }
  ~ClearPass() { destroy(); }
  ClearPass(const ClearPass&) = delete;
  ClearPass& operator=(const ClearPass&) = delete;

  /// Rebuilds the framebuffers (and pass) for the target's current images.
  void rebuild(const RenderTarget& target) {
    destroy();
    create(target);
  }

  void record(VkCommandBuffer cmd, std::uint32_t imageIndex, std::array<float, 4> color) const {
    VkClearValue clear{};
    clear.color = {{color[0], color[1], color[2], color[3]}};
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = renderPass_;
    begin.framebuffer = framebuffers_.at(imageIndex);
    begin.renderArea = {{0, 0}, extent_};
    begin.clearValueCount = 1;
    begin.pClearValues = &clear;
    vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdEndRenderPass(cmd);
  }

  [[nodiscard]] VkExtent2D extent() const { return extent_; }

 private:
  void create(const RenderTarget& target) {
    // flags, format, samples, load/store, stencil load/store, initial and final layout.
    const VkAttachmentDescription color{0,
                                        target.colorFormat(),
                                        VK_SAMPLE_COUNT_1_BIT,
                                        VK_ATTACHMENT_LOAD_OP_CLEAR,
                                        VK_ATTACHMENT_STORE_OP_STORE,
                                        VK_ATTACHMENT_LOAD_OP_DONT_CARE,
                                        VK_ATTACHMENT_STORE_OP_DONT_CARE,
                                        VK_IMAGE_LAYOUT_UNDEFINED,
                                        target.finalLayout()};
    VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &ref;
    // In: wait for the acquire semaphore's stage (and any earlier use of the image).
    // Out: make the colour writes visible to a later transfer (readback) or present.
    std::array<VkSubpassDependency, 2> deps{};
    deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    deps[0].dstSubpass = 0;
    deps[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
    deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    deps[0].srcAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    deps[1].srcSubpass = 0;
    deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    deps[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    deps[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT;
    deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    deps[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    info.attachmentCount = 1;
    info.pAttachments = &color;
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = static_cast<std::uint32_t>(deps.size());
    info.pDependencies = deps.data();
    check(vkCreateRenderPass(context_.device(), &info, nullptr, &renderPass_), "vkCreateRenderPass");

    extent_ = target.extent();
    for (std::uint32_t i = 0; i < target.imageCount(); ++i) {
      VkImageView view = target.imageView(i);
      VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
      fb.renderPass = renderPass_;
      fb.attachmentCount = 1;
      fb.pAttachments = &view;
      fb.width = extent_.width;
      fb.height = extent_.height;
      fb.layers = 1;
      VkFramebuffer f = VK_NULL_HANDLE;
      check(vkCreateFramebuffer(context_.device(), &fb, nullptr, &f), "vkCreateFramebuffer");
      framebuffers_.push_back(f);
    }
  }

  void destroy() {
    for (VkFramebuffer f : framebuffers_) vkDestroyFramebuffer(context_.device(), f, nullptr);
    framebuffers_.clear();
    if (renderPass_ != VK_NULL_HANDLE) vkDestroyRenderPass(context_.device(), renderPass_, nullptr);
    renderPass_ = VK_NULL_HANDLE;
  }

  const Context& context_;
  VkRenderPass renderPass_ = VK_NULL_HANDLE;
  std::vector<VkFramebuffer> framebuffers_;
  VkExtent2D extent_{};
};

/// A sample of the given size, title and clear colour whose only pass is a ClearPass to
/// frameColor(): made in pipelinesAndDescriptorSetsInit and dropped in
/// pipelinesAndDescriptorSetsCleanup, as a sample's swapchain-dependent objects are (both counted).
class ClearPassSample : public BaseProject {
 public:
  ClearPassSample(int width, int height, std::string title, glm::vec4 clear)
      : width_(width), height_(height), title_(std::move(title)), clear_(clear) {}

  int pipelineInits = 0, pipelineCleanups = 0;
  std::optional<ClearPass> pass;

 protected:
  void setWindowParameters() override {
    windowWidth = width_;
    windowHeight = height_;
    windowTitle = title_;
    clearColor = clear_;
  }
  void pipelinesAndDescriptorSetsInit() override {
    ++pipelineInits;
    pass.emplace(context(), target());
  }
  void pipelinesAndDescriptorSetsCleanup() override {
    ++pipelineCleanups;
    pass.reset();
  }
  void populateCommandBuffer(VkCommandBuffer cmd, std::uint32_t imageIndex) override {
    pass->record(cmd, imageIndex, frameColor());
  }
  /// The colour this frame clears to: clearColor.
  [[nodiscard]] virtual std::array<float, 4> frameColor() const {
    return {clearColor.r, clearColor.g, clearColor.b, clearColor.a};
  }

 private:
  int width_, height_;
  std::string title_;
  glm::vec4 clear_;
};

}  // namespace fw::core::test
