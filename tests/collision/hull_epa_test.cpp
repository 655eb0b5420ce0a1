// Hull–hull contacts by GJK and the certified EPA (src/hull_epa.cpp): hand-computed depths of hull
// cubes and an octahedron (also rotated), and deep, shallow and near-parallel random hull pairs
// judged by the exact oracle (depth and normal within the band), with the bit-exact mirror; the
// SIMD supports (src/hull_support.cpp) give the same contacts on every target.
#include "contact_checks.hpp"

#include "fw/cases/cases.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/contact.hpp"
#include "fw/collision/shape_codec.hpp"
#include "oracle/cgal/contact.hpp"

#include <gtest/gtest.h>
#include <hwy/targets.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace {

using contact_checks::expectVec;
using contact_checks::sameBits;
using fw::collision::Collider;
using fw::collision::Contact;

std::vector<glm::vec3> cube(float h) {
  std::vector<glm::vec3> p;
  for (int i = 0; i < 8; ++i) p.emplace_back(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
  return p;
}

std::vector<glm::vec3> octahedron() { return {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}; }

// Face–face: cube [-1, 1]^3 against the same cube moved by (1.5, 0.2, 0.1): depth 0.5 along +x,
// witnesses on a's face x = 1 and b's face x = 0.5. Vertex–face: the octahedron's top vertex
// (0, 0, 1) inside the cube whose bottom face is z = 0.8: depth 0.2 along +z. Both again under one
// rotation of the whole pair (depth the same, normal rotated).
TEST(HullEpa, CubesAndAnOctahedronHaveTheirHandComputedDepths) {
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 2, 3)));
  for (const glm::mat4& world : {glm::mat4(1.0f), turn}) {
    const glm::dmat3 r(world);
    const Collider a = Collider::convexHull(cube(1), world);
    const Collider b = Collider::convexHull(cube(1), world * glm::translate(glm::mat4(1.0f), {1.5f, 0.2f, 0.1f}));
    const Contact c = fw::collision::contact(a, b);
    ASSERT_TRUE(c.overlap);
    EXPECT_NEAR(c.depth, 0.5, 1e-6);
    expectVec(c.normal, r * glm::dvec3(1, 0, 0), 1e-6);
    EXPECT_NEAR((glm::transpose(r) * c.pointA).x, 1.0, 1e-6);
    EXPECT_NEAR((glm::transpose(r) * c.pointB).x, 0.5, 1e-6);
    const Collider o = Collider::convexHull(octahedron(), world);
    const Collider top = Collider::convexHull(cube(1), world * glm::translate(glm::mat4(1.0f), {0.1f, -0.2f, 1.8f}));
    const Contact v = fw::collision::contact(o, top);
    ASSERT_TRUE(v.overlap);
    EXPECT_NEAR(v.depth, 0.2, 1e-6);
    expectVec(v.normal, r * glm::dvec3(0, 0, 1), 1e-6);
    expectVec(v.pointA, r * glm::dvec3(0, 0, 1), 1e-6);
  }
}

/// n points near an ellipsoid of half axes (sx, sy, sz).
std::vector<glm::vec3> blob(fw::cases::RandomSource& d, int n, glm::vec3 size) {
  std::vector<glm::vec3> p;
  while (static_cast<int>(p.size()) < n) {
    const glm::dvec3 u(d.uniform(-1, 1), d.uniform(-1, 1), d.uniform(-1, 1));
    if (glm::dot(u, u) < 0.05 || glm::dot(u, u) > 1.0) continue;
    p.push_back(glm::vec3(glm::normalize(u) * d.uniform(0.85, 1.0)) * size);
  }
  return p;
}

glm::mat4 randomFrame(fw::cases::RandomSource& d, glm::vec3 at) {
  const glm::vec3 axis(d.uniform(-1, 1), d.uniform(-1, 1), d.uniform(-1, 1) + 1e-3);
  return glm::rotate(glm::translate(glm::mat4(1.0f), at), static_cast<float>(d.uniform(0, 6.28)), glm::normalize(axis));
}

/// The contact judged by the exact oracle, and its mirror bit-exact.
void expectRight(const Collider& a, const Collider& b) {
  const Contact ab = fw::collision::contact(a, b);
  const oracle::cgal::ContactJudgement j = oracle::cgal::judgeContact(a, b, ab);
  EXPECT_FALSE(j.wrong) << "separation error " << j.separationError << ", normal excess " << j.normalExcess
                        << ", delta " << j.exact.verdict.delta << ", depth " << ab.depth;
  if (fw::collision::encodeShape(a) != fw::collision::encodeShape(b)) {
    EXPECT_TRUE(sameBits(fw::collision::contact(b, a), fw::collision::mirrored(ab)));
  }
}

