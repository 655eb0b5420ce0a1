// The boxes of a bounding volume hierarchy (fw::collision::BroadPhase::nodes()), coloured by depth,
// with the nodes a query visited highlighted.
#pragma once

#include "fw/collision/broad_phase.hpp"
#include "fw/debug/line_vertex.hpp"
#include "fw/debug/palette.hpp"

#include <climits>
#include <cstdint>
#include <span>
#include <vector>

namespace fw::debug {

/// Which node depths are drawn (the root is depth 0), both ends included.
struct DepthRange {
  int min = 0;        ///< shallowest depth drawn
  int max = INT_MAX;  ///< deepest depth drawn
};

/// The depth of every node of a flat node array (root 0, a child one more than its parent), in one
/// forward pass (children come after their parent). fw::Error when a child index is out of range
/// or not after its parent.
[[nodiscard]] std::vector<int> nodeDepths(std::span<const collision::BvhNode> nodes);

/// The 12 edges of every node box whose depth is in `depths` (empty bounds skipped), in node
/// order, tagged kTreeTag: coloured by palette.depthRamp from depths.min (first stop) to the
/// deepest drawn depth (last stop), or palette.visited for the nodes listed in `visited`
/// (node indices; fw::Error when one is out of range).
void appendTree(std::vector<LineVertex>& out, std::span<const collision::BvhNode> nodes, const Palette& palette,
                const DepthRange& depths, std::span<const std::uint32_t> visited = {});

}  // namespace fw::debug
