// fw::core::Context: instance (+ validation layer and debug messenger), physical-device choice,
// logical device with one graphics queue, and a resettable command pool.
#include "fw/core/context.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>
#include <sstream>

namespace fw::core {

namespace {

const char* resultName(VkResult result) {
  switch (result) {
#define FW_CASE(r) \
  case r:          \
    return #r;
    FW_CASE(VK_SUCCESS)
    FW_CASE(VK_NOT_READY)
    FW_CASE(VK_TIMEOUT)
    FW_CASE(VK_INCOMPLETE)
    FW_CASE(VK_SUBOPTIMAL_KHR)
    FW_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    FW_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    FW_CASE(VK_ERROR_INITIALIZATION_FAILED)
    FW_CASE(VK_ERROR_DEVICE_LOST)
    FW_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    FW_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    FW_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    FW_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    FW_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    FW_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    FW_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    FW_CASE(VK_ERROR_FRAGMENTED_POOL)
    FW_CASE(VK_ERROR_OUT_OF_POOL_MEMORY)
    FW_CASE(VK_ERROR_SURFACE_LOST_KHR)
    FW_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    FW_CASE(VK_ERROR_OUT_OF_DATE_KHR)
    FW_CASE(VK_ERROR_VALIDATION_FAILED_EXT)
#undef FW_CASE
    default:
      return "VkResult";
  }
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool envIs(const char* name, const char* value) {
  const char* v = std::getenv(name);
  return v != nullptr && std::strcmp(v, value) == 0;
}

// Rank of a device type in the automatic choice: lower is better.
int typeRank(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
      return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
      return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
      return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
      return 3;
    default:
      return 4;
  }
}

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr const char* kNoDeviceHint =
    "no Vulkan device found: install a Vulkan driver, e.g. `apt install mesa-vulkan-drivers` for "
    "lavapipe (the CPU device), and check `vulkaninfo --summary`";

}  // namespace

void check(VkResult result, const char* what) {
  if (result == VK_SUCCESS) return;
  std::ostringstream os;
  os << what << " failed: " << resultName(result) << " (" << static_cast<int>(result) << ")";
  if (result == VK_ERROR_OUT_OF_DEVICE_MEMORY || result == VK_ERROR_OUT_OF_HOST_MEMORY)
    os << "; reduce the image size or the number of objects";
  if (result == VK_ERROR_DEVICE_LOST) os << "; the driver reset the device (a shader hung or crashed)";
  throw Error(os.str());
}

struct Context::Impl {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceFeatures enabledFeatures{};
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  std::uint32_t queueFamily = 0;
  VkCommandPool commandPool = VK_NULL_HANDLE;
  std::uint32_t apiVersion = VK_API_VERSION_1_1;
  bool validation = false;
  bool debugUtils = false;
  std::atomic<std::uint32_t> messageCount{0};
  std::vector<std::string> deviceNames;
  mutable std::mutex submitMutex;  // the queue and the pool need external synchronisation
  PFN_vkSetDebugUtilsObjectNameEXT setObjectName = nullptr;

  static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT types,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                  void* user) {
    auto* self = static_cast<Impl*>(user);
    if ((severity & (VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT)) == 0)
      return VK_FALSE;
    self->messageCount.fetch_add(1);
    const char* level = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "ERROR" : "WARNING";
    const char* kind = (types & VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT)    ? "validation"
                       : (types & VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT) ? "performance"
                                                                                   : "general";
    std::fprintf(stderr, "[vulkan %s %s] %s\n", kind, level, data && data->pMessage ? data->pMessage : "(no message)");
    return VK_FALSE;  // never abort the call: the count is what tests check
  }

  VkDebugUtilsMessengerCreateInfoEXT messengerInfo() {
    VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = &Impl::onMessage;
    info.pUserData = this;
    return info;
  }

  void createInstance(const ContextOptions& options);
  void pickDevice(const ContextOptions& options);
  void createDevice(const ContextOptions& options);
  void destroy();
};

