// fw::core::Context: instance, validation, physical-device choice, logical device, queue and
// command pool. Everything else in the library borrows a Context&.
//
// CONTRACT (shared by core, gpu, render, debug; extend, do not break):
//  - ContextOptions::validation turns on VK_LAYER_KHRONOS_validation plus a debug messenger;
//    every warning/error message is printed to stderr and counted: validationMessageCount().
//    Tests assert it is zero. Validation is on by default in Debug builds and whenever the
//    environment variable TESTBED_VALIDATION=1 is set (CTest sets it for every test).
//  - Device choice: discrete GPU, then integrated, then virtual, then CPU (lavapipe).
//    ContextOptions::deviceName (from --device NAME) or env TESTBED_DEVICE picks the first device
//    whose name contains that text (case-insensitive); no match is an fw::Error listing the names.
//  - One graphics queue family that also supports presentation when a surface is given.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fw/base/error.hpp"
#include "fw/core/handle.hpp"

namespace fw::core {

struct ContextOptions {
  std::string applicationName = "testbed";
  bool validation = false;                      ///< see header comment; also forced on by TESTBED_VALIDATION=1
  std::string deviceName;                       ///< substring match; empty = automatic choice (or TESTBED_DEVICE)
  std::vector<const char*> instanceExtensions;  ///< e.g. GLFW's surface extensions
  bool presentation = false;                    ///< enable VK_KHR_swapchain on the device
  /// When set (WindowTarget::presentationSupport does it), the graphics queue family must also
  /// pass this test: (instance, physical device, queue family) -> can present to the window.
  std::function<bool(VkInstance, VkPhysicalDevice, std::uint32_t)> presentationSupport;
};

/// What the device choice knows about one enumerated device.
struct DeviceCandidate {
  std::string name;                                           ///< VkPhysicalDeviceProperties::deviceName
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;  ///< discrete, integrated, virtual, CPU, other
  std::string whyNot;                                         ///< non-empty: why it cannot be used
};

/// The device choice of the header comment, as a pure function over the enumerated devices (in the
/// loader's order): with `wanted` non-empty, the first whose name contains it (case-insensitive),
/// an fw::Error listing every name if none does or if that one is unusable; else the first usable
/// device of the best type (discrete > integrated > virtual > CPU > other), an fw::Error if none is
/// usable. Returns the index into `candidates`.
[[nodiscard]] std::size_t chooseDevice(const std::vector<DeviceCandidate>& candidates, const std::string& wanted);

class Context {
 public:
  explicit Context(const ContextOptions& options = {});
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  [[nodiscard]] VkInstance instance() const;
  [[nodiscard]] VkPhysicalDevice physicalDevice() const;
  [[nodiscard]] VkDevice device() const;
  [[nodiscard]] VkQueue graphicsQueue() const;
  [[nodiscard]] std::uint32_t graphicsQueueFamily() const;
  [[nodiscard]] VkCommandPool commandPool() const;  ///< resettable command buffers
  [[nodiscard]] const VkPhysicalDeviceProperties& properties() const;
  [[nodiscard]] std::string deviceName() const;

  /// Memory type index with the given bits and properties; throws fw::Error if none.
  [[nodiscard]] std::uint32_t findMemoryType(std::uint32_t typeBits, VkMemoryPropertyFlags properties) const;
  /// First of `candidates` that supports `features` with optimal tiling; throws if none.
  [[nodiscard]] VkFormat findSupportedFormat(const std::vector<VkFormat>& candidates,
                                             VkFormatFeatureFlags features) const;
  /// Depth format for attachments (D32_SFLOAT where supported).
  [[nodiscard]] VkFormat depthFormat() const;

  /// Records `record` into a one-time command buffer, submits it and waits (uploads, readbacks).
  void submitImmediate(const std::function<void(VkCommandBuffer)>& record) const;

  /// Validation-layer warnings and errors seen so far (0 when validation is off).
  [[nodiscard]] std::uint32_t validationMessageCount() const;
  [[nodiscard]] bool validationEnabled() const;

  /// Waits for the device to be idle.
  void waitIdle() const;

  /// Vulkan version the device is used at: min(instance API version, device API version).
  [[nodiscard]] std::uint32_t apiVersion() const;
  /// Core features turned on at device creation (the supported ones of samplerAnisotropy,
  /// fillModeNonSolid, wideLines, independentBlend, depthClamp, shaderInt64... see context.cpp).
  [[nodiscard]] const VkPhysicalDeviceFeatures& enabledFeatures() const;
  /// Names of every Vulkan device the loader reports (for messages and --help).
  [[nodiscard]] std::vector<std::string> availableDeviceNames() const;
  /// Gives a handle a name shown in validation messages (no-op without validation).
  void setObjectName(std::uint64_t handle, VkObjectType type, const char* name) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;  // pimpl keeps set-up details (messenger, queues) out of the header
};

}  // namespace fw::core
