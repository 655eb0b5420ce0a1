// fw::core::Context on the machine's Vulkan devices (lavapipe in CI), with validation on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>

#include "fw/core/context.hpp"
#include "fw/core/handle.hpp"
#include "vulkan_fixture.hpp"

namespace {

using fw::core::Context;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

int typeRank(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

TEST(Context, AutomaticChoicePrefersTheBestDeviceType) {
  ::unsetenv("TESTBED_DEVICE");
  Context context(test_vulkan::validatedOptions());
  ASSERT_NE(context.physicalDevice(), VK_NULL_HANDLE);
  ASSERT_NE(context.device(), VK_NULL_HANDLE);
  EXPECT_TRUE(context.validationEnabled());
  EXPECT_FALSE(context.deviceName().empty());
  EXPECT_GE(context.apiVersion(), VK_API_VERSION_1_1);
  // Oracle: no enumerated device has a better type than the chosen one.
  std::uint32_t n = 0;
  ASSERT_EQ(vkEnumeratePhysicalDevices(context.instance(), &n, nullptr), VK_SUCCESS);
  std::vector<VkPhysicalDevice> devices(n);
  ASSERT_EQ(vkEnumeratePhysicalDevices(context.instance(), &n, devices.data()), VK_SUCCESS);
  for (VkPhysicalDevice d : devices) {
    VkPhysicalDeviceProperties p{};
    vkGetPhysicalDeviceProperties(d, &p);
    EXPECT_GE(typeRank(p.deviceType), typeRank(context.properties().deviceType)) << p.deviceName;
  }
  EXPECT_EQ(context.validationMessageCount(), 0u);
}

TEST(Context, GraphicsQueueFamilyIsValid) {
  Context context(test_vulkan::validatedOptions());
  std::uint32_t n = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(context.physicalDevice(), &n, nullptr);
  std::vector<VkQueueFamilyProperties> families(n);
  vkGetPhysicalDeviceQueueFamilyProperties(context.physicalDevice(), &n, families.data());
  ASSERT_LT(context.graphicsQueueFamily(), n);
  EXPECT_NE(families[context.graphicsQueueFamily()].queueFlags & VK_QUEUE_GRAPHICS_BIT, 0u);
  EXPECT_NE(context.graphicsQueue(), VK_NULL_HANDLE);
  EXPECT_NE(context.commandPool(), VK_NULL_HANDLE);
  EXPECT_EQ(context.validationMessageCount(), 0u);
}

TEST(Context, FindMemoryTypeFindsHostVisibleCoherentMemory) {
  Context context(test_vulkan::validatedOptions());
  const VkMemoryPropertyFlags wanted = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  const std::uint32_t index = context.findMemoryType(~0u, wanted);
  VkPhysicalDeviceMemoryProperties mem{};
  vkGetPhysicalDeviceMemoryProperties(context.physicalDevice(), &mem);
  ASSERT_LT(index, mem.memoryTypeCount);
  EXPECT_EQ(mem.memoryTypes[index].propertyFlags & wanted, wanted);
  // Restricting the allowed types to exactly that one still finds it; excluding every type throws.
  EXPECT_EQ(context.findMemoryType(1u << index, wanted), index);
  EXPECT_THROW((void)context.findMemoryType(0u, wanted), fw::Error);
  EXPECT_EQ(context.validationMessageCount(), 0u);
}

TEST(Context, DepthFormatSupportsDepthAttachments) {
  Context context(test_vulkan::validatedOptions());
  const VkFormat depth = context.depthFormat();
  VkFormatProperties props{};
  vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), depth, &props);
  EXPECT_NE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT, 0u);
  vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), VK_FORMAT_D32_SFLOAT, &props);
  if (props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) {
    EXPECT_EQ(depth, VK_FORMAT_D32_SFLOAT);
  }
  EXPECT_EQ(context.validationMessageCount(), 0u);
}

