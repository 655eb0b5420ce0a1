// Tree boxes: every node box is its node's bounds, coloured along the ramp by a depth found by
// brute force (each node's parent searched among all nodes), within the depth range, the visited
// nodes highlighted; the ramp itself against hand-computed colours.
#include "line_checks.hpp"

#include "fw/base/error.hpp"
#include "fw/cases/random_scene.hpp"
#include "fw/collision/broad_phase.hpp"
#include "fw/debug/tree_lines.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <ranges>
#include <set>
#include <vector>

namespace {

using namespace fw::collision;
using fw::debug::DepthRange;
using fw::debug::packRgba8;
using fw::debug::Palette;

/// Depths by brute force: a node's parent is the inner node whose children hold it.
std::vector<int> bruteDepths(std::span<const BvhNode> nodes) {
  std::vector<int> parent(nodes.size(), -1);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (nodes[i].isLeaf) continue;
    for (std::uint32_t c = nodes[i].first; c < nodes[i].first + nodes[i].count; ++c) parent[c] = static_cast<int>(i);
  }
  std::vector<int> depth(nodes.size(), 0);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    for (int p = parent[i]; p >= 0; p = parent[p]) ++depth[i];
  }
  return depth;
}

/// The tree of a random scene of mixed shapes.
BroadPhase sceneTree() { return BroadPhase::build(fw::cases::randomScene(300, 21)); }

TEST(TreeLines, BoxesAreNodeBoundsColouredAlongTheRampByDepth) {
  const BroadPhase tree = sceneTree();
  const auto nodes = tree.nodes();
  const std::vector<int> depth = bruteDepths(nodes);
  const int deepest = *std::max_element(depth.begin(), depth.end());
  ASSERT_GE(deepest, 3);
  const Palette palette;
  std::vector<fw::debug::LineVertex> lines;
  fw::debug::appendTree(lines, nodes, palette, DepthRange{});
  ASSERT_EQ(lines.size(), 24 * nodes.size());
  std::map<int, std::uint32_t> colourOfDepth;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::span<const fw::debug::LineVertex> box(lines.data() + 24 * i, 24);
    debug_test::expectBoxEdges(box, debug_test::boxCorners(nodes[i].bounds.min, nodes[i].bounds.max));
    for (const auto& v : box) EXPECT_EQ(v.tag, fw::debug::kTreeTag);
    const auto [it, fresh] = colourOfDepth.emplace(depth[i], box[0].rgba8);
    EXPECT_EQ(it->second, box[0].rgba8) << "two colours at depth " << depth[i];
  }
  EXPECT_EQ(colourOfDepth.at(0), palette.depthRamp.front());
  EXPECT_EQ(colourOfDepth.at(deepest), palette.depthRamp.back());
  EXPECT_EQ(colourOfDepth.size(),
            std::set<std::uint32_t>(std::views::values(colourOfDepth).begin(), std::views::values(colourOfDepth).end())
                .size())
      << "two depths share a colour";
}

TEST(TreeLines, OnlyTheDepthRangeIsDrawnAndTheRampSpansIt) {
  const BroadPhase tree = sceneTree();
  const auto nodes = tree.nodes();
  const std::vector<int> depth = bruteDepths(nodes);
  const Palette palette;
  std::vector<fw::debug::LineVertex> lines;
  fw::debug::appendTree(lines, nodes, palette, DepthRange{2, 4});
  std::size_t expected = 0;
  for (const int d : depth) expected += (d >= 2 && d <= 4) ? 1 : 0;
  ASSERT_EQ(lines.size(), 24 * expected);
  std::size_t k = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (depth[i] < 2 || depth[i] > 4) continue;
    const std::span<const fw::debug::LineVertex> box(lines.data() + 24 * k++, 24);
    debug_test::expectBoxEdges(box, debug_test::boxCorners(nodes[i].bounds.min, nodes[i].bounds.max));
    if (depth[i] == 2) {
      EXPECT_EQ(box[0].rgba8, palette.depthRamp.front());
    }
    if (depth[i] == 4) {
      EXPECT_EQ(box[0].rgba8, palette.depthRamp.back());
    }
  }
}

