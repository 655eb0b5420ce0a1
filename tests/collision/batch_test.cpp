// collideBatch (both entries: placed pairs and BoxBatch index pairs) gives the scalar collides()
// verdict on every pair, through all three stages (float filter, exact stage, scalar test): every generator family in
// both orders (extreme magnitudes included), near-contact box pairs placed at relative gaps of 1e-7 .. 1e-4 on face and
// cross axes (around the float filter's rounding bound, near-parallel faces and edges among them), mixed pair types in
// one batch, sizes that are not multiples of the 16 lanes, near-parallel faces (the exact stage's
// pairs) under every SIMD target, sphere-obb and point-obb pairs off faces, edges and corners at
// relative gaps of 1e-7 .. 1e-3 (the sphere filter and its exact stage) under every SIMD target,
// and the errors on bad spans or indices.
// The share of lanes the filter leaves to the scalar test is printed, not asserted, except that
// the filter must decide most well-separated random box pairs (else the equality would be empty).
#include "fw/collision/batch.hpp"

#include "fw/base/error.hpp"
#include "fw/cases/cases.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/placed.hpp"

#include <gtest/gtest.h>
#include <hwy/targets.h>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace fw::collision;

/// The longest stretch batch.cpp sends past the filter (kMaxBypass there).
constexpr std::size_t kMaxBypassForTest = 1024;

/// Colliders 2i and 2i + 1 of `pool` are pair i. Runs both batch entries in both orders against
/// the scalar verdict, fails at the first difference, and returns the box-batch counts (a, b order).
BatchStats checkBatchEqualsScalar(const std::vector<PlacedCollider>& pool, const std::string& what) {
  const std::size_t count = pool.size() / 2;
  std::vector<PlacedPair> forward, backward;
  std::vector<IndexPair> forwardIndex, backwardIndex;
  for (std::size_t i = 0; i < count; ++i) {
    forward.push_back({&pool[2 * i], &pool[2 * i + 1]});
    backward.push_back({&pool[2 * i + 1], &pool[2 * i]});
    forwardIndex.push_back({static_cast<std::uint32_t>(2 * i), static_cast<std::uint32_t>(2 * i + 1)});
    backwardIndex.push_back({static_cast<std::uint32_t>(2 * i + 1), static_cast<std::uint32_t>(2 * i)});
  }
  const BoxBatch batch(pool);
  const auto out = std::make_unique<bool[]>(4 * count + 1);
  const std::span<bool> placedAB(out.get(), count), placedBA(out.get() + count, count);
  const std::span<bool> indexAB(out.get() + 2 * count, count), indexBA(out.get() + 3 * count, count);
  BatchStats stats;
  collideBatch(forward, placedAB);
  collideBatch(backward, placedBA, nullptr);
  collideBatch(batch, forwardIndex, indexAB, &stats);
  collideBatch(batch, backwardIndex, indexBA);
  for (std::size_t i = 0; i < count; ++i) {
    const bool expected = collides(pool[2 * i], pool[2 * i + 1]);
    EXPECT_EQ(placedAB[i], expected) << what << " pair " << i << " (placed pairs, a b)";
    EXPECT_EQ(placedBA[i], expected) << what << " pair " << i << " (placed pairs, b a)";
    EXPECT_EQ(indexAB[i], expected) << what << " pair " << i << " (box batch, a b)";
    EXPECT_EQ(indexBA[i], expected) << what << " pair " << i << " (box batch, b a)";
    if (placedAB[i] != expected || placedBA[i] != expected || indexAB[i] != expected || indexBA[i] != expected) break;
  }
  return stats;
}

std::vector<PlacedCollider> clearBoxPairs();