/// A raw TRANSFER_DST VkBuffer of `size` bytes bound to its own memory of `properties`, freed on
/// destruction. Raw on purpose: these tests exercise Context alone, not fw::core::Buffer.
struct RawBuffer {
  RawBuffer(const Context& context, VkDeviceSize size, VkMemoryPropertyFlags properties) : device(context.device()) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = size;
    info.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    fw::core::check(vkCreateBuffer(device, &info, nullptr, &buffer), "vkCreateBuffer");
    VkMemoryRequirements req{};
    vkGetBufferMemoryRequirements(device, buffer, &req);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = context.findMemoryType(req.memoryTypeBits, properties);
    fw::core::check(vkAllocateMemory(device, &alloc, nullptr, &memory), "vkAllocateMemory");
    fw::core::check(vkBindBufferMemory(device, buffer, memory, 0), "vkBindBufferMemory");
  }
  ~RawBuffer() {
    vkDestroyBuffer(device, buffer, nullptr);
    vkFreeMemory(device, memory, nullptr);
  }
  RawBuffer(const RawBuffer&) = delete;
  RawBuffer& operator=(const RawBuffer&) = delete;

  VkDevice device;
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
};

TEST(Context, SubmitImmediateRunsTheRecordedCommands) {
  Context context(test_vulkan::validatedOptions());
  VkDevice dev = context.device();
  constexpr VkDeviceSize kSize = 1024;
  {
    const RawBuffer raw(context, kSize, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    constexpr std::uint32_t kPattern = 0xC0FFEE11u;
    context.submitImmediate([&](VkCommandBuffer cmd) {
      vkCmdFillBuffer(cmd, raw.buffer, 0, kSize, kPattern);
      VkMemoryBarrier toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
      toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
      toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
      vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &toHost, 0, nullptr,
                           0, nullptr);
    });
    void* mapped = nullptr;
    ASSERT_EQ(vkMapMemory(dev, raw.memory, 0, kSize, 0, &mapped), VK_SUCCESS);
    const auto* words = static_cast<const std::uint32_t*>(mapped);
    for (std::size_t i = 0; i < kSize / 4; ++i) ASSERT_EQ(words[i], kPattern) << "word " << i;
    vkUnmapMemory(dev, raw.memory);
  }  // the buffer and its memory are destroyed here, before the message count is read
  EXPECT_EQ(context.validationMessageCount(), 0u);
}

// The messenger must see real problems, or "zero messages" in every other test means nothing.
// A fill at an offset that is not a multiple of 4 is invalid (VUID-vkCmdFillBuffer-dstOffset-00025);
// it is only recorded, never submitted, so the driver never executes it.
TEST(Context, ValidationMessagesAreCounted) {
  Context context(test_vulkan::validatedOptions());
  ASSERT_TRUE(context.validationEnabled());
  VkDevice dev = context.device();
  const RawBuffer raw(context, 64, 0);
  VkCommandBufferAllocateInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  cmdInfo.commandPool = context.commandPool();
  cmdInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cmdInfo.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  ASSERT_EQ(vkAllocateCommandBuffers(dev, &cmdInfo, &cmd), VK_SUCCESS);
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  ASSERT_EQ(vkBeginCommandBuffer(cmd, &begin), VK_SUCCESS);
  EXPECT_EQ(context.validationMessageCount(), 0u);
  std::fprintf(stderr, "(the next validation error is expected)\n");
  vkCmdFillBuffer(cmd, raw.buffer, 1, 4, 0u);
  EXPECT_GE(context.validationMessageCount(), 1u);
  (void)vkEndCommandBuffer(cmd);
  vkFreeCommandBuffers(dev, context.commandPool(), 1, &cmd);
}

