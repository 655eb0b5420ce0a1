#include "fw/gpu/descriptor.hpp"

#include <algorithm>
#include <map>
#include <string>

namespace fw::gpu {

VkDescriptorType descriptorType(DescriptorKind kind) {
  switch (kind) {
    case DescriptorKind::UniformBuffer: return VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    case DescriptorKind::CombinedImageSampler: return VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    case DescriptorKind::StorageBuffer: return VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    case DescriptorKind::InputAttachment: return VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT;
    case DescriptorKind::StorageImage: return VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  }
  throw Error("fw::gpu::descriptorType: unknown kind");
}

namespace {
bool isBuffer(DescriptorKind kind) {
  return kind == DescriptorKind::UniformBuffer || kind == DescriptorKind::StorageBuffer;
}

/// A write of one descriptor at `binding`; the caller points it at its image or buffer info.
VkWriteDescriptorSet singleWrite(std::uint32_t binding, VkDescriptorType type) {
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = type;
  return write;
}

/// Applies `write` to every frame's set (the same binding is updated in each).
void writeEverySet(VkDevice device, const std::vector<VkDescriptorSet>& sets, VkWriteDescriptorSet write) {
  for (VkDescriptorSet set : sets) {
    write.dstSet = set;
    vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
  }
}
}  // namespace

DescriptorSetLayout::DescriptorSetLayout(const core::Context& context, std::vector<DescriptorBinding> bindings)
    : bindings_(std::move(bindings)) {
  std::vector<VkDescriptorSetLayoutBinding> vk;
  for (const DescriptorBinding& b : bindings_) {
    const auto duplicates = std::count_if(bindings_.begin(), bindings_.end(),
                                          [&](const DescriptorBinding& o) { return o.binding == b.binding; });
    if (duplicates > 1) throw Error("DescriptorSetLayout: binding " + std::to_string(b.binding) + " is declared twice");
    if (b.kind == DescriptorKind::InputAttachment && b.stages != VK_SHADER_STAGE_FRAGMENT_BIT) {
      throw Error("DescriptorSetLayout: input attachment binding " + std::to_string(b.binding) +
                  " must be visible to the fragment stage only");
    }
    vk.push_back({b.binding, descriptorType(b.kind), 1, b.stages, nullptr});
  }
  VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  info.bindingCount = static_cast<std::uint32_t>(vk.size());
  info.pBindings = vk.data();
  VkDescriptorSetLayout layout = VK_NULL_HANDLE;
  core::check(vkCreateDescriptorSetLayout(context.device(), &info, nullptr, &layout), "vkCreateDescriptorSetLayout");
  layout_ = {context.device(), layout, vkDestroyDescriptorSetLayout};
}

const DescriptorBinding& DescriptorSetLayout::binding(std::uint32_t number) const {
  for (const DescriptorBinding& b : bindings_) {
    if (b.binding == number) return b;
  }
  throw Error("DescriptorSetLayout: no binding " + std::to_string(number));
}

DescriptorSet::DescriptorSet(const core::Context& context, const DescriptorSetLayout& layout, std::uint32_t frameCount)
    : context_(&context), layout_(&layout) {
  if (frameCount == 0) throw Error("DescriptorSet: frameCount must be > 0");
  std::map<VkDescriptorType, std::uint32_t> counts;
  for (const DescriptorBinding& b : layout.bindings()) counts[descriptorType(b.kind)] += frameCount;
  std::vector<VkDescriptorPoolSize> sizes;
  for (const auto& [type, count] : counts) sizes.push_back({type, count});
  VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  poolInfo.maxSets = frameCount;
  poolInfo.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
  poolInfo.pPoolSizes = sizes.data();
  VkDescriptorPool pool = VK_NULL_HANDLE;
  core::check(vkCreateDescriptorPool(context.device(), &poolInfo, nullptr, &pool), "vkCreateDescriptorPool");
  pool_ = {context.device(), pool, vkDestroyDescriptorPool};

  std::vector<VkDescriptorSetLayout> layouts(frameCount, layout.handle());
  VkDescriptorSetAllocateInfo allocInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  allocInfo.descriptorPool = pool;
  allocInfo.descriptorSetCount = frameCount;
  allocInfo.pSetLayouts = layouts.data();
  sets_.resize(frameCount);
  core::check(vkAllocateDescriptorSets(context.device(), &allocInfo, sets_.data()), "vkAllocateDescriptorSets");

  for (const DescriptorBinding& b : layout.bindings()) {
    if (!isBuffer(b.kind) || b.size == 0) continue;
    Owned owned{b.binding, {}};
    const VkBufferUsageFlags usage = b.kind == DescriptorKind::UniformBuffer ? VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT
                                                                             : VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    for (std::uint32_t f = 0; f < frameCount; ++f) {
      owned.perFrame.emplace_back(context, b.size, usage, core::MemoryKind::HostVisible);
      std::vector<std::byte> zeros(b.size);
      owned.perFrame.back().write(zeros);
      const VkDescriptorBufferInfo info = owned.perFrame.back().descriptorInfo();
      VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
      write.dstSet = sets_[f];
      write.dstBinding = b.binding;
      write.descriptorCount = 1;
      write.descriptorType = descriptorType(b.kind);
      write.pBufferInfo = &info;
      vkUpdateDescriptorSets(context.device(), 1, &write, 0, nullptr);
    }
    owned_.push_back(std::move(owned));
  }
}

void DescriptorSet::update(std::uint32_t frame, std::uint32_t binding, std::span<const std::byte> data) {
  for (Owned& o : owned_) {
    if (o.binding == binding) {
      o.perFrame.at(frame).write(data);
      return;
    }
  }
  throw Error("DescriptorSet::update: binding " + std::to_string(binding) +
              " has no buffer owned by the set (declare it with a size, or use setBuffer)");
}

void DescriptorSet::update(std::uint32_t frame, std::span<const std::byte> data) {
  if (owned_.empty()) throw Error("DescriptorSet::update: the set owns no uniform or storage buffer");
  owned_.front().perFrame.at(frame).write(data);
}

const core::Buffer& DescriptorSet::buffer(std::uint32_t frame, std::uint32_t binding) const {
  for (const Owned& o : owned_) {
    if (o.binding == binding) return o.perFrame.at(frame);
  }
  throw Error("DescriptorSet::buffer: binding " + std::to_string(binding) + " has no owned buffer");
}

void DescriptorSet::setImage(std::uint32_t binding, VkImageView view, VkSampler sampler, VkImageLayout layout) {
  const DescriptorBinding& b = layout_->binding(binding);
  if (b.kind != DescriptorKind::CombinedImageSampler && b.kind != DescriptorKind::InputAttachment &&
      b.kind != DescriptorKind::StorageImage) {
    throw Error("DescriptorSet::setImage: binding " + std::to_string(binding) + " is not an image binding");
  }
  const VkDescriptorImageInfo info{b.kind == DescriptorKind::CombinedImageSampler ? sampler : VK_NULL_HANDLE, view,
                                   layout};
  VkWriteDescriptorSet write = singleWrite(binding, descriptorType(b.kind));
  write.pImageInfo = &info;
  writeEverySet(context_->device(), sets_, write);
}

void DescriptorSet::setBuffer(std::uint32_t binding, VkBuffer buffer, VkDeviceSize offset, VkDeviceSize range) {
  const DescriptorBinding& b = layout_->binding(binding);
  if (!isBuffer(b.kind))
    throw Error("DescriptorSet::setBuffer: binding " + std::to_string(binding) + " is not a buffer");
  const VkDescriptorBufferInfo info{buffer, offset, range};
  VkWriteDescriptorSet write = singleWrite(binding, descriptorType(b.kind));
  write.pBufferInfo = &info;
  writeEverySet(context_->device(), sets_, write);
}

void DescriptorSet::bind(VkCommandBuffer cmd, VkPipelineLayout layout, std::uint32_t setIndex,
                         std::uint32_t frame) const {
  const VkDescriptorSet set = sets_.at(frame);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, setIndex, 1, &set, 0, nullptr);
}

}  // namespace fw::gpu
