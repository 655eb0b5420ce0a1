// fw::core::OffscreenTarget: colour images without a window, plus readback to the host; every
// image is a core::Image (memory, view and read-back live there once).
#include "fw/core/offscreen_target.hpp"

#include <string>
#include <utility>

#include "fw/core/format.hpp"

namespace fw::core {

namespace {
// TRANSFER_DST for the initial clear, TRANSFER_SRC for readback, SAMPLED for post-processing
// (plus STORAGE where the format allows it: a compute pass may write the frame, see imageUsage()).
constexpr VkImageUsageFlags kUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                     VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
}  // namespace

OffscreenTarget::OffscreenTarget(const Context& context, VkExtent2D extent, std::uint32_t imageCount, VkFormat format)
    : context_(context), extent_(extent), format_(format), count_(imageCount) {
  if (extent.width == 0 || extent.height == 0) throw Error("OffscreenTarget: the extent must be at least 1x1");
  if (imageCount == 0) throw Error("OffscreenTarget: at least one image is needed");
  VkFormatProperties props{};
  vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &props);
  const VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
  if ((props.optimalTilingFeatures & needed) != needed)
    throw Error("OffscreenTarget: " + formatName(format) + " cannot be a sampled colour attachment on '" +
                context.deviceName() + "'");
  usage_ = kUsage |
           ((props.optimalTilingFeatures & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT) != 0 ? VK_IMAGE_USAGE_STORAGE_BIT : 0);
  createImages();
}

OffscreenTarget::~OffscreenTarget() { (void)vkDeviceWaitIdle(context_.device()); }

VkImageUsageFlags OffscreenTarget::imageUsage() const { return usage_; }

const Image& OffscreenTarget::colorImage(std::uint32_t i) const {
  if (i >= images_.size()) throw Error("OffscreenTarget::colorImage: index out of range");
  return images_[i];
}

VkImageView OffscreenTarget::imageView(std::uint32_t i) const { return colorImage(i).view(); }

VkImage OffscreenTarget::image(std::uint32_t i) const { return colorImage(i).handle(); }

void OffscreenTarget::createImages() {
  std::vector<Image> images;
  for (std::uint32_t i = 0; i < count_; ++i)
    images.emplace_back(context_, ImageDesc{extent_.width, extent_.height, format_, usage_, VK_IMAGE_ASPECT_COLOR_BIT});
  // Clear every image and leave it in finalLayout(), so readback and LOAD render passes are
  // defined even before the first frame.
  context_.submitImmediate([&](VkCommandBuffer cmd) {
    for (const Image& image : images) {
      image.transition(cmd, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
      const VkClearColorValue zero{};
      const VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
      vkCmdClearColorImage(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &all);
      image.transition(cmd, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, finalLayout());
    }
  });
  images_ = std::move(images);
  next_ = 0;
  ++generation_;
}

void OffscreenTarget::resize(VkExtent2D extent) {
  if (extent.width == 0 || extent.height == 0) throw Error("OffscreenTarget::resize: the extent must be at least 1x1");
  context_.waitIdle();
  images_.clear();
  extent_ = extent;
  createImages();
}

void OffscreenTarget::emptySubmit(VkSemaphore wait, VkSemaphore signal) const {
  const VkPipelineStageFlags stage = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  if (wait != VK_NULL_HANDLE) {
    submit.waitSemaphoreCount = 1;
    submit.pWaitSemaphores = &wait;
    submit.pWaitDstStageMask = &stage;
  }
  if (signal != VK_NULL_HANDLE) {
    submit.signalSemaphoreCount = 1;
    submit.pSignalSemaphores = &signal;
  }
  check(vkQueueSubmit(context_.graphicsQueue(), 1, &submit, VK_NULL_HANDLE), "vkQueueSubmit (offscreen semaphore)");
}

std::optional<std::uint32_t> OffscreenTarget::acquire(VkSemaphore signalWhenReady) {
  const std::uint32_t index = next_;
  next_ = (next_ + 1) % count_;
  if (signalWhenReady != VK_NULL_HANDLE) emptySubmit(VK_NULL_HANDLE, signalWhenReady);
  return index;
}

bool OffscreenTarget::present(std::uint32_t /*image*/, VkSemaphore waitRenderFinished) {
  if (waitRenderFinished != VK_NULL_HANDLE) emptySubmit(waitRenderFinished, VK_NULL_HANDLE);
  return true;
}

std::vector<std::uint8_t> OffscreenTarget::readback(std::uint32_t i) const {
  if (!isRgba8Like(format_))
    throw Error("OffscreenTarget::readback supports only R8G8B8A8 and B8G8R8A8 formats (got " + formatName(format_) +
                ")");
  const std::vector<std::byte> bytes = colorImage(i).download(finalLayout());
  std::vector<std::uint8_t> pixels(bytes.size());
  for (std::size_t p = 0; p < bytes.size(); ++p) pixels[p] = static_cast<std::uint8_t>(bytes[p]);
  if (isBgraOrder(format_))
    for (std::size_t p = 0; p < pixels.size(); p += 4) std::swap(pixels[p], pixels[p + 2]);
  return pixels;
}

}  // namespace fw::core
