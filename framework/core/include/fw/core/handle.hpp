// fw::core handles: `check` for every VkResult, and the RAII owners of every Vulkan handle of the
// framework — one template for the handles a VkDevice or VkInstance destroys (buffers, memory,
// images, views, samplers, layouts, pools, pipelines, render passes, framebuffers, fences,
// semaphores, swapchains; surfaces, debug messengers), unique_ptrs for the instance and device
// themselves, and one owner for command buffers (freed to their pool).
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <type_traits>
#include <utility>

#include "fw/base/error.hpp"

namespace fw::core {

/// Throws fw::Error naming `what` and the VkResult (vk::to_string) when result is not VK_SUCCESS.
void check(VkResult result, const char* what);

/// Owns one handle created from `parent` (a VkDevice or VkInstance); destroys it with the matching
/// vkDestroy*/vkFree* call. Move-only. Note: every vkDestroyX(Parent, X, const VkAllocationCallbacks*)
/// has this shape, so one template covers them all (vkFreeMemory and extension functions fetched
/// with vkGet*ProcAddr included).
template <typename Parent, typename T>
class OwnedHandle {
 public:
  /// The destroy function's type (e.g. vkDestroyBuffer, vkDestroySurfaceKHR).
  using Destroy = void(VKAPI_PTR*)(Parent, T, const VkAllocationCallbacks*);

  OwnedHandle() = default;
  /// Takes ownership of `handle`.
  OwnedHandle(Parent parent, T handle, Destroy destroy) : parent_(parent), handle_(handle), destroy_(destroy) {}
  ~OwnedHandle() { reset(); }
  OwnedHandle(const OwnedHandle&) = delete;
  OwnedHandle& operator=(const OwnedHandle&) = delete;
  OwnedHandle(OwnedHandle&& other) noexcept { *this = std::move(other); }
  OwnedHandle& operator=(OwnedHandle&& other) noexcept {
    if (this != &other) {
      reset();
      parent_ = std::exchange(other.parent_, VK_NULL_HANDLE);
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
    if (handle_ != VK_NULL_HANDLE && destroy_ != nullptr) destroy_(parent_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }

 private:
  Parent parent_ = VK_NULL_HANDLE;
  T handle_ = VK_NULL_HANDLE;
  Destroy destroy_ = nullptr;
};

/// A handle destroyed by its VkDevice (buffers, images, pipelines, fences, swapchains...).
template <typename T>
using DeviceHandle = OwnedHandle<VkDevice, T>;
/// A handle destroyed by its VkInstance (surfaces, debug messengers).
template <typename T>
using InstanceHandle = OwnedHandle<VkInstance, T>;

/// Destroys a VkInstance (every child must be gone).
struct InstanceDeleter {
  void operator()(VkInstance instance) const { vkDestroyInstance(instance, nullptr); }
};
/// Waits for the device to finish, then destroys it (every child must be gone).
struct DeviceDeleter {
  void operator()(VkDevice device) const {
    (void)vkDeviceWaitIdle(device);  // nothing to do on failure: the device goes either way
    vkDestroyDevice(device, nullptr);
  }
};
/// The owned VkInstance (dispatchable handles are pointers, so unique_ptr fits).
using UniqueInstance = std::unique_ptr<std::remove_pointer_t<VkInstance>, InstanceDeleter>;
/// The owned VkDevice.
using UniqueDevice = std::unique_ptr<std::remove_pointer_t<VkDevice>, DeviceDeleter>;

/// Frees one command buffer back to its pool (CommandBuffer's deleter).
struct CommandBufferFree {
  VkDevice device = VK_NULL_HANDLE;     ///< the pool's device
  VkCommandPool pool = VK_NULL_HANDLE;  ///< the pool it came from
  void operator()(VkCommandBuffer cmd) const { vkFreeCommandBuffers(device, pool, 1, &cmd); }
};

/// One primary command buffer allocated from `pool`, freed back to it. Move-only.
class CommandBuffer {
 public:
  CommandBuffer() = default;
  /// Allocates a primary command buffer from `pool` (throws fw::Error on failure).
  CommandBuffer(VkDevice device, VkCommandPool pool);
  /// The raw handle (VK_NULL_HANDLE when empty).
  [[nodiscard]] VkCommandBuffer get() const { return cmd_.get(); }
  /// Frees it now (no-op when empty).
  void reset() { cmd_.reset(); }

 private:
  std::unique_ptr<std::remove_pointer_t<VkCommandBuffer>, CommandBufferFree> cmd_;
};

/// Creates an unsignalled (or, with `signalled`, signalled) fence.
[[nodiscard]] DeviceHandle<VkFence> createFence(VkDevice device, bool signalled = false);
/// Creates a binary semaphore.
[[nodiscard]] DeviceHandle<VkSemaphore> createSemaphore(VkDevice device);

}  // namespace fw::core
