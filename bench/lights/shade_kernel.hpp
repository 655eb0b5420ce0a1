// The lighting benchmark's bare kernel ("kernel" rows, shaders/bench/shade_kernel.comp): the
// G-buffer of the benchmark frame (the CPU reference's, the values the GPU's G-buffer stores) in
// storage buffers, every light on every covered pixel with lighting.glsl's pointLightContribution,
// the sums written back.
#pragma once

#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <vector>

#include "fw/core/buffer.hpp"
#include "fw/core/context.hpp"
#include "fw/core/pass_timer.hpp"
#include "fw/gpu/descriptor.hpp"
#include "fw/gpu/pipeline.hpp"
#include "fw/scene/scene.hpp"
#include "oracle/cpu_shading/reference.hpp"

namespace bench::lights {

/// shaders/bench/shade_kernel.comp over one G-buffer: storage buffers, one compute pipeline.
class ShadeKernel {
 public:
  /// Uploads `gbuffer` (unpacked to vec4s) for a camera at `eye` and ambient colour `ambient`.
  ShadeKernel(const fw::core::Context& context, const oracle::cpu_shading::GBuffer& gbuffer, glm::vec3 eye,
              glm::vec3 ambient);

  /// Replaces the lights (a new buffer, the descriptor re-pointed).
  void setLights(const std::vector<fw::scene::PointLight>& lights);
  /// Records the dispatch, ending pass "lighting" on `timer`.
  void record(VkCommandBuffer cmd, fw::core::PassTimer& timer) const;
  /// The last dispatch's per-pixel sums (rgb; background 0).
  [[nodiscard]] std::vector<glm::vec4> sums() const;

 private:
  struct Push {  // mirrors Push in shade_kernel.comp
    glm::vec4 cameraPosition;
    glm::vec4 ambient;
    std::uint32_t width, height;
  };

  const fw::core::Context& context_;
  std::uint32_t width_, height_;
  fw::gpu::DescriptorSetLayout layout_;
  fw::gpu::DescriptorSet set_;
  std::vector<fw::core::Buffer> inputs_;  // position, normal, albedo
  fw::core::Buffer sums_;
  std::unique_ptr<fw::core::Buffer> lights_;
  fw::gpu::ComputePipeline pipeline_;
  Push push_{};
};

}  // namespace bench::lights
