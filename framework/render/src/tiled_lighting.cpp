#include "fw/render/tiled_lighting.hpp"

#include "fw/core/barrier.hpp"

namespace fw::render {

TiledLighting::TiledLighting(const core::Context& context, const gpu::DescriptorSetLayout& frameLayout,
                             const gpu::DescriptorSetLayout& gbufferLayout, const core::RenderTarget& target)
    : context_(context),
      output_(context, target),
      listsLayout_(context, {{0, gpu::DescriptorKind::StorageBuffer, VK_SHADER_STAGE_COMPUTE_BIT, 0}}),
      coarsePipeline_(context, "deferred/tiled_coarse.comp",
                      {frameLayout.handle(), gbufferLayout.handle(), listsLayout_.handle()}),
      pipeline_(context, output_.writesTarget() ? "deferred/tiled.comp" : "deferred/tiled_lit.comp",
                {frameLayout.handle(), gbufferLayout.handle(), listsLayout_.handle(), output_.layout().handle()}),
      listsSet_(context, listsLayout_, 1) {}

bool TiledLighting::prepare(const core::RenderTarget& target) {
  const bool outputChanged = output_.prepare(target);
  const VkExtent2D extent = target.extent();
  if (extent.width == extent_.width && extent.height == extent_.height) return outputChanged;
  // One count per coarse tile, then kCoarseCapacity indices per coarse tile (tile_cull.glsl's layout).
  const VkDeviceSize coarseTiles =
      VkDeviceSize{(extent.width + kCoarseSize - 1) / kCoarseSize} * ((extent.height + kCoarseSize - 1) / kCoarseSize);
  coarseLists_.reset();  // the old buffer goes first: the previous frames using it have finished (a resize waits)
  coarseLists_.emplace(context_, coarseTiles * (1 + kCoarseCapacity) * sizeof(std::uint32_t),
                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, core::MemoryKind::DeviceLocal);
  listsSet_.setBuffer(0, coarseLists_->handle());
  extent_ = extent;
  return true;
}

void TiledLighting::record(VkCommandBuffer cmd, const gpu::DescriptorSet& frameSet,
                           const gpu::DescriptorSet& gbufferSet, std::uint32_t imageIndex) const {
  // Before: the G-buffer writes visible, the last frame's compute done with the coarse lists
  // (written and read there), its resolve or readback done with the output.
  output_.recordBefore(cmd, imageIndex);
  const VkDescriptorSet sets[4] = {frameSet.handle(0), gbufferSet.handle(0), listsSet_.handle(0),
                                   output_.set(imageIndex)};
  coarsePipeline_.bind(cmd);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, coarsePipeline_.layout(), 0, 3, sets, 0, nullptr);
  vkCmdDispatch(cmd, (extent_.width + kCoarseSize - 1) / kCoarseSize, (extent_.height + kCoarseSize - 1) / kCoarseSize,
                1);

  // The coarse lists before the fine pass reads them.
  core::memoryBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);

  pipeline_.bind(cmd);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout(), 0, 4, sets, 0, nullptr);
  vkCmdDispatch(cmd, (extent_.width + kTileSize - 1) / kTileSize, (extent_.height + kTileSize - 1) / kTileSize, 1);
  output_.recordAfter(cmd, imageIndex);
}

}  // namespace fw::render
