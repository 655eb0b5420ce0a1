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

#include "enumerate.hpp"

namespace fw::core {

namespace {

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
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 3;
    default: return 4;
  }
}

// The instance extensions of the loader (layer == nullptr) or of `layer`.
std::vector<VkExtensionProperties> instanceExtensions(const char* layer) {
  return enumerate<VkExtensionProperties>(
      "vkEnumerateInstanceExtensionProperties",
      [&](std::uint32_t* n, VkExtensionProperties* p) { return vkEnumerateInstanceExtensionProperties(layer, n, p); });
}

// The extensions `device` offers.
std::vector<VkExtensionProperties> deviceExtensions(VkPhysicalDevice device) {
  return enumerate<VkExtensionProperties>("vkEnumerateDeviceExtensionProperties",
                                          [&](std::uint32_t* n, VkExtensionProperties* p) {
                                            return vkEnumerateDeviceExtensionProperties(device, nullptr, n, p);
                                          });
}

// Whether `available` lists the extension `name`.
bool hasExtension(const std::vector<VkExtensionProperties>& available, const char* name) {
  return std::any_of(available.begin(), available.end(),
                     [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, name) == 0; });
}

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";
constexpr const char* kNoDeviceHint =
    "no Vulkan device found: install a Vulkan driver, e.g. `apt install mesa-vulkan-drivers` for "
    "lavapipe (the CPU device), and check `vulkaninfo --summary`";

}  // namespace

std::size_t chooseDevice(const std::vector<DeviceCandidate>& candidates, const std::string& wanted) {
  auto listNames = [&] {
    std::string s;
    for (const DeviceCandidate& c : candidates) {
      s += "\n  - " + c.name;
      if (!c.whyNot.empty()) s += " (unusable: " + c.whyNot + ")";
    }
    return s;
  };
  if (!wanted.empty()) {
    const std::string needle = lower(wanted);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const DeviceCandidate& c = candidates[i];
      if (lower(c.name).find(needle) == std::string::npos) continue;
      if (!c.whyNot.empty())
        throw Error("Vulkan device '" + c.name + "' matches '" + wanted + "' but cannot be used: " + c.whyNot);
      return i;
    }
    throw Error("no Vulkan device name contains '" + wanted +
                "' (--device / TESTBED_DEVICE); available devices:" + listNames());
  }
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (!candidates[i].whyNot.empty()) continue;
    // Strictly better only: among equals the first enumerated wins (the loader's order).
    if (!best || typeRank(candidates[i].type) < typeRank(candidates[*best].type)) best = i;
  }
  if (!best) throw Error(std::string("no usable Vulkan device; devices found:") + listNames());
  return *best;
}

struct Context::Impl {
  VkInstance instance = VK_NULL_HANDLE;  // = instanceOwner.get(), kept for brevity
  VkDevice device = VK_NULL_HANDLE;      // = deviceOwner.get()
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceFeatures enabledFeatures{};
  VkQueue queue = VK_NULL_HANDLE;
  std::uint32_t queueFamily = 0;
  std::uint32_t apiVersion = VK_API_VERSION_1_1;
  bool validation = false;
  bool debugUtils = false;
  std::atomic<std::uint32_t> messageCount{0};
  std::vector<std::string> deviceNames;
  mutable std::mutex submitMutex;  // the queue and the pool need external synchronisation
  PFN_vkSetDebugUtilsObjectNameEXT setObjectName = nullptr;
  // The owners come last, so they go first (reverse declaration order: pool, device, messenger,
  // instance), while the message counter the messenger writes to is still alive.
  UniqueInstance instanceOwner;
  InstanceHandle<VkDebugUtilsMessengerEXT> messenger;
  UniqueDevice deviceOwner;
  DeviceHandle<VkCommandPool> commandPool;

  static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT types,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* self = static_cast<Impl*>(user);
    if ((severity &
         (VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT)) == 0)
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
    info.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = &Impl::onMessage;
    info.pUserData = this;
    return info;
  }

  void createInstance(const ContextOptions& options);
  void chooseValidation(const ContextOptions& options);
  std::vector<VkExtensionProperties> availableInstanceExtensions();
  void createMessenger();
  void pickDevice(const ContextOptions& options);
  void createDevice(const ContextOptions& options);
};