void Context::Impl::createInstance(const ContextOptions& options) {
  std::uint32_t loaderVersion = VK_API_VERSION_1_0;
  check(vkEnumerateInstanceVersion(&loaderVersion), "vkEnumerateInstanceVersion");
  if (loaderVersion < VK_API_VERSION_1_1)
    throw Error("the Vulkan loader supports only Vulkan 1.0; Vulkan 1.1 or newer is needed (update libvulkan1)");
  // Ask for what the loader offers, up to 1.3; devices below 1.1 are rejected in pickDevice.
  const std::uint32_t requested = std::min<std::uint32_t>(loaderVersion, VK_API_VERSION_1_3);

  // Asked for explicitly: a missing layer is an error. On by default in Debug builds (unless
  // TESTBED_VALIDATION=0): a missing layer is only a warning there.
  const bool askedFor = options.validation || envIs("TESTBED_VALIDATION", "1");
  validation = askedFor;
#ifndef NDEBUG
  validation = validation || !envIs("TESTBED_VALIDATION", "0");
#endif

  std::vector<const char*> layers;
  std::vector<const char*> extensions = options.instanceExtensions;
  std::uint32_t count = 0;
  check(vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr), "vkEnumerateInstanceExtensionProperties");
  std::vector<VkExtensionProperties> available(count);
  check(vkEnumerateInstanceExtensionProperties(nullptr, &count, available.data()), "vkEnumerateInstanceExtensionProperties");
  auto hasExtension = [&](const char* name) {
    return std::any_of(available.begin(), available.end(), [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
  };

  if (validation) {
    check(vkEnumerateInstanceLayerProperties(&count, nullptr), "vkEnumerateInstanceLayerProperties");
    std::vector<VkLayerProperties> layerProps(count);
    check(vkEnumerateInstanceLayerProperties(&count, layerProps.data()), "vkEnumerateInstanceLayerProperties");
    const bool found = std::any_of(layerProps.begin(), layerProps.end(),
                                   [](const VkLayerProperties& l) { return std::strcmp(l.layerName, kValidationLayer) == 0; });
    if (!found && !askedFor) {
      std::fprintf(stderr, "warning: %s is not installed (apt install vulkan-validationlayers); running this Debug "
                           "build without validation\n", kValidationLayer);
      validation = false;
    } else if (!found) {
      throw Error(std::string("validation was requested but ") + kValidationLayer +
                  " is not installed: install it with `apt install vulkan-validationlayers`, or run without "
                  "--validation / TESTBED_VALIDATION=1");
    }
  }
  if (validation) {
    layers.push_back(kValidationLayer);
    // The layer itself provides VK_EXT_debug_utils.
    check(vkEnumerateInstanceExtensionProperties(kValidationLayer, &count, nullptr), "vkEnumerateInstanceExtensionProperties");
    std::vector<VkExtensionProperties> layerExt(count);
    check(vkEnumerateInstanceExtensionProperties(kValidationLayer, &count, layerExt.data()), "vkEnumerateInstanceExtensionProperties");
    available.insert(available.end(), layerExt.begin(), layerExt.end());
  }
  debugUtils = validation && hasExtension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  if (validation && !debugUtils)
    throw Error("validation was requested but VK_EXT_debug_utils is missing; reinstall vulkan-validationlayers");
  if (debugUtils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

  VkInstanceCreateFlags flags = 0;
#ifdef VK_KHR_portability_enumeration
  // MoltenVK (macOS) only shows up with the portability enumeration bit.
  if (hasExtension(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME)) {
    extensions.push_back(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
    flags |= VK_INSTANCE_CREATE_ENUMERATE_PORTABILITY_BIT_KHR;
  }
#endif
  for (const char* ext : options.instanceExtensions)
    if (!hasExtension(ext))
      throw Error(std::string("the Vulkan instance extension ") + ext +
                  " is not available (for a window: is a display server running? try `xvfb-run -a`)");

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = options.applicationName.c_str();
  app.applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0);
  app.pEngineName = "fw";
  app.engineVersion = VK_MAKE_API_VERSION(0, 0, 1, 0);
  app.apiVersion = requested;

  VkDebugUtilsMessengerCreateInfoEXT chained = messengerInfo();  // also reports create/destroy
  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  info.pNext = debugUtils ? &chained : nullptr;
  info.flags = flags;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  const VkResult r = vkCreateInstance(&info, nullptr, &instance);
  if (r == VK_ERROR_INCOMPATIBLE_DRIVER) throw Error(kNoDeviceHint);
  check(r, "vkCreateInstance");
  apiVersion = requested;

  if (debugUtils) {
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    setObjectName = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(vkGetInstanceProcAddr(instance, "vkSetDebugUtilsObjectNameEXT"));
    if (create == nullptr) throw Error("vkCreateDebugUtilsMessengerEXT missing although VK_EXT_debug_utils is enabled");
    VkDebugUtilsMessengerCreateInfoEXT mi = messengerInfo();
    check(create(instance, &mi, nullptr, &messenger), "vkCreateDebugUtilsMessengerEXT");
  }
}

void Context::Impl::pickDevice(const ContextOptions& options) {
  std::uint32_t count = 0;
  VkResult r = vkEnumeratePhysicalDevices(instance, &count, nullptr);
  if (r == VK_ERROR_INITIALIZATION_FAILED || (r == VK_SUCCESS && count == 0)) throw Error(kNoDeviceHint);
  check(r, "vkEnumeratePhysicalDevices");
  std::vector<VkPhysicalDevice> devices(count);
  check(vkEnumeratePhysicalDevices(instance, &count, devices.data()), "vkEnumeratePhysicalDevices");
  devices.resize(count);

  struct Candidate {
    VkPhysicalDevice device;
    VkPhysicalDeviceProperties props;
    std::optional<std::uint32_t> family;  // graphics (+ present) family, if any
    std::string whyNot;                   // why it cannot be used
  };
  std::vector<Candidate> candidates;
  for (VkPhysicalDevice d : devices) {
    Candidate c{d, {}, std::nullopt, {}};
    vkGetPhysicalDeviceProperties(d, &c.props);
    deviceNames.emplace_back(c.props.deviceName);
    std::uint32_t nf = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(d, &nf, nullptr);
    std::vector<VkQueueFamilyProperties> families(nf);
    vkGetPhysicalDeviceQueueFamilyProperties(d, &nf, families.data());
    for (std::uint32_t i = 0; i < nf; ++i) {
      if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) == 0 || families[i].queueCount == 0) continue;
      if (options.presentationSupport && !options.presentationSupport(instance, d, i)) continue;
      c.family = i;
      break;
    }
    if (!c.family) c.whyNot = options.presentationSupport ? "no graphics queue that can present to the window" : "no graphics queue";
    if (c.props.apiVersion < VK_API_VERSION_1_1) c.whyNot = "supports only Vulkan 1.0";
    if (options.presentation && c.whyNot.empty()) {
      std::uint32_t ne = 0;
      check(vkEnumerateDeviceExtensionProperties(d, nullptr, &ne, nullptr), "vkEnumerateDeviceExtensionProperties");
      std::vector<VkExtensionProperties> exts(ne);
      check(vkEnumerateDeviceExtensionProperties(d, nullptr, &ne, exts.data()), "vkEnumerateDeviceExtensionProperties");
      const bool swapchain = std::any_of(exts.begin(), exts.end(), [](const VkExtensionProperties& e) {
        return std::strcmp(e.extensionName, VK_KHR_SWAPCHAIN_EXTENSION_NAME) == 0;
      });
      if (!swapchain) c.whyNot = "no VK_KHR_swapchain";
    }
    candidates.push_back(c);
  }

  auto listNames = [&] {
    std::string s;
    for (const Candidate& c : candidates) {
      s += "\n  - ";
      s += c.props.deviceName;
      if (!c.whyNot.empty()) s += " (unusable: " + c.whyNot + ")";
    }
    return s;
  };

  std::string wanted = options.deviceName;
  if (wanted.empty()) {
    if (const char* env = std::getenv("TESTBED_DEVICE")) wanted = env;
  }
  const Candidate* chosen = nullptr;
  if (!wanted.empty()) {
    const std::string needle = lower(wanted);
    for (const Candidate& c : candidates) {
      if (lower(c.props.deviceName).find(needle) == std::string::npos) continue;
      if (!c.whyNot.empty())
        throw Error("Vulkan device '" + std::string(c.props.deviceName) + "' matches '" + wanted + "' but cannot be used: " + c.whyNot);
      chosen = &c;
      break;
    }
    if (chosen == nullptr)
      throw Error("no Vulkan device name contains '" + wanted + "' (--device / TESTBED_DEVICE); available devices:" + listNames());
  } else {
    for (const Candidate& c : candidates) {
      if (!c.whyNot.empty()) continue;
      if (chosen == nullptr || typeRank(c.props.deviceType) < typeRank(chosen->props.deviceType)) chosen = &c;
    }
    if (chosen == nullptr) throw Error(std::string("no usable Vulkan device; devices found:") + listNames());
  }
  physicalDevice = chosen->device;
  properties = chosen->props;
  queueFamily = *chosen->family;
  apiVersion = std::min(apiVersion, properties.apiVersion);
}

