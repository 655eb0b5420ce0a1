// fw::core::memoryBarrier: the one-call form of a global VkMemoryBarrier, for the passes that hand a
// buffer or image from one stage to the next (compute to vertex, transfer to host, ...).
#pragma once

#include <vulkan/vulkan.h>

namespace fw::core {

/// Records a pipeline barrier with one global memory barrier: the `srcAccess` accesses of
/// `srcStages` (and everything those stages did before) made available and visible to the
/// `dstAccess` accesses of `dstStages`.
inline void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags srcStages, VkAccessFlags srcAccess,
                          VkPipelineStageFlags dstStages, VkAccessFlags dstAccess) {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = srcAccess;
  barrier.dstAccessMask = dstAccess;
  vkCmdPipelineBarrier(cmd, srcStages, dstStages, 0, 1, &barrier, 0, nullptr, 0, nullptr);
}

}  // namespace fw::core
