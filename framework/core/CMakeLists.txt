# fw::core — the Vulkan foundation, one layer that everything above borrows from: check and the RAII
# handle owners, Context (instance, validation, device choice, queue, command pool), Buffer, Image
# and the format facts (vulkan_format_traits.hpp), render targets built on Image (GLFW window
# swapchain | offscreen images), the frame loop, input and its replay (InputScript), the benchmark report, and the course's BaseProject
# lifecycle.
find_package(CLI11 CONFIG REQUIRED)
fw_add_module(core
  SOURCES src/handle.cpp src/format.cpp src/context.cpp src/buffer.cpp src/image.cpp
          src/offscreen_target.cpp src/window_target.cpp src/frame_loop.cpp src/base_project.cpp
          src/pass_timer.cpp src/frame_timer.cpp src/input_script.cpp src/benchmark_report.cpp
  PUBLIC_DEPS fw_base Vulkan::Vulkan glfw glm::glm
  PRIVATE_DEPS CLI11::CLI11 fw_json)
