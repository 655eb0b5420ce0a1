// tests/bvh: the float ray walk's edge cases (zero direction components, rays lying in face planes,
// scenes and rays out of the float test's range) against the brute force, and the batched entry
// closestHits against closestHit bit for bit (packets of coherent rays and single rays alike, on
// every SIMD target of the packet walk).
#include "fw/base/error.hpp"
#include "fw/cases/cases.hpp"
#include "fw/cases/random_scene.hpp"
#include "fw/collision/broad_phase.hpp"
#include "fw/collision/ray.hpp"
#include "oracle/embree/brute_force.hpp"

#include <gtest/gtest.h>
#include <hwy/highway.h>
#include <hwy/targets.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace fw::collision;
using oracle::embree::bruteForceHit;

/// closestHit, anyHit and closestHits of every ray equal the brute force's answer; returns the hits.
std::size_t expectRaysAsBruteForce(const BroadPhase& tree, const std::vector<Collider>& objects,
                                   const std::vector<Ray>& rays, const std::string& what) {
  std::vector<std::optional<RayHit>> batch(rays.size());
  tree.closestHits(rays, batch);
  std::size_t hits = 0;
  for (std::size_t r = 0; r < rays.size(); ++r) {
    const auto want = bruteForceHit(objects, rays[r]);
    const auto got = tree.closestHit(rays[r]);
    EXPECT_EQ(tree.anyHit(rays[r]), want.has_value()) << what << ", ray " << r;
    EXPECT_EQ(got.has_value(), want.has_value()) << what << ", ray " << r;
    EXPECT_EQ(batch[r].has_value(), want.has_value()) << what << ", ray " << r << " (closestHits)";
    if (!want || !got || !batch[r]) continue;
    ++hits;
    EXPECT_TRUE(got->id == want->id && got->t == want->t) << what << ", ray " << r;
    EXPECT_TRUE(batch[r]->id == want->id && batch[r]->t == want->t) << what << ", ray " << r << " (closestHits)";
  }
  return hits;
}

/// Unit cubes (aabb colliders) on an integer grid, every other cell, so faces lie on integer planes.
std::vector<Collider> gridCubes(float scale) {
  std::vector<Collider> out;
  for (int x = 0; x < 8; ++x)
    for (int y = 0; y < 8; ++y)
      for (int z = 0; z < 8; ++z)
        if ((x + y + z) % 2 == 0)
          out.push_back(Collider::aabb(scale * glm::vec3(2 * x, 2 * y, 2 * z),
                                       scale * glm::vec3(2 * x + 1, 2 * y + 1, 2 * z + 1)));
  return out;
}

/// Axis-parallel rays (two direction components exactly 0 or -0) whose origins lie on the cubes'
/// face planes and edges (integer coordinates), and rays with one zero component.
std::vector<Ray> planeRays(float scale) {
  std::vector<Ray> rays;
  for (int a = 0; a < 3; ++a) {
    for (const float sign : {1.0f, -1.0f}) {
      for (int u = -1; u <= 16; ++u) {
        for (int v = -1; v <= 16; v += 3) {
          Ray r;
          r.origin = glm::vec3(scale * static_cast<float>(u));
          r.origin[(a + 2) % 3] = scale * static_cast<float>(v);
          r.origin[a] = sign > 0 ? -scale : 17.0f * scale;
          r.dir = glm::vec3(sign > 0 ? 0.0f : -0.0f);
          r.dir[a] = sign;
          r.tmax = 40.0f * scale;
          rays.push_back(r);
          r.dir[(a + 1) % 3] = 0.25f * sign;  // one zero component left
          rays.push_back(r);
        }
      }
    }
  }
  return rays;
}

TEST(BvhRayEdges, RaysInFacePlanesWithZeroDirectionComponents) {
  for (const float scale : {1.0f, 0.001f, 1000.0f}) {
    const auto objects = gridCubes(scale);
    const auto tree = BroadPhase::build(objects);
    const auto rays = planeRays(scale);
    const std::size_t hits = expectRaysAsBruteForce(tree, objects, rays, "scale " + std::to_string(scale));
    EXPECT_GT(hits, rays.size() / 4);  // not a scene that every ray misses
    EXPECT_LT(hits, rays.size());
  }
}

