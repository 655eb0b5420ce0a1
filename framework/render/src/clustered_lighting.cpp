#include "fw/render/clustered_lighting.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "fw/base/error.hpp"
#include "fw/core/barrier.hpp"

namespace fw::render {

namespace {

constexpr std::uint32_t kLightsPerGroup = 64;     // clustered_assign.comp's workgroup
constexpr std::uint32_t kClustersPerGroup = 256;  // clustered_allocate.comp's workgroup
constexpr std::uint32_t kMaxGroups = 65535;       // the least maxComputeWorkGroupCount Vulkan guarantees
// Up to this many lights, each light's tile rows are spread over kRowLanes threads: few lights are
// large ones, whose rectangles cover many tiles, and one thread per light would leave most of the
// device idle (on lavapipe, 64 lights are one workgroup on one core).
constexpr std::uint32_t kFewLights = 4096, kRowLanes = 8;

/// The workgroups of a linear dispatch of `groups` groups, split over y where x would pass 65535
/// (the shaders' linearGroup() undoes it; groups beyond `groups` find nothing to do).
VkExtent2D linearGroups(std::uint32_t groups) {
  const std::uint32_t x = std::clamp(groups, 1u, kMaxGroups);
  return {x, (groups + x - 1) / x};
}

void dispatchLinear(VkCommandBuffer cmd, VkExtent2D groups, std::uint32_t lanes = 1) {
  vkCmdDispatch(cmd, groups.width, groups.height, lanes);
}

void computeBarrier(VkCommandBuffer cmd) {
  core::memoryBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
}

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

gpu::DescriptorSetLayout clusterLayout(const core::Context& context) {
  std::vector<gpu::DescriptorBinding> bindings;
  for (std::uint32_t b = 0; b < 5; ++b)
    bindings.push_back({b, gpu::DescriptorKind::StorageBuffer, VK_SHADER_STAGE_COMPUTE_BIT, 0});
  return gpu::DescriptorSetLayout(context, bindings);
}

}  // namespace

bool ClusteredLighting::canWriteTarget(const core::RenderTarget& target) {
  return target.colorFormat() == VK_FORMAT_R8G8B8A8_UNORM && (target.imageUsage() & VK_IMAGE_USAGE_STORAGE_BIT) != 0;
}

ClusteredLighting::ClusteredLighting(const core::Context& context, const gpu::DescriptorSetLayout& frameLayout,
                                     const gpu::DescriptorSetLayout& gbufferLayout, const core::RenderTarget& target,
                                     std::uint32_t capacity)
    : context_(context),
      target_(target),
      writesTarget_(canWriteTarget(target)),
      clusterLayout_(clusterLayout(context)),
      outputLayout_(context, {{0, gpu::DescriptorKind::StorageImage, VK_SHADER_STAGE_COMPUTE_BIT, 0}}),
      boundsPipeline_(context, "deferred/clustered_bounds.comp",
                      {frameLayout.handle(), gbufferLayout.handle(), clusterLayout_.handle()}, sizeof(Push)),
      assignPipeline_(context, "deferred/clustered_assign.comp",
                      {frameLayout.handle(), gbufferLayout.handle(), clusterLayout_.handle()}, sizeof(Push)),
      allocatePipeline_(context, "deferred/clustered_allocate.comp",
                        {frameLayout.handle(), gbufferLayout.handle(), clusterLayout_.handle()}, sizeof(Push)),
      shadePipeline_(context, writesTarget_ ? "deferred/clustered.comp" : "deferred/clustered_lit.comp",
                     {frameLayout.handle(), gbufferLayout.handle(), clusterLayout_.handle(), outputLayout_.handle()},
                     sizeof(Push)),
      clusterSet_(context, clusterLayout_, 1),
      requestedCapacity_(capacity) {
  if (capacity > 2 * kMaxCapacity) {
    throw Error("ClusteredLighting: a light-list capacity of " + std::to_string(capacity) +
                " entries; expected at most 2^26 (0: by the image size)");
  }
}

const core::Image& ClusteredLighting::litImage() const {
  if (!lit_) throw Error("ClusteredLighting::litImage: the shading writes the target itself (no lit image)");
  return *lit_;
}

bool ClusteredLighting::prepare(const core::RenderTarget& target) {
  const VkExtent2D extent = target.extent();
  const bool sameExtent = extent.width == extent_.width && extent.height == extent_.height;
  if (sameExtent && target.generation() == generation_) return false;
  outputSets_.clear();  // the old sets and images go first: the frames using them have finished (a resize waits)
  lit_.reset();
  if (writesTarget_) {
    for (std::uint32_t i = 0; i < target.imageCount(); ++i) {
      outputSets_.emplace_back(context_, outputLayout_, 1);
      outputSets_.back().setImage(0, target.imageView(i), VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
    }
  } else {
    lit_.emplace(context_, core::ImageDesc{extent.width, extent.height, kLitFormat,
                                           VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_SAMPLED_BIT});
    outputSets_.emplace_back(context_, outputLayout_, 1);
    outputSets_.back().setImage(0, lit_->view(), VK_NULL_HANDLE, VK_IMAGE_LAYOUT_GENERAL);
  }
  generation_ = target.generation();
  if (sameExtent) return true;

  const VkDeviceSize tiles =
      VkDeviceSize{(extent.width + kTileSize - 1) / kTileSize} * ((extent.height + kTileSize - 1) / kTileSize);
  const VkDeviceSize clusters = tiles * kSlices;
  // By the image size, within the device's largest storage buffer (the lists' 16-byte header first).
  const VkDeviceSize listLimit = (context_.properties().limits.maxStorageBufferRange - 16) / sizeof(std::uint32_t);
  capacity_ =
      requestedCapacity_ != 0
          ? requestedCapacity_
          : static_cast<std::uint32_t>(std::min<VkDeviceSize>(
                std::clamp<VkDeviceSize>(clusters * kEntriesPerCluster, kMinCapacity, kMaxCapacity), listLimit));
  const auto storage = [&](std::optional<core::Buffer>& buffer, VkDeviceSize bytes, std::uint32_t binding) {
    const VkDeviceSize limit = context_.properties().limits.maxStorageBufferRange;
    if (bytes > limit) {
      throw Error("deferred-clustered: a " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                  " image needs a storage buffer of " + std::to_string(bytes) + " bytes, more than this device's " +
                  std::to_string(limit) + " (maxStorageBufferRange)");
    }
    buffer.reset();
    buffer.emplace(context_, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, core::MemoryKind::DeviceLocal);
    clusterSet_.setBuffer(binding, buffer->handle());
  };
  storage(tiles_, tiles * kTileWords * sizeof(std::uint32_t), 0);
  storage(bounds_, clusters * 2 * 4 * sizeof(float), 1);
  storage(counts_, clusters * sizeof(std::uint32_t), 2);
  storage(ranges_, clusters * 2 * sizeof(std::uint32_t), 3);
  storage(lists_, (4 + VkDeviceSize{capacity_}) * sizeof(std::uint32_t), 4);
  extent_ = extent;
  return true;
}

void ClusteredLighting::recordCull(VkCommandBuffer cmd, const VkDescriptorSet (&sets)[4], std::uint32_t lightCount,
                                   const PassMark& mark) const {
  const VkExtent2D tiles{(extent_.width + kTileSize - 1) / kTileSize, (extent_.height + kTileSize - 1) / kTileSize};
  const std::uint32_t clusters = tiles.width * tiles.height * kSlices;
  const VkExtent2D allocateGroups = linearGroups((clusters + kClustersPerGroup - 1) / kClustersPerGroup);
  Push push;
  push.capacity = capacity_;
  // Every workgroup of the allocation may take at most groupLimit entries, so that their sum stays
  // below 2^32 and the shared counter never wraps (clustered_allocate.comp).
  const std::uint64_t groups = std::uint64_t{allocateGroups.width} * allocateGroups.height;
  push.groupLimit =
      static_cast<std::uint32_t>(std::min<std::uint64_t>(std::numeric_limits<std::uint32_t>::max() / groups, 1u << 30));

  boundsPipeline_.bind(cmd);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, boundsPipeline_.layout(), 0, 3, sets, 0, nullptr);
  boundsPipeline_.push(cmd, &push, sizeof(push));
  vkCmdDispatch(cmd, tiles.width, tiles.height, 1);
  computeBarrier(cmd);
  mark("cluster-bounds");

  const VkExtent2D lightGroups = linearGroups((lightCount + kLightsPerGroup - 1) / kLightsPerGroup);
  const std::uint32_t lanes = lightCount <= kFewLights ? kRowLanes : 1;
  if (lightCount > 0) {
    assignPipeline_.bind(cmd);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, assignPipeline_.layout(), 0, 3, sets, 0, nullptr);
    assignPipeline_.push(cmd, &push, sizeof(push));
    dispatchLinear(cmd, lightGroups, lanes);
    computeBarrier(cmd);
  }
  // Always: the shading reads every occupied cluster's range (count 0 without lights).
  allocatePipeline_.bind(cmd);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, allocatePipeline_.layout(), 0, 3, sets, 0, nullptr);
  allocatePipeline_.push(cmd, &push, sizeof(push));
  dispatchLinear(cmd, allocateGroups);
  computeBarrier(cmd);
  if (lightCount > 0) {
    push.fill = 1;
    assignPipeline_.bind(cmd);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, assignPipeline_.layout(), 0, 3, sets, 0, nullptr);
    assignPipeline_.push(cmd, &push, sizeof(push));
    dispatchLinear(cmd, lightGroups, lanes);
    computeBarrier(cmd);
  }
  mark("cluster-lists");
}