/// checkBatchEqualsScalar on `pool` as given (stretches of undecided lanes may bypass the filter),
/// then with three clear box pairs after each of its pairs, so that no block leaves more than a
/// quarter of its lanes undecided and every box pair of the pool goes through the filter; prints the filter's share on
/// the pool's pairs and returns the counts of the first run.
BatchStats expectBatchEqualsScalar(const std::vector<PlacedCollider>& pool, const std::string& what) {
  const BatchStats asGiven = checkBatchEqualsScalar(pool, what);
  static const std::vector<PlacedCollider> clear = clearBoxPairs();
  std::vector<PlacedCollider> interleaved;
  for (std::size_t i = 0; i + 1 < pool.size(); i += 2) {
    interleaved.insert(interleaved.end(), {pool[i], pool[i + 1]});
    for (std::size_t c = 0; c < 3; ++c) {
      const std::size_t k = 2 * ((3 * (i / 2) + c) % (clear.size() / 2));
      interleaved.insert(interleaved.end(), {clear[k], clear[k + 1]});
    }
  }
  BatchStats filter = checkBatchEqualsScalar(interleaved, what + " (between clear pairs)");
  EXPECT_EQ(filter.bypassed, 0u) << what;
  EXPECT_EQ(filter.exactOnly, 0u) << what;
  filter.filtered -= 3 * (pool.size() / 2);  // the clear pairs: always filtered, all decided (see below)
  std::printf(
      "[ share    ] %-28s %7zu pairs, %7zu filtered, %6zu exact stage, %6zu scalar (%6.2f%%); as given %6zu "
      "straight to the exact stage, %6zu bypassed\n",
      what.c_str(), pool.size() / 2, filter.filtered, filter.refined, filter.undecided,
      filter.filtered > 0 ? 100.0 * static_cast<double>(filter.undecided) / static_cast<double>(filter.filtered) : 0.0,
      asGiven.exactOnly, asGiven.bypassed);
  return asGiven;
}

int familyCount() { return static_cast<int>(fw::cases::familyNames().size() + fw::cases::extremeFamilyNames().size()); }

std::string familyName(int family) {
  const auto& names = fw::cases::familyNames();
  const auto& extreme = fw::cases::extremeFamilyNames();
  return family < static_cast<int>(names.size()) ? names[family] : extreme[family - names.size()];
}

/// `count` generated cases, case i from family familyOf(i), placed as pairs of a pool.
template <class FamilyOf>
std::vector<PlacedCollider> generatedPool(fw::cases::RandomSource& draw, int count, const FamilyOf& familyOf) {
  std::vector<PlacedCollider> pool;
  for (int i = 0; i < count; ++i) {
    const fw::cases::Case c = fw::cases::generateCase(draw, familyOf(i));
    pool.push_back(PlacedCollider::place(c.a));
    pool.push_back(PlacedCollider::place(c.b));
  }
  return pool;
}

class BatchFamilies : public ::testing::TestWithParam<int> {};

TEST_P(BatchFamilies, BatchGivesTheScalarVerdictInBothOrders) {
  const int family = GetParam();
  fw::cases::RandomSource draw(9100 + static_cast<std::uint64_t>(family));
  const int count = family < static_cast<int>(fw::cases::familyNames().size()) ? 20000 : 400;
  (void)expectBatchEqualsScalar(generatedPool(draw, count, [&](int) { return family; }), familyName(family));
}

INSTANTIATE_TEST_SUITE_P(EveryFamily, BatchFamilies, ::testing::Range(0, familyCount()));

/// A box's half extents, each uniform in [0.2, 1].
glm::dvec3 randomHalfExtents(fw::cases::RandomSource& draw) {
  return glm::dvec3(draw.uniform(0.2, 1.0), draw.uniform(0.2, 1.0), draw.uniform(0.2, 1.0));
}

/// A point uniform in the cube [-r, r]^3.
glm::dvec3 randomPoint(fw::cases::RandomSource& draw, double r) {
  return glm::dvec3(draw.uniform(-r, r), draw.uniform(-r, r), draw.uniform(-r, r));
}

/// A random rotation (a normalised Gaussian quaternion).
glm::dmat3 randomRotation(fw::cases::RandomSource& draw) {
  const glm::dquat q = glm::normalize(glm::dquat(draw.normal(), draw.normal(), draw.normal(), draw.normal()));
  return glm::mat3_cast(q);
}

glm::dvec3 randomUnit(fw::cases::RandomSource& draw) {
  return glm::normalize(glm::dvec3(draw.normal(), draw.normal(), draw.normal()));
}

