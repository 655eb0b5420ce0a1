#include "fw/render/tiled_lighting.hpp"

#include "fw/core/barrier.hpp"

namespace fw::render {

TiledLighting::TiledLighting(const core::Context& context, const gpu::DescriptorSetLayout& frameLayout,
                             const gpu::DescriptorSetLayout& gbufferLayout)
    : context_(context),
      outputLayout_(context, {{0, gpu::DescriptorKind::StorageImage, VK_SHADER_STAGE_COMPUTE_BIT, 0},
                              {1, gpu::DescriptorKind::StorageBuffer, VK_SHADER_STAGE_COMPUTE_BIT, 0}}),
      coarsePipeline_(context, "deferred/tiled_coarse.comp",
                      {frameLayout.handle(), gbufferLayout.handle(), outputLayout_.handle()}),
      pipeline_(context, "deferred/tiled.comp", {frameLayout.handle(), gbufferLayout.handle(), outputLayout_.handle()}),
      outputSet_(context, outputLayout_, 1) {}

bool TiledLighting::prepare(VkExtent2D extent) {
  if (lit_ && lit_->extent().width == extent.width && lit_->extent().height == extent.height) return false;
  lit_.reset();  // the old image goes first: the previous frames using it have finished (a resize waits)
  lit_.emplace(context_, core::ImageDesc{extent.width, extent.height, kLitFormat,
                                         VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
  outputSet_.setImage(0, lit_->view(), VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
  // One count per coarse tile, then kCoarseCapacity indices per coarse tile (tile_cull.glsl's layout).
  const VkDeviceSize coarseTiles =
      VkDeviceSize{(extent.width + kCoarseSize - 1) / kCoarseSize} * ((extent.height + kCoarseSize - 1) / kCoarseSize);
  coarseLists_.reset();
  coarseLists_.emplace(context_, coarseTiles * (1 + kCoarseCapacity) * sizeof(std::uint32_t),
                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, core::MemoryKind::DeviceLocal);
  outputSet_.setBuffer(1, coarseLists_->handle());
  return true;
}

void TiledLighting::record(VkCommandBuffer cmd, const gpu::DescriptorSet& frameSet,
                           const gpu::DescriptorSet& gbufferSet) const {
  // Before: the G-buffer pass's colour writes (and its final layout transition, which its exit
  // dependency orders before the fragment stage) must be visible to the compute's reads; the last
  // frame's resolve must have finished reading the lit image, whose old contents are discarded, and
  // the last frame's compute must have finished with the coarse lists (written and read there).
  VkMemoryBarrier gbufferWrites{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  gbufferWrites.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  gbufferWrites.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  VkImageMemoryBarrier toStorage{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  toStorage.srcAccessMask = 0;
  toStorage.dstAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  toStorage.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  toStorage.newLayout = VK_IMAGE_LAYOUT_GENERAL;
  toStorage.srcQueueFamilyIndex = toStorage.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  toStorage.image = lit_->handle();
  toStorage.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd,
                       VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
                           VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &gbufferWrites, 0, nullptr, 1, &toStorage);

  const VkDescriptorSet sets[3] = {frameSet.handle(0), gbufferSet.handle(0), outputSet_.handle(0)};
  const VkExtent2D extent = lit_->extent();
  coarsePipeline_.bind(cmd);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, coarsePipeline_.layout(), 0, 3, sets, 0, nullptr);
  vkCmdDispatch(cmd, (extent.width + kCoarseSize - 1) / kCoarseSize, (extent.height + kCoarseSize - 1) / kCoarseSize,
                1);

  // The coarse lists before the fine pass reads them.
  core::memoryBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);

  pipeline_.bind(cmd);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout(), 0, 3, sets, 0, nullptr);
  vkCmdDispatch(cmd, (extent.width + kTileSize - 1) / kTileSize, (extent.height + kTileSize - 1) / kTileSize, 1);

  // After: the compute's writes before the resolve pass samples the image (it stays GENERAL).
  VkImageMemoryBarrier toSampled = toStorage;
  toSampled.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  toSampled.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
  toSampled.oldLayout = VK_IMAGE_LAYOUT_GENERAL;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, 0, 0, nullptr,
                       0, nullptr, 1, &toSampled);
}

}  // namespace fw::render
