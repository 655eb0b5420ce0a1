# fw::render — renderers over fw::gpu: the GpuScene every renderer shares, the Renderer interface
# and its one factory (makeRenderer by mode name), the ForwardRenderer (the baseline every scene can
# use, with the debug views), orbit and fly cameras, and the headless renderOffscreen() behind
# `testbed render`.
add_library(fw_render
  src/debug_view.cpp
  src/gpu_scene.cpp
  src/renderer.cpp
  src/camera_control.cpp
  src/light_buffer.cpp
  src/forward_renderer.cpp
  src/deferred_frame.cpp
  src/deferred_renderer.cpp
  src/subpass_renderer.cpp
  src/tiled_lighting.cpp
  src/compute_output.cpp
  src/clustered_lighting.cpp
  src/volume_lighting.cpp
  src/offscreen.cpp)
add_library(fw::render ALIAS fw_render)
target_include_directories(fw_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fw_render PUBLIC fw_gpu fw_core fw_scene glm::glm PRIVATE testbed_warnings)