/// An obb with half extents `half`, rotation `rotation` and centre `centre` (a float world matrix).
Collider box(const glm::dvec3& half, const glm::dmat3& rotation, const glm::dvec3& centre) {
  glm::mat4 world(1.0f);
  for (int c = 0; c < 3; ++c) world[c] = glm::vec4(glm::vec3(rotation[c]), 0.0f);
  world[3] = glm::vec4(glm::vec3(centre), 1.0f);
  return Collider::obb(-glm::vec3(half), glm::vec3(half), world);
}

/// Support of the box {sum s_i half_i r_i} along `axis`.
double support(const glm::dvec3& half, const glm::dmat3& rotation, const glm::dvec3& axis) {
  return std::abs(glm::dot(rotation[0], axis)) * half.x + std::abs(glm::dot(rotation[1], axis)) * half.y +
         std::abs(glm::dot(rotation[2], axis)) * half.z;
}

TEST(Batch, NearContactBoxPairsGetTheScalarVerdict) {
  // B sits along an axis of the pair (a face normal of A or B, or a cross axis) at centre distance
  // (support_A + support_B) (1 + gap): touching for gap 0, separated by a relative gap > 0 (when
  // that axis is a separating one), overlapping by |gap| for gap < 0. B is A turned by 0 or
  // 1e-7 .. 1e-2 rad (near-parallel faces and edges) or by a random rotation.
  fw::cases::RandomSource draw(4242);
  const std::array<double, 11> gaps = {-1e-3, -1e-4, -1e-5, -1e-6, -1e-7, 0.0, 1e-7, 1e-6, 1e-5, 1e-4, 1e-3};
  for (const double gap : gaps) {
    std::vector<PlacedCollider> pool;
    int hits = 0;
    for (int i = 0; i < 6000; ++i) {
      // Every third pair at another scale (1e-4 .. 1e3) and far from the origin (up to 1e4), so
      // that the bound's size terms and the centre subtraction vary over the filter's range.
      const bool rescaled = i % 3 == 2;
      const double scale = rescaled ? std::pow(10.0, draw.uniform(-4.0, 3.0)) : 1.0;
      const double reach = rescaled ? std::pow(10.0, draw.uniform(1.0, 4.0)) : 10.0;
      const glm::dvec3 halfA =
          scale * glm::dvec3(draw.uniform(0.1, 2.0), draw.uniform(0.1, 2.0), draw.uniform(0.1, 2.0));
      const glm::dvec3 halfB =
          scale * glm::dvec3(draw.uniform(0.1, 2.0), draw.uniform(0.1, 2.0), draw.uniform(0.1, 2.0));
      const glm::dmat3 ra = randomRotation(draw);
      glm::dmat3 rb = randomRotation(draw);
      const int turn = draw.index(3);
      if (turn < 2) {
        const double angle = turn == 0 ? 0.0 : std::pow(10.0, draw.uniform(-7.0, -2.0));
        rb = glm::dmat3(glm::rotate(glm::dmat4(ra), angle, randomUnit(draw)));
      }
      const int k = draw.index(15);
      glm::dvec3 axis = k < 3 ? ra[k] : k < 6 ? rb[k - 3] : glm::cross(ra[(k - 6) / 3], rb[(k - 6) % 3]);
      if (glm::length(axis) < 1e-3) axis = ra[draw.index(3)];  // parallel edges: use a face
      axis = glm::normalize(axis);
      const glm::dvec3 ca(draw.uniform(-reach, reach), draw.uniform(-reach, reach), draw.uniform(-reach, reach));
      const double distance = (support(halfA, ra, axis) + support(halfB, rb, axis)) * (1.0 + gap);
      pool.push_back(PlacedCollider::place(box(halfA, ra, ca)));
      pool.push_back(PlacedCollider::place(box(halfB, rb, ca + axis * distance)));
      if (!rescaled) hits += collides(pool[pool.size() - 2], pool.back()) ? 1 : 0;
    }
    char name[64];
    std::snprintf(name, sizeof name, "near contact gap %+.0e", gap);
    (void)expectBatchEqualsScalar(pool, name);
    // The placement does what it says on the 4000 pairs at unit scale: a positive gap on a unit
    // axis separates (float world matrices move the boxes by ~6e-8 relative, so only from 1e-5
    // on); a negative one overlaps on that axis, which most pairs do on every other axis too.
    if (gap >= 1e-5) {
      EXPECT_EQ(hits, 0) << name;
    }
    if (gap < 0.0) {
      EXPECT_GT(hits, 2000) << name;
      EXPECT_LT(hits, 4000) << name;
    }
  }
}

