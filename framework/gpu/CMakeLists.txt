# fw::gpu — the course's pipeline-side wrappers over fw::core's Context, Buffer and Image: Texture,
# VertexDescriptor, Model, DescriptorSetLayout/DescriptorSet, Pipeline, RenderPass, shader lookup.
add_library(fw_gpu
  src/texture.cpp
  src/vertex_descriptor.cpp
  src/model.cpp
  src/descriptor.cpp
  src/pipeline.cpp
  src/render_pass.cpp
  src/shader_dir.cpp)
add_library(fw::gpu ALIAS fw_gpu)
target_include_directories(fw_gpu PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fw_gpu PUBLIC fw_core fw_base glm::glm PRIVATE testbed_stb testbed_warnings)
# Where compiled SPIR-V lives (shaders/CMakeLists.txt); env TESTBED_SHADER_DIR overrides at run time.
target_compile_definitions(fw_gpu PRIVATE TESTBED_SHADER_DIR="${TESTBED_SHADER_DIR}")
add_dependencies(fw_gpu testbed_shaders)
