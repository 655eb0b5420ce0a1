#include "fw/render/compute_output.hpp"

#include "fw/base/error.hpp"

namespace fw::render {

namespace {

VkImageMemoryBarrier imageBarrier(VkImage image, VkImageLayout from, VkImageLayout to, VkAccessFlags src,
                                  VkAccessFlags dst) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = src;
  b.dstAccessMask = dst;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  return b;
}

}  // namespace

ComputeOutput::ComputeOutput(const core::Context& context, const core::RenderTarget& target)
    : context_(context),
      target_(target),
      writesTarget_(canWriteTarget(target)),
      layout_(context, {{0, gpu::DescriptorKind::StorageImage, VK_SHADER_STAGE_COMPUTE_BIT, 0}}) {}

bool ComputeOutput::canWriteTarget(const core::RenderTarget& target) {
  return target.colorFormat() == VK_FORMAT_R8G8B8A8_UNORM && (target.imageUsage() & VK_IMAGE_USAGE_STORAGE_BIT) != 0;
}

bool ComputeOutput::prepare(const core::RenderTarget& target) {
  const VkExtent2D extent = target.extent();
  if (extent.width == extent_.width && extent.height == extent_.height && target.generation() == generation_) {
    return false;
  }
  sets_.clear();  // the old sets and image go first: the frames using them have finished (a resize waits)
  lit_.reset();
  if (writesTarget_) {
    for (std::uint32_t i = 0; i < target.imageCount(); ++i) {
      sets_.emplace_back(context_, layout_, 1);
      sets_.back().setImage(0, target.imageView(i), VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
    }
  } else {
    lit_.emplace(context_, core::ImageDesc{extent.width, extent.height, kLitFormat,
                                           VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
    sets_.emplace_back(context_, layout_, 1);
    sets_.back().setImage(0, lit_->view(), VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
  }
  extent_ = extent;
  generation_ = target.generation();
  return true;
}

VkDescriptorSet ComputeOutput::set(std::uint32_t imageIndex) const {
  return sets_.at(writesTarget_ ? imageIndex : 0).handle(0);
}

const core::Image& ComputeOutput::litImage() const {
  if (!lit_) throw Error("ComputeOutput::litImage: the compute writes the target itself (no lit image)");
  return *lit_;
}

VkImage ComputeOutput::outputImage(std::uint32_t imageIndex) const {
  return writesTarget_ ? target_.image(imageIndex) : litImage().handle();
}

void ComputeOutput::recordBefore(VkCommandBuffer cmd, std::uint32_t imageIndex) const {
  VkMemoryBarrier before{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  before.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  before.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
  const VkImageMemoryBarrier toStorage = imageBarrier(outputImage(imageIndex), VK_IMAGE_LAYOUT_UNDEFINED,
                                                      VK_IMAGE_LAYOUT_GENERAL, 0, VK_ACCESS_SHADER_WRITE_BIT);
  vkCmdPipelineBarrier(cmd,
                       VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
                           VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &before, 0, nullptr,
                       1, &toStorage);
}

void ComputeOutput::recordAfter(VkCommandBuffer cmd, std::uint32_t imageIndex) const {
  if (writesTarget_) {
    const VkImageMemoryBarrier done = imageBarrier(
        outputImage(imageIndex), VK_IMAGE_LAYOUT_GENERAL, target_.finalLayout(), VK_ACCESS_SHADER_WRITE_BIT,
        VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT |
            VK_ACCESS_SHADER_READ_BIT);
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                         VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                             VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                         0, 0, nullptr, 0, nullptr, 1, &done);
    return;
  }
  const VkImageMemoryBarrier done =
      imageBarrier(outputImage(imageIndex), VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL,
                   VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT);
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, 0, 0, nullptr,
                       0, nullptr, 1, &done);
}

}  // namespace fw::render
