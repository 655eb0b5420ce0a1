// tests/bvh: the invariants a planted bug breaks first. The pair cache with leaves moved just past
// (and just inside) their grown bounds, against selfPairs() and the brute force with the exact
// filter; and every node's bounds holding its children's and its leaves' bounds, checked by a walk
// of the node array here (not by the tree's own code), after every way a tree is made or moved.
#include "fw/base/error.hpp"
#include "fw/cases/cases.hpp"
#include "fw/cases/random_scene.hpp"
#include "fw/collision/broad_phase.hpp"
#include "oracle/embree/brute_force.hpp"
#include "same_tree.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace {

using namespace fw::collision;
using oracle::embree::bruteForcePairs;

// ---------------------------------------------------------------- pair cache at its margin

constexpr float kRelative = 0.1f;  // the cache's margins: a unit cube grows by 0.1 * 1 + 0.02
constexpr float kAbsolute = 0.02f;
constexpr float kMargin = kRelative * 1.0f + kAbsolute;
constexpr float kEps = 0.01f;  // "just": 1% of the margin, far above the float rounding here

/// A unit cube (an aabb collider) centred at `at`.
Collider cube(const glm::vec3& at) {
  return Collider::aabb({-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}, glm::translate(glm::mat4(1.0f), at));
}

/// Two unit cubes `gap` apart along axis `axis` (the second on the side `sign`), the pair number
/// `k` placed well away from every other pair; returns the second cube's direction.
glm::vec3 addCubePair(std::vector<Collider>& objects, int k, int axis, float sign, float gap) {
  const glm::vec3 at(10.0f * static_cast<float>(k), 40.0f, 0.0f);
  glm::vec3 e(0.0f);
  e[axis] = sign;
  objects.push_back(cube(at));
  objects.push_back(cube(at + (1.0f + gap) * e));
  return e;
}

/// Moves object `i` by `by`.
void shift(std::vector<Collider>& objects, std::size_t i, const glm::vec3& by) {
  objects[i].world = glm::translate(glm::mat4(1.0f), by) * objects[i].world;
}

/// Pairs of cubes along every axis and both directions, each cube to move by `move` (in margins)
/// towards its partner: from `gap` (in margins) apart they end `gap - 2 move` apart.
struct MarginScene {
  std::vector<Collider> objects;
  std::vector<std::size_t> first;  // index of each pair's first cube
  std::vector<glm::vec3> dir;      // from its first cube to its second

  void addPairs(float gap) {
    for (int axis = 0; axis < 3; ++axis) {
      for (const float sign : {1.0f, -1.0f}) {
        first.push_back(objects.size());
        dir.push_back(addCubePair(objects, static_cast<int>(first.size()), axis, sign, gap * kMargin));
      }
    }
  }
  /// Moves both cubes of pairs [from, to) towards each other by `move` margins each.
  void close(std::size_t from, std::size_t to, float move) {
    for (std::size_t p = from; p < to; ++p) {
      shift(objects, first[p], move * kMargin * dir[p]);
      shift(objects, first[p] + 1, -move * kMargin * dir[p]);
    }
  }
  /// Static cubes far from the pairs, so that a few escaped leaves are regrown one by one.
  void addFillers(int count) {
    for (int i = 0; i < count; ++i)
      objects.push_back(cube({3.0f * static_cast<float>(i % 20), -40.0f, 3.0f * static_cast<float>(i / 20)}));
  }
};

/// The cached answer equals selfPairs() and the brute force with the exact filter, and holds
/// `wantPairs` pairs (the test's own count of the pairs that now overlap).
void expectCacheExact(BroadPhase& tree, PairCache& cache, const std::vector<Collider>& objects, std::size_t wantPairs,
                      const std::string& what) {
  tree.refit(objects);
  const auto cached = tree.selfPairs(cache);
  EXPECT_EQ(cached, tree.selfPairs()) << what;
  EXPECT_EQ(cached, bruteForcePairs(objects, true)) << what;
  EXPECT_EQ(cached.size(), wantPairs) << what;
}

