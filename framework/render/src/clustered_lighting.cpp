#include "fw/render/clustered_lighting.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "fw/base/error.hpp"
#include "fw/core/barrier.hpp"

namespace fw::render {

namespace {

constexpr std::uint32_t kLightsPerGroup = 64;  // clustered_bin.comp's workgroup
constexpr std::uint32_t kBinsPerGroup = 256;   // clustered_allocate.comp's workgroup
constexpr std::uint32_t kMaxGroups = 65535;    // the least maxComputeWorkGroupCount Vulkan guarantees
// The bin pass spreads each light's bins over up to kMaxLanes threads (the dispatch's z), about
// kLaneThreads threads in all: few lights are large ones, whose rectangles cover many bins, and one
// thread per light would leave most of the device idle (on lavapipe, 64 lights are one workgroup).
// Each lane computes its light's rectangle again, so many (small) lights get one lane each.
constexpr std::uint32_t kMaxLanes = 64, kLaneThreads = 4096;
constexpr std::uint32_t kBindings = 6;  // set 2: cluster_cull.glsl's buffers

/// The workgroups of a linear dispatch of `groups` groups, split over y where x would pass 65535
/// (the shaders' linearGroup() undoes it; groups beyond `groups` find nothing to do).
VkExtent2D linearGroups(std::uint32_t groups) {
  const std::uint32_t x = std::clamp(groups, 1u, kMaxGroups);
  return {x, (groups + x - 1) / x};
}

void computeBarrier(VkCommandBuffer cmd) {
  core::memoryBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
}

gpu::DescriptorSetLayout clusterLayout(const core::Context& context) {
  std::vector<gpu::DescriptorBinding> bindings;
  for (std::uint32_t b = 0; b < kBindings; ++b)
    bindings.push_back({b, gpu::DescriptorKind::StorageBuffer, VK_SHADER_STAGE_COMPUTE_BIT, 0});
  return gpu::DescriptorSetLayout(context, bindings);
}

}  // namespace

ClusteredLighting::ClusteredLighting(const core::Context& context, const gpu::DescriptorSetLayout& frameLayout,
                                     const gpu::DescriptorSetLayout& gbufferLayout, const core::RenderTarget& target,
                                     std::uint32_t capacity)
    : context_(context),
      output_(context, target),
      clusterLayout_(clusterLayout(context)),
      boundsPipeline_(context, "deferred/clustered_bounds.comp",
                      {frameLayout.handle(), gbufferLayout.handle(), clusterLayout_.handle()}, sizeof(Push)),
      binPipeline_(context, "deferred/clustered_bin.comp",
                   {frameLayout.handle(), gbufferLayout.handle(), clusterLayout_.handle()}, sizeof(Push)),
      allocatePipeline_(context, "deferred/clustered_allocate.comp",
                        {frameLayout.handle(), gbufferLayout.handle(), clusterLayout_.handle()}, sizeof(Push)),
      shadePipeline_(context, output_.writesTarget() ? "deferred/clustered.comp" : "deferred/clustered_lit.comp",
                     {frameLayout.handle(), gbufferLayout.handle(), clusterLayout_.handle(), output_.layout().handle()},
                     sizeof(Push)),
      clusterSet_(context, clusterLayout_, 1),
      requestedCapacity_(capacity) {
  if (capacity > 2 * kMaxCapacity) {
    throw Error("ClusteredLighting: a light-list capacity of " + std::to_string(capacity) +
                " entries; expected at most 2^26 (0: by the image size)");
  }
}

bool ClusteredLighting::prepare(const core::RenderTarget& target) {
  const bool outputChanged = output_.prepare(target);
  const VkExtent2D extent = target.extent();
  if (extent.width == extent_.width && extent.height == extent_.height) return outputChanged;

  const VkDeviceSize tiles =
      VkDeviceSize{(extent.width + kTileSize - 1) / kTileSize} * ((extent.height + kTileSize - 1) / kTileSize);
  const VkDeviceSize clusters = tiles * kSlices;
  const VkDeviceSize bins =
      VkDeviceSize{(extent.width + kBinSize - 1) / kBinSize} * ((extent.height + kBinSize - 1) / kBinSize);
  // By the image size, within the device's largest storage buffer (the lists' 16-byte header first).
  const VkDeviceSize listLimit = (context_.properties().limits.maxStorageBufferRange - 16) / sizeof(std::uint32_t);
  capacity_ =
      requestedCapacity_ != 0
          ? requestedCapacity_
          : static_cast<std::uint32_t>(std::min<VkDeviceSize>(
                std::clamp<VkDeviceSize>(clusters * kEntriesPerCluster, kMinCapacity, kMaxCapacity) + kBinEntries,
                listLimit));
  const auto storage = [&](std::optional<core::Buffer>& buffer, VkDeviceSize bytes, std::uint32_t binding,
                           VkBufferUsageFlags extra = 0) {
    const VkDeviceSize limit = context_.properties().limits.maxStorageBufferRange;
    if (bytes > limit) {
      throw Error("deferred-clustered: a " + std::to_string(extent.width) + "x" + std::to_string(extent.height) +
                  " image needs a storage buffer of " + std::to_string(bytes) + " bytes, more than this device's " +
                  std::to_string(limit) + " (maxStorageBufferRange)");
    }
    buffer.reset();
    buffer.emplace(context_, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | extra, core::MemoryKind::DeviceLocal);
    clusterSet_.setBuffer(binding, buffer->handle());
  };
  storage(tiles_, tiles * kTileWords * sizeof(std::uint32_t), 0);
  storage(bounds_, clusters * 2 * 4 * sizeof(float), 1);
  storage(binCounts_, bins * sizeof(std::uint32_t), 2, VK_BUFFER_USAGE_TRANSFER_DST_BIT);  // zeroed per frame
  storage(binRanges_, bins * 2 * sizeof(std::uint32_t), 3);
  storage(lists_, (4 + VkDeviceSize{capacity_}) * sizeof(std::uint32_t), 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
  storage(ranges_, clusters * 2 * sizeof(std::uint32_t), 5);
  bins_ = static_cast<std::uint32_t>(bins);
  extent_ = extent;
  return true;
}

void ClusteredLighting::recordCull(VkCommandBuffer cmd, const VkDescriptorSet (&sets)[4], std::uint32_t lightCount,
                                   const PassMark& mark) const {
  const VkExtent2D tiles{(extent_.width + kTileSize - 1) / kTileSize, (extent_.height + kTileSize - 1) / kTileSize};
  const VkExtent2D allocateGroups = linearGroups((bins_ + kBinsPerGroup - 1) / kBinsPerGroup);
  Push push;
  push.capacity = capacity_;
  // Every workgroup of the allocation may take at most groupLimit entries and every tile at most
  // tileLimit, so that each counter's sum stays below 2^32 and never wraps (clustered_allocate.comp,
  // cluster_lists.glsl).
  const std::uint64_t groups = std::uint64_t{allocateGroups.width} * allocateGroups.height;
  const auto share = [](std::uint64_t parts) {
    return static_cast<std::uint32_t>(
        std::min<std::uint64_t>(std::numeric_limits<std::uint32_t>::max() / parts, 1u << 30));
  };
  push.groupLimit = share(groups);
  push.tileLimit = share(std::uint64_t{tiles.width} * tiles.height);
  const auto run = [&](const gpu::ComputePipeline& pipeline, VkExtent2D groups, std::uint32_t lanes) {
    pipeline.bind(cmd);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout(), 0, 3, sets, 0, nullptr);
    pipeline.push(cmd, &push, sizeof(push));
    vkCmdDispatch(cmd, groups.width, groups.height, lanes);
    computeBarrier(cmd);
  };

  // The bins' counts and both allocation counters start at 0 (the barrier before record() ordered
  // the previous frame's computes before these writes).
  vkCmdFillBuffer(cmd, binCounts_->handle(), 0, VK_WHOLE_SIZE, 0);
  vkCmdFillBuffer(cmd, lists_->handle(), 0, 4 * sizeof(std::uint32_t), 0);
  core::memoryBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                      VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
  const VkExtent2D lightGroups = linearGroups((lightCount + kLightsPerGroup - 1) / kLightsPerGroup);
  const std::uint32_t lanes = std::clamp(kLaneThreads / std::max(lightCount, 1u), 1u, kMaxLanes);
  if (lightCount > 0) run(binPipeline_, lightGroups, lanes);
  mark("cluster-count");
  run(allocatePipeline_, allocateGroups, 1);  // always: every bin gets a range (count 0 without lights)
  mark("cluster-allocate");
  if (lightCount > 0) {
    push.fill = 1;
    run(binPipeline_, lightGroups, lanes);
  }
  mark("cluster-fill");
  run(boundsPipeline_, tiles, 1);
  mark("cluster-lists");
}

void ClusteredLighting::record(VkCommandBuffer cmd, const gpu::DescriptorSet& frameSet,
                               const gpu::DescriptorSet& gbufferSet, std::uint32_t imageIndex, std::uint32_t lightCount,
                               bool composite, const PassMark& mark) const {
  output_.recordBefore(cmd, imageIndex);
  const VkDescriptorSet sets[4] = {frameSet.handle(0), gbufferSet.handle(0), clusterSet_.handle(0),
                                   output_.set(imageIndex)};
  recordCull(cmd, sets, composite ? lightCount : 0, mark);

  Push push;
  push.capacity = capacity_;
  shadePipeline_.bind(cmd);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, shadePipeline_.layout(), 0, 4, sets, 0, nullptr);
  shadePipeline_.push(cmd, &push, sizeof(push));
  vkCmdDispatch(cmd, (extent_.width + kTileSize - 1) / kTileSize, (extent_.height + kTileSize - 1) / kTileSize, 1);
  output_.recordAfter(cmd, imageIndex);
}

}  // namespace fw::render
