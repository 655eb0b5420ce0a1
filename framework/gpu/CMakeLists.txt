# fw::gpu — the course's pipeline-side wrappers over fw::core's Context, Buffer and Image: Texture,
# VertexDescriptor, Model, DescriptorSetLayout/DescriptorSet, Pipeline, RenderPass, shader lookup.
fw_add_module(gpu
  SOURCES src/texture.cpp src/vertex_descriptor.cpp src/model.cpp src/descriptor.cpp src/pipeline.cpp
          src/render_pass.cpp src/shader_dir.cpp
  PUBLIC_DEPS fw_core fw_base glm::glm)
# Where compiled SPIR-V lives (shaders/CMakeLists.txt); env TESTBED_SHADER_DIR overrides at run time.
target_compile_definitions(fw_gpu PRIVATE TESTBED_SHADER_DIR="${TESTBED_SHADER_DIR}")
add_dependencies(fw_gpu testbed_shaders)