TEST(BvhPairCacheMargin, LeavesJustInsideKeepTheCacheAndJustPastAreRegrown) {
  MarginScene s;
  s.addPairs(2.0f * (1.0f - 2.0f * kEps));  // pairs 0..5: grown bounds overlap, cubes apart
  s.addPairs(2.0f * (1.0f + 0.5f * kEps));  // pairs 6..11: grown bounds apart by kEps margins
  s.addFillers(400);                        // 24 moving leaves of 424: fewer than an eighth
  auto tree = BroadPhase::build(s.objects);
  PairCache cache(kRelative, kAbsolute);
  ASSERT_TRUE(tree.selfPairs(cache).empty());
  ASSERT_EQ(tree.selfPairs().size(), 0u);
  // Just inside: each cube of pairs 0..5 moves (1 - eps) margins; they now overlap by 2 eps
  // margins, and no leaf left its grown bounds (no refill, no regrowth).
  s.close(0, 6, 1.0f - kEps);
  expectCacheExact(tree, cache, s.objects, 6, "just inside");
  EXPECT_EQ(cache.fills(), 1u);
  EXPECT_EQ(cache.regrown(), 0u);
  // Just past: each cube of pairs 6..11 moves (1 + eps) margins, eps beyond its grown bounds,
  // into a partner whose grown bounds it did not touch: only a regrown leaf finds that pair.
  s.close(6, 12, 1.0f + kEps);
  expectCacheExact(tree, cache, s.objects, 12, "just past");
  EXPECT_EQ(cache.fills(), 1u);
  EXPECT_EQ(cache.regrown(), 12u);
}

TEST(BvhPairCacheMargin, EveryLeafJustPastRefillsTheCache) {
  MarginScene s;
  s.addPairs(2.0f * (1.0f + 0.5f * kEps));  // grown bounds apart: nothing cached
  s.addPairs(2.0f * (1.0f + 0.5f * kEps));
  auto tree = BroadPhase::build(s.objects);
  PairCache cache(kRelative, kAbsolute);
  ASSERT_TRUE(tree.selfPairs(cache).empty());
  ASSERT_EQ(cache.size(), 0u);
  s.close(0, 12, 1.0f + kEps);  // every leaf escapes: more than an eighth, the cache is filled again
  expectCacheExact(tree, cache, s.objects, 12, "all just past");
  EXPECT_EQ(cache.fills(), 2u);
}

// ---------------------------------------------------------------- node bounds hold what is below

bool contains(const Aabb& outer, const Aabb& inner) {
  return outer.min.x <= inner.min.x && outer.min.y <= inner.min.y && outer.min.z <= inner.min.z &&
         outer.max.x >= inner.max.x && outer.max.y >= inner.max.y && outer.max.z >= inner.max.z;
}

/// Walks the node array from the root (explicit stack) and checks that every node's bounds hold
/// each child's bounds, that a leaf node's hold each of its leaves' bounds, that each leaf's bounds
/// hold its shape's world bounds (worldBounds of its collider at leafWorld), and that every non-empty
/// leaf is reached once; the tree has at least `minInner` inner nodes.
void expectBoundsNested(const BroadPhase& tree, const std::string& what, std::size_t minInner) {
  const auto nodes = tree.nodes();
  const auto order = tree.leafOrder();
  std::vector<int> reached(tree.leafCount(), 0);
  std::size_t inner = 0;
  std::vector<std::uint32_t> stack;
  if (!nodes.empty()) stack.push_back(0);
  while (!stack.empty()) {
    const std::uint32_t k = stack.back();
    stack.pop_back();
    const BvhNode& node = nodes[k];
    for (std::uint32_t i = 0; i < node.count; ++i) {
      const std::uint32_t c = node.first + i;
      if (!node.isLeaf) {
        ASSERT_GT(c, k) << what << ": a child comes after its parent";
        ASSERT_TRUE(contains(node.bounds, nodes[c].bounds)) << what << ": node " << k << ", child " << c;
        stack.push_back(c);
        continue;
      }
      const std::uint32_t id = order[c];
      ++reached[id];
      const Aabb& leaf = tree.leafBounds(id);
      ASSERT_TRUE(contains(node.bounds, leaf)) << what << ": leaf node " << k << ", leaf " << id;
      ASSERT_TRUE(contains(leaf, worldBounds(tree.leafCollider(id), tree.leafWorld(id)))) << what << ": leaf " << id;
    }
    inner += node.isLeaf ? 0 : 1;
  }
  for (std::uint32_t id = 0; id < tree.leafCount(); ++id) {
    const bool empty = worldBounds(tree.leafCollider(id), tree.leafWorld(id)).isEmpty();
    ASSERT_EQ(reached[id], empty ? 0 : 1) << what << ": leaf " << id;
  }
  EXPECT_GE(inner, minInner) << what << ": a real hierarchy";
}