/// Boxes flat along one axis (min = max there) and points, all on the integer planes planeRays' origins
/// lie in: a ray whose zero direction component lies in such a box's plane enters it.
std::vector<Collider> flatBoxesAndPoints(float scale) {
  std::vector<Collider> out;
  for (int x = 0; x < 8; ++x)
    for (int y = 0; y < 8; ++y)
      for (int z = 0; z < 8; ++z) {
        const glm::vec3 at = scale * glm::vec3(2 * x, 2 * y, 2 * z);
        if ((x + y + z) % 3 == 0) {
          glm::vec3 hi = at + scale;
          hi[(x + y + z) % 2] = at[(x + y + z) % 2];
          out.push_back(Collider::aabb(at, hi));
        } else if ((x + y + z) % 3 == 1) {
          out.push_back(Collider::point(at));
        }
      }
  return out;
}

TEST(BvhRayEdges, RaysInThePlaneOfFlatBoxesAndThroughPoints) {
  for (const float scale : {1.0f, 0.001f, 1000.0f}) {
    const auto objects = flatBoxesAndPoints(scale);
    const auto rays = planeRays(scale);
    for (const bool wide : {true, false}) {  // the wide nodes' walk and the binary nodes' walk
      const auto tree = BroadPhase::build(objects, BuildOptions{.rayNodes = wide});
      const std::string what = "scale " + std::to_string(scale) + (wide ? "" : ", no wide nodes");
      EXPECT_GT(expectRaysAsBruteForce(tree, objects, rays, what), rays.size() / 8);
    }
  }
}

TEST(BvhRayEdges, ManualHierarchiesWithEmptyNodesAnswerAsWorkedOutByHand) {
  // Empty bvh children give nodes of no children next to leaves: the wide nodes must not splice
  // them in. Leaves depth first: the sphere (id 0), the point (id 1).
  const Collider root =
      Collider::bvh({Collider::bvh({}), Collider::sphere({0, 0, 0}, 1.0f),
                     Collider::bvh({Collider::bvh({}), Collider::point({5, 0, 0})}), Collider::bvh({})});
  const auto tree = BroadPhase::fromHierarchy(root);
  ASSERT_EQ(tree.leafCount(), 2u);
  const std::vector<Ray> rays = {
      {{-10, 0, 0}, {1, 0, 0}, 100.0f}, {{5, 0, 10}, {0, 0, -1}, 100.0f}, {{0, 10, 0}, {1, 0, 0}, 100.0f}};
  std::vector<std::optional<RayHit>> batch(rays.size());
  tree.closestHits(rays, batch);
  for (const auto& hits : {std::vector<std::optional<RayHit>>{tree.closestHit(rays[0]), tree.closestHit(rays[1]),
                                                              tree.closestHit(rays[2])},
                           batch}) {
    ASSERT_TRUE(hits[0] && hits[1]);
    EXPECT_TRUE(hits[0]->id == 0 && hits[0]->t == 9.0);
    EXPECT_TRUE(hits[1]->id == 1 && hits[1]->t == 10.0);
    EXPECT_FALSE(hits[2]);
  }
}

TEST(BvhRayEdges, RaysGrazingBoxCornersAndEdges) {
  // Rays aimed at the cubes' corners and edge midpoints from random origins: the direction is
  // rounded to float, so each ray passes within rounding of a box's boundary, where the float test
  // must still never miss a box the exact cast hits.
  const auto objects = gridCubes(0.37f);
  const auto tree = BroadPhase::build(objects);
  fw::cases::RandomSource rng(405);
  std::vector<Ray> rays;
  for (std::size_t i = 0; i < objects.size(); i += 3) {
    const Aabb b = worldBounds(objects[i]);
    for (int k = 0; k < 12; ++k) {
      glm::vec3 at((k & 1) ? b.max.x : b.min.x, (k & 2) ? b.max.y : b.min.y, (k & 4) ? b.max.z : b.min.z);
      const int axis = (k - 8) % 3;  // k >= 8: the midpoint of an edge along this axis
      if (k >= 8) at[axis] = 0.5f * (b.min[axis] + b.max[axis]);
      const glm::vec3 from(static_cast<float>(rng.uniform(-3.0, 9.0)), static_cast<float>(rng.uniform(-3.0, 9.0)),
                           static_cast<float>(rng.uniform(-3.0, 9.0)));
      rays.push_back({from, at - from, 2.0f});
    }
  }
  const std::size_t hits = expectRaysAsBruteForce(tree, objects, rays, "grazing");
  EXPECT_GT(hits, rays.size() / 2);
}

