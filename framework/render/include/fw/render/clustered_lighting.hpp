// fw::render::ClusteredLighting: the lighting stage of mode "deferred-clustered": lights culled per
// cluster, a 16x16 screen tile x one of 32 exponential view-depth slices (shaders/include/
// cluster_cull.glsl). Five computes: one thread per light counting itself into the bins (2x2 tiles)
// its pixel rectangle meets, a scan that gives every bin its range of one light-list buffer, the
// same threads filling those ranges (clustered_bin.comp, clustered_allocate.comp); per tile, the
// clusters' bounds from the G-buffer and each cluster's list from its bin's lights
// (clustered_bounds.comp, cluster_lists.glsl); then the shading per tile (clustered.comp). Where the target is an
// R8G8B8A8_UNORM image with STORAGE usage (every offscreen target), the shading writes the encoded
// frame itself and no full-screen fragment pass follows; elsewhere it writes the linear lit value
// into an RGBA32F image that DeferredRenderer's resolve encodes (clustered_lit.comp). The design and
// why no light is dropped: docs/render-modes.md.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "fw/core/buffer.hpp"
#include "fw/core/context.hpp"
#include "fw/core/image.hpp"
#include "fw/core/render_target.hpp"
#include "fw/gpu/descriptor.hpp"
#include "fw/gpu/pipeline.hpp"
#include "fw/render/compute_output.hpp"

namespace fw::render {

class ClusteredLighting {
 public:
  /// Marks the end of a pass on the renderer's PassTimer (Renderer::markPass), by name.
  using PassMark = std::function<void(std::string_view)>;

  /// Pixels per tile side (one 16x16 workgroup per tile; kTileSize in tile_cull.glsl).
  static constexpr std::uint32_t kTileSize = 16;
  /// View-depth slices per tile (kSlices in cluster_cull.glsl: one bit each in a tile's mask).
  static constexpr std::uint32_t kSlices = 32;
  /// Tiles per bin side (kBinTiles in cluster_cull.glsl): the first level of the lists, by pixel rectangle.
  static constexpr std::uint32_t kBinTiles = 2;
  /// Pixels per bin side.
  static constexpr std::uint32_t kBinSize = kTileSize * kBinTiles;
  /// Words per tile in the tile buffer: its slice mask, then its 256 pixels' slices, 4 per word.
  static constexpr std::uint32_t kTileWords = 1 + kTileSize * kTileSize / 4;
  /// Light-list entries per cluster the list buffer is sized for (within kMinCapacity, kMaxCapacity),
  /// plus kBinEntries for the bins' lists, within the device's maxStorageBufferRange; a bin whose
  /// list does not fit has its tiles test every light, a cluster whose list does not fit is shaded
  /// from every light.
  static constexpr std::uint32_t kEntriesPerCluster = 32;
  /// The least and the most light-list entries for the clusters (4 MiB, 128 MiB).
  static constexpr std::uint32_t kMinCapacity = 1u << 20, kMaxCapacity = 1u << 25;
  /// Entries added for the bins' lists: two per light of the largest light count (2^20), so that a
  /// million small lights, each in one or two bins, leave the clusters their share.
  static constexpr std::uint32_t kBinEntries = 1u << 21;

  /// The pipelines over set 0 `frameLayout` (DeferredFrame), set 1 `gbufferLayout` (the three
  /// G-buffer samplers, visible to compute), set 2 the cluster buffers and set 3 the output image;
  /// writesTarget() is decided here from `target` (its format and usage never change). `capacity`:
  /// the light-list entries (0: kEntriesPerCluster per cluster within kMinCapacity, kMaxCapacity,
  /// plus kBinEntries).
  ClusteredLighting(const core::Context& context, const gpu::DescriptorSetLayout& frameLayout,
                    const gpu::DescriptorSetLayout& gbufferLayout, const core::RenderTarget& target,
                    std::uint32_t capacity = 0);

  /// True where `target` can be written by the shading pass itself (ComputeOutput::canWriteTarget).
  [[nodiscard]] static bool canWriteTarget(const core::RenderTarget& target) {
    return ComputeOutput::canWriteTarget(target);
  }
  /// True if the shading writes the target's encoded frame (no resolve pass needed).
  [[nodiscard]] bool writesTarget() const { return output_.writesTarget(); }

  /// (Re)creates the cluster buffers and the output image or sets when `target`'s extent or
  /// generation changed; returns true if it did.
  bool prepare(const core::RenderTarget& target);
  /// Records the passes for target image `imageIndex`, with `lightCount` lights in frameSet's buffer;
  /// the lights are culled only for the composite view (`composite`). Barriers: the G-buffer writes,
  /// the previous frame's compute, resolve and target uses before; each pass's writes before the next
  /// reads them; after, the output before its readers (the target in its finalLayout(), ready for
  /// readback or an overlay pass; the lit image in GENERAL for the resolve's fragment reads).
  /// `mark` names the stages' ends: "cluster-count", "cluster-allocate", "cluster-fill" (the bins'
  /// lists; the count includes zeroing the counters), "cluster-lists" (the tiles' bounds and their
  /// clusters' lists); the caller marks the shading.
  void record(VkCommandBuffer cmd, const gpu::DescriptorSet& frameSet, const gpu::DescriptorSet& gbufferSet,
              std::uint32_t imageIndex, std::uint32_t lightCount, bool composite, const PassMark& mark) const;

  /// Entries of the light-list buffer for the current extent.
  [[nodiscard]] std::uint32_t listCapacity() const { return capacity_; }
  /// The lit image (only where !writesTarget(): linear ambient + lights per pixel, composite view).
  [[nodiscard]] const core::Image& litImage() const { return output_.litImage(); }

 private:
  /// The push constants of every pass (ClusterPush in cluster_cull.glsl).
  struct Push {
    std::uint32_t capacity = 0, fill = 0, groupLimit = 0, tileLimit = 0;
  };

  void recordCull(VkCommandBuffer cmd, const VkDescriptorSet (&sets)[4], std::uint32_t lightCount,
                  const PassMark& mark) const;

  const core::Context& context_;
  ComputeOutput output_;                    // set 3: the target or the lit image
  gpu::DescriptorSetLayout clusterLayout_;  // set 2: the cluster buffers
  gpu::ComputePipeline boundsPipeline_;
  gpu::ComputePipeline binPipeline_;
  gpu::ComputePipeline allocatePipeline_;
  gpu::ComputePipeline shadePipeline_;
  gpu::DescriptorSet clusterSet_;
  VkExtent2D extent_{0, 0};
  std::uint32_t requestedCapacity_;  // 0: by the image size
  std::uint32_t capacity_ = 0;
  std::uint32_t bins_ = 0;  // bins of the current extent
  std::optional<core::Buffer> tiles_, bounds_, binCounts_, binRanges_, lists_, ranges_;
};

}  // namespace fw::render