/// A second centre 0 .. 0.3 or 4 .. 8 from `centre` in a random direction: a clear pair for shapes of
/// unit size (deep overlap or far apart).
glm::dvec3 clearPartner(fw::cases::RandomSource& draw, const glm::dvec3& centre) {
  const double distance = draw.chance(0.5) ? draw.uniform(0.0, 0.3) : draw.uniform(4.0, 8.0);
  return centre + randomUnit(draw) * distance;
}

/// Random well-separated or deeply overlapping box pairs (every fourth an aabb-obb pair).
std::vector<PlacedCollider> clearBoxPairs() {
  fw::cases::RandomSource draw(31337);
  std::vector<PlacedCollider> pool;
  for (int i = 0; i < 4000; ++i) {
    const glm::dvec3 half = randomHalfExtents(draw);
    const glm::dvec3 ca = randomPoint(draw, 5);
    const glm::dvec3 cb = clearPartner(draw, ca);
    pool.push_back(PlacedCollider::place(box(half, randomRotation(draw), ca)));
    if (i % 4 == 0) {
      pool.push_back(PlacedCollider::place(Collider::aabb(glm::vec3(cb - half), glm::vec3(cb + half))));
    } else {
      pool.push_back(PlacedCollider::place(box(half, randomRotation(draw), cb)));
    }
  }
  return pool;
}

/// The filter must decide nearly all clear pairs (its bound is ~1e-5 relative), or "batch ==
/// scalar" would hold vacuously.
TEST(Batch, FilterDecidesClearBoxPairs) {
  const BatchStats stats = expectBatchEqualsScalar(clearBoxPairs(), "clear box pairs");
  EXPECT_EQ(stats.filtered, 4000u);
  EXPECT_LT(stats.undecided, 40u);
}

TEST(Batch, MostlyUndecidedStretchesBypassTheFilterAndItComesBack) {
  // 2000 overlapping boxes face to face with the same rotation (every cross axis degenerate: the
  // filter cannot prove those overlaps), then the 4000 clear pairs.
  fw::cases::RandomSource draw(5150);
  std::vector<PlacedCollider> pool;
  for (int i = 0; i < 2000; ++i) {
    const glm::dvec3 half = randomHalfExtents(draw);
    const glm::dmat3 rotation = randomRotation(draw);
    const glm::dvec3 centre = randomPoint(draw, 5);
    pool.push_back(PlacedCollider::place(box(half, rotation, centre)));
    pool.push_back(PlacedCollider::place(box(half, rotation, centre + rotation[0] * (2.0 * half.x * 0.999))));
  }
  const std::vector<PlacedCollider> clear = clearBoxPairs();
  pool.insert(pool.end(), clear.begin(), clear.end());
  const BatchStats stats = expectBatchEqualsScalar(pool, "resting contact, then clear");
  EXPECT_EQ(stats.filtered + stats.exactOnly + stats.bypassed, 6000u);
  EXPECT_GT(stats.bypassed, 1500u);                                        // the resting stretch skips it
  EXPECT_GT(stats.filtered - stats.undecided, 4000u - kMaxBypassForTest);  // the clear pairs do not
}

