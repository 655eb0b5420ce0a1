// fw::gpu::DeviceHandle: the one RAII owner for every device-level Vulkan handle of the module
// (buffers, memory, images, views, samplers, layouts, pools, pipelines, render passes, framebuffers).
#pragma once

#include <vulkan/vulkan.h>

#include <utility>

namespace fw::gpu {

/// Owns one handle created from `device`; destroys it with the matching vkDestroy*/vkFree* call.
/// Move-only. Note: every vkDestroyX(VkDevice, X, const VkAllocationCallbacks*) has this shape,
/// so one template covers them all (vkFreeMemory included).
template <typename T>
class DeviceHandle {
 public:
  using Destroy = void (*)(VkDevice, T, const VkAllocationCallbacks*);

  DeviceHandle() = default;
  /// Takes ownership of `handle`.
  DeviceHandle(VkDevice device, T handle, Destroy destroy) : device_(device), handle_(handle), destroy_(destroy) {}
  ~DeviceHandle() { reset(); }
  DeviceHandle(const DeviceHandle&) = delete;
  DeviceHandle& operator=(const DeviceHandle&) = delete;
  DeviceHandle(DeviceHandle&& other) noexcept { *this = std::move(other); }
  DeviceHandle& operator=(DeviceHandle&& other) noexcept {
    if (this != &other) {
      reset();
      device_ = std::exchange(other.device_, VK_NULL_HANDLE);
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
      destroy_ = std::exchange(other.destroy_, nullptr);
    }
    return *this;
  }

  /// The raw handle (VK_NULL_HANDLE when empty).
  [[nodiscard]] T get() const { return handle_; }
  /// True when a handle is owned.
  [[nodiscard]] explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }
  /// Destroys the owned handle now (no-op when empty).
  void reset() {
    if (handle_ != VK_NULL_HANDLE && destroy_ != nullptr) destroy_(device_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  T handle_ = VK_NULL_HANDLE;
  Destroy destroy_ = nullptr;
};

}  // namespace fw::gpu
