// fw::core::Window (GLFW) and fw::core::WindowTarget (surface + swapchain).
#include "fw/core/window_target.hpp"

#include "enumerate.hpp"
#include "fw/core/image.hpp"

#include <algorithm>
#include <mutex>
#include <string>
#include <utility>

namespace fw::core {

namespace {

// GLFW is initialised by the first Window and terminated with the last one.
std::mutex glfwMutex;
int glfwUsers = 0;
std::string lastGlfwError;

void onGlfwError(int code, const char* description) {
  lastGlfwError = std::string(description ? description : "unknown") + " (GLFW error " + std::to_string(code) + ")";
}

void acquireGlfw() {
  std::lock_guard lock(glfwMutex);
  if (glfwUsers == 0) {
    glfwSetErrorCallback(&onGlfwError);
    if (glfwInit() != GLFW_TRUE)
      throw Error("cannot open a window: GLFW could not initialise (" + lastGlfwError +
                  "). Is there a display? Run under `xvfb-run -a`, set DISPLAY, or use --offscreen");
    if (glfwVulkanSupported() != GLFW_TRUE) {
      glfwTerminate();
      throw Error("GLFW found no Vulkan loader; install libvulkan1 and a driver (mesa-vulkan-drivers)");
    }
  }
  ++glfwUsers;
}

void releaseGlfw() {
  std::lock_guard lock(glfwMutex);
  if (--glfwUsers == 0) glfwTerminate();
}

}  // namespace

// ---------------------------------------------------------------- Window

Window::Window(const WindowOptions& options) {
  acquireGlfw();
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, options.resizable ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(std::max(1, options.width), std::max(1, options.height), options.title.c_str(), nullptr,
                             nullptr);
  if (window_ == nullptr) {
    releaseGlfw();
    throw Error("glfwCreateWindow failed: " + lastGlfwError);
  }
  glfwSetWindowUserPointer(window_, this);
  glfwSetFramebufferSizeCallback(window_, &Window::onFramebufferSize);
  glfwSetWindowIconifyCallback(window_, &Window::onIconify);
  glfwSetKeyCallback(window_, &Window::onKey);
  glfwSetMouseButtonCallback(window_, &Window::onMouseButton);
  glfwSetScrollCallback(window_, &Window::onScroll);
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window_, &x, &y);
  input_.cursor_ = input_.previousCursor_ = {x, y};
}

Window::~Window() {
  glfwDestroyWindow(window_);
  releaseGlfw();
}

std::vector<const char*> Window::requiredInstanceExtensions() {
  std::uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (names == nullptr)
    throw Error("GLFW cannot create Vulkan surfaces here (" + lastGlfwError +
                "); create a Window first, or use --offscreen");
  return {names, names + count};
}

bool Window::presentationSupport(VkInstance instance, VkPhysicalDevice device, std::uint32_t family) {
  return glfwGetPhysicalDevicePresentationSupport(instance, device, family) == GLFW_TRUE;
}

VkExtent2D Window::framebufferExtent() const {
  int w = 0;
  int h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {static_cast<std::uint32_t>(std::max(0, w)), static_cast<std::uint32_t>(std::max(0, h))};
}

bool Window::minimised() const {
  const VkExtent2D e = framebufferExtent();
  return iconified_ || glfwGetWindowAttrib(window_, GLFW_ICONIFIED) == GLFW_TRUE || e.width == 0 || e.height == 0;
}

void Window::iconify() { glfwIconifyWindow(window_); }

void Window::restore() {
  glfwRestoreWindow(window_);
  resized_ = true;  // the swapchain may be out of date after a restore
}

void Window::setSize(int width, int height) {
  glfwSetWindowSize(window_, width, height);
  pollEvents();
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }

void Window::pollEvents() { glfwPollEvents(); }

bool Window::consumeResized() { return std::exchange(resized_, false); }

void Window::pollInput() {
  input_.keysPressed_.fill(false);
  input_.scroll_ = 0.0;
  input_.previousCursor_ = input_.cursor_;
  pollEvents();
  double x = 0.0, y = 0.0;
  glfwGetCursorPos(window_, &x, &y);
  input_.cursor_ = {x, y};
}

void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }

