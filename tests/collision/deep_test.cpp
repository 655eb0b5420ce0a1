// Deeply nested bvh colliders (10,000 and 100,000 levels, built in code): every walk - validation,
// the dispatcher (robust and legacy), world bounds, ray casts, the broad phase, copies and
// destruction, the exact oracle - must answer without recursion on the depth, and answer right.
//
// The independent expectation: the chain's single leaf at the bottom, placed directly by the
// composed matrix that the test multiplies out itself (in double, level by level), tested against
// the same probe; and, where the geometry is simple enough, the verdict worked out by hand.
#include "fw/collision/broad_phase.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/ray.hpp"
#include "oracle/cgal/oracle.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <sys/resource.h>

#include <cmath>
#include <utility>
#include <vector>

namespace {

using fw::collision::Algorithm;
using fw::collision::Collider;
using fw::collision::collidesWith;

/// Peak resident memory of this process so far, in MiB.
double peakRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

/// The matrix of level d: a translation by (0.25, 0, 0), with a quarter turn about z every 7th
/// level and a scale by 2 (then 0.5 on the next level) every 11th, so the composition is not a plain
/// sum; every entry and every product stays exact in float and double (dyadic, small).
glm::mat4 levelMatrix(int d) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0.25f, 0.0f, 0.0f));
  if (d % 7 == 3)
    m = m * glm::mat4(glm::vec4(0, 1, 0, 0), glm::vec4(-1, 0, 0, 0), glm::vec4(0, 0, 1, 0), glm::vec4(0, 0, 0, 1));
  if (d % 11 == 5) m = m * glm::scale(glm::mat4(1.0f), glm::vec3(2.0f));
  if (d % 11 == 6) m = m * glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
  return m;
}

struct Chain {
  Collider root;        // depth levels of bvh, one leaf at the bottom
  Collider flatLeaf;    // that leaf placed by the composed matrix
  glm::dmat4 composed;  // product of every level's matrix and the leaf's own, computed here
};

/// A chain of `depth` nested bvh nodes (each with the level matrix) around a single leaf.
Chain makeChain(int depth, const Collider& leaf) {
  Chain out;
  glm::dmat4 composed(1.0);
  for (int d = 0; d < depth; ++d) composed = composed * glm::dmat4(levelMatrix(d));
  out.composed = composed * glm::dmat4(leaf.world);
  Collider node = leaf;
  for (int d = depth - 1; d >= 0; --d) {
    std::vector<Collider> kids;
    kids.push_back(std::move(node));
    node = Collider::bvh(std::move(kids), levelMatrix(d));
  }
  out.root = std::move(node);
  out.flatLeaf = leaf;
  out.flatLeaf.world = glm::mat4(out.composed);
  EXPECT_EQ(glm::dmat4(out.flatLeaf.world), out.composed) << "the composed matrix must be exact in float";
  return out;
}

/// Where the leaf's local origin lands in the world.
glm::dvec3 landing(const Chain& c) { return glm::dvec3(c.composed[3]); }