TEST(TreeLines, VisitedNodesAreHighlightedAndNoOthers) {
  const BroadPhase tree = sceneTree();
  const auto nodes = tree.nodes();
  // The nodes a box query walks: the root, then the children of every visited inner node it overlaps.
  const Aabb query{glm::vec3(-1.0f), glm::vec3(1.0f)};
  std::vector<std::uint32_t> visited, stack{0};
  while (!stack.empty()) {
    const std::uint32_t i = stack.back();
    stack.pop_back();
    visited.push_back(i);
    if (nodes[i].isLeaf || !nodes[i].bounds.overlaps(query)) continue;
    for (std::uint32_t c = nodes[i].first; c < nodes[i].first + nodes[i].count; ++c) stack.push_back(c);
  }
  ASSERT_GT(visited.size(), 1u);
  ASSERT_LT(visited.size(), nodes.size());
  Palette palette;
  palette.visited = packRgba8(1, 2, 3);
  std::vector<fw::debug::LineVertex> lines;
  fw::debug::appendTree(lines, nodes, palette, DepthRange{}, visited);
  const std::set<std::uint32_t> seen(visited.begin(), visited.end());
  for (std::uint32_t i = 0; i < nodes.size(); ++i) {
    EXPECT_EQ(lines[24 * i].rgba8 == palette.visited, seen.count(i) == 1) << "node " << i;
  }
}

TEST(TreeLines, MalformedArraysAndVisitedIndicesThrow) {
  std::vector<BvhNode> nodes(3);
  nodes[0] = {Aabb{}, 0, 2, false};  // a child that is itself
  EXPECT_THROW((void)fw::debug::nodeDepths(nodes), fw::Error);
  nodes[0] = {Aabb{}, 1, 5, false};  // children past the end
  EXPECT_THROW((void)fw::debug::nodeDepths(nodes), fw::Error);
  nodes[0] = {Aabb{}, 1, 2, false};
  EXPECT_EQ(fw::debug::nodeDepths(nodes), (std::vector<int>{0, 1, 1}));
  std::vector<fw::debug::LineVertex> lines;
  const std::vector<std::uint32_t> bad{3};
  EXPECT_THROW(fw::debug::appendTree(lines, nodes, Palette{}, DepthRange{}, bad), fw::Error);
}

TEST(TreeLines, ABvhCollidersHierarchyIsDrawnNodeForNode) {
  const Collider root = Collider::bvh({Collider::obb({0, 0, 0}, {1, 1, 1}),
                                       Collider::bvh({Collider::sphere({3, 0, 0}, 0.5f), Collider::point({0, 4, 0})})},
                                      glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3)));
  const BroadPhase tree = BroadPhase::fromHierarchy(root);
  std::vector<fw::debug::LineVertex> lines;
  fw::debug::appendTree(lines, tree.nodes(), Palette{}, DepthRange{});
  ASSERT_EQ(lines.size(), 24 * tree.nodes().size());
  for (std::size_t i = 0; i < tree.nodes().size(); ++i) {
    const Aabb& b = tree.nodes()[i].bounds;
    debug_test::expectBoxEdges(std::span(lines).subspan(24 * i, 24), debug_test::boxCorners(b.min, b.max));
  }
}

TEST(Ramp, ColoursAtTheStopsAndBetweenThem) {
  const std::vector<std::uint32_t> two{packRgba8(0, 0, 0, 255), packRgba8(255, 255, 255, 255)};
  EXPECT_EQ(fw::debug::rampColour(two, 0.0), two[0]);
  EXPECT_EQ(fw::debug::rampColour(two, 1.0), two[1]);
  EXPECT_EQ(fw::debug::rampColour(two, -3.0), two[0]);
  EXPECT_EQ(fw::debug::rampColour(two, 7.0), two[1]);
  EXPECT_EQ(fw::debug::rampColour(two, 0.5), packRgba8(128, 128, 128, 255));  // 127.5 rounds up
  const std::vector<std::uint32_t> three{packRgba8(0, 0, 0), packRgba8(10, 20, 30), packRgba8(20, 40, 60)};
  EXPECT_EQ(fw::debug::rampColour(three, 0.5), three[1]);
  EXPECT_EQ(fw::debug::rampColour(three, 0.75), packRgba8(15, 30, 45));
  EXPECT_EQ(fw::debug::rampColour({}, 0.3), packRgba8(255, 255, 255));
}

}  // namespace