void Window::onKey(GLFWwindow* window, int key, int /*scancode*/, int action, int /*mods*/) {
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(window));
  if (self == nullptr || !InputState::valid(key)) return;  // GLFW_KEY_UNKNOWN is -1
  const auto k = static_cast<std::size_t>(key);
  if (action == GLFW_PRESS) self->input_.keysPressed_[k] = true;
  if (action != GLFW_REPEAT) self->input_.keysDown_[k] = action == GLFW_PRESS;
}

void Window::onMouseButton(GLFWwindow* window, int button, int action, int /*mods*/) {
  auto* self = static_cast<Window*>(glfwGetWindowUserPointer(window));
  if (self == nullptr || button < 0 || button >= InputState::kButtons) return;
  self->input_.buttonsDown_[static_cast<std::size_t>(button)] = action == GLFW_PRESS;
}

void Window::onScroll(GLFWwindow* window, double /*dx*/, double dy) {
  if (auto* self = static_cast<Window*>(glfwGetWindowUserPointer(window))) self->input_.scroll_ += dy;
}

void Window::onFramebufferSize(GLFWwindow* window, int /*width*/, int /*height*/) {
  if (auto* self = static_cast<Window*>(glfwGetWindowUserPointer(window))) self->resized_ = true;
}

void Window::onIconify(GLFWwindow* window, int iconified) {
  if (auto* self = static_cast<Window*>(glfwGetWindowUserPointer(window))) {
    self->iconified_ = iconified == GLFW_TRUE;
    self->resized_ = true;
  }
}

// ---------------------------------------------------------------- WindowTarget

WindowTarget::WindowTarget(const Context& context, Window& window) : context_(context), window_(window) {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  check(glfwCreateWindowSurface(context.instance(), window.handle(), nullptr, &surface), "glfwCreateWindowSurface");
  surface_ = {context.instance(), surface, vkDestroySurfaceKHR};
  VkBool32 supported = VK_FALSE;
  check(vkGetPhysicalDeviceSurfaceSupportKHR(context.physicalDevice(), context.graphicsQueueFamily(), surface,
                                             &supported),
        "vkGetPhysicalDeviceSurfaceSupportKHR");
  if (supported != VK_TRUE) {
    throw Error("the graphics queue of '" + context.deviceName() +
                "' cannot present to this window; create the Context with presentation = true and "
                "presentationSupport = Window::presentationSupport");
  }
  createSwapchain();  // on a throw, the owners release what was made
}

// The device may still present or render into the images: wait, then the owners go (views,
// swapchain, then the surface, which must die before the instance and after the swapchain).
WindowTarget::~WindowTarget() { (void)vkDeviceWaitIdle(context_.device()); }

VkImageView WindowTarget::imageView(std::uint32_t i) const {
  if (i >= views_.size()) throw Error("WindowTarget::imageView: index out of range");
  return views_[i].get();
}

VkImage WindowTarget::image(std::uint32_t i) const {
  if (i >= images_.size()) throw Error("WindowTarget::image: index out of range");
  return images_[i];
}

