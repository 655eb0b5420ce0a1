// fw::core::OffscreenTarget: colour images without a window, plus readback to the host.
#include "fw/core/offscreen_target.hpp"

#include <cstring>
#include <utility>
#include <string>

namespace fw::core {

namespace {

constexpr VkImageUsageFlags kUsage =
    VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;

// Byte order of an 8-bit, 4-channel format: false for RGBA, true for BGRA; throws otherwise.
bool isBgra(VkFormat format) {
  switch (format) {
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
      return false;
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
      return true;
    default:
      throw Error("OffscreenTarget::readback supports only R8G8B8A8 and B8G8R8A8 formats (got VkFormat " +
                  std::to_string(static_cast<int>(format)) + ")");
  }
}

}  // namespace

OffscreenTarget::OffscreenTarget(const Context& context, VkExtent2D extent, std::uint32_t imageCount, VkFormat format)
    : context_(context), extent_(extent), format_(format), count_(imageCount) {
  if (extent.width == 0 || extent.height == 0) throw Error("OffscreenTarget: the extent must be at least 1x1");
  if (imageCount == 0) throw Error("OffscreenTarget: at least one image is needed");
  VkFormatProperties props{};
  vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), format, &props);
  const VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
  if ((props.optimalTilingFeatures & needed) != needed)
    throw Error("OffscreenTarget: VkFormat " + std::to_string(static_cast<int>(format)) +
                " cannot be a sampled colour attachment on '" + context.deviceName() + "'");
  try {
    createImages();
  } catch (...) {
    destroyImages();
    throw;
  }
}

OffscreenTarget::~OffscreenTarget() {
  vkDeviceWaitIdle(context_.device());
  destroyImages();
}

VkImageUsageFlags OffscreenTarget::imageUsage() const { return kUsage | VK_IMAGE_USAGE_TRANSFER_DST_BIT; }

VkImageView OffscreenTarget::imageView(std::uint32_t i) const {
  if (i >= views_.size()) throw Error("OffscreenTarget::imageView: index out of range");
  return views_[i];
}

VkImage OffscreenTarget::image(std::uint32_t i) const {
  if (i >= images_.size()) throw Error("OffscreenTarget::image: index out of range");
  return images_[i];
}

void OffscreenTarget::createImages() {
  VkDevice dev = context_.device();
  for (std::uint32_t i = 0; i < count_; ++i) {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format_;
    info.extent = {extent_.width, extent_.height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = kUsage | VK_IMAGE_USAGE_TRANSFER_DST_BIT;  // TRANSFER_DST for the initial clear
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage image = VK_NULL_HANDLE;
    check(vkCreateImage(dev, &info, nullptr, &image), "vkCreateImage (offscreen colour)");
    images_.push_back(image);

    VkMemoryRequirements req{};
    vkGetImageMemoryRequirements(dev, image, &req);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = context_.findMemoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    VkDeviceMemory memory = VK_NULL_HANDLE;
    check(vkAllocateMemory(dev, &alloc, nullptr, &memory), "vkAllocateMemory (offscreen colour)");
    memory_.push_back(memory);
    check(vkBindImageMemory(dev, image, memory, 0), "vkBindImageMemory");

    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format_;
    view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    VkImageView v = VK_NULL_HANDLE;
    check(vkCreateImageView(dev, &view, nullptr, &v), "vkCreateImageView (offscreen colour)");
    views_.push_back(v);
  }

  // Clear every image and leave it in finalLayout(), so readback and LOAD render passes are
  // defined even before the first frame.
  context_.submitImmediate([&](VkCommandBuffer cmd) {
    for (VkImage image : images_) {
      VkImageMemoryBarrier toDst{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
      toDst.srcAccessMask = 0;
      toDst.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
      toDst.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
      toDst.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
      toDst.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      toDst.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      toDst.image = image;
      toDst.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
      vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0,
                           nullptr, 1, &toDst);
      VkClearColorValue zero{};
      vkCmdClearColorImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &toDst.subresourceRange);
      VkImageMemoryBarrier toFinal = toDst;
      toFinal.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
      toFinal.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT |
                              VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_SHADER_READ_BIT;
      toFinal.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
      toFinal.newLayout = finalLayout();
      vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, 0, 0, nullptr, 0,
                           nullptr, 1, &toFinal);
    }
  });
  next_ = 0;
  ++generation_;
}

void OffscreenTarget::destroyImages() {
  VkDevice dev = context_.device();
  for (VkImageView v : views_) vkDestroyImageView(dev, v, nullptr);
  for (VkImage i : images_) vkDestroyImage(dev, i, nullptr);
  for (VkDeviceMemory m : memory_) vkFreeMemory(dev, m, nullptr);
  views_.clear();
  images_.clear();
  memory_.clear();
}

void OffscreenTarget::resize(VkExtent2D extent) {
  if (extent.width == 0 || extent.height == 0) throw Error("OffscreenTarget::resize: the extent must be at least 1x1");
  context_.waitIdle();
  destroyImages();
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
  const bool bgra = isBgra(format_);
  VkImage src = image(i);
  VkDevice dev = context_.device();
  const VkDeviceSize size = VkDeviceSize(extent_.width) * extent_.height * 4;

  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  struct Cleanup {  // staging buffer freed on every path
    VkDevice dev;
    VkBuffer& buffer;
    VkDeviceMemory& memory;
    ~Cleanup() {
      if (buffer != VK_NULL_HANDLE) vkDestroyBuffer(dev, buffer, nullptr);
      if (memory != VK_NULL_HANDLE) vkFreeMemory(dev, memory, nullptr);
    }
  } cleanup{dev, buffer, memory};
  check(vkCreateBuffer(dev, &info, nullptr, &buffer), "vkCreateBuffer (readback staging)");
  VkMemoryRequirements req{};
  vkGetBufferMemoryRequirements(dev, buffer, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = context_.findMemoryType(
      req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  check(vkAllocateMemory(dev, &alloc, nullptr, &memory), "vkAllocateMemory (readback staging)");
  check(vkBindBufferMemory(dev, buffer, memory, 0), "vkBindBufferMemory");

  context_.submitImmediate([&](VkCommandBuffer cmd) {
    // Make every earlier write to the image (previous submissions included) visible to the copy.
    VkImageMemoryBarrier before{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    before.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_SHADER_WRITE_BIT;
    before.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    before.oldLayout = finalLayout();
    before.newLayout = finalLayout();
    before.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    before.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    before.image = src;
    before.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0,
                         nullptr, 1, &before);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {extent_.width, extent_.height, 1};
    vkCmdCopyImageToBuffer(cmd, src, finalLayout(), buffer, 1, &region);
    VkBufferMemoryBarrier toHost{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
    toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    toHost.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    toHost.buffer = buffer;
    toHost.size = VK_WHOLE_SIZE;
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0, nullptr, 1, &toHost, 0,
                         nullptr);
  });

  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(size));
  void* mapped = nullptr;
  check(vkMapMemory(dev, memory, 0, VK_WHOLE_SIZE, 0, &mapped), "vkMapMemory (readback)");
  std::memcpy(pixels.data(), mapped, pixels.size());
  vkUnmapMemory(dev, memory);
  if (bgra)
    for (std::size_t p = 0; p < pixels.size(); p += 4) std::swap(pixels[p], pixels[p + 2]);
  return pixels;
}

}  // namespace fw::core
