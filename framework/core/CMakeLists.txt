# fw::core — the Vulkan foundation: instance, validation, device and queue (Context), render targets
# (GLFW window swapchain | offscreen images), the frame loop and the course's BaseProject lifecycle.
# Every other Vulkan module borrows a fw::core::Context&.
add_library(fw_core
  src/context.cpp
  src/offscreen_target.cpp
  src/window_target.cpp
  src/frame_loop.cpp
  src/base_project.cpp)
add_library(fw::core ALIAS fw_core)
target_include_directories(fw_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fw_core PUBLIC fw_base Vulkan::Vulkan glfw glm::glm PRIVATE testbed_warnings)
