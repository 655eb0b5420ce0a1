#include "fw/core/buffer.hpp"

#include <cstring>
#include <string>
#include <type_traits>

#include "fw/core/barrier.hpp"

namespace fw::core {

DeviceHandle<VkDeviceMemory> allocateMemory(const Context& context, const VkMemoryRequirements& requirements,
                                            VkMemoryPropertyFlags properties) {
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = requirements.size;
  info.memoryTypeIndex = context.findMemoryType(requirements.memoryTypeBits, properties);
  VkDeviceMemory memory = VK_NULL_HANDLE;
  check(vkAllocateMemory(context.device(), &info, nullptr, &memory), "vkAllocateMemory");
  return {context.device(), memory, vkFreeMemory};
}

template <typename Resource>
DeviceHandle<VkDeviceMemory> bindNewMemory(const Context& context, Resource resource,
                                           VkMemoryPropertyFlags properties) {
  static_assert(std::is_same_v<Resource, VkBuffer> || std::is_same_v<Resource, VkImage>);
  VkMemoryRequirements requirements{};
  if constexpr (std::is_same_v<Resource, VkBuffer>) {
    vkGetBufferMemoryRequirements(context.device(), resource, &requirements);
  } else {
    vkGetImageMemoryRequirements(context.device(), resource, &requirements);
  }
  DeviceHandle<VkDeviceMemory> memory = allocateMemory(context, requirements, properties);
  if constexpr (std::is_same_v<Resource, VkBuffer>) {
    check(vkBindBufferMemory(context.device(), resource, memory.get(), 0), "vkBindBufferMemory");
  } else {
    check(vkBindImageMemory(context.device(), resource, memory.get(), 0), "vkBindImageMemory");
  }
  return memory;
}
template DeviceHandle<VkDeviceMemory> bindNewMemory<VkBuffer>(const Context&, VkBuffer, VkMemoryPropertyFlags);
template DeviceHandle<VkDeviceMemory> bindNewMemory<VkImage>(const Context&, VkImage, VkMemoryPropertyFlags);

Buffer::Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryKind memory)
    : context_(&context), size_(size), memory_(memory) {
  if (size == 0) throw Error("fw::core::Buffer: size must be > 0 (an empty mesh or light list?)");
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  if (memory == MemoryKind::DeviceLocal)
    info.usage |= VK_BUFFER_USAGE_TRANSFER_DST_BIT | VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  check(vkCreateBuffer(context.device(), &info, nullptr, &buffer), "vkCreateBuffer");
  buffer_ = {context.device(), buffer, vkDestroyBuffer};
  memoryHandle_ = bindNewMemory(context, buffer,
                                memory == MemoryKind::HostVisible
                                    ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                    : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (memory == MemoryKind::HostVisible) {
    check(vkMapMemory(context.device(), memoryHandle_.get(), 0, VK_WHOLE_SIZE, 0, &mapped_), "vkMapMemory");
  }
}

Buffer Buffer::withData(const Context& context, std::span<const std::byte> data, VkBufferUsageFlags usage,
                        MemoryKind memory) {
  Buffer buffer(context, data.size(), usage, memory);
  buffer.write(data);
  return buffer;
}

void Buffer::write(std::span<const std::byte> data, VkDeviceSize offset) {
  if (offset + data.size() > size_) {
    throw Error("fw::core::Buffer::write: " + std::to_string(data.size()) + " bytes at offset " +
                std::to_string(offset) + " do not fit in a buffer of " + std::to_string(size_) + " bytes");
  }
  if (data.empty()) return;
  if (memory_ == MemoryKind::HostVisible) {
    std::memcpy(static_cast<std::byte*>(mapped_) + offset, data.data(), data.size());
    return;
  }
  // Note: device-local memory is not reachable from the CPU; copy through a host-visible staging buffer.
  Buffer staging(*context_, data.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryKind::HostVisible);
  std::memcpy(staging.mapped_, data.data(), data.size());
  context_->submitImmediate([&](VkCommandBuffer cmd) {
    VkBufferCopy region{0, offset, data.size()};
    vkCmdCopyBuffer(cmd, staging.handle(), buffer_.get(), 1, &region);
    // Make the copy visible to whatever reads the buffer next (vertex input, shaders, transfers).
    memoryBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT,
                  VK_ACCESS_MEMORY_READ_BIT);
  });
}

std::vector<std::byte> Buffer::download() const {
  std::vector<std::byte> out(size_);
  if (memory_ == MemoryKind::HostVisible) {
    std::memcpy(out.data(), mapped_, size_);
    return out;
  }
  Buffer staging(*context_, size_, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::HostVisible);
  context_->submitImmediate([&](VkCommandBuffer cmd) {
    VkBufferCopy region{0, 0, size_};
    vkCmdCopyBuffer(cmd, buffer_.get(), staging.handle(), 1, &region);
    // Note: a fence wait alone does not make device writes visible to the host; this barrier does.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_HOST_BIT,
                  VK_ACCESS_HOST_READ_BIT);
  });
  std::memcpy(out.data(), staging.mapped_, size_);
  return out;
}

}  // namespace fw::core