TEST(Context, SelectsLlvmpipeByCaseInsensitiveName) {
  Context probe(test_vulkan::validatedOptions());
  const auto names = probe.availableDeviceNames();
  const bool hasLavapipe = std::any_of(
      names.begin(), names.end(), [](const std::string& n) { return lower(n).find("llvmpipe") != std::string::npos; });
  if (!hasLavapipe) GTEST_SKIP() << "lavapipe (mesa-vulkan-drivers) is not installed";
  Context context(test_vulkan::validatedOptions("LLVMpipe"));
  EXPECT_NE(lower(context.deviceName()).find("llvmpipe"), std::string::npos);
  EXPECT_EQ(context.properties().deviceType, VK_PHYSICAL_DEVICE_TYPE_CPU);
  EXPECT_EQ(context.validationMessageCount(), 0u);
  EXPECT_EQ(probe.validationMessageCount(), 0u);
}

TEST(Context, EnvironmentVariableSelectsTheDevice) {
  Context probe(test_vulkan::validatedOptions());
  const std::string first = probe.availableDeviceNames().front();
  ::setenv("TESTBED_DEVICE", lower(first).c_str(), 1);
  Context context(test_vulkan::validatedOptions());
  ::unsetenv("TESTBED_DEVICE");
  EXPECT_EQ(context.deviceName(), first);
  EXPECT_EQ(context.validationMessageCount(), 0u);
}

TEST(Context, UnknownDeviceNameThrowsListingTheDevices) {
  Context probe(test_vulkan::validatedOptions());
  const auto names = probe.availableDeviceNames();
  ASSERT_FALSE(names.empty());
  try {
    Context context(test_vulkan::validatedOptions("no-such-gpu-7f3a"));
    FAIL() << "an unknown device name must throw";
  } catch (const fw::Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("no-such-gpu-7f3a"), std::string::npos) << message;
    for (const std::string& name : names) EXPECT_NE(message.find(name), std::string::npos) << message;
  }
  EXPECT_EQ(probe.validationMessageCount(), 0u);
}

// Sets an environment variable for one scope and restores it afterwards.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

/// The fw::Error message of creating a validated Context with both environment variables set to
/// `value`; nullopt when the Context was created.
std::optional<std::string> contextErrorWith(const char* var1, const char* var2, const char* value) {
  ScopedEnv env1(var1, value);
  ScopedEnv env2(var2, value);
  try {
    Context context(test_vulkan::validatedOptions());
    return std::nullopt;
  } catch (const fw::Error& e) {
    return std::string(e.what());
  }
}

TEST(Context, MissingValidationLayerSaysWhatToInstall) {
  const auto error = contextErrorWith("VK_LAYER_PATH", "VK_ADD_LAYER_PATH", "/nonexistent-layer-dir");
  if (!error) GTEST_SKIP() << "the loader still found the validation layer (it ignores VK_LAYER_PATH here)";
  EXPECT_NE(error->find("vulkan-validationlayers"), std::string::npos) << *error;
}

TEST(Context, NoVulkanDriverSaysToInstallLavapipe) {
  const auto error = contextErrorWith("VK_ICD_FILENAMES", "VK_DRIVER_FILES", "/nonexistent-icd.json");
  ASSERT_TRUE(error.has_value()) << "a Context without any driver must throw";
  EXPECT_NE(error->find("mesa-vulkan-drivers"), std::string::npos) << *error;
}

// ---- the device choice as a pure function, on synthetic device lists (so it does not hold
// trivially on a one-device machine) ----

using fw::core::chooseDevice;
using fw::core::DeviceCandidate;

constexpr VkPhysicalDeviceType kCpu = VK_PHYSICAL_DEVICE_TYPE_CPU;
constexpr VkPhysicalDeviceType kDiscrete = VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU;
constexpr VkPhysicalDeviceType kIntegrated = VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU;
constexpr VkPhysicalDeviceType kVirtual = VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU;
constexpr VkPhysicalDeviceType kOther = VK_PHYSICAL_DEVICE_TYPE_OTHER;

