# oracle::cpu_shading: the CPU shading reference. An independent software renderer in double
# precision over the same fw::scene::Scene as the Vulkan renderers, sharing no code with them but the
# scene data: its own camera matrices, homogeneous clipping, Vulkan's rasterisation rules (pixel
# centres at +0.5, 8-bit sub-pixel snapping, top-left fill rule, perspective-correct attributes, a
# D32 depth test with LESS), the GPU sampler's filtering, the G-buffer's storage rounding and
# shaders/include/lighting.glsl's formula. Also the image comparison of docs/rendering.md ("Image
# comparison") that `testbed check-render` and the tests use.
add_library(oracle_cpu_shading src/reference.cpp src/geometry.cpp src/view_image.cpp src/texture.cpp src/compare.cpp)
add_library(oracle::cpu_shading ALIAS oracle_cpu_shading)
target_include_directories(oracle_cpu_shading PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(oracle_cpu_shading PUBLIC fw_scene glm::glm PRIVATE Threads::Threads testbed_warnings)