void WindowTarget::createSwapchain() {
  VkPhysicalDevice pd = context_.physicalDevice();
  VkSurfaceCapabilitiesKHR caps{};
  check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(pd, surface_.get(), &caps),
        "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");

  VkExtent2D extent = caps.currentExtent;
  if (extent.width == 0xFFFFFFFFu) {  // the surface lets the swapchain decide: use the framebuffer size
    const VkExtent2D fb = window_.framebufferExtent();
    extent.width = std::clamp(fb.width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(fb.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (extent.width == 0 || extent.height == 0) {
    needsRecreate_ = true;  // minimised: keep the old swapchain, try again when restored
    return;
  }

  const std::vector<VkSurfaceFormatKHR> formats = enumerate<VkSurfaceFormatKHR>(
      "vkGetPhysicalDeviceSurfaceFormatsKHR", [&](std::uint32_t* n, VkSurfaceFormatKHR* f) {
        return vkGetPhysicalDeviceSurfaceFormatsKHR(pd, surface_.get(), n, f);
      });
  if (formats.empty()) throw Error("the window surface offers no formats");
  // UNORM first so that window output matches the 8-bit UNORM offscreen images byte for byte.
  const VkFormat preferred[] = {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_B8G8R8A8_SRGB,
                                VK_FORMAT_R8G8B8A8_SRGB};
  VkSurfaceFormatKHR chosen = formats[0];
  bool found = false;
  for (VkFormat want : preferred) {
    for (const VkSurfaceFormatKHR& f : formats)
      if (f.format == want && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
        chosen = f;
        found = true;
        break;
      }
    if (found) break;
  }
  if (format_ != VK_FORMAT_UNDEFINED && chosen.format != format_)
    throw Error("the window surface changed its format on recreation; this is not supported");

  std::uint32_t imageCount = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) imageCount = std::min(imageCount, caps.maxImageCount);

  usage_ = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  usage_ |= caps.supportedUsageFlags & (VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);

  VkCompositeAlphaFlagBitsKHR alpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  if ((caps.supportedCompositeAlpha & alpha) == 0) {
    for (VkCompositeAlphaFlagBitsKHR a : {VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR, VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR,
                                          VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR})
      if (caps.supportedCompositeAlpha & a) {
        alpha = a;
        break;
      }
  }

  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface_.get();
  info.minImageCount = imageCount;
  info.imageFormat = chosen.format;
  info.imageColorSpace = chosen.colorSpace;
  info.imageExtent = extent;
  info.imageArrayLayers = 1;
  info.imageUsage = usage_;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = alpha;
  info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always supported; vsync
  info.clipped = VK_TRUE;
  info.oldSwapchain = swapchain_.get();
  VkSwapchainKHR created = VK_NULL_HANDLE;
  check(vkCreateSwapchainKHR(context_.device(), &info, nullptr, &created), "vkCreateSwapchainKHR");
  views_.clear();
  images_.clear();
  swapchain_ = {context_.device(), created, vkDestroySwapchainKHR};  // the old one goes here
  format_ = chosen.format;
  extent_ = extent;

  images_ = enumerate<VkImage>("vkGetSwapchainImagesKHR", [&](std::uint32_t* n, VkImage* images) {
    return vkGetSwapchainImagesKHR(context_.device(), created, n, images);
  });
  for (VkImage image : images_) views_.push_back(createImageView(context_, image, format_, VK_IMAGE_ASPECT_COLOR_BIT));
  needsRecreate_ = false;
  ++generation_;
}

void WindowTarget::recreate() {
  if (window_.minimised()) {
    needsRecreate_ = true;
    return;
  }
  context_.waitIdle();
  createSwapchain();
}

std::optional<std::uint32_t> WindowTarget::acquire(VkSemaphore signalWhenReady) {
  if (window_.minimised()) {
    // Nothing to draw into; wait briefly for events instead of spinning (a restore, programmatic
    // or by the user, still gets through within the timeout).
    glfwWaitEventsTimeout(0.02);
    return std::nullopt;
  }
  bool stale = needsRecreate_ || !swapchain_;
  if (window_.consumeResized() && !stale) {
    // A size event: recreate only if the surface really changed size (GLFW also reports moves
    // to the same size, e.g. when the window is first mapped).
    VkSurfaceCapabilitiesKHR caps{};
    check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(context_.physicalDevice(), surface_.get(), &caps),
          "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
    const VkExtent2D now = caps.currentExtent.width == 0xFFFFFFFFu ? window_.framebufferExtent() : caps.currentExtent;
    stale = now.width != extent_.width || now.height != extent_.height;
  }
  if (stale) {
    recreate();
    if (needsRecreate_ || !swapchain_) return std::nullopt;
  }
  std::uint32_t index = 0;
  const VkResult r =
      vkAcquireNextImageKHR(context_.device(), swapchain_.get(), UINT64_MAX, signalWhenReady, VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) {
    recreate();
    return std::nullopt;
  }
  if (r == VK_SUBOPTIMAL_KHR) {
    needsRecreate_ = true;  // the semaphore will be signalled: render this one, recreate after present
    return index;
  }
  check(r, "vkAcquireNextImageKHR");
  return index;
}

bool WindowTarget::present(std::uint32_t image, VkSemaphore waitRenderFinished) {
  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  if (waitRenderFinished != VK_NULL_HANDLE) {
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &waitRenderFinished;
  }
  const VkSwapchainKHR swapchain = swapchain_.get();
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain;
  info.pImageIndices = &image;
  const VkResult r = vkQueuePresentKHR(context_.graphicsQueue(), &info);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) return false;
  check(r, "vkQueuePresentKHR");
  return !needsRecreate_;
}

}  // namespace fw::core
