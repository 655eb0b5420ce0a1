// fw::core::FrameLoop: command buffers, fences and semaphores for frames in flight.
#include "fw/core/frame_loop.hpp"

#include <algorithm>

namespace fw::core {

FrameLoop::FrameLoop(const Context& context, RenderTarget& target, std::uint32_t framesInFlight)
    : context_(context), target_(target), useSemaphores_(target.isWindow()) {
  if (framesInFlight == 0) throw Error("FrameLoop: at least one frame in flight is needed");
  VkDevice dev = context.device();
  for (std::uint32_t i = 0; i < framesInFlight; ++i) {
    Slot slot;
    slot.cmd = CommandBuffer(dev, context.commandPool());
    slot.inFlight = createFence(dev, true);  // signalled: the first wait returns at once
    if (useSemaphores_) slot.imageAvailable = createSemaphore(dev);
    slots_.push_back(std::move(slot));
  }
  syncWithTarget();
}

// Wait for every frame, then the owners free command buffers, fences and semaphores.
FrameLoop::~FrameLoop() { (void)vkDeviceWaitIdle(context_.device()); }

// Per-image state follows the target's images: rebuilt whenever they were recreated.
void FrameLoop::syncWithTarget() {
  if (targetGeneration_ == target_.generation() && imageFence_.size() == target_.imageCount()) return;
  if (!renderFinished_.empty()) check(vkDeviceWaitIdle(context_.device()), "vkDeviceWaitIdle");
  renderFinished_.clear();
  const std::uint32_t n = target_.imageCount();
  imageFence_.assign(n, VK_NULL_HANDLE);
  if (useSemaphores_) {
    for (std::uint32_t i = 0; i < n; ++i) renderFinished_.push_back(createSemaphore(context_.device()));
  }
  targetGeneration_ = target_.generation();
}

std::optional<Frame> FrameLoop::beginFrame() {
  Slot& slot = slots_[current_];
  VkDevice dev = context_.device();
  const VkFence inFlight = slot.inFlight.get();
  check(vkWaitForFences(dev, 1, &inFlight, VK_TRUE, UINT64_MAX), "vkWaitForFences (frame)");

  const std::optional<std::uint32_t> image = target_.acquire(slot.imageAvailable.get());
  syncWithTarget();  // acquire may have recreated the images
  if (!image) return std::nullopt;
  if (*image >= imageFence_.size()) throw Error("FrameLoop: the target returned an image index out of range");

  // If an older frame still renders into this image (more frames in flight than images, or an
  // out-of-order acquire), wait for it.
  if (imageFence_[*image] != VK_NULL_HANDLE && imageFence_[*image] != inFlight)
    check(vkWaitForFences(dev, 1, &imageFence_[*image], VK_TRUE, UINT64_MAX), "vkWaitForFences (image)");
  imageFence_[*image] = inFlight;

  check(vkResetCommandBuffer(slot.cmd.get(), 0), "vkResetCommandBuffer");
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(vkBeginCommandBuffer(slot.cmd.get(), &begin), "vkBeginCommandBuffer (frame)");
  return Frame{slot.cmd.get(), *image, current_};
}

void FrameLoop::endFrame(const Frame& frame) {
  Slot& slot = slots_.at(frame.frameIndex);
  const VkCommandBuffer cmd = slot.cmd.get();
  const VkFence inFlight = slot.inFlight.get();
  check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer (frame)");
  check(vkResetFences(context_.device(), 1, &inFlight), "vkResetFences");

  const VkPipelineStageFlags waitStage = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkSemaphore renderFinished = useSemaphores_ ? renderFinished_.at(frame.imageIndex).get() : VK_NULL_HANDLE;
  const VkSemaphore imageAvailable = slot.imageAvailable.get();
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  if (useSemaphores_) {
    submit.waitSemaphoreCount = 1;
    submit.pWaitSemaphores = &imageAvailable;
    submit.pWaitDstStageMask = &waitStage;
    submit.signalSemaphoreCount = 1;
    submit.pSignalSemaphores = &renderFinished;
  }
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  check(vkQueueSubmit(context_.graphicsQueue(), 1, &submit, inFlight), "vkQueueSubmit (frame)");
  ++submitted_;

  if (!target_.present(frame.imageIndex, renderFinished)) {
    target_.recreate();
    syncWithTarget();
  }
  current_ = (current_ + 1) % framesInFlight();
}

void FrameLoop::waitIdle() const {
  std::vector<VkFence> fences;
  for (const Slot& slot : slots_) fences.push_back(slot.inFlight.get());
  check(
      vkWaitForFences(context_.device(), static_cast<std::uint32_t>(fences.size()), fences.data(), VK_TRUE, UINT64_MAX),
      "vkWaitForFences (all frames)");
}

}  // namespace fw::core
