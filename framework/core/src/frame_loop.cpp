// fw::core::FrameLoop: command buffers, fences and semaphores for frames in flight.
#include "fw/core/frame_loop.hpp"

#include <algorithm>

namespace fw::core {

FrameLoop::FrameLoop(const Context& context, RenderTarget& target, std::uint32_t framesInFlight)
    : context_(context), target_(target), useSemaphores_(target.isWindow()) {
  if (framesInFlight == 0) throw Error("FrameLoop: at least one frame in flight is needed");
  VkDevice dev = context.device();
  slots_.resize(framesInFlight);
  try {
    for (Slot& slot : slots_) {
      VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
      alloc.commandPool = context.commandPool();
      alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
      alloc.commandBufferCount = 1;
      check(vkAllocateCommandBuffers(dev, &alloc, &slot.cmd), "vkAllocateCommandBuffers (frame)");
      VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
      fence.flags = VK_FENCE_CREATE_SIGNALED_BIT;  // the first wait returns at once
      check(vkCreateFence(dev, &fence, nullptr, &slot.inFlight), "vkCreateFence (frame)");
      if (useSemaphores_) {
        VkSemaphoreCreateInfo sem{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        check(vkCreateSemaphore(dev, &sem, nullptr, &slot.imageAvailable), "vkCreateSemaphore (image available)");
      }
    }
    syncWithTarget();
  } catch (...) {
    release();
    throw;
  }
}

FrameLoop::~FrameLoop() { release(); }

void FrameLoop::release() {
  VkDevice dev = context_.device();
  vkDeviceWaitIdle(dev);
  destroyPerImage();
  for (Slot& slot : slots_) {
    if (slot.imageAvailable != VK_NULL_HANDLE) vkDestroySemaphore(dev, slot.imageAvailable, nullptr);
    if (slot.inFlight != VK_NULL_HANDLE) vkDestroyFence(dev, slot.inFlight, nullptr);
    if (slot.cmd != VK_NULL_HANDLE) vkFreeCommandBuffers(dev, context_.commandPool(), 1, &slot.cmd);
    slot = Slot{};
  }
}

void FrameLoop::destroyPerImage() {
  for (VkSemaphore s : renderFinished_) vkDestroySemaphore(context_.device(), s, nullptr);
  renderFinished_.clear();
  imageFence_.clear();
}

// Per-image state follows the target's images: rebuilt whenever they were recreated.
void FrameLoop::syncWithTarget() {
  if (targetGeneration_ == target_.generation() && imageFence_.size() == target_.imageCount()) return;
  if (!renderFinished_.empty()) check(vkDeviceWaitIdle(context_.device()), "vkDeviceWaitIdle");
  destroyPerImage();
  const std::uint32_t n = target_.imageCount();
  imageFence_.assign(n, VK_NULL_HANDLE);
  if (useSemaphores_) {
    for (std::uint32_t i = 0; i < n; ++i) {
      VkSemaphoreCreateInfo sem{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
      VkSemaphore s = VK_NULL_HANDLE;
      check(vkCreateSemaphore(context_.device(), &sem, nullptr, &s), "vkCreateSemaphore (render finished)");
      renderFinished_.push_back(s);
    }
  }
  targetGeneration_ = target_.generation();
}

std::optional<Frame> FrameLoop::beginFrame() {
  Slot& slot = slots_[current_];
  VkDevice dev = context_.device();
  check(vkWaitForFences(dev, 1, &slot.inFlight, VK_TRUE, UINT64_MAX), "vkWaitForFences (frame)");

  const std::optional<std::uint32_t> image = target_.acquire(useSemaphores_ ? slot.imageAvailable : VK_NULL_HANDLE);
  syncWithTarget();  // acquire may have recreated the images
  if (!image) return std::nullopt;
  if (*image >= imageFence_.size()) throw Error("FrameLoop: the target returned an image index out of range");

  // If an older frame still renders into this image (more frames in flight than images, or an
  // out-of-order acquire), wait for it.
  if (imageFence_[*image] != VK_NULL_HANDLE && imageFence_[*image] != slot.inFlight)
    check(vkWaitForFences(dev, 1, &imageFence_[*image], VK_TRUE, UINT64_MAX), "vkWaitForFences (image)");
  imageFence_[*image] = slot.inFlight;

  check(vkResetCommandBuffer(slot.cmd, 0), "vkResetCommandBuffer");
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(vkBeginCommandBuffer(slot.cmd, &begin), "vkBeginCommandBuffer (frame)");
  return Frame{slot.cmd, *image, current_};
}

void FrameLoop::endFrame(const Frame& frame) {
  Slot& slot = slots_.at(frame.frameIndex);
  check(vkEndCommandBuffer(slot.cmd), "vkEndCommandBuffer (frame)");
  check(vkResetFences(context_.device(), 1, &slot.inFlight), "vkResetFences");

  const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkSemaphore renderFinished = useSemaphores_ ? renderFinished_.at(frame.imageIndex) : VK_NULL_HANDLE;
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  if (useSemaphores_) {
    submit.waitSemaphoreCount = 1;
    submit.pWaitSemaphores = &slot.imageAvailable;
    submit.pWaitDstStageMask = &waitStage;
    submit.signalSemaphoreCount = 1;
    submit.pSignalSemaphores = &renderFinished;
  }
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &slot.cmd;
  check(vkQueueSubmit(context_.graphicsQueue(), 1, &submit, slot.inFlight), "vkQueueSubmit (frame)");
  ++submitted_;

  if (!target_.present(frame.imageIndex, renderFinished)) {
    target_.recreate();
    syncWithTarget();
  }
  current_ = (current_ + 1) % framesInFlight();
}

void FrameLoop::waitIdle() const {
  std::vector<VkFence> fences;
  for (const Slot& slot : slots_) fences.push_back(slot.inFlight);
  check(vkWaitForFences(context_.device(), static_cast<std::uint32_t>(fences.size()), fences.data(), VK_TRUE, UINT64_MAX),
        "vkWaitForFences (all frames)");
}

}  // namespace fw::core