void Context::Impl::createDevice(const ContextOptions& options) {
  VkPhysicalDeviceFeatures supported{};
  vkGetPhysicalDeviceFeatures(physicalDevice, &supported);
  // Optional features the modules above use when present (wireframes, anisotropic sampling...).
  enabledFeatures.samplerAnisotropy = supported.samplerAnisotropy;
  enabledFeatures.fillModeNonSolid = supported.fillModeNonSolid;
  enabledFeatures.wideLines = supported.wideLines;
  enabledFeatures.independentBlend = supported.independentBlend;
  enabledFeatures.depthClamp = supported.depthClamp;
  enabledFeatures.shaderInt64 = supported.shaderInt64;
  enabledFeatures.fragmentStoresAndAtomics = supported.fragmentStoresAndAtomics;
  enabledFeatures.vertexPipelineStoresAndAtomics = supported.vertexPipelineStoresAndAtomics;

  std::vector<const char*> extensions;
  if (options.presentation) extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  std::uint32_t ne = 0;
  check(vkEnumerateDeviceExtensionProperties(physicalDevice, nullptr, &ne, nullptr), "vkEnumerateDeviceExtensionProperties");
  std::vector<VkExtensionProperties> exts(ne);
  check(vkEnumerateDeviceExtensionProperties(physicalDevice, nullptr, &ne, exts.data()), "vkEnumerateDeviceExtensionProperties");
  for (const VkExtensionProperties& e : exts)
    if (std::strcmp(e.extensionName, "VK_KHR_portability_subset") == 0) extensions.push_back("VK_KHR_portability_subset");

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queueInfo.queueFamilyIndex = queueFamily;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;

  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queueInfo;
  info.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  info.pEnabledFeatures = &enabledFeatures;
  check(vkCreateDevice(physicalDevice, &info, nullptr, &device), "vkCreateDevice");
  vkGetDeviceQueue(device, queueFamily, 0, &queue);

  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = queueFamily;
  check(vkCreateCommandPool(device, &poolInfo, nullptr, &commandPool), "vkCreateCommandPool");
}

