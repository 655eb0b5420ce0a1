// fw::core::check and the small RAII constructors. VkResult names come from the Vulkan headers'
// own vk::to_string, so new result codes are named without a table to maintain here.
#include "fw/core/handle.hpp"

#include <vulkan/vulkan.hpp>

#include <sstream>

namespace fw::core {

void check(VkResult result, const char* what) {
  if (result == VK_SUCCESS) return;
  std::ostringstream os;
  os << what << " failed: " << vk::to_string(static_cast<vk::Result>(result)) << " (VkResult "
     << static_cast<int>(result) << ")";
  if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
    os << "; reduce the image size or the number of objects";
  if (result == VK_ERROR_DEVICE_LOST) os << "; the driver reset the device (a shader hung or crashed)";
  throw Error(os.str());
}

CommandBuffer::CommandBuffer(VkDevice device, VkCommandPool pool) {
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = pool;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  check(vkAllocateCommandBuffers(device, &alloc, &cmd), "vkAllocateCommandBuffers");
  cmd_ = {cmd, CommandBufferFree{device, pool}};
}

DeviceHandle<VkFence> createFence(VkDevice device, bool signalled) {
  VkFenceCreateInfo info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  if (signalled) info.flags = VK_FENCE_CREATE_SIGNALED_BIT;
  VkFence fence = VK_NULL_HANDLE;
  check(vkCreateFence(device, &info, nullptr, &fence), "vkCreateFence");
  return {device, fence, vkDestroyFence};
}

DeviceHandle<VkSemaphore> createSemaphore(VkDevice device) {
  VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore semaphore = VK_NULL_HANDLE;
  check(vkCreateSemaphore(device, &info, nullptr, &semaphore), "vkCreateSemaphore");
  return {device, semaphore, vkDestroySemaphore};
}

}  // namespace fw::core
