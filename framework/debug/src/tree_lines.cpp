// Tree boxes by depth (docs/debugger.md, "Trees") and the palette's ramp.
#include "fw/debug/tree_lines.hpp"

#include "fw/base/error.hpp"
#include "fw/debug/wireframes.hpp"

#include "circle.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace fw::debug {

std::uint32_t rampColour(std::span<const std::uint32_t> stops, double t) {
  if (stops.empty()) return packRgba8(255, 255, 255);
  if (stops.size() == 1 || !(t > 0.0)) return stops.front();
  if (t >= 1.0) return stops.back();
  const double x = t * static_cast<double>(stops.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(x), stops.size() - 2);
  const double f = x - static_cast<double>(i);
  std::uint32_t out = 0;
  for (int shift = 0; shift < 32; shift += 8) {
    const double a = (stops[i] >> shift) & 0xFFu, b = (stops[i + 1] >> shift) & 0xFFu;
    out |= static_cast<std::uint32_t>(std::lround(a + (b - a) * f)) << shift;
  }
  return out;
}

std::vector<int> nodeDepths(std::span<const collision::BvhNode> nodes) {
  std::vector<int> depth(nodes.size(), 0);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const collision::BvhNode& node = nodes[i];
    if (node.isLeaf) continue;
    if (node.first <= i || node.first > nodes.size() || node.count > nodes.size() - node.first) {
      throw fw::Error("tree node " + std::to_string(i) + ": children " + std::to_string(node.first) + " .. +" +
                      std::to_string(node.count) + " are not after it inside the array of " +
                      std::to_string(nodes.size()) + " nodes");
    }
    for (std::uint32_t c = node.first; c < node.first + node.count; ++c) depth[c] = depth[i] + 1;
  }
  return depth;
}

void appendTree(std::vector<LineVertex>& out, std::span<const collision::BvhNode> nodes, const Palette& palette,
                const DepthRange& depths, std::span<const std::uint32_t> visited) {
  const std::vector<int> depth = nodeDepths(nodes);
  std::vector<char> isVisited(nodes.size(), 0);
  for (const std::uint32_t v : visited) {
    if (v >= nodes.size()) {
      throw fw::Error("visited node " + std::to_string(v) + " is not in the tree of " + std::to_string(nodes.size()) +
                      " nodes");
    }
    isVisited[v] = 1;
  }
  int deepest = depths.min;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (depth[i] <= depths.max) deepest = std::max(deepest, depth[i]);
  }
  const double span = deepest > depths.min ? deepest - depths.min : 1.0;
  LineStyle style;
  style.tag = kTreeTag;
  appendThrough(out, [&](LineSink& sink) {
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const collision::Aabb& b = nodes[i].bounds;
      if (depth[i] < depths.min || depth[i] > depths.max || b.isEmpty()) continue;
      style.rgba8 = isVisited[i] ? palette.visited : rampColour(palette.depthRamp, (depth[i] - depths.min) / span);
      appendBox(sink, collision::asBox(collision::WorldAabb{glm::dvec3(b.min), glm::dvec3(b.max)}), style);
    }
  });
}

}  // namespace fw::debug