void ClusteredLighting::record(VkCommandBuffer cmd, const gpu::DescriptorSet& frameSet,
                               const gpu::DescriptorSet& gbufferSet, std::uint32_t imageIndex, std::uint32_t lightCount,
                               bool composite, const PassMark& mark) const {
  // Before: the G-buffer pass's colour writes visible to the computes; the previous frame's
  // computes (they reuse the cluster buffers), its resolve (the lit image) and its readback or
  // overlay (the target) finished. The output's old contents are discarded (UNDEFINED).
  const VkImage output = writesTarget_ ? target_.image(imageIndex) : lit_->handle();
  VkMemoryBarrier before{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  before.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  before.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  const VkImageMemoryBarrier toStorage =
      imageBarrier(output, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, 0, VK_ACCESS_SHADER_WRITE_BIT);
  vkCmdPipelineBarrier(cmd,
                       VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
                           VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &before, 0, nullptr, 1, &toStorage);

  const VkDescriptorSet sets[4] = {frameSet.handle(0), gbufferSet.handle(0), clusterSet_.handle(0),
                                   outputSets_.at(writesTarget_ ? imageIndex : 0).handle(0)};
  recordCull(cmd, sets, composite ? lightCount : 0, mark);

  Push push;
  push.capacity = capacity_;
  shadePipeline_.bind(cmd);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, shadePipeline_.layout(), 0, 4, sets, 0, nullptr);
  shadePipeline_.push(cmd, &push, sizeof(push));
  vkCmdDispatch(cmd, (extent_.width + kTileSize - 1) / kTileSize, (extent_.height + kTileSize - 1) / kTileSize, 1);

  // After: the target in its final layout for the readback, the present or an overlay pass; the lit
  // image (GENERAL) for the resolve's fragment reads.
  if (writesTarget_) {
    const VkImageMemoryBarrier done =
        imageBarrier(output, VK_IMAGE_LAYOUT_GENERAL, target_.finalLayout(), VK_ACCESS_SHADER_WRITE_BIT,
                     VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                         VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_SHADER_READ_BIT);
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                         VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                             VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                         0, 0, nullptr, 0, nullptr, 1, &done);
  } else {
    const VkImageMemoryBarrier done = imageBarrier(output, VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_GENERAL,
                                                   VK_ACCESS_SHADER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT);
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, 0, 0,
                         nullptr, 0, nullptr, 1, &done);
  }
}

}  // namespace fw::render