/// Overlapping or separated boxes face to face (gap -1e-4 .. 1e-4 of the centre distance), the
/// second turned by 1e-6 .. 1e-3 rad, every third pair an aabb-obb one: the float filter cannot see
/// their cross axes, the exact stage can.
std::vector<PlacedCollider> nearParallelBoxPairs() {
  fw::cases::RandomSource draw(8086);
  std::vector<PlacedCollider> pool;
  for (int i = 0; i < 3000; ++i) {
    const glm::dvec3 halfA = randomHalfExtents(draw), halfB = randomHalfExtents(draw);
    const bool aabb = i % 3 == 0;
    const glm::dmat3 ra = aabb ? glm::dmat3(1.0) : randomRotation(draw);
    const double angle = std::pow(10.0, draw.uniform(-6.0, -3.0));
    const glm::dmat3 rb = glm::dmat3(glm::rotate(glm::dmat4(ra), angle, randomUnit(draw)));
    const int k = draw.index(3);
    const double gap = draw.uniform(-1e-4, 1e-4);
    const glm::dvec3 ca = randomPoint(draw, 5);
    const glm::dvec3 cb = ca + ra[k] * ((halfA[k] + halfB[k]) * (1.0 + gap));
    pool.push_back(aabb ? PlacedCollider::place(Collider::aabb(glm::vec3(ca - halfA), glm::vec3(ca + halfA)))
                        : PlacedCollider::place(box(halfA, ra, ca)));
    pool.push_back(PlacedCollider::place(box(halfB, rb, cb)));
  }
  return pool;
}

TEST(Batch, ExactStageDecidesNearParallelBoxPairs) {
  // The exact stage must carry these pairs (else "batch == scalar" would say nothing about it), and
  // the stretches sent straight to it must give the same verdicts.
  const std::vector<PlacedCollider> pool = nearParallelBoxPairs();
  const BatchStats stats = expectBatchEqualsScalar(pool, "near-parallel faces");
  EXPECT_GT(stats.refined, 2000u);
  EXPECT_GT(stats.exactOnly, 1000u);
  EXPECT_LT(stats.undecided + stats.bypassed, 300u);
}

/// Runs `check(target name)` under each SIMD target Highway compiled the filters for that this CPU
/// has, then restores the default dispatch.
template <class Check>
void forEachSimdTarget(const Check& check) {
  const std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  for (const std::int64_t target : targets) {
    hwy::SetSupportedTargetsForTest(target);
    check(std::string(hwy::TargetName(target)));
  }
  hwy::SetSupportedTargetsForTest(0);
}

TEST(Batch, EverySimdTargetGivesTheScalarVerdicts) {
  // Highway compiled the float filter and the exact stage for each x86-64 target: run both under
  // each one this CPU has.
  const std::vector<PlacedCollider> pool = clearBoxPairs(), nearParallel = nearParallelBoxPairs();
  forEachSimdTarget([&](const std::string& target) {
    const BatchStats stats = expectBatchEqualsScalar(pool, "clear pairs on " + target);
    EXPECT_LT(stats.undecided, 40u) << target;
    const BatchStats exact = expectBatchEqualsScalar(nearParallel, "near-parallel on " + target);
    EXPECT_GT(exact.refined, 2000u) << target;
  });
}

/// A sheared frame: the rotation times a shear with off-diagonal entries in [-0.5, 0.5] (above the
/// diagonal), or the rotation alone.
glm::dmat3 randomFrame(fw::cases::RandomSource& draw, bool sheared) {
  glm::dmat3 h(1.0);
  if (sheared) {
    h[1].x = draw.uniform(-0.5, 0.5);
    h[2].x = draw.uniform(-0.5, 0.5);
    h[2].y = draw.uniform(-0.5, 0.5);
  }
  return randomRotation(draw) * h;
}