namespace {

// The loader's Vulkan version, up to 1.3; devices below 1.1 are rejected in pickDevice.
std::uint32_t requestedApiVersion() {
  std::uint32_t loaderVersion = VK_API_VERSION_1_0;
  check(vkEnumerateInstanceVersion(&loaderVersion), "vkEnumerateInstanceVersion");
  if (loaderVersion < VK_API_VERSION_1_1)
    throw Error("the Vulkan loader supports only Vulkan 1.0; Vulkan 1.1 or newer is needed (update libvulkan1)");
  return std::min<std::uint32_t>(loaderVersion, VK_API_VERSION_1_3);
}

}  // namespace

// Sets `validation`. Asked for explicitly: a missing layer is an error. On by default in Debug
// builds (unless TESTBED_VALIDATION=0): a missing layer is only a warning there (and validation
// goes off).
void Context::Impl::chooseValidation(const ContextOptions& options) {
  const bool askedFor = options.validation || envIs("TESTBED_VALIDATION", "1");
  validation = askedFor;
#ifndef NDEBUG
  validation = validation || !envIs("TESTBED_VALIDATION", "0");
#endif
  if (!validation) return;
  const std::vector<VkLayerProperties> layerProps = enumerate<VkLayerProperties>(
      "vkEnumerateInstanceLayerProperties",
      [](std::uint32_t* n, VkLayerProperties* p) { return vkEnumerateInstanceLayerProperties(n, p); });
  const bool found = std::any_of(layerProps.begin(), layerProps.end(), [](const VkLayerProperties& l) {
    return std::strcmp(l.layerName, kValidationLayer) == 0;
  });
  if (!found && !askedFor) {
    std::fprintf(stderr,
                 "warning: %s is not installed (apt install vulkan-validationlayers); running this Debug "
                 "build without validation\n",
                 kValidationLayer);
    validation = false;
  } else if (!found) {
    throw Error(std::string("validation was requested but ") + kValidationLayer +
                " is not installed: install it with `apt install vulkan-validationlayers`, or run without "
                "--validation / TESTBED_VALIDATION=1");
  }
}

// The loader's instance extensions, and the validation layer's when validation is on (the layer
// itself provides VK_EXT_debug_utils).
std::vector<VkExtensionProperties> Context::Impl::availableInstanceExtensions() {
  std::vector<VkExtensionProperties> available = instanceExtensions(nullptr);
  if (validation) {
    const std::vector<VkExtensionProperties> layerExt = instanceExtensions(kValidationLayer);
    available.insert(available.end(), layerExt.begin(), layerExt.end());
  }
  return available;
}

