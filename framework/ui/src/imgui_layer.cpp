// ImGuiLayer: Dear ImGui's GLFW and Vulkan backends (compiled from Debian's libimgui-dev example
// sources, framework/ui/CMakeLists.txt) set up for one subpass of a gpu::RenderPass.
#include "fw/ui/imgui_layer.hpp"

#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_vulkan.h>

#include <algorithm>
#include <cfloat>
#include <string>

#include "fw/base/error.hpp"

namespace fw::ui {
namespace {

/// The Vulkan backend's VkResult hook: every failing call becomes an fw::Error.
void checkBackendResult(VkResult result) { core::check(result, "Dear ImGui's Vulkan backend"); }

/// A pool for what the Vulkan backend allocates: one combined image sampler set (the font).
core::DeviceHandle<VkDescriptorPool> makePool(const core::Context& context) {
  const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
  VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  info.maxSets = 1;
  info.poolSizeCount = 1;
  info.pPoolSizes = &size;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  core::check(vkCreateDescriptorPool(context.device(), &info, nullptr, &pool), "vkCreateDescriptorPool (ImGui)");
  return {context.device(), pool, vkDestroyDescriptorPool};
}

}  // namespace

void ImGuiLayer::ContextDeleter::operator()(ImGuiContext* imgui) const { ImGui::DestroyContext(imgui); }

ImGuiLayer::ImGuiLayer(const core::Context& context, const gpu::RenderPass& pass, const ImGuiLayerOptions& options)
    : context_(context), window_(options.window) {
  if (options.framesInFlight == 0) throw Error("ImGuiLayer: framesInFlight must be at least 1");
  if (options.subpass >= pass.subpassCount()) {
    throw Error("ImGuiLayer: subpass " + std::to_string(options.subpass) + " of a render pass with " +
                std::to_string(pass.subpassCount()) + " subpasses");
  }
  IMGUI_CHECKVERSION();
  imgui_.reset(ImGui::CreateContext());
  makeCurrent();
  try {
    initImGui(pass, options);
  } catch (...) {
    shutdown();  // a backend set up before the failure lets go (the window gets its callbacks back)
    throw;
  }
}

void ImGuiLayer::initImGui(const gpu::RenderPass& pass, const ImGuiLayerOptions& options) {
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini beside the program: the layout starts the same every run
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  pool_ = makePool(context_);
  if (window_ != nullptr) {
    // Installs ImGui's callbacks in front of the Window's own (they are called in turn).
    if (!ImGui_ImplGlfw_InitForVulkan(window_->handle(), true)) throw Error("ImGuiLayer: the GLFW backend failed");
    glfwBackend_ = true;
  } else {
    // Offscreen: the same key codes as the GLFW backend (KeysDown[] is indexed by GLFW_KEY_*).
    io.KeyMap[ImGuiKey_Tab] = GLFW_KEY_TAB;
    io.KeyMap[ImGuiKey_LeftArrow] = GLFW_KEY_LEFT;
    io.KeyMap[ImGuiKey_RightArrow] = GLFW_KEY_RIGHT;
    io.KeyMap[ImGuiKey_UpArrow] = GLFW_KEY_UP;
    io.KeyMap[ImGuiKey_DownArrow] = GLFW_KEY_DOWN;
    io.KeyMap[ImGuiKey_Backspace] = GLFW_KEY_BACKSPACE;
    io.KeyMap[ImGuiKey_Delete] = GLFW_KEY_DELETE;
    io.KeyMap[ImGuiKey_Enter] = GLFW_KEY_ENTER;
    io.KeyMap[ImGuiKey_Escape] = GLFW_KEY_ESCAPE;
    io.KeyMap[ImGuiKey_Space] = GLFW_KEY_SPACE;
  }
  initVulkan(pass, options.subpass, options.framesInFlight);
}

void ImGuiLayer::initVulkan(const gpu::RenderPass& pass, std::uint32_t subpass, std::uint32_t framesInFlight) {
  ImGui_ImplVulkan_InitInfo info{};
  info.Instance = context_.instance();
  info.PhysicalDevice = context_.physicalDevice();
  info.Device = context_.device();
  info.QueueFamily = context_.graphicsQueueFamily();
  info.Queue = context_.graphicsQueue();
  info.DescriptorPool = pool_.get();
  info.Subpass = subpass;
  // Note: the backend cycles its vertex and index buffers over ImageCount render() calls, so a
  // buffer is rewritten only after the frame that used it has finished (framesInFlight frames).
  info.MinImageCount = 2;
  info.ImageCount = std::max<std::uint32_t>(2, framesInFlight);
  info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  info.CheckVkResultFn = checkBackendResult;
  if (!ImGui_ImplVulkan_Init(&info, pass.handle())) throw Error("ImGuiLayer: the Vulkan backend failed");
  vulkanBackend_ = true;
  context_.submitImmediate([](VkCommandBuffer cmd) {
    if (!ImGui_ImplVulkan_CreateFontsTexture(cmd)) throw Error("ImGuiLayer: the font upload failed");
  });
  ImGui_ImplVulkan_DestroyFontUploadObjects();  // submitImmediate waited: the staging buffer is free
}

ImGuiLayer::~ImGuiLayer() { shutdown(); }

void ImGuiLayer::shutdown() {
  makeCurrent();
  (void)vkDeviceWaitIdle(context_.device());  // the last frames' vertex buffers may still be read
  if (vulkanBackend_) ImGui_ImplVulkan_Shutdown();
  if (glfwBackend_) ImGui_ImplGlfw_Shutdown();
  vulkanBackend_ = glfwBackend_ = false;
}

void ImGuiLayer::makeCurrent() const { ImGui::SetCurrentContext(imgui_.get()); }

void ImGuiLayer::setInput(const ScriptedInput& input) {
  if (window_ != nullptr) throw Error("ImGuiLayer::setInput: the layer reads its window's input (offscreen only)");
  if (!(input.displaySize.x > 0.0f && input.displaySize.y > 0.0f)) {
    throw Error("ImGuiLayer::setInput: displaySize must be positive (the frame's size in pixels)");
  }
  if (!(input.deltaSeconds > 0.0f)) throw Error("ImGuiLayer::setInput: deltaSeconds must be positive");
  input_ = input;
  haveInput_ = true;
}

void ImGuiLayer::applyScriptedInput() {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(input_.displaySize.x, input_.displaySize.y);
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  io.DeltaTime = input_.deltaSeconds;
  io.MousePos = input_.mouse.x < 0.0f || input_.mouse.y < 0.0f ? ImVec2(-FLT_MAX, -FLT_MAX)
                                                               : ImVec2(input_.mouse.x, input_.mouse.y);
  for (std::size_t b = 0; b < input_.mouseButtons.size(); ++b) io.MouseDown[b] = input_.mouseButtons[b];
  std::fill(std::begin(io.KeysDown), std::end(io.KeysDown), false);
  for (const int key : input_.keysDown) {
    if (key < 0 || key >= IM_ARRAYSIZE(io.KeysDown)) {
      throw Error("ImGuiLayer::setInput: key code " + std::to_string(key) + " is not a GLFW key code");
    }
    io.KeysDown[key] = true;
  }
  const auto down = [&](int a, int b) { return io.KeysDown[a] || io.KeysDown[b]; };
  io.KeyCtrl = down(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL);
  io.KeyShift = down(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT);
  io.KeyAlt = down(GLFW_KEY_LEFT_ALT, GLFW_KEY_RIGHT_ALT);
  io.KeySuper = down(GLFW_KEY_LEFT_SUPER, GLFW_KEY_RIGHT_SUPER);
}

void ImGuiLayer::newFrame() {
  makeCurrent();
  if (frameOpen_) ImGui::EndFrame();  // the last frame was never rendered (e.g. skipped): drop it
  ImGui_ImplVulkan_NewFrame();
  if (window_ != nullptr) {
    ImGui_ImplGlfw_NewFrame();
  } else {
    if (!haveInput_) throw Error("ImGuiLayer::newFrame: offscreen, call setInput() first (display size, time step)");
    applyScriptedInput();
  }
  ImGui::NewFrame();
  frameOpen_ = true;
}

void ImGuiLayer::render(VkCommandBuffer cmd) {
  makeCurrent();
  if (!frameOpen_) throw Error("ImGuiLayer::render: no frame to render (call newFrame() first)");
  frameOpen_ = false;
  ImGui::Render();
  ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
}

bool ImGuiLayer::wantsMouse() const {
  makeCurrent();
  return ImGui::GetIO().WantCaptureMouse;
}

bool ImGuiLayer::wantsKeyboard() const {
  makeCurrent();
  return ImGui::GetIO().WantTextInput;
}

}  // namespace fw::ui
