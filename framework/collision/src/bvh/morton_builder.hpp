// Internal: the Morton-order builder (BuildMethod::Morton), the fast build for scenes re-placed every
// frame. docs/broad-phase.md, "Build".
#pragma once

#include "build_item.hpp"
#include "fw/collision/broad_phase.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace fw::collision::detail {

/// The tree over `items` in the Morton order of their centroids: each centroid quantised to 10 bits
/// per axis over the centroids' bounds (`root`), the 30-bit codes interleaved and sorted (radix, by
/// code then item index), every node split at the highest bit in which its first and last codes
/// differ (at the median when they are equal), a node of at most `maxLeaf` items kept as a leaf.
/// Writes `nodes` (children after their parent, two per inner node; bounds not set) and `leafOrder`
/// (the leaf ids by slot: the sorted order); `keys` and `spare` are scratch, kept between frames.
void buildMorton(std::span<const BuildItem> items, const NodeStats& root, int maxLeaf, std::vector<BvhNode>& nodes,
                 std::vector<std::uint32_t>& leafOrder, std::vector<std::uint64_t>& keys,
                 std::vector<std::uint64_t>& spare);

}  // namespace fw::collision::detail
