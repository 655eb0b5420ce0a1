// fw::core::Window and fw::core::WindowTarget: a GLFW window and the swapchain that presents to it.
//
// Order of life (BaseProject does this for you):
//   Window window({800, 600, "title"});                     // glfwInit + the window
//   ContextOptions o; o.instanceExtensions = Window::requiredInstanceExtensions();
//   o.presentation = true; o.presentationSupport = Window::presentationSupport;
//   Context context(o);
//   WindowTarget target(context, window);                    // surface + swapchain
// and destruction in the reverse order (target, context, window): the surface must die before
// the instance, the window after the surface.
#pragma once

#include <vulkan/vulkan.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <glm/vec2.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/handle.hpp"
#include "fw/core/render_target.hpp"

namespace fw::core {

/// What the window looks like when it opens.
struct WindowOptions {
  int width = 800;                ///< client area width in screen coordinates
  int height = 600;               ///< client area height in screen coordinates
  std::string title = "testbed";  ///< window title
  bool resizable = true;          ///< the user may resize it
};

/// Keyboard and mouse as a sample reads them once per frame (Window::input()). Keys and buttons are
/// GLFW's codes (GLFW_KEY_*, GLFW_MOUSE_BUTTON_*). "Pressed" means it went down since the previous
/// frame (an edge, for toggles such as view switches); "down" means it is held now.
class InputState {
 public:
  /// True while `key` is held.
  [[nodiscard]] bool keyDown(int key) const { return valid(key) && keysDown_[static_cast<std::size_t>(key)]; }
  /// True when `key` went down since the previous frame (also for a press and release in between).
  [[nodiscard]] bool keyPressed(int key) const { return valid(key) && keysPressed_[static_cast<std::size_t>(key)]; }
  /// True while mouse button `button` is held.
  [[nodiscard]] bool mouseDown(int button) const {
    return button >= 0 && button < kButtons && buttonsDown_[static_cast<std::size_t>(button)];
  }
  /// Cursor position in screen coordinates (origin top-left).
  [[nodiscard]] glm::dvec2 cursor() const { return cursor_; }
  /// Cursor movement since the previous frame.
  [[nodiscard]] glm::dvec2 cursorDelta() const { return cursor_ - previousCursor_; }
  /// Vertical scroll since the previous frame, in notches (positive: away from the user).
  [[nodiscard]] double scroll() const { return scroll_; }

 private:
  friend class Window;
  friend class InputScript;  // replays a script's frames in place of the window's events
  static constexpr int kKeys = GLFW_KEY_LAST + 1;
  static constexpr int kButtons = GLFW_MOUSE_BUTTON_LAST + 1;
  [[nodiscard]] static bool valid(int key) { return key >= 0 && key < kKeys; }
  std::array<bool, kKeys> keysDown_{};
  std::array<bool, kKeys> keysPressed_{};
  std::array<bool, kButtons> buttonsDown_{};
  glm::dvec2 cursor_{0.0};
  glm::dvec2 previousCursor_{0.0};
  double scroll_ = 0.0;
};

/// A GLFW window (no OpenGL context). Initialises GLFW on first use and terminates it when the
/// last Window dies. Not copyable, not movable (GLFW keeps a pointer to it).
class Window {
 public:
  /// Opens the window; throws fw::Error when there is no display (run under `xvfb-run -a` or set
  /// DISPLAY) or GLFW lacks Vulkan support.
  explicit Window(const WindowOptions& options = {});
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  [[nodiscard]] GLFWwindow* handle() const { return window_; }
  /// Instance extensions the surface needs (VK_KHR_surface + the platform one).
  [[nodiscard]] static std::vector<const char*> requiredInstanceExtensions();
  /// For ContextOptions::presentationSupport: can this queue family present to GLFW windows?
  [[nodiscard]] static bool presentationSupport(VkInstance instance, VkPhysicalDevice device, std::uint32_t family);

