// Seeded random differential tests: robust against the exact oracle on every generator family
// (>= 100k pairs in all), with each family's hit rate bounded so no test passes on trivial data;
// symmetry; invariance under a shared rigid motion outside the band.
#include "fw/cases/cases.hpp"

#include "fw/collision/collider.hpp"
#include "oracle/cgal/oracle.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <string>

namespace {

using fw::collision::Collider;
using fw::collision::collidesWith;
using fw::collision::Impl;
using fw::cases::Case;

constexpr int kPairsPerFamily = 11200;  // x 9 families = 100800 pairs

class Differential : public ::testing::TestWithParam<int> {};

TEST_P(Differential, RobustAgreesWithOracleOutsideBand) {
  const int family = GetParam();
  fw::cases::Draw draw(1000 + static_cast<std::uint64_t>(family));
  int hits = 0, wrong = 0, band = 0;
  std::string firstWrong;
  for (int i = 0; i < kPairsPerFamily; ++i) {
    const Case c = fw::cases::generateCase(draw, family);
    const oracle::cgal::Verdict v = oracle::cgal::judge(c.a, c.b);
    const bool robust = collidesWith(c.a, c.b, Impl::Robust);
    hits += v.collides;
    band += v.inBand;
    if (robust != v.collides && !v.inBand) {
      if (++wrong == 1) firstWrong = fw::cases::formatCase(c);
    }
  }
  EXPECT_EQ(wrong, 0) << "first wrong case: " << firstWrong;
  const double rate = static_cast<double>(hits) / kPairsPerFamily;
  EXPECT_GE(rate, 0.2) << "hit rate too low for a meaningful test";
  EXPECT_LE(rate, 0.8) << "hit rate too high for a meaningful test";
  RecordProperty("hit_rate", std::to_string(rate));
  RecordProperty("in_band", std::to_string(band));
}

INSTANTIATE_TEST_SUITE_P(Families, Differential, ::testing::Range(0, 9),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return fw::cases::familyNames()[static_cast<std::size_t>(info.param)];
                         });

TEST(Symmetry, EveryOrderedPairGivesTheSameAnswer) {
  fw::cases::Draw draw(77);
  for (int i = 0; i < 20000; ++i) {
    const Case c = fw::cases::generateCase(draw, i % 9);
    for (Impl impl : {Impl::Robust, Impl::Legacy}) {
      ASSERT_EQ(collidesWith(c.a, c.b, impl), collidesWith(c.b, c.a, impl)) << fw::cases::formatCase(c);
    }
  }
}

TEST(RigidMotion, SharedRotationAndTranslationKeepTheVerdictOutsideBand) {
  fw::cases::Draw draw(99);
  int checked = 0;
  for (int i = 0; i < 4000; ++i) {
    Case c = fw::cases::generateCase(draw, i % 9);
    const oracle::cgal::Verdict before = oracle::cgal::judge(c.a, c.b);
    const glm::mat4 motion = glm::translate(glm::mat4(1.0f), glm::vec3(draw.uniform(-5, 5), draw.uniform(-5, 5), draw.uniform(-5, 5))) *
                             glm::rotate(glm::mat4(1.0f), static_cast<float>(draw.uniform(0, 6.28)), glm::normalize(glm::vec3(1, 2, 3)));
    c.a.world = motion * c.a.world;
    c.b.world = motion * c.b.world;
    const oracle::cgal::Verdict after = oracle::cgal::judge(c.a, c.b);
    // The float rounding of the moved matrices perturbs the shapes by far less than the band; aabbs
    // change shape under rotation (their world bounds), so they are excluded.
    if (before.inBand || after.inBand) continue;
    const bool hasAabb = fw::cases::formatCase(c).find("\"aabb\"") != std::string::npos;
    if (hasAabb) continue;
    ++checked;
    EXPECT_EQ(collidesWith(c.a, c.b), before.collides) << fw::cases::formatCase(c);
  }
  EXPECT_GT(checked, 1000);
}

}  // namespace