TEST(BvhRayEdges, HugeScenesAndSubnormalDirectionsTakeTheExactTest) {
  // Coordinates near the float range (beyond 2^125) and a subnormal direction component: the float
  // test cannot hold them, and the answers are still the brute force's.
  std::vector<Collider> objects;
  for (int i = 0; i < 40; ++i) objects.push_back(Collider::sphere({static_cast<float>(i) * 4e36f, 0.0f, 0.0f}, 1e36f));
  objects.push_back(Collider::aabb({-1.0f, -1.0f, -1.0f}, {1.0f, 1.0f, 1.0f}));
  const auto tree = BroadPhase::build(objects);
  std::vector<Ray> rays;
  for (int i = 0; i < 40; ++i) {
    rays.push_back({{static_cast<float>(i) * 4e36f - 3e36f, 0.0f, 0.0f}, {1.0f, 1e-40f, 0.0f}, 3e38f});
    rays.push_back({{static_cast<float>(i) * 4e36f, 5e36f, 0.0f}, {0.0f, -1.0f, 0.0f}, 3e38f});
  }
  rays.push_back({{-5.0f, 0.0f, 0.0f}, {1.0f, 1e-42f, -1e-41f}, 10.0f});
  EXPECT_GT(expectRaysAsBruteForce(tree, objects, rays, "huge"), 40u);
}

TEST(BvhRayBatch, ClosestHitsEqualsClosestHitOnCoherentAndRandomRays) {
  const auto objects = fw::cases::randomScene(4000, 401);
  const auto tree = BroadPhase::build(objects);
  auto rays = fw::cases::randomRays(1001, 402, objects);  // not a multiple of four
  // Camera rays: a 24 x 24 image from outside the scene, consecutive rays in one octant (packets).
  const glm::vec3 eye(0.5f, 0.25f, 60.0f);
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 24; ++x)
      rays.push_back({eye, glm::normalize(glm::vec3((x - 11.5f) / 24.0f, (y - 11.5f) / 24.0f, -1.0f)), 200.0f});
  const std::size_t hits = expectRaysAsBruteForce(tree, objects, rays, "random scene");
  EXPECT_GT(hits, rays.size() / 4);
  const auto morton = BroadPhase::build(objects, {.method = BuildMethod::Morton});
  EXPECT_EQ(expectRaysAsBruteForce(morton, objects, rays, "Morton tree"), hits);
  // A manual hierarchy (no wide nodes) and the empty tree answer the same way.
  // (Of the scene's non-bvh objects, so that leaf ids are their indices and the matrices stay float.)
  std::vector<Collider> flat;
  for (const Collider& c : objects)
    if (c.type != ShapeType::Bvh && flat.size() < 300) flat.push_back(c);
  const auto manual = BroadPhase::fromHierarchy(Collider::bvh(flat));
  expectRaysAsBruteForce(manual, flat, std::vector<Ray>(rays.begin(), rays.begin() + 200), "manual");
  std::vector<std::optional<RayHit>> out(rays.size(), RayHit{});
  BroadPhase().closestHits(rays, out);
  for (const auto& h : out) EXPECT_FALSE(h.has_value());
}