/// Sphere-obb and point-obb pairs around the float filter's bounds: the sphere's centre off a face,
/// an edge or a corner of the box, its radius the distance to the box times (1 + gap) for gap 0 or
/// +-1e-7 .. 1e-3 (log-uniform), or centred inside the box (one in eight); every fourth box sheared
/// (there the radius is not the distance), every fifth pair a point, every third at another scale
/// (1e-4 .. 1e3) and far from the origin (up to 1e4).
std::vector<PlacedCollider> sphereBoxPairs(std::uint64_t seed, int count) {
  fw::cases::RandomSource draw(seed);
  std::vector<PlacedCollider> pool;
  for (int i = 0; i < count; ++i) {
    const bool rescaled = i % 3 == 2;
    const double scale = rescaled ? std::pow(10.0, draw.uniform(-4.0, 3.0)) : 1.0;
    const double reach = rescaled ? std::pow(10.0, draw.uniform(1.0, 4.0)) : 10.0;
    const glm::dvec3 half = scale * randomHalfExtents(draw);
    const glm::dmat3 frame = randomFrame(draw, i % 4 == 0);
    const glm::dvec3 centre = randomPoint(draw, reach);
    // A box point on a face, an edge or a corner (each coordinate at a face with probability 1/2,
    // one at least) and an offset out of the box along those faces' normals: for an unsheared box
    // the offset's length is the distance to the box.
    glm::dvec3 local(draw.uniform(-1.0, 1.0), draw.uniform(-1.0, 1.0), draw.uniform(-1.0, 1.0));
    glm::dvec3 offset(0.0);
    const int first = draw.index(3);
    for (int k = 0; k < 3; ++k) {
      if (k != first && draw.chance(0.5)) continue;
      local[k] = local[k] < 0.0 ? -1.0 : 1.0;
      offset[k] = local[k] * scale * draw.uniform(0.05, 1.0);
    }
    const double lift = glm::length(offset);
    const int kind = draw.index(8);
    const double gap = kind == 0 ? 0.0 : (kind < 4 ? -1.0 : 1.0) * std::pow(10.0, draw.uniform(-7.0, -3.0));
    const glm::dvec3 c = kind == 7 ? centre + frame * (0.5 * local * half) : centre + frame * (local * half + offset);
    const bool point = i % 5 == 0;
    const Collider obb = box(glm::dvec3(1.0), frame * glm::dmat3(half.x, 0, 0, 0, half.y, 0, 0, 0, half.z), centre);
    const double radius = point ? 0.0 : lift * (1.0 + gap);
    pool.push_back(PlacedCollider::place(point ? Collider::point(glm::vec3(c))
                                               : Collider::sphere(glm::vec3(c), static_cast<float>(radius))));
    pool.push_back(PlacedCollider::place(obb));
  }
  return pool;
}

/// Sphere-obb pairs clear by far more than the filter's bound: spheres of radius 0.2 .. 1 at 0 ..
/// 0.3 or 4 .. 8 from a unit-sized box's centre (box first, every other box sheared).
std::vector<PlacedCollider> clearSpherePairs(std::uint64_t seed, int count) {
  fw::cases::RandomSource draw(seed);
  std::vector<PlacedCollider> pool;
  for (int i = 0; i < count; ++i) {
    const glm::dvec3 half = randomHalfExtents(draw);
    const glm::dvec3 centre = randomPoint(draw, 5);
    const glm::dvec3 c = clearPartner(draw, centre);
    pool.push_back(PlacedCollider::place(box(half, randomFrame(draw, i % 2 == 0), centre)));
    pool.push_back(PlacedCollider::place(Collider::sphere(glm::vec3(c), static_cast<float>(draw.uniform(0.2, 1.0)))));
  }
  return pool;
}

/// The pairs of `pool` with a pair of `clear` after each one (so that no float block is mostly
/// undecided and every pair of the pool goes through the float filter).
std::vector<PlacedCollider> withClearPairs(const std::vector<PlacedCollider>& pool,
                                           const std::vector<PlacedCollider>& clear) {
  std::vector<PlacedCollider> out;
  for (std::size_t i = 0; i + 1 < pool.size(); i += 2) {
    const std::size_t k = 2 * ((i / 2) % (clear.size() / 2));
    out.insert(out.end(), {pool[i], pool[i + 1], clear[k], clear[k + 1]});
  }
  return out;
}