void Context::Impl::destroy() {
  if (device != VK_NULL_HANDLE) {
    vkDeviceWaitIdle(device);
    if (commandPool != VK_NULL_HANDLE) vkDestroyCommandPool(device, commandPool, nullptr);
    vkDestroyDevice(device, nullptr);
  }
  if (messenger != VK_NULL_HANDLE) {
    auto destroyFn = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    if (destroyFn != nullptr) destroyFn(instance, messenger, nullptr);
  }
  if (instance != VK_NULL_HANDLE) vkDestroyInstance(instance, nullptr);
  device = VK_NULL_HANDLE;
  messenger = VK_NULL_HANDLE;
  instance = VK_NULL_HANDLE;
}

Context::Context(const ContextOptions& options) : impl_(std::make_unique<Impl>()) {
  try {
    impl_->createInstance(options);
    impl_->pickDevice(options);
    impl_->createDevice(options);
  } catch (...) {
    impl_->destroy();  // the destructor does not run for a throwing constructor
    throw;
  }
}

Context::~Context() { impl_->destroy(); }

VkInstance Context::instance() const { return impl_->instance; }
VkPhysicalDevice Context::physicalDevice() const { return impl_->physicalDevice; }
VkDevice Context::device() const { return impl_->device; }
VkQueue Context::graphicsQueue() const { return impl_->queue; }
std::uint32_t Context::graphicsQueueFamily() const { return impl_->queueFamily; }
VkCommandPool Context::commandPool() const { return impl_->commandPool; }
const VkPhysicalDeviceProperties& Context::properties() const { return impl_->properties; }
std::string Context::deviceName() const { return impl_->properties.deviceName; }
std::uint32_t Context::validationMessageCount() const { return impl_->messageCount.load(); }
bool Context::validationEnabled() const { return impl_->validation; }
std::uint32_t Context::apiVersion() const { return impl_->apiVersion; }
const VkPhysicalDeviceFeatures& Context::enabledFeatures() const { return impl_->enabledFeatures; }
std::vector<std::string> Context::availableDeviceNames() const { return impl_->deviceNames; }

