#include "shade_kernel.hpp"

#include <cstring>
#include <span>

#include "fw/core/barrier.hpp"
#include "fw/render/light_buffer.hpp"

namespace bench::lights {

namespace {

constexpr std::uint32_t kLights = 3, kSums = 4;  // bindings of shade_kernel.comp (0-2: the G-buffer)

std::vector<fw::gpu::DescriptorBinding> kernelBindings() {
  std::vector<fw::gpu::DescriptorBinding> bindings;
  for (std::uint32_t b = 0; b <= kSums; ++b) {
    bindings.push_back({b, fw::gpu::DescriptorKind::StorageBuffer, VK_SHADER_STAGE_COMPUTE_BIT, 0});
  }
  return bindings;
}

}  // namespace

ShadeKernel::ShadeKernel(const fw::core::Context& context, const oracle::cpu_shading::GBuffer& gbuffer, glm::vec3 eye,
                         glm::vec3 ambient)
    : context_(context),
      width_(gbuffer.width),
      height_(gbuffer.height),
      layout_(context, kernelBindings()),
      set_(context, layout_, 1),
      sums_(context, VkDeviceSize(gbuffer.width) * gbuffer.height * sizeof(glm::vec4),
            VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, fw::core::MemoryKind::DeviceLocal),
      pipeline_(context, "bench/shade_kernel.comp", {layout_.handle()}, sizeof(Push)) {
  push_.cameraPosition = glm::vec4(eye, 1.0f);
  push_.ambient = glm::vec4(ambient, 0.0f);
  push_.width = width_;
  push_.height = height_;
  // The G-buffer's stored values (docs/rendering.md, "G-buffer"), as its RGBA32F / RGBA16F texels read.
  for (const std::span<const glm::vec4> data :
       {std::span<const glm::vec4>(gbuffer.position), std::span<const glm::vec4>(gbuffer.normal),
        std::span<const glm::vec4>(gbuffer.albedo)}) {
    inputs_.push_back(fw::core::Buffer::withData(context, std::as_bytes(data), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                 fw::core::MemoryKind::DeviceLocal));
    set_.setBuffer(static_cast<std::uint32_t>(inputs_.size() - 1), inputs_.back().handle());
  }
  set_.setBuffer(kSums, sums_.handle());
}

void ShadeKernel::setLights(const std::vector<fw::scene::PointLight>& lights) {
  fw::scene::Lights all;
  all.points = lights;
  const std::vector<std::byte> packed = fw::render::packLights(all);
  lights_ = std::make_unique<fw::core::Buffer>(fw::core::Buffer::withData(
      context_, packed, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, fw::core::MemoryKind::DeviceLocal));
  set_.setBuffer(kLights, lights_->handle());
}

void ShadeKernel::record(VkCommandBuffer cmd, fw::core::PassTimer& timer) const {
  // Note: an execution dependency from everything before (the timer's first timestamp) to the
  // dispatch. lavapipe runs a dispatch at once but resolves timestamps with its rasteriser's
  // work, so without it both timestamps land after the dispatch (0.13 ms seen for a 180 ms one).
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 0, nullptr, 0,
                       nullptr, 0, nullptr);
  pipeline_.bind(cmd);
  const VkDescriptorSet set = set_.handle(0);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout(), 0, 1, &set, 0, nullptr);
  pipeline_.push(cmd, &push_, sizeof push_);
  vkCmdDispatch(cmd, (width_ + 7) / 8, (height_ + 7) / 8, 1);
  // The sums are for a later download (transfer).
  fw::core::memoryBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                          VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
  timer.mark(cmd, "lighting");
}

std::vector<glm::vec4> ShadeKernel::sums() const {
  const std::vector<std::byte> bytes = sums_.download();
  std::vector<glm::vec4> out(bytes.size() / sizeof(glm::vec4));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(glm::vec4));
  return out;
}

}  // namespace bench::lights