void checkChain(int depth, bool withOracle) {
  const double before = peakRssMiB();
  const Chain chain = makeChain(depth, Collider::obb({-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}));
  const glm::dvec3 p = landing(chain);
  // Probes worked out by hand from the landing point (the leaf's linear part is a rotation by a
  // multiple of 90 degrees times 1 or 2, so its world extent is +-0.5 or +-1 on every axis).
  const double half = std::abs(chain.composed[0][0]) + std::abs(chain.composed[1][0]);  // 0.5 * (|c0.x|+|c1.x|) * 2
  const float hx = static_cast<float>(0.5 * half);
  const Collider inside = Collider::point(glm::vec3(p));
  const Collider touching = Collider::sphere(glm::vec3(p) + glm::vec3(hx + 1.0f, 0, 0), 1.0f);
  const Collider apart = Collider::sphere(glm::vec3(p) + glm::vec3(hx + 1.25f, 0, 0), 1.0f);
  for (Algorithm impl : {Algorithm::Robust, Algorithm::Legacy}) {
    SCOPED_TRACE(impl == Algorithm::Robust ? "robust" : "legacy");
    EXPECT_TRUE(collidesWith(chain.root, inside, impl));
    EXPECT_TRUE(collidesWith(inside, chain.root, impl));
    EXPECT_EQ(collidesWith(chain.root, touching, impl), collidesWith(chain.flatLeaf, touching, impl));
    EXPECT_FALSE(collidesWith(chain.root, apart, impl));
    EXPECT_FALSE(collidesWith(apart, chain.root, impl));
    // bvh against bvh: the chain against itself and against a one-level wrapper of the probe.
    EXPECT_TRUE(collidesWith(chain.root, chain.root, impl));
    EXPECT_TRUE(collidesWith(chain.root, Collider::bvh({inside}), impl));
    EXPECT_FALSE(collidesWith(Collider::bvh({apart}), chain.root, impl));
  }
  EXPECT_TRUE(collidesWith(chain.root, touching));  // closed sets: touching collides (robust)

  // World bounds: exactly the flat leaf's.
  const fw::collision::Aabb deep = fw::collision::worldBounds(chain.root);
  const fw::collision::Aabb flat = fw::collision::worldBounds(chain.flatLeaf);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(deep.min[i], flat.min[i]) << "axis " << i;
    EXPECT_EQ(deep.max[i], flat.max[i]) << "axis " << i;
    EXPECT_LE(deep.min[i], static_cast<float>(p[i] - 0.5 * half));
    EXPECT_GE(deep.max[i], static_cast<float>(p[i] + 0.5 * half));
  }

  // Rays: the same t as on the flat leaf, and the hand-computed entry on the -x face.
  const fw::collision::Ray ray{glm::vec3(p) - glm::vec3(10.0f, 0, 0), {1, 0, 0}, 100.0f};
  const auto tDeep = fw::collision::raycast(chain.root, ray);
  const auto tFlat = fw::collision::raycast(chain.flatLeaf, ray);
  ASSERT_TRUE(tDeep.has_value());
  ASSERT_TRUE(tFlat.has_value());
  EXPECT_EQ(*tDeep, *tFlat);
  EXPECT_NEAR(*tDeep, 10.0 - 0.5 * half, 1e-9);

  // Broad phase: the manual hierarchy has one leaf at depth + 1 nodes; a build over the chain and
  // probes answers as brute force; copies and moves of the tree and of the chain work.
  const auto manual = fw::collision::BroadPhase::fromHierarchy(chain.root);
  EXPECT_EQ(manual.leafCount(), 1u);
  EXPECT_EQ(manual.depth(), depth + 1);
  EXPECT_EQ(manual.leafWorld(0), chain.composed);
  EXPECT_EQ(manual.query(inside), std::vector<std::uint32_t>{0});
  EXPECT_TRUE(manual.query(apart).empty());
  const std::vector<Collider> objects = {chain.root, apart, inside};  // deep copies
  const auto tree = fw::collision::BroadPhase::build(objects);
  const std::vector<fw::collision::LeafPair> expected = {{0, 2}};
  EXPECT_EQ(tree.selfPairs(), expected);
  const auto hit = tree.closestHit(ray);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->id, 0u);
  EXPECT_EQ(hit->t, *tFlat);

  Collider copy = chain.root;  // copy and assignment, then destruction, all iterative
  copy = objects[0];
  EXPECT_TRUE(collidesWith(copy, inside));
  Collider moved = std::move(copy);
  EXPECT_FALSE(collidesWith(moved, apart));

  if (withOracle) {
    const oracle::cgal::Verdict vi = oracle::cgal::judge(chain.root, inside);
    EXPECT_TRUE(vi.collides);
    EXPECT_FALSE(vi.inBand);
    const oracle::cgal::Verdict va = oracle::cgal::judge(apart, chain.root);
    EXPECT_FALSE(va.collides);
    EXPECT_FALSE(va.inBand);
    EXPECT_EQ(oracle::cgal::judge(chain.root, touching).collides,
              oracle::cgal::judge(chain.flatLeaf, touching).collides);
  }
  // Linear memory: a level costs a few hundred bytes (a Collider, a stack frame, a node).
  EXPECT_LT(peakRssMiB() - before, 64.0 + depth * 4e-3) << "peak memory grew by more than ~4 KiB per level";
}

TEST(DeepNesting, TenThousandLevelsAnswerAsTheFlatLeaf) { checkChain(10000, true); }
TEST(DeepNesting, HundredThousandLevelsAnswerAsTheFlatLeaf) { checkChain(100000, true); }

TEST(DeepNesting, WideLevelsPruneAndAnswerRight) {
  // Every level also holds a sphere far off to the side: 20,000 levels, 20,001 leaves. legacy prunes
  // by the aggregate bounds of every node (computed once, bottom-up), robust ORs over all leaves.
  const int depth = 20000;
  Collider node = Collider::point({0, 0, 0});
  for (int d = depth - 1; d >= 0; --d) {
    std::vector<Collider> kids;
    kids.push_back(Collider::sphere({0, 50.0f, 0}, 1.0f));
    kids.push_back(std::move(node));
    node = Collider::bvh(std::move(kids), glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 1.0f)));
  }
  // Leaves: the spheres at (0, 50, d + 1) for d = 0 .. depth - 1, the point at (0, 0, depth).
  const Collider sideHit = Collider::sphere({0, 52.0f, 700.0f}, 1.0f);  // touches the sphere of level 699
  const Collider sideMiss = Collider::sphere({0, 52.5f, 700.0f}, 1.0f);
  const Collider bottom = Collider::point({0, 0, static_cast<float>(depth)});
  for (Algorithm impl : {Algorithm::Robust, Algorithm::Legacy}) {
    EXPECT_TRUE(collidesWith(node, bottom, impl));
    EXPECT_FALSE(collidesWith(node, Collider::point({0, 0, depth + 0.5f}), impl));
    EXPECT_FALSE(collidesWith(node, sideMiss, impl));
  }
  EXPECT_TRUE(collidesWith(node, sideHit));
  const fw::collision::Aabb b = fw::collision::worldBounds(node);
  // Spheres: x in [-1, 1], y in [49, 51], z in [d, d + 2]; the point (0, 0, depth).
  EXPECT_EQ(b.min, glm::vec3(-1.0f, 0.0f, 0.0f));
  EXPECT_EQ(b.max, glm::vec3(1.0f, 51.0f, static_cast<float>(depth + 1)));
  const auto manual = fw::collision::BroadPhase::fromHierarchy(node);
  EXPECT_EQ(manual.leafCount(), static_cast<std::size_t>(depth + 1));
  EXPECT_EQ(manual.query(bottom), std::vector<std::uint32_t>{static_cast<std::uint32_t>(depth)});  // depth-first: last
  const auto hit = manual.closestHit({{0, 0, depth + 10.0f}, {0, 0, -1}, 100.0f});
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->t, 10.0);
}

}  // namespace
