// Internal: the Morton-order builder (BuildMethod::Morton), the fast build for scenes re-placed every
// frame, in two stages that both run on the build's threads: the sorted order, then the nodes.
// docs/broad-phase.md, "Build".
#pragma once

#include "build_item.hpp"
#include "fw/collision/broad_phase.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace fw::collision::detail {

/// The Morton order of `items`' centroids: each centroid quantised to 10 bits per axis over the
/// centroids' bounds (`root`), the 30-bit codes interleaved and radix-sorted (by code, then item
/// index). Writes `keys` (code << 32 | item index, sorted) and `leafOrder` (the leaf ids by slot);
/// `spare` is scratch. On up to `threads` threads, the same result on any count.
void mortonOrder(std::span<const BuildItem> items, const NodeStats& root, int threads,
                 std::vector<std::uint32_t>& leafOrder, std::vector<std::uint64_t>& keys,
                 std::vector<std::uint64_t>& spare);

/// The tree over the sorted `keys`: every node split at the highest bit in which its first and
/// last codes differ (at the median when they are equal), a node of at most `maxLeaf` items kept
/// as a leaf. The top levels are split on the caller; every range of at most kTaskItems items is a
/// task (`tasks`, `taskNodes`: scratch) built on up to `threads` threads with its bounds from
/// `slotBounds` (leaf bounds by slot) and stitched in task order, so `nodes` (children after their
/// parent, two per inner node, bounds set) is the same on any thread count.
void mortonNodes(std::span<const std::uint64_t> keys, int maxLeaf, std::span<const Aabb> slotBounds, int threads,
                 std::vector<BvhNode>& nodes, std::vector<BuildTask>& tasks,
                 std::vector<std::vector<BvhNode>>& taskNodes);

}  // namespace fw::collision::detail