TEST(BvhRayBatch, EverySimdTargetAndMixedOctantsGiveClosestHitsAnswers) {
  // Highway compiled the packet walk for each x86-64 target (eight lanes on AVX2 and AVX-512, four
  // on SSE): run it under each one this CPU has, on camera rays and on runs of eight rays whose
  // octants change after 1 .. 7 rays (a partial packet of four or more, the rest one by one).
  const auto objects = fw::cases::randomScene(3000, 405);
  const auto tree = BroadPhase::build(objects);
  std::vector<Ray> rays;
  const glm::vec3 eye(-0.5f, 0.75f, 55.0f);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 32; ++x)
      rays.push_back({eye, glm::normalize(glm::vec3((x - 15.5f) / 32.0f, (y - 7.5f) / 16.0f, -1.0f)), 200.0f});
  for (int split = 1; split < 8; ++split) {
    for (int l = 0; l < 8; ++l) {
      const float side = l < split ? 1.0f : -1.0f;  // the x sign of the direction flips at `split`
      rays.push_back({eye, glm::normalize(glm::vec3(side * 0.05f * (l + 1), 0.02f * l, -1.0f)), 200.0f});
    }
  }
  const std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  for (const std::int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    EXPECT_GT(expectRaysAsBruteForce(tree, objects, rays, hwy::TargetName(target)), rays.size() / 4);
  }
  hwy::SetSupportedTargetsForTest(0);
}

TEST(BvhRayLazyNodes, CastsAfterBuildRefitAndCopyAnswerAsBruteForceOnSeveralThreads) {
  // The wide nodes are laid out and refreshed by the first cast after a build or refit: casts
  // right after each (from four threads at once, on one const tree, and on a copy made before the
  // refresh) answer as the brute force over the moved objects.
  auto objects = fw::cases::randomScene(3000, 407);
  const auto rays = fw::cases::randomRays(400, 408, objects);
  auto tree = BroadPhase::build(objects, {.method = BuildMethod::Morton});
  const auto castFromThreads = [&](const BroadPhase& t, const std::vector<Collider>& truth, const char* what) {
    std::vector<std::vector<std::optional<RayHit>>> got(4, std::vector<std::optional<RayHit>>(rays.size()));
    std::vector<std::thread> threads;
    for (std::size_t k = 0; k < got.size(); ++k)
      threads.emplace_back([&, k] {
        if (k % 2 == 0) {
          t.closestHits(rays, got[k]);
        } else {
          for (std::size_t r = 0; r < rays.size(); ++r) got[k][r] = t.closestHit(rays[r]);
        }
      });
    for (std::thread& th : threads) th.join();
    for (std::size_t r = 0; r < rays.size(); ++r) {
      const auto want = bruteForceHit(truth, rays[r]);
      for (const auto& g : got) {
        ASSERT_EQ(g[r].has_value(), want.has_value()) << what << ", ray " << r;
        if (!want) continue;
        ASSERT_TRUE(g[r]->id == want->id && g[r]->t == want->t) << what << ", ray " << r;
      }
    }
  };
  castFromThreads(tree, objects, "after the build");
  for (auto& c : objects) c.world = glm::translate(glm::mat4(1.0f), glm::vec3(3.0f, -2.0f, 1.0f)) * c.world;
  tree.refit(objects);  // far beyond the boxes' sizes: stale wide bounds would miss every hit
  const BroadPhase copy = tree;
  castFromThreads(tree, objects, "after the refit");
  castFromThreads(copy, objects, "a copy made before the first cast");
  tree.rebuild(objects, {});  // the SAH layout replaces the Morton one
  castFromThreads(tree, objects, "after the rebuild");
}

TEST(BvhRayBatch, BadInputIsRefusedNamingTheRay) {
  const auto objects = fw::cases::randomScene(100, 403);
  const auto tree = BroadPhase::build(objects);
  std::vector<Ray> rays = fw::cases::randomRays(9, 404, objects);
  std::vector<std::optional<RayHit>> out(rays.size());
  rays[6].dir = glm::vec3(0.0f);
  try {
    tree.closestHits(rays, out);
    FAIL() << "a zero direction was accepted";
  } catch (const fw::Error& e) {
    EXPECT_NE(std::string(e.what()).find("ray 6"), std::string::npos) << e.what();
  }
  rays[6].dir = glm::vec3(1.0f, 0.0f, 0.0f);
  out.pop_back();
  EXPECT_THROW(tree.closestHits(rays, out), fw::Error);
}

}  // namespace