/// Every object moved by up to `by` and turned a little, from `seed`.
void scatter(std::vector<Collider>& objects, float by, std::uint64_t seed) {
  fw::cases::RandomSource rng(seed);
  const auto u = [&] { return static_cast<float>(rng.uniform(-by, by)); };
  for (auto& c : objects)
    c.world = glm::translate(glm::mat4(1.0f), glm::vec3(u(), u(), u())) * c.world *
              glm::rotate(glm::mat4(1.0f), u(), glm::vec3(1, 0, 0));
}

TEST(BvhBoundsNested, AfterBuildRebuildAndRefit) {
  auto objects = fw::cases::randomScene(6000, 301);
  const std::size_t kInner = 6000 / 8;
  expectBoundsNested(BroadPhase::build(objects), "build", kInner);
  expectBoundsNested(BroadPhase::build(objects, {.threads = 0}), "parallel build", kInner);
  expectBoundsNested(BroadPhase::build(objects, {.binCount = 4, .maxLeafSize = 1}), "build, 4 bins, leaves of 1",
                     kInner);
  auto tree = BroadPhase::build(fw::cases::randomScene(500, 302));
  tree.rebuild(objects);
  expectBoundsNested(tree, "rebuild(objects)", kInner);
  // Motion far beyond the boxes' sizes: the old node bounds hold nothing of the new positions.
  scatter(objects, 4.0f, 303);
  tree.refit(objects);
  expectBoundsNested(tree, "refit(objects)", kInner);
  for (std::uint32_t i = 0; i < objects.size(); i += 2) {
    objects[i].world = glm::translate(glm::mat4(1.0f), glm::vec3(5.0f, -3.0f, 2.0f)) * objects[i].world;
    tree.setWorld(i, objects[i].world);
  }
  tree.refit();
  expectBoundsNested(tree, "setWorld + refit()", kInner);
  tree.rebuild();
  expectBoundsNested(tree, "setWorld + rebuild()", kInner);
  auto moved = objects;
  tree.rebuild(std::move(moved));
  expectBoundsNested(tree, "rebuild(vector&&)", kInner);
}

TEST(BvhBoundsNested, MortonBuildRebuildAndRefit) {
  auto objects = fw::cases::randomScene(6000, 307);
  const BuildOptions morton{.method = BuildMethod::Morton};
  expectBoundsNested(BroadPhase::build(objects, morton), "Morton build", 6000 / 8);
  expectBoundsNested(BroadPhase::build(objects, {.maxLeafSize = 1, .method = BuildMethod::Morton}),
                     "Morton, leaves of 1", 6000 / 2);
  expectBoundsNested(BroadPhase::build(objects, {.threads = 7, .method = BuildMethod::Morton}), "Morton, 7 threads",
                     6000 / 8);
  auto tree = BroadPhase::build(fw::cases::randomScene(300, 308), morton);
  tree.rebuild(objects, morton);
  expectBoundsNested(tree, "Morton rebuild(objects)", 6000 / 8);
  scatter(objects, 4.0f, 309);
  tree.refit(objects);
  expectBoundsNested(tree, "Morton refit(objects)", 6000 / 8);
  // Coincident centroids (one Morton code for all): median splits, still nested.
  std::vector<Collider> same(500, Collider::sphere({1.0f, 2.0f, 3.0f}, 0.5f));
  expectBoundsNested(BroadPhase::build(same, morton), "Morton, one code", 500 / 8);
}