TEST(Batch, SphereFilterGivesTheScalarVerdictNearContact) {
  // Many of these pairs touch within the float bounds (the sphere filter must leave them to the exact
  // stage, which must decide nearly all), the rest are clear: the filter must decide most of
  // those, under every SIMD target. As given, about half of each float block is left to the exact
  // stage, so stretches of pairs go straight to it too; with a clear pair after each, none does.
  const std::vector<PlacedCollider> pool = sphereBoxPairs(6021, 12000);
  const std::vector<PlacedCollider> interleaved = withClearPairs(pool, clearSpherePairs(77, 512));
  forEachSimdTarget([&](const std::string& target) {
    const BatchStats given = checkBatchEqualsScalar(pool, "sphere-box on " + target);
    EXPECT_EQ(given.sphereFiltered + given.sphereExactOnly, 12000u) << target;
    EXPECT_EQ(given.filtered + given.exactOnly + given.bypassed, 0u) << target;
    EXPECT_GT(given.sphereRefined, 4 * given.sphereUndecided) << target;  // the exact stage decides most
    const BatchStats stats = checkBatchEqualsScalar(interleaved, "sphere-box between clear pairs on " + target);
    EXPECT_EQ(stats.sphereFiltered, 24000u) << target;
    EXPECT_EQ(stats.sphereExactOnly, 0u) << target;
    EXPECT_GT(stats.sphereRefined + stats.sphereUndecided, 600u) << target;   // near contact
    EXPECT_LT(stats.sphereRefined + stats.sphereUndecided, 9000u) << target;  // not the clear ones
    EXPECT_GT(stats.sphereRefined, 4 * stats.sphereUndecided) << target;
    std::printf(
        "[ share    ] sphere-box on %-16s %zu pairs, %zu to the exact stage (%zu straight), %zu left to the "
        "scalar test\n",
        target.c_str(), std::size_t{12000}, given.sphereRefined + given.sphereUndecided, given.sphereExactOnly,
        given.sphereUndecided);
  });
  int hits = 0;
  for (std::size_t i = 0; i < pool.size(); i += 2) hits += collides(pool[i], pool[i + 1]) ? 1 : 0;
  EXPECT_GT(hits, 3000);  // both verdicts are well represented
  EXPECT_LT(hits, 9000);
}

TEST(Batch, SpheresRestingOnFacesGoStraightToTheExactStage) {
  // 3000 spheres resting on a face (touching within 1e-9 .. 1e-6 of the radius, either way): float
  // cannot decide them, so after the first blocks most pairs skip the float filter; then 3000 clear
  // pairs, which end the stretch at its next probe (at most kMaxBypass pairs in) and go through the
  // float filter again.
  fw::cases::RandomSource draw(4242);
  const std::vector<PlacedCollider> clear = clearSpherePairs(99, 3000);
  std::vector<PlacedCollider> pool;
  for (int i = 0; i < 3000; ++i) {
    const glm::dvec3 half = randomHalfExtents(draw);
    const glm::dmat3 frame = randomFrame(draw, false);
    const glm::dvec3 centre = randomPoint(draw, 5);
    const int axis = draw.index(3);
    const double radius = draw.uniform(0.2, 1.0);
    glm::dvec3 local(draw.uniform(-0.9, 0.9) * half.x, draw.uniform(-0.9, 0.9) * half.y,
                     draw.uniform(-0.9, 0.9) * half.z);
    const double gap = (draw.chance(0.5) ? 1.0 : -1.0) * std::pow(10.0, draw.uniform(-9.0, -6.0));
    local[axis] = (draw.chance(0.5) ? 1.0 : -1.0) * (half[axis] + radius * (1.0 + gap));
    pool.push_back(
        PlacedCollider::place(Collider::sphere(glm::vec3(centre + frame * local), static_cast<float>(radius))));
    pool.push_back(PlacedCollider::place(box(half, frame, centre)));
  }
  pool.insert(pool.end(), clear.begin(), clear.end());
  forEachSimdTarget([&](const std::string& target) {
    const BatchStats stats = checkBatchEqualsScalar(pool, "resting spheres on " + target);
    EXPECT_EQ(stats.sphereFiltered + stats.sphereExactOnly, 6000u) << target;
    EXPECT_GT(stats.sphereExactOnly, 2000u) << target;                     // the stretches run
    EXPECT_GT(stats.sphereFiltered, 3000u - kMaxBypassForTest) << target;  // and end
    EXPECT_LT(stats.sphereRefined + stats.sphereUndecided, 3000u + kMaxBypassForTest)
        << target;  // float: the clear ones
  });
  int hits = 0;
  for (std::size_t i = 0; i < 6000; i += 2) hits += collides(pool[i], pool[i + 1]) ? 1 : 0;
  EXPECT_GT(hits, 1000);  // both verdicts are well represented among the resting spheres
  EXPECT_LT(hits, 2000);
}