void Context::waitIdle() const { check(vkDeviceWaitIdle(impl_->device), "vkDeviceWaitIdle"); }

std::uint32_t Context::findMemoryType(std::uint32_t typeBits, VkMemoryPropertyFlags properties) const {
  VkPhysicalDeviceMemoryProperties mem{};
  vkGetPhysicalDeviceMemoryProperties(impl_->physicalDevice, &mem);
  for (std::uint32_t i = 0; i < mem.memoryTypeCount; ++i)
    if ((typeBits & (1u << i)) != 0 && (mem.memoryTypes[i].propertyFlags & properties) == properties) return i;
  std::ostringstream os;
  os << "no memory type on '" << impl_->properties.deviceName << "' has the properties 0x" << std::hex << properties
     << " for type bits 0x" << typeBits;
  throw Error(os.str());
}

VkFormat Context::findSupportedFormat(const std::vector<VkFormat>& candidates, VkFormatFeatureFlags features) const {
  for (VkFormat f : candidates) {
    VkFormatProperties props{};
    vkGetPhysicalDeviceFormatProperties(impl_->physicalDevice, f, &props);
    if ((props.optimalTilingFeatures & features) == features) return f;
  }
  std::ostringstream os;
  os << "none of the " << candidates.size() << " candidate formats supports features 0x" << std::hex << features
     << " with optimal tiling on '" << impl_->properties.deviceName << "'";
  throw Error(os.str());
}

VkFormat Context::depthFormat() const {
  return findSupportedFormat({VK_FORMAT_D32_SFLOAT, VK_FORMAT_D32_SFLOAT_S8_UINT, VK_FORMAT_D24_UNORM_S8_UINT},
                             VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT);
}

void Context::submitImmediate(const std::function<void(VkCommandBuffer)>& record) const {
  std::lock_guard lock(impl_->submitMutex);
  VkDevice dev = impl_->device;
  VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  alloc.commandPool = impl_->commandPool;
  alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  alloc.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  check(vkAllocateCommandBuffers(dev, &alloc, &cmd), "vkAllocateCommandBuffers");
  VkFence fence = VK_NULL_HANDLE;
  // Frees the command buffer and the fence on every path, exceptions included.
  struct Cleanup {
    VkDevice dev;
    VkCommandPool pool;
    VkCommandBuffer& cmd;
    VkFence& fence;
    ~Cleanup() {
      if (fence != VK_NULL_HANDLE) vkDestroyFence(dev, fence, nullptr);
      vkFreeCommandBuffers(dev, pool, 1, &cmd);
    }
  } cleanup{dev, impl_->commandPool, cmd, fence};

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(vkBeginCommandBuffer(cmd, &begin), "vkBeginCommandBuffer");
  record(cmd);
  check(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");

  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  check(vkCreateFence(dev, &fenceInfo, nullptr, &fence), "vkCreateFence");
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cmd;
  check(vkQueueSubmit(impl_->queue, 1, &submit, fence), "vkQueueSubmit");
  check(vkWaitForFences(dev, 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
}

void Context::setObjectName(std::uint64_t handle, VkObjectType type, const char* name) const {
  if (impl_->setObjectName == nullptr) return;
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = name;
  check(impl_->setObjectName(impl_->device, &info), "vkSetDebugUtilsObjectNameEXT");
}

}  // namespace fw::core
