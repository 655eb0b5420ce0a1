#include "fw/core/image.hpp"

#include <cstring>
#include <string>

#include "fw/core/barrier.hpp"
#include "fw/core/buffer.hpp"

namespace fw::core {

namespace {
struct AccessStage {
  VkAccessFlags access;
  VkPipelineStageFlags stage;
};

// What a layout implies about who touched the image before (as source) or touches it next (as destination).
AccessStage accessFor(VkImageLayout layout) {
  switch (layout) {
    case VK_IMAGE_LAYOUT_UNDEFINED: return {0, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT};
    case VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL: return {VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT};
    case VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL: return {VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT};
    case VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL:
      return {VK_ACCESS_SHADER_READ_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT};
    case VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL:
      return {VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
              VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT};
    case VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL:
      return {VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
              VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT};
    case VK_IMAGE_LAYOUT_PRESENT_SRC_KHR:
      return {0, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT};  // presentation synchronises through semaphores
    default: return {VK_ACCESS_MEMORY_READ_BIT | VK_ACCESS_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT};
  }
}
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout oldLayout,
                  VkImageLayout newLayout, AccessStage src, AccessStage dst) {
  VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  barrier.srcAccessMask = src.access;
  barrier.dstAccessMask = dst.access;
  barrier.oldLayout = oldLayout;
  barrier.newLayout = newLayout;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = {aspect, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd, src.stage, dst.stage, 0, 0, nullptr, 0, nullptr, 1, &barrier);
}
}  // namespace

void transitionImageLayout(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout oldLayout,
                           VkImageLayout newLayout) {
  imageBarrier(cmd, image, aspect, oldLayout, newLayout, accessFor(oldLayout), accessFor(newLayout));
}

DeviceHandle<VkImageView> createImageView(const Context& context, VkImage image, VkFormat format,
                                          VkImageAspectFlags aspect) {
  VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  info.image = image;
  info.viewType = VK_IMAGE_VIEW_TYPE_2D;
  info.format = format;
  info.subresourceRange = {aspect, 0, 1, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  check(vkCreateImageView(context.device(), &info, nullptr, &view), "vkCreateImageView");
  return {context.device(), view, vkDestroyImageView};
}

Image::Image(const Context& context, const ImageDesc& desc) : context_(&context), desc_(desc) {
  if (desc.width == 0 || desc.height == 0) throw Error("fw::core::Image: width and height must be > 0");
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = desc.format;
  info.extent = {desc.width, desc.height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = desc.usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage image = VK_NULL_HANDLE;
  check(vkCreateImage(context.device(), &info, nullptr, &image), "vkCreateImage");
  image_ = {context.device(), image, vkDestroyImage};
  memory_ = bindNewMemory(context, image, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  view_ = createImageView(context, image, desc.format, desc.aspect);
}

void Image::transition(VkCommandBuffer cmd, VkImageLayout oldLayout, VkImageLayout newLayout) const {
  transitionImageLayout(cmd, image_.get(), desc_.aspect, oldLayout, newLayout);
}

void Image::upload(std::span<const std::byte> texels, VkImageLayout finalLayout) {
  const VkDeviceSize expected = VkDeviceSize{desc_.width} * desc_.height * texelSize(desc_.format);
  if (texels.size() != expected) {
    throw Error("fw::core::Image::upload: expected " + std::to_string(expected) + " bytes for " +
                std::to_string(desc_.width) + "x" + std::to_string(desc_.height) + ", got " +
                std::to_string(texels.size()));
  }
  Buffer staging(*context_, expected, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryKind::HostVisible);
  std::memcpy(staging.mapped(), texels.data(), texels.size());
  context_->submitImmediate([&](VkCommandBuffer cmd) {
    transition(cmd, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
    VkBufferImageCopy region{};
    region.imageSubresource = {desc_.aspect, 0, 0, 1};
    region.imageExtent = {desc_.width, desc_.height, 1};
    vkCmdCopyBufferToImage(cmd, staging.handle(), image_.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, finalLayout);
  });
}

std::vector<std::byte> Image::download(VkImageLayout currentLayout) const {
  const VkDeviceSize size = VkDeviceSize{desc_.width} * desc_.height * texelSize(desc_.format);
  Buffer staging(*context_, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::HostVisible);
  context_->submitImmediate([&](VkCommandBuffer cmd) {
    // Note: whatever wrote the image before (a render pass in an earlier submission, a copy, a
    // compute shader) must be finished and visible to the copy, also when the layout already is
    // TRANSFER_SRC_OPTIMAL: hence one barrier from every earlier write, not accessFor(currentLayout).
    imageBarrier(cmd, image_.get(), desc_.aspect, currentLayout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                 {VK_ACCESS_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT},
                 {VK_ACCESS_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT});
    VkBufferImageCopy region{};
    region.imageSubresource = {desc_.aspect, 0, 0, 1};
    region.imageExtent = {desc_.width, desc_.height, 1};
    vkCmdCopyImageToBuffer(cmd, image_.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.handle(), 1, &region);
    // Note: a fence wait alone does not make device writes visible to the host; this barrier does.
    memoryBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_HOST_BIT,
                  VK_ACCESS_HOST_READ_BIT);
    if (currentLayout != VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL && currentLayout != VK_IMAGE_LAYOUT_UNDEFINED) {
      transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, currentLayout);
    }
  });
  std::vector<std::byte> out(size);
  std::memcpy(out.data(), staging.mapped(), size);
  return out;
}

}  // namespace fw::core