TEST(BvhMorton, PairsAndQueriesAsBruteForceAndRebuildAsFreshBuild) {
  auto objects = fw::cases::randomScene(5000, 310);
  const BuildOptions morton{.method = BuildMethod::Morton};
  auto tree = BroadPhase::build(objects, morton);
  const auto pairs = tree.selfPairs();
  EXPECT_EQ(pairs, bruteForcePairs(objects, true));
  EXPECT_GT(pairs.size(), objects.size() / 2);
  EXPECT_EQ(tree.candidatePairs(), BroadPhase::build(objects).candidatePairs());  // the SAH tree's
  for (const Collider& probe : fw::cases::randomScene(50, 311)) {
    std::vector<std::uint32_t> want;
    for (std::uint32_t i = 0; i < objects.size(); ++i)
      if (collidesWith(objects[i], probe)) want.push_back(i);
    EXPECT_EQ(tree.query(probe), want);
  }
  // In place, after motion: the fresh Morton tree node for node.
  scatter(objects, 2.0f, 312);
  tree.rebuild(objects, morton);
  bvh_test::expectSameTree(tree, BroadPhase::build(objects, morton));
  EXPECT_EQ(tree.selfPairs(), bruteForcePairs(objects, true));
  EXPECT_TRUE(BroadPhase::build(std::vector<Collider>{}, morton).selfPairs().empty());
  EXPECT_EQ(BroadPhase::build(std::vector<Collider>(1, objects[0]), morton).leafOrder().size(),
            worldBounds(objects[0]).isEmpty() ? 0u : 1u);
}

TEST(BvhParallelPlacement, BadObjectNamedAsSeriallyAndTheSameTree) {
  // Placement runs in chunks on several threads: the error names the smallest bad index, as the
  // serial pass does, and a good scene gives the serial tree.
  auto objects = fw::cases::randomScene(20000, 305);
  objects[15000].params[0] = NAN;
  objects[9000].params[1] = NAN;
  for (const int threads : {1, 0, 3}) {
    try {
      (void)BroadPhase::build(objects, {.threads = threads});
      FAIL() << "a NaN parameter was accepted";
    } catch (const fw::Error& e) {
      EXPECT_NE(std::string(e.what()).find("object 9000:"), std::string::npos) << threads << ": " << e.what();
    }
  }
  objects = fw::cases::randomScene(20000, 306);
  const auto serial = BroadPhase::build(objects);
  auto parallel = BroadPhase::build(objects, {.threads = 0});
  ASSERT_EQ(parallel.nodes().size(), serial.nodes().size());
  for (std::uint32_t id = 0; id < objects.size(); ++id) {
    ASSERT_EQ(parallel.leafBounds(id).min, serial.leafBounds(id).min) << id;
    ASSERT_EQ(parallel.leafBounds(id).max, serial.leafBounds(id).max) << id;
  }
  expectBoundsNested(parallel, "parallel placement", 20000 / 8);
}

TEST(BvhBoundsNested, ManualHierarchyAfterRefit) {
  // Three levels of bvh colliders with their own matrices, so the composed matrices matter.
  auto leaves = fw::cases::randomScene(600, 304);
  std::vector<Collider> groups;
  for (std::size_t g = 0; g < 20; ++g) {
    std::vector<Collider> part(leaves.begin() + static_cast<std::ptrdiff_t>(30 * g),
                               leaves.begin() + static_cast<std::ptrdiff_t>(30 * (g + 1)));
    groups.push_back(Collider::bvh(std::move(part), glm::translate(glm::mat4(1.0f), glm::vec3(0.1f * g, 0, 0))));
  }
  Collider root = Collider::bvh(std::move(groups));
  const std::size_t kInner = 21;  // the root and its 20 groups
  auto tree = BroadPhase::fromHierarchy(root);
  expectBoundsNested(tree, "fromHierarchy", kInner);
  for (std::size_t g = 0; g < root.children.size(); g += 3)
    root.children[g].world = glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0, 1, 0)) *
                             glm::translate(glm::mat4(1.0f), glm::vec3(6.0f, 0, 0)) * root.children[g].world;
  tree.refit(root);
  expectBoundsNested(tree, "refit(root)", kInner);
}

}  // namespace
