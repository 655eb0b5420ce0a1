#include "difference_heat_map.hpp"

#include "fw/core/format.hpp"
#include "fw/gpu/texture.hpp"
#include "fw/render/deferred_frame.hpp"

namespace deferred_shading {

namespace {

/// Push constants of difference.frag.
struct HeatMapPush {
  std::uint32_t legendRows = 0;  ///< rows of the legend strip at the bottom
  std::uint32_t encodeSrgb = 1;  ///< 1: write the colours as they are (UNORM); 0: the target encodes (SRGB)
};

/// One colour attachment: the output target's image, fully overwritten (no clear, no load).
fw::gpu::RenderPassDesc outputPass(const fw::core::RenderTarget& output) {
  fw::gpu::AttachmentDesc colour;
  colour.source = fw::gpu::AttachmentSource::Target;
  colour.format = output.colorFormat();
  colour.finalLayout = output.finalLayout();
  colour.load = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  return {{colour}, {fw::gpu::SubpassDesc{{0}, std::nullopt, {}}}};
}

fw::gpu::PipelineDesc heatMapPipeline(const fw::gpu::DescriptorSetLayout& layout) {
  fw::gpu::PipelineDesc desc =
      fw::render::fullscreenPipelineDesc("deferred_shading/difference.frag", {layout.handle()});
  desc.pushConstantSize = sizeof(HeatMapPush);
  desc.pushConstantStages = VK_SHADER_STAGE_FRAGMENT_BIT;
  return desc;
}

}  // namespace

DifferenceHeatMap::DifferenceHeatMap(const fw::core::Context& context, fw::core::RenderTarget& output)
    : context_(context),
      output_(output),
      pass_(context, outputPass(output)),
      layout_(context, {{0, fw::gpu::DescriptorKind::CombinedImageSampler, VK_SHADER_STAGE_FRAGMENT_BIT},
                        {1, fw::gpu::DescriptorKind::CombinedImageSampler, VK_SHADER_STAGE_FRAGMENT_BIT}}),
      pipeline_(context, pass_, heatMapPipeline(layout_)),
      set_(context, layout_, 1),
      sampler_(fw::gpu::createSampler(context, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_FILTER_NEAREST)) {}

void DifferenceHeatMap::record(VkCommandBuffer cmd, std::uint32_t imageIndex, const fw::core::Image& frame,
                               const fw::core::Image& reference) {
  pass_.prepare(output_);
  if (frame.view() != boundFrame_ || reference.view() != boundReference_) {
    // Only after a resize, when nothing that uses the set is in flight any more.
    set_.setImage(0, frame.view(), sampler_.get());
    set_.setImage(1, reference.view(), sampler_.get());
    boundFrame_ = frame.view();
    boundReference_ = reference.view();
  }
  for (const fw::core::Image* image : {&frame, &reference})
    image->transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  const HeatMapPush push{legendRows(output_.extent().height), fw::core::isSrgbFormat(output_.colorFormat()) ? 0u : 1u};
  pass_.begin(cmd, imageIndex);
  pipeline_.bind(cmd);
  set_.bind(cmd, pipeline_.layout(), 0, 0);
  pipeline_.push(cmd, &push, sizeof push);
  vkCmdDraw(cmd, 3, 1, 0, 0);
  fw::gpu::RenderPass::end(cmd);
  for (const fw::core::Image* image : {&frame, &reference})
    image->transition(cmd, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
}

}  // namespace deferred_shading