TEST(DeviceChoice, BestTypeWinsWhateverTheEnumerationOrder) {
  const std::vector<DeviceCandidate> devices = {{"llvmpipe (LLVM 15)", kCpu, ""},
                                                {"Virtio GPU", kVirtual, ""},
                                                {"Intel UHD 770", kIntegrated, ""},
                                                {"NVIDIA H100", kDiscrete, ""},
                                                {"Mystery", kOther, ""}};
  EXPECT_EQ(chooseDevice(devices, ""), 3u);  // discrete
  // Every rotation of the list: the discrete GPU still wins; without it, the integrated one; then
  // virtual; then the CPU; then other.
  for (std::size_t r = 0; r < devices.size(); ++r) {
    std::vector<DeviceCandidate> rotated(devices.begin() + static_cast<std::ptrdiff_t>(r), devices.end());
    rotated.insert(rotated.end(), devices.begin(), devices.begin() + static_cast<std::ptrdiff_t>(r));
    EXPECT_EQ(rotated[chooseDevice(rotated, "")].name, "NVIDIA H100") << "rotation " << r;
  }
  std::vector<DeviceCandidate> remaining = devices;
  for (const char* expected : {"NVIDIA H100", "Intel UHD 770", "Virtio GPU", "llvmpipe (LLVM 15)", "Mystery"}) {
    const std::size_t chosen = chooseDevice(remaining, "");
    EXPECT_EQ(remaining[chosen].name, expected);
    remaining.erase(remaining.begin() + static_cast<std::ptrdiff_t>(chosen));
  }
}

TEST(DeviceChoice, UnusableDevicesAreSkippedAndTiesGoToTheFirst) {
  const std::vector<DeviceCandidate> devices = {{"NVIDIA A", kDiscrete, "no graphics queue"},
                                                {"llvmpipe", kCpu, ""},
                                                {"NVIDIA B", kDiscrete, ""},
                                                {"NVIDIA C", kDiscrete, ""}};
  EXPECT_EQ(chooseDevice(devices, ""), 2u);
  const std::vector<DeviceCandidate> none = {{"old GPU", kDiscrete, "supports only Vulkan 1.0"}};
  try {
    (void)chooseDevice(none, "");
    ADD_FAILURE() << "no usable device must throw";
  } catch (const fw::Error& e) {
    EXPECT_NE(std::string(e.what()).find("old GPU (unusable: supports only Vulkan 1.0)"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)chooseDevice({}, ""), fw::Error);
}

TEST(DeviceChoice, NameMatchesCaseInsensitivelyAndOverridesTheType) {
  const std::vector<DeviceCandidate> devices = {{"NVIDIA H100 80GB", kDiscrete, ""},
                                                {"llvmpipe (LLVM 15.0.6, 256 bits)", kCpu, ""},
                                                {"Intel Arc", kIntegrated, "no VK_KHR_swapchain"}};
  EXPECT_EQ(chooseDevice(devices, "LLVMPIPE"), 1u);
  EXPECT_EQ(chooseDevice(devices, "h100"), 0u);
  EXPECT_EQ(chooseDevice(devices, "nv"), 0u);  // a part of the name is enough
  try {
    (void)chooseDevice(devices, "arc");
    ADD_FAILURE() << "a matching but unusable device must throw";
  } catch (const fw::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no VK_KHR_swapchain"), std::string::npos) << e.what();
  }
}

TEST(DeviceChoice, ANameThatMatchesNothingThrowsListingEveryDevice) {
  const std::vector<DeviceCandidate> devices = {{"NVIDIA H100", kDiscrete, ""}, {"llvmpipe", kCpu, ""}};
  try {
    (void)chooseDevice(devices, "radeon");
    ADD_FAILURE() << "a name that matches nothing must throw";
  } catch (const fw::Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("'radeon'"), std::string::npos) << message;
    EXPECT_NE(message.find("NVIDIA H100"), std::string::npos) << message;
    EXPECT_NE(message.find("llvmpipe"), std::string::npos) << message;
  }
}

}  // namespace
