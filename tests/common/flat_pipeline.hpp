// The flat-colour pipeline of the GPU tests (shaders/tests/lines.vert|frag): positions only, one
// colour and a clip-from-object matrix in push constants, no culling. Header-only; the tests that
// include it link fw::gpu.
#pragma once

#include "fw/gpu/pipeline.hpp"
#include "fw/gpu/vertex_descriptor.hpp"

#include <glm/glm.hpp>

namespace test_flat {

/// Push constants of shaders/tests/lines.vert|frag.
struct FlatPush {
  glm::mat4 clipFromObject{1.0f};  ///< clip space from the vertices' space
  glm::vec4 color{1.0f};           ///< the colour every fragment gets
};

/// The pipeline description of shaders/tests/lines.vert|frag (depth state as PipelineDesc's defaults).
inline fw::gpu::PipelineDesc flatPipelineDesc() {
  fw::gpu::PipelineDesc desc;
  desc.vertexShader = "tests/lines.vert";
  desc.fragmentShader = "tests/lines.frag";
  desc.vertex = fw::gpu::VertexDescriptor{fw::gpu::VertexComponent::Position};
  desc.pushConstantSize = sizeof(FlatPush);
  desc.cullMode = VK_CULL_MODE_NONE;
  return desc;
}

}  // namespace test_flat
