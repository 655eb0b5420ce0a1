// tests/bvh: the parallel frame (BuildOptions::threads, BroadPhase::setThreads). The Morton tree is
// the same node for node on any thread count, and every pair list (candidates, selfPairs with and
// without the pair cache, tree against tree) at 1, 2 and 7 threads is the brute force's.
#include "fw/base/error.hpp"
#include "fw/cases/cases.hpp"
#include "fw/cases/random_scene.hpp"
#include "fw/collision/broad_phase.hpp"
#include "oracle/embree/brute_force.hpp"
#include "same_tree.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <vector>

namespace {

using namespace fw::collision;
using oracle::embree::bruteForcePairs;

// Large enough that the pair walk of a tree of leaves of 1 splits into tasks (more than 2^14 nodes)
// and the Morton build into several subtrees of at most 4096 leaves.
constexpr std::size_t kObjects = 12000;

/// Every pair i < j whose world bounds overlap: the candidate pairs, by brute force.
std::vector<LeafPair> bruteForceCandidates(const std::vector<Collider>& objects) {
  std::vector<Aabb> bounds;
  for (const Collider& c : objects) bounds.push_back(worldBounds(c));
  std::vector<LeafPair> out;
  for (std::uint32_t i = 0; i < objects.size(); ++i)
    for (std::uint32_t j = i + 1; j < objects.size(); ++j)
      if (bounds[i].overlaps(bounds[j])) out.push_back({i, j});
  return out;
}

/// Every colliding pair (i of a, j of b), by brute force over the pairs whose world bounds overlap.
std::vector<LeafPair> bruteForceCross(const std::vector<Collider>& a, const std::vector<Collider>& b) {
  std::vector<Aabb> boundsB;
  for (const Collider& c : b) boundsB.push_back(worldBounds(c));
  std::vector<LeafPair> out;
  for (std::uint32_t i = 0; i < a.size(); ++i) {
    const Aabb boundsA = worldBounds(a[i]);
    for (std::uint32_t j = 0; j < b.size(); ++j)
      if (boundsA.overlaps(boundsB[j]) && collidesWith(a[i], b[j])) out.push_back({i, j});
  }
  return out;
}

/// Every object moved by up to `by`, from `seed`.
void shift(std::vector<Collider>& objects, float by, std::uint64_t seed) {
  fw::cases::RandomSource rng(seed);
  const auto u = [&] { return static_cast<float>(rng.uniform(-by, by)); };
  for (auto& c : objects) c.world = glm::translate(glm::mat4(1.0f), glm::vec3(u(), u(), u())) * c.world;
}

TEST(BvhParallelFrame, MortonTreeIsTheSameOnAnyThreadCount) {
  const auto objects = fw::cases::randomScene(kObjects, 401);
  // Coincident centroids: one Morton code for all, so every split is a median, tasks included.
  const std::vector<Collider> same(10000, Collider::sphere({1.0f, 2.0f, 3.0f}, 0.5f));
  for (const auto* scene : {&objects, &same}) {
    for (const int leaf : {4, 1}) {
      const BuildOptions serial{.maxLeafSize = leaf, .threads = 1, .method = BuildMethod::Morton};
      const auto want = BroadPhase::build(*scene, serial);
      ASSERT_GT(want.nodes().size(), 4096u);
      auto inPlace = BroadPhase::build(fw::cases::randomScene(300, 402), serial);
      for (const int threads : {2, 7, 0}) {
        SCOPED_TRACE(testing::Message() << "leaves of " << leaf << ", " << threads << " threads");
        BuildOptions options = serial;
        options.threads = threads;
        bvh_test::expectSameTree(BroadPhase::build(*scene, options), want);
        inPlace.rebuild(*scene, options);
        bvh_test::expectSameTree(inPlace, want);
      }
    }
  }
}

TEST(BvhParallelFrame, PairListsAreBruteForcesAtOneTwoAndSevenThreads) {
  auto objects = fw::cases::randomScene(kObjects, 403);
  const auto others = fw::cases::randomScene(3000, 404);
  const auto candidates = bruteForceCandidates(objects);
  const auto pairs = bruteForcePairs(objects, true);
  const auto cross = bruteForceCross(objects, others);
  ASSERT_GT(pairs.size(), 4096u);  // the sorted lists take the radix sort
  ASSERT_GT(cross.size(), 100u);
  auto moved = objects;
  shift(moved, 0.02f, 405);  // small motion: the pair cache keeps most pairs
  const auto movedPairs = bruteForcePairs(moved, true);
  for (const BuildMethod method : {BuildMethod::Sah, BuildMethod::Morton}) {
    for (const int threads : {1, 2, 7}) {
      SCOPED_TRACE(testing::Message() << (method == BuildMethod::Sah ? "SAH, " : "Morton, ") << threads << " threads");
      auto tree = BroadPhase::build(objects, {.maxLeafSize = 1, .threads = threads, .method = method});
      ASSERT_GT(tree.nodes().size(), std::size_t{1} << 14);  // the walk runs as tasks
      EXPECT_EQ(tree.threads(), threads);
      EXPECT_EQ(tree.candidatePairs(), candidates);
      EXPECT_EQ(tree.selfPairs(), pairs);
      const auto other = BroadPhase::build(others, {.threads = threads});
      EXPECT_EQ(tree.pairs(other), cross);
      PairCache cache;
      EXPECT_EQ(tree.selfPairs(cache), pairs);
      tree.refit(moved);
      EXPECT_EQ(tree.selfPairs(cache), movedPairs);
      EXPECT_EQ(cache.fills(), 1u);
      EXPECT_EQ(tree.selfPairs(), movedPairs);
    }
  }
}

TEST(BvhParallelFrame, SetThreadsRefusesNegativeCountsAndKeepsTheAnswers) {
  const auto objects = fw::cases::randomScene(kObjects, 406);
  auto tree = BroadPhase::build(objects, {.maxLeafSize = 1});
  EXPECT_EQ(tree.threads(), 1);
  const auto serial = tree.selfPairs();
  EXPECT_THROW(tree.setThreads(-1), fw::Error);
  EXPECT_EQ(tree.threads(), 1);
  tree.setThreads(7);
  EXPECT_EQ(tree.threads(), 7);
  EXPECT_EQ(tree.selfPairs(), serial);
  EXPECT_EQ(tree.selfPairs(), bruteForcePairs(objects, true));
  tree.rebuild(BuildOptions{.threads = 2});  // every build takes its options' count
  EXPECT_EQ(tree.threads(), 2);
}

}  // namespace
