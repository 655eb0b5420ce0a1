// fw::core::FrameLoop: frames in flight over a RenderTarget. Owns, per frame in flight, a command
// buffer, a fence and an image-available semaphore; per target image, a render-finished
// semaphore (an image's semaphore is reused only after that image was acquired again, i.e. after
// its previous presentation finished: the validation-clean choice).
//
//   while (auto frame = loop.beginFrame()) {   // nullopt: skip (minimised / out of date)
//     record into frame->cmd for target image frame->imageIndex ...
//     loop.endFrame(*frame);                   // submit + present (+ recreate when needed)
//   }
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/handle.hpp"
#include "fw/core/render_target.hpp"

namespace fw::core {

/// One frame being recorded.
struct Frame {
  VkCommandBuffer cmd = VK_NULL_HANDLE;  ///< primary command buffer, already begun
  std::uint32_t imageIndex = 0;          ///< target image to render into (framebuffer index)
  std::uint32_t frameIndex = 0;          ///< which frame in flight (per-frame uniform buffers)
};

class FrameLoop {
 public:
  static constexpr std::uint32_t kDefaultFramesInFlight = 2;

  FrameLoop(const Context& context, RenderTarget& target, std::uint32_t framesInFlight = kDefaultFramesInFlight);
  ~FrameLoop();
  FrameLoop(const FrameLoop&) = delete;
  FrameLoop& operator=(const FrameLoop&) = delete;

  /// Waits for this frame slot's previous submission, acquires a target image and begins the
  /// command buffer. nullopt when the target cannot be rendered now (nothing to end).
  [[nodiscard]] std::optional<Frame> beginFrame();
  /// Ends the command buffer, submits it (waiting for the image, signalling render-finished and
  /// the slot's fence) and presents; recreates the target's images when present says so.
  void endFrame(const Frame& frame);

  [[nodiscard]] std::uint32_t framesInFlight() const { return static_cast<std::uint32_t>(slots_.size()); }
  /// Frames submitted so far.
  [[nodiscard]] std::uint64_t submittedFrames() const { return submitted_; }
  /// Waits until every submitted frame has finished on the device.
  void waitIdle() const;

 private:
  struct Slot {
    CommandBuffer cmd;
    DeviceHandle<VkFence> inFlight;
    DeviceHandle<VkSemaphore> imageAvailable;  // empty offscreen
  };
  void syncWithTarget();

  const Context& context_;
  RenderTarget& target_;
  std::vector<Slot> slots_;
  std::vector<DeviceHandle<VkSemaphore>> renderFinished_;  // per target image
  std::vector<VkFence> imageFence_;                        // fence of the frame that last used each image
  std::uint64_t targetGeneration_ = 0;
  std::uint32_t current_ = 0;
  std::uint64_t submitted_ = 0;
  bool useSemaphores_ = true;  // false offscreen: one queue orders everything, no semaphores needed
};

}  // namespace fw::core
