// fw::gpu::DescriptorSetLayout and DescriptorSet: the "blueprint" of a shader's resources and the
// sets that fill it, one per frame in flight so that the CPU can write frame N+1's uniforms while
// the GPU still reads frame N's.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "fw/core/buffer.hpp"
#include "fw/core/context.hpp"
#include "fw/core/handle.hpp"

namespace fw::gpu {

/// The resource kinds the course's shaders use.
enum class DescriptorKind { UniformBuffer, CombinedImageSampler, StorageBuffer, InputAttachment, StorageImage };

/// One binding of a set. For UniformBuffer/StorageBuffer with `size` > 0 the DescriptorSet owns one
/// host-visible buffer of that size per frame (written with update()); with size 0 you attach your
/// own buffer with setBuffer().
struct DescriptorBinding {
  std::uint32_t binding = 0;
  DescriptorKind kind = DescriptorKind::UniformBuffer;
  VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;
  VkDeviceSize size = 0;  ///< bytes of the per-frame buffer the set owns (buffers only)
};

/// The VkDescriptorType of a kind.
[[nodiscard]] VkDescriptorType descriptorType(DescriptorKind kind);

class DescriptorSetLayout {
 public:
  /// Creates the layout; binding numbers must be unique.
  DescriptorSetLayout(const core::Context& context, std::vector<DescriptorBinding> bindings);

  [[nodiscard]] VkDescriptorSetLayout handle() const { return layout_.get(); }                ///< the layout
  [[nodiscard]] const std::vector<DescriptorBinding>& bindings() const { return bindings_; }  ///< as declared
  /// The binding with this number; throws fw::Error if it is not declared.
  [[nodiscard]] const DescriptorBinding& binding(std::uint32_t number) const;

 private:
  std::vector<DescriptorBinding> bindings_;
  core::DeviceHandle<VkDescriptorSetLayout> layout_;
};

class DescriptorSet {
 public:
  /// Allocates `frameCount` sets of `layout` from a pool sized for exactly them, and the per-frame
  /// buffers of its sized buffer bindings (uniform buffers are zero-filled).
  DescriptorSet(const core::Context& context, const DescriptorSetLayout& layout, std::uint32_t frameCount);

  /// Copies `data` into frame `frame`'s buffer of binding `binding` (a memcpy into mapped memory:
  /// no allocation, safe every frame once that frame's previous use has finished).
  void update(std::uint32_t frame, std::uint32_t binding, std::span<const std::byte> data);
  /// update() for the set's first owned buffer binding (the course's "one UBO per set" case).
  void update(std::uint32_t frame, std::span<const std::byte> data);
  /// Points binding `binding` of every frame's set at an image (sampler may be null for input
  /// attachments and storage images; a storage image is used in `layout` GENERAL).
  void setImage(std::uint32_t binding, VkImageView view, VkSampler sampler,
                VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  /// Points binding `binding` of every frame's set at an external buffer.
  void setBuffer(std::uint32_t binding, VkBuffer buffer, VkDeviceSize offset = 0, VkDeviceSize range = VK_WHOLE_SIZE);

  /// Binds frame `frame`'s set as set number `setIndex` of `layout`.
  void bind(VkCommandBuffer cmd, VkPipelineLayout layout, std::uint32_t setIndex, std::uint32_t frame) const;

  [[nodiscard]] VkDescriptorSet handle(std::uint32_t frame) const { return sets_.at(frame); }          ///< frame's set
  [[nodiscard]] std::uint32_t frameCount() const { return static_cast<std::uint32_t>(sets_.size()); }  ///< frames
  /// The buffer the set owns for `binding` in `frame` (throws if it owns none).
  [[nodiscard]] const core::Buffer& buffer(std::uint32_t frame, std::uint32_t binding) const;

 private:
  struct Owned {
    std::uint32_t binding;
    std::vector<core::Buffer> perFrame;
  };
  const core::Context* context_;
  const DescriptorSetLayout* layout_;
  core::DeviceHandle<VkDescriptorPool> pool_;
  std::vector<VkDescriptorSet> sets_;  // freed with the pool
  std::vector<Owned> owned_;
};

}  // namespace fw::gpu
