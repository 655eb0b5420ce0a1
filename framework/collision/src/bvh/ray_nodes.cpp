// The ray walk's wide nodes: the collapse of the binary tree and the refresh of their bounds.
#include "ray_nodes.hpp"

#include <algorithm>
#include <array>
#include <limits>
#include <utility>

namespace fw::collision::detail {
namespace {

/// Half the surface area of a box (what the collapse compares).
float halfArea(const Aabb& b) {
  const glm::vec3 e = b.max - b.min;
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

/// A lane's source: a node of the binary array, or (with kSlot) one leaf slot.
constexpr std::uint32_t kSlot = 0x80000000u;

/// What the wide node of `n` holds: the slots of a leaf node (of 2 to 4 leaves), or the children of
/// an inner node, an inner child replaced by its own children while they fit (largest surface
/// area first), then a leaf child by its slots while they fit.
std::array<std::uint32_t, 4> collapsedChildren(std::span<const BvhNode> nodes, std::uint32_t n, std::uint32_t& count) {
  std::array<std::uint32_t, 4> kids{};
  count = nodes[n].count;
  for (std::uint32_t i = 0; i < count; ++i) kids[i] = (nodes[n].isLeaf ? kSlot : 0u) | (nodes[n].first + i);
  if (nodes[n].isLeaf) return kids;
  for (bool inner : {true, false}) {
    for (;;) {
      std::uint32_t pick = count;
      float area = -1.0f;
      for (std::uint32_t i = 0; i < count; ++i) {
        if ((kids[i] & kSlot) != 0) continue;
        const BvhNode& c = nodes[kids[i]];
        // A node of no children (an empty manual node) has nothing to put in its lane's place.
        if (c.isLeaf == inner || c.count == 0 || count - 1 + c.count > 4) continue;
        const float a = halfArea(c.bounds);
        if (a > area) {
          area = a;
          pick = i;
        }
      }
      if (pick == count) break;
      const BvhNode c = nodes[kids[pick]];
      const std::uint32_t tag = c.isLeaf ? kSlot : 0u;
      kids[pick] = tag | c.first;
      for (std::uint32_t j = 1; j < c.count; ++j) kids[count++] = tag | (c.first + j);
    }
  }
  return kids;
}

}  // namespace

void collapseRayNodes(std::span<const BvhNode> nodes, std::vector<RayNode>& wide, std::vector<RaySources>& sources) {
  wide.clear();
  sources.clear();
  if (nodes.empty() || nodes[0].isLeaf || nodes.size() >= kSlot) return;
  for (const BvhNode& n : nodes) {
    if ((!n.isLeaf && n.count > 4) || (n.isLeaf && n.first + n.count >= RayNode::kLeafChild)) return;
  }
  // (binary node, wide node): an inner node, or a leaf node of 2 to 4 leaves (a lane per leaf).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> stack{{0u, 0u}};
  wide.emplace_back();
  sources.emplace_back();
  while (!stack.empty()) {
    const auto [n, w] = stack.back();
    stack.pop_back();
    std::uint32_t count = 0;
    const std::array<std::uint32_t, 4> kids = collapsedChildren(nodes, n, count);
    for (std::uint32_t j = 0; j < 4; ++j) {
      sources[w][j] = j < count ? kids[j] : RayNode::kNoChild;
      wide[w].next[j] = RayNode::kNoChild;
      wide[w].count[j] = 0;
      if (j >= count) continue;
      if ((kids[j] & kSlot) != 0) {  // one leaf
        wide[w].next[j] = RayNode::kLeafChild | (kids[j] & ~kSlot);
        wide[w].count[j] = 1;
        continue;
      }
      const BvhNode& kid = nodes[kids[j]];
      if (kid.isLeaf && (kid.count == 1 || kid.count > 4)) {  // tested leaf by leaf in the walk
        wide[w].next[j] = RayNode::kLeafChild | kid.first;
        wide[w].count[j] = kid.count;
        continue;
      }
      wide[w].next[j] = static_cast<std::uint32_t>(wide.size());
      stack.emplace_back(kids[j], static_cast<std::uint32_t>(wide.size()));
      wide.emplace_back();
      sources.emplace_back();
    }
  }
}

void fillRayNodes(std::span<const BvhNode> nodes, std::span<const Aabb> slotBounds, std::span<RayNode> wide,
                  std::span<const RaySources> sources) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  for (std::size_t k = 0; k < wide.size(); ++k) {
    RayNode& w = wide[k];
    for (int j = 0; j < 4; ++j) {
      const std::uint32_t src = sources[k][j];
      const Aabb* b = &nodes[0].bounds;
      if (src != RayNode::kNoChild) b = (src & kSlot) != 0 ? &slotBounds[src & ~kSlot] : &nodes[src].bounds;
      const bool none = src == RayNode::kNoChild || b->isEmpty();
      for (int a = 0; a < 3; ++a) {
        w.lo[a][j] = none ? kInf : b->min[a];
        w.hi[a][j] = none ? kInf : b->max[a];
      }
    }
  }
}

}  // namespace fw::collision::detail
