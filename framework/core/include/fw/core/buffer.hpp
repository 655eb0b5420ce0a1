// fw::core::Buffer: a VkBuffer with its own memory, either host-visible (persistently mapped, for
// data that changes every frame: uniforms, lights) or device-local (vertices, indices; filled once
// through a staging buffer and Context::submitImmediate).
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <span>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/handle.hpp"

namespace fw::core {

/// Where a buffer's memory lives.
enum class MemoryKind {
  HostVisible,  ///< HOST_VISIBLE | HOST_COHERENT, mapped for the buffer's whole life
  DeviceLocal,  ///< DEVICE_LOCAL; written by staging copies only
};

/// Allocates memory for `requirements` with `properties` (one allocation per resource: simple and
/// plenty for a teaching framework; a production engine would sub-allocate).
[[nodiscard]] DeviceHandle<VkDeviceMemory> allocateMemory(const Context& context,
                                                          const VkMemoryRequirements& requirements,
                                                          VkMemoryPropertyFlags properties);
/// Allocates memory of `properties` for `resource` (a VkBuffer or VkImage, by its own
/// requirements) and binds it at offset 0.
template <typename Resource>
[[nodiscard]] DeviceHandle<VkDeviceMemory> bindNewMemory(const Context& context, Resource resource,
                                                         VkMemoryPropertyFlags properties);

class Buffer {
 public:
  /// An uninitialised buffer of `size` bytes. Device-local buffers also get TRANSFER_DST|SRC usage
  /// so that they can be uploaded to and read back.
  Buffer(const Context& context, VkDeviceSize size, VkBufferUsageFlags usage, MemoryKind memory);

  /// A buffer holding `data`: host-visible ones are written directly, device-local ones through a
  /// staging buffer and one submitImmediate (call at init time, never per frame).
  [[nodiscard]] static Buffer withData(const Context& context, std::span<const std::byte> data,
                                       VkBufferUsageFlags usage, MemoryKind memory);

  /// Writes `data` at `offset`: a memcpy into the mapping (host-visible) or a staging upload
  /// (device-local). Throws fw::Error when it does not fit.
  void write(std::span<const std::byte> data, VkDeviceSize offset = 0);
  /// The whole content, read back (through a staging copy for device-local buffers). For tests and tools.
  [[nodiscard]] std::vector<std::byte> download() const;

  [[nodiscard]] VkBuffer handle() const { return buffer_.get(); }  ///< the VkBuffer
  [[nodiscard]] VkDeviceSize size() const { return size_; }        ///< size in bytes
  [[nodiscard]] MemoryKind memoryKind() const { return memory_; }  ///< where the memory lives
  [[nodiscard]] void* mapped() const { return mapped_; }           ///< host pointer, null if device-local
  /// Descriptor info covering the whole buffer.
  [[nodiscard]] VkDescriptorBufferInfo descriptorInfo() const { return {buffer_.get(), 0, size_}; }

 private:
  const Context* context_;
  DeviceHandle<VkBuffer> buffer_;
  DeviceHandle<VkDeviceMemory> memoryHandle_;
  VkDeviceSize size_ = 0;
  MemoryKind memory_;
  void* mapped_ = nullptr;
};

/// Views any trivially-copyable contiguous range as bytes (for Buffer::write and friends).
template <typename T>
[[nodiscard]] std::span<const std::byte> asBytes(std::span<const T> values) {
  return std::as_bytes(values);
}

}  // namespace fw::core