  /// Current framebuffer size in pixels (0x0 while minimised).
  [[nodiscard]] VkExtent2D framebufferExtent() const;
  /// True while the window is minimised: iconified as the window system reports it (GLFW's
  /// iconify callback / attribute), or with a 0x0 framebuffer.
  [[nodiscard]] bool minimised() const;
  /// Asks the window manager to minimise the window. Note: only a window manager iconifies X11
  /// windows; without one (bare Xvfb) nothing happens and minimised() stays false, as it should.
  void iconify();
  /// Asks the window manager to restore a minimised window.
  void restore();
  /// Resizes the client area (screen coordinates) and processes the resulting events.
  void setSize(int width, int height);
  /// True once the user asked to close the window.
  [[nodiscard]] bool shouldClose() const;
  /// Processes pending window events (non-blocking).
  static void pollEvents();
  /// Returns and clears the "framebuffer size changed" flag set by GLFW's callback.
  [[nodiscard]] bool consumeResized();

  /// Keyboard, mouse and scroll as of the last pollInput() (no global callbacks: GLFW's callbacks
  /// reach this Window through its user pointer).
  [[nodiscard]] const InputState& input() const { return input_; }
  /// Starts a new input frame (clears presses and scroll), processes pending events and samples the
  /// cursor. BaseProject calls it once per frame.
  void pollInput();
  /// Asks the window to close (as the user's close button does).
  void requestClose();

 private:
  static void onFramebufferSize(GLFWwindow* window, int width, int height);
  static void onIconify(GLFWwindow* window, int iconified);
  static void onKey(GLFWwindow* window, int key, int scancode, int action, int mods);
  static void onMouseButton(GLFWwindow* window, int button, int action, int mods);
  static void onScroll(GLFWwindow* window, double dx, double dy);

  GLFWwindow* window_ = nullptr;
  InputState input_;
  bool resized_ = false;
  bool iconified_ = false;
};

/// The swapchain of one Window: FIFO present mode, B8G8R8A8_UNORM (else another 8-bit UNORM or
/// SRGB format the surface offers), recreated when out of date, suboptimal or resized.
class WindowTarget final : public RenderTarget {
 public:
  /// Creates the surface and the swapchain; throws fw::Error if the context's queue cannot
  /// present to this window (create the Context with Window::presentationSupport).
  WindowTarget(const Context& context, Window& window);
  ~WindowTarget() override;

  [[nodiscard]] VkFormat colorFormat() const override { return format_; }
  [[nodiscard]] VkExtent2D extent() const override { return extent_; }
  [[nodiscard]] std::uint32_t imageCount() const override { return static_cast<std::uint32_t>(images_.size()); }
  [[nodiscard]] VkImageView imageView(std::uint32_t i) const override;
  [[nodiscard]] VkImage image(std::uint32_t i) const override;
  /// PRESENT_SRC_KHR.
  [[nodiscard]] VkImageLayout finalLayout() const override { return VK_IMAGE_LAYOUT_PRESENT_SRC_KHR; }
  [[nodiscard]] VkImageUsageFlags imageUsage() const override { return usage_; }

  /// Recreates first if the window was resized; returns nullopt while minimised (after waiting up
  /// to ~20 ms for events, so a minimised loop does not spin the CPU) or when the swapchain was
  /// out of date (it is recreated; try again).
  [[nodiscard]] std::optional<std::uint32_t> acquire(VkSemaphore signalWhenReady) override;
  /// Queues the image for presentation; false when the swapchain is out of date or suboptimal.
  [[nodiscard]] bool present(std::uint32_t image, VkSemaphore waitRenderFinished) override;
  /// Rebuilds the swapchain at the window's current size (no-op while minimised).
  void recreate() override;
  [[nodiscard]] std::uint64_t generation() const override { return generation_; }
  [[nodiscard]] bool isWindow() const override { return true; }

  [[nodiscard]] VkSwapchainKHR swapchain() const { return swapchain_.get(); }  ///< the swapchain
  [[nodiscard]] VkSurfaceKHR surface() const { return surface_.get(); }        ///< the window's surface
  [[nodiscard]] Window& window() const { return window_; }                     ///< the window

 private:
  void createSwapchain();

  const Context& context_;
  Window& window_;
  // Declaration order is destruction order reversed: views, swapchain, surface.
  InstanceHandle<VkSurfaceKHR> surface_;
  DeviceHandle<VkSwapchainKHR> swapchain_;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{0, 0};
  VkImageUsageFlags usage_ = 0;
  std::vector<VkImage> images_;                   // owned by the swapchain
  std::vector<DeviceHandle<VkImageView>> views_;  // one per swapchain image
  std::uint64_t generation_ = 0;
  bool needsRecreate_ = false;
};

}  // namespace fw::core