// Random hull pairs overlapping from deep (centres together) to grazing, and flat slabs resting
// face on face at angles down to 1e-6 (many near-tied facets of D, where EPA most often stalls and
// the separating-axis test takes over).
TEST(HullEpa, DeepShallowAndNearParallelPairsAreRightAgainstTheExactOracle) {
  fw::cases::RandomSource d(2413);
  int overlapping = 0;
  for (int i = 0; i < 60; ++i) {
    SCOPED_TRACE(i);
    const glm::vec3 sa(d.uniform(0.3, 1.5), d.uniform(0.3, 1.5), d.uniform(0.3, 1.5));
    const glm::vec3 sb(d.uniform(0.3, 1.5), d.uniform(0.3, 1.5), d.uniform(0.3, 1.5));
    const Collider a = Collider::convexHull(blob(d, 8 + d.index(24), sa), randomFrame(d, glm::vec3(0.0f)));
    const float reach = static_cast<float>(d.uniform(0.0, 1.6)) * (std::max({sa.x, sa.y, sa.z}) + 0.3f);
    const glm::vec3 dir = glm::normalize(glm::vec3(d.uniform(-1, 1), d.uniform(-1, 1), d.uniform(-1, 1) + 1e-3));
    const Collider b = Collider::convexHull(blob(d, 8 + d.index(24), sb), randomFrame(d, reach * dir));
    overlapping += fw::collision::contact(a, b).overlap ? 1 : 0;
    expectRight(a, b);
  }
  EXPECT_GT(overlapping, 30);
  for (int i = 0; i < 30; ++i) {
    SCOPED_TRACE(i);
    const double tilt = std::pow(10.0, -d.uniform(0, 6));
    const std::vector<glm::vec3> slab = {{-1, -1, -0.2f}, {1, -1, -0.2f}, {-1, 1, -0.2f}, {1, 1, -0.2f},
                                         {-1, -1, 0.2f},  {1, -1, 0.2f},  {-1, 1, 0.2f},  {1, 1, 0.2f}};
    const Collider a = Collider::convexHull(slab);
    const glm::mat4 world =
        glm::rotate(glm::translate(glm::mat4(1.0f),
                                   {static_cast<float>(d.uniform(-0.5, 0.5)), static_cast<float>(d.uniform(-0.5, 0.5)),
                                    static_cast<float>(0.4 - d.uniform(0.0, 0.05))}),
                    static_cast<float>(tilt), glm::normalize(glm::vec3(d.uniform(-1, 1), d.uniform(-1, 1), 0.0f)));
    std::vector<glm::vec3> small = slab;
    for (glm::vec3& v : small) v *= glm::vec3(0.6f, 0.6f, 1.0f);
    expectRight(a, Collider::convexHull(small, world));
  }
}

// Hull pairs of 5 to 40 points (so from fewer vertices than one block of support lanes to several
// blocks and a partial one), apart, touching and overlapping: every SIMD target Highway compiled the
// supports for that this CPU has gives the same contacts bit for bit (the supports are computed
// without FMA: the same vertex on every target), and they are right against the exact oracle.
TEST(HullEpa, EverySimdTargetGivesTheSameContactsAndTheyAreRight) {
  fw::cases::RandomSource d(977);
  std::vector<std::pair<Collider, Collider>> pairs;
  for (int i = 0; i < 36; ++i) {
    const glm::vec3 sa(d.uniform(0.4, 1.4), d.uniform(0.4, 1.4), d.uniform(0.4, 1.4));
    const glm::vec3 sb(d.uniform(0.4, 1.4), d.uniform(0.4, 1.4), d.uniform(0.4, 1.4));
    const float reach = static_cast<float>(d.uniform(0.0, 2.5)) * std::max({sa.x, sa.y, sa.z});
    const glm::vec3 dir = glm::normalize(glm::vec3(d.uniform(-1, 1), d.uniform(-1, 1), d.uniform(-1, 1) + 1e-3));
    pairs.emplace_back(Collider::convexHull(blob(d, 5 + i, sa), randomFrame(d, glm::vec3(0.0f))),
                       Collider::convexHull(blob(d, 40 - i, sb), randomFrame(d, reach * dir)));
  }
  const std::vector<std::int64_t> targets = hwy::SupportedAndGeneratedTargets();
  ASSERT_FALSE(targets.empty());
  std::vector<Contact> first;
  int overlapping = 0;
  for (const std::int64_t target : targets) {
    SCOPED_TRACE(hwy::TargetName(target));
    hwy::SetSupportedTargetsForTest(target);
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const Contact c = fw::collision::contact(pairs[i].first, pairs[i].second);
      if (first.size() < pairs.size()) {
        first.push_back(c);
        overlapping += c.overlap ? 1 : 0;
      } else {
        EXPECT_TRUE(sameBits(c, first[i])) << "pair " << i;
      }
    }
  }
  hwy::SetSupportedTargetsForTest(0);
  EXPECT_GT(overlapping, 8);
  EXPECT_LT(overlapping, 30);
  for (const auto& [a, b] : pairs) expectRight(a, b);
}

}  // namespace