TEST(Batch, SphereFilterDecidesClearSpherePairs) {
  // Every pair is clear by far more than the filter's bound, so it must decide all but a few.
  const BatchStats stats = checkBatchEqualsScalar(clearSpherePairs(1729, 4000), "clear sphere pairs");
  EXPECT_EQ(stats.sphereFiltered, 4000u);
  EXPECT_LT(stats.sphereRefined + stats.sphereUndecided, 40u);
}

TEST(Batch, MixedPairTypesInOneBatch) {
  // Pairs of every family interleaved, so boxes, spheres, capsules and bvhs share blocks and the
  // lanes of a block belong to scattered pairs.
  fw::cases::RandomSource draw(2718);
  const int families = static_cast<int>(fw::cases::familyNames().size());
  const BatchStats stats =
      expectBatchEqualsScalar(generatedPool(draw, 30000, [&](int i) { return i % families; }), "mixed families");
  EXPECT_GT(stats.filtered, 0u);
  EXPECT_LT(stats.filtered, 30000u);
}

TEST(Batch, SizesThatAreNotMultiplesOfTheLanes) {
  // Random pairs over a small pool of boxes and spheres, each size run through both entries.
  std::vector<PlacedCollider> pool;
  fw::cases::RandomSource draw(99);
  for (int i = 0; i < 64; ++i) {
    const glm::dvec3 centre = randomPoint(draw, 2);
    const glm::dvec3 half = randomHalfExtents(draw);
    pool.push_back(i % 8 == 7 ? PlacedCollider::place(Collider::sphere(glm::vec3(centre), 0.5f))
                              : PlacedCollider::place(box(half, randomRotation(draw), centre)));
  }
  const BoxBatch batch(pool);
  for (const std::size_t size :
       {std::size_t{0}, std::size_t{1}, std::size_t{15}, std::size_t{16}, std::size_t{17}, std::size_t{1000003}}) {
    std::vector<IndexPair> indexPairs(size);
    std::vector<PlacedPair> placedPairs(size);
    for (std::size_t i = 0; i < size; ++i) {
      indexPairs[i] = {static_cast<std::uint32_t>(draw.index(64)), static_cast<std::uint32_t>(draw.index(64))};
      placedPairs[i] = {&pool[indexPairs[i].a], &pool[indexPairs[i].b]};
    }
    const auto placedOut = std::make_unique<bool[]>(size + 1);
    const auto indexOut = std::make_unique<bool[]>(size + 1);
    collideBatch(placedPairs, std::span<bool>(placedOut.get(), size));
    collideBatch(batch, indexPairs, std::span<bool>(indexOut.get(), size));
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < size; ++i) {
      const bool expected = collides(*placedPairs[i].a, *placedPairs[i].b);
      wrong += (placedOut[i] != expected ? 1 : 0) + (indexOut[i] != expected ? 1 : 0);
    }
    EXPECT_EQ(wrong, 0u) << "size " << size;
  }
}

TEST(Batch, BadSpansAndIndicesThrow) {
  const std::vector<PlacedCollider> pool = {PlacedCollider::place(Collider::obb({-1, -1, -1}, {1, 1, 1})),
                                            PlacedCollider::place(Collider::sphere({0, 0, 0}, 1.0f))};
  const BoxBatch batch(pool);
  const std::vector<IndexPair> pairs = {{0, 1}, {1, 0}};
  const std::vector<PlacedPair> placedPairs = {{&pool[0], &pool[1]}, {&pool[1], &pool[0]}};
  bool out[3] = {};
  EXPECT_THROW(collideBatch(batch, pairs, std::span<bool>(out, 1)), fw::Error);
  EXPECT_THROW(collideBatch(placedPairs, std::span<bool>(out, 3)), fw::Error);
  const std::vector<IndexPair> outOfRange = {{0, 1}, {2, 0}};
  try {
    collideBatch(batch, outOfRange, std::span<bool>(out, 2));
    FAIL() << "an index past the batch was accepted";
  } catch (const fw::Error& e) {
    EXPECT_NE(std::string(e.what()).find("pair 1 names collider 2 of a batch of 2"), std::string::npos) << e.what();
  }
  collideBatch(batch, pairs, std::span<bool>(out, 2));
  EXPECT_TRUE(out[0]);
  EXPECT_TRUE(out[1]);
}

}  // namespace