void Context::Impl::createInstance(const ContextOptions& options) {
  const std::uint32_t requested = requestedApiVersion();
  chooseValidation(options);
  std::vector<const char*> layers;
  std::vector<const char*> extensions = options.instanceExtensions;
  const std::vector<VkExtensionProperties> available = availableInstanceExtensions();
  if (validation) layers.push_back(kValidationLayer);
  debugUtils = validation && hasExtension(available, VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  if (validation && !debugUtils)
    throw Error("validation was requested but VK_EXT_debug_utils is missing; reinstall vulkan-validationlayers");
  if (debugUtils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);

  VkInstanceCreateFlags flags = 0;
#ifdef VK_KHR_portability_enumeration
  // MoltenVK (macOS) only shows up with the portability enumeration bit.
  if (hasExtension(available, VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME)) {
    extensions.push_back(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
    flags |= VK_INSTANCE_CREATE_ENUMERATE_PORTABILITY_BIT_KHR;
  }
#endif
  for (const char* ext : options.instanceExtensions)
    if (!hasExtension(available, ext))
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
  instanceOwner.reset(instance);
  apiVersion = requested;
  if (debugUtils) createMessenger();
}

void Context::Impl::createMessenger() {
  auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
  auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
  setObjectName = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
      vkGetInstanceProcAddr(instance, "vkSetDebugUtilsObjectNameEXT"));
  if (create == nullptr || destroy == nullptr)
    throw Error("vkCreate/DestroyDebugUtilsMessengerEXT missing although VK_EXT_debug_utils is enabled");
  VkDebugUtilsMessengerCreateInfoEXT mi = messengerInfo();
  VkDebugUtilsMessengerEXT created = VK_NULL_HANDLE;
  check(create(instance, &mi, nullptr, &created), "vkCreateDebugUtilsMessengerEXT");
  messenger = {instance, created, destroy};
}

void Context::Impl::pickDevice(const ContextOptions& options) {
  const std::vector<VkPhysicalDevice> devices =
      enumerate<VkPhysicalDevice>("vkEnumeratePhysicalDevices", [&](std::uint32_t* n, VkPhysicalDevice* d) {
        const VkResult r = vkEnumeratePhysicalDevices(instance, n, d);
        if (r == VK_ERROR_INITIALIZATION_FAILED) throw Error(kNoDeviceHint);
        return r;
      });
  if (devices.empty()) throw Error(kNoDeviceHint);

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
    const std::vector<VkQueueFamilyProperties> families = enumerate<VkQueueFamilyProperties>(
        "vkGetPhysicalDeviceQueueFamilyProperties",
        [&](std::uint32_t* n, VkQueueFamilyProperties* f) { vkGetPhysicalDeviceQueueFamilyProperties(d, n, f); });
    for (std::uint32_t i = 0; i < families.size(); ++i) {
      if ((families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) == 0 || families[i].queueCount == 0) continue;
      if (options.presentationSupport && !options.presentationSupport(instance, d, i)) continue;
      c.family = i;
      break;
    }
    if (!c.family)
      c.whyNot = options.presentationSupport ? "no graphics queue that can present to the window" : "no graphics queue";
    if (c.props.apiVersion < VK_API_VERSION_1_1) c.whyNot = "supports only Vulkan 1.0";
    if (options.presentation && c.whyNot.empty()) {
      if (!hasExtension(deviceExtensions(d), VK_KHR_SWAPCHAIN_EXTENSION_NAME)) c.whyNot = "no VK_KHR_swapchain";
    }
    candidates.push_back(c);
  }

  std::vector<DeviceCandidate> pure;
  for (const Candidate& c : candidates) pure.push_back({c.props.deviceName, c.props.deviceType, c.whyNot});
  std::string wanted = options.deviceName;
  if (wanted.empty()) {
    if (const char* env = std::getenv("TESTBED_DEVICE")) wanted = env;
  }
  const Candidate* chosen = &candidates.at(chooseDevice(pure, wanted));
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
  for (const VkExtensionProperties& e : deviceExtensions(physicalDevice))
    if (std::strcmp(e.extensionName, "VK_KHR_portability_subset") == 0)
      extensions.push_back("VK_KHR_portability_subset");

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
  deviceOwner.reset(device);
  vkGetDeviceQueue(device, queueFamily, 0, &queue);

  VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  poolInfo.queueFamilyIndex = queueFamily;
  VkCommandPool pool = VK_NULL_HANDLE;
  check(vkCreateCommandPool(device, &poolInfo, nullptr, &pool), "vkCreateCommandPool");
  commandPool = {device, pool, vkDestroyCommandPool};
}

// A throwing step leaves impl_'s owners to release what was created so far, in reverse order.
Context::Context(const ContextOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->createInstance(options);
  impl_->pickDevice(options);
  impl_->createDevice(options);
}

Context::~Context() = default;

VkInstance Context::instance() const { return impl_->instance; }
VkPhysicalDevice Context::physicalDevice() const { return impl_->physicalDevice; }
VkDevice Context::device() const { return impl_->device; }
VkQueue Context::graphicsQueue() const { return impl_->queue; }
std::uint32_t Context::graphicsQueueFamily() const { return impl_->queueFamily; }
VkCommandPool Context::commandPool() const { return impl_->commandPool.get(); }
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
  // Both freed on every path, exceptions included.
  const CommandBuffer cmd(impl_->device, impl_->commandPool.get());
  const DeviceHandle<VkFence> fence = createFence(impl_->device);
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  check(vkBeginCommandBuffer(cmd.get(), &begin), "vkBeginCommandBuffer");
  record(cmd.get());
  check(vkEndCommandBuffer(cmd.get()), "vkEndCommandBuffer");

  const VkCommandBuffer raw = cmd.get();
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &raw;
  check(vkQueueSubmit(impl_->queue, 1, &submit, fence.get()), "vkQueueSubmit");
  const VkFence f = fence.get();
  check(vkWaitForFences(impl_->device, 1, &f, VK_TRUE, UINT64_MAX), "vkWaitForFences");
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
