// PlacedCollider, collides() and collideBatch(): the placed path gives collidesWith's verdicts bit
// for bit (same placement, same canonical order) on every generator family, extreme ones included,
// in both orders; placing is the checked entry (invalid input throws, naming the problem); a placed
// bvh collides iff one of its leaves does.
#include "fw/cases/cases.hpp"

#include "fw/base/error.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/placed.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace fw::collision;

/// Every family (the extreme ones too: magnitudes near the float limit, deep bvh chains).
int familyCount() { return static_cast<int>(fw::cases::familyNames().size() + fw::cases::extremeFamilyNames().size()); }

class PlacedFamilies : public ::testing::TestWithParam<int> {};

TEST_P(PlacedFamilies, CollidesGivesCollidesWithsVerdictInBothOrders) {
  const int family = GetParam();
  fw::cases::RandomSource draw(500 + static_cast<std::uint64_t>(family));
  const int count = family < static_cast<int>(fw::cases::familyNames().size()) ? 6000 : 300;
  int hits = 0;
  for (int i = 0; i < count; ++i) {
    const fw::cases::Case c = fw::cases::generateCase(draw, family);
    const bool expected = collidesWith(c.a, c.b);
    const PlacedCollider a = PlacedCollider::place(c.a), b = PlacedCollider::place(c.b);
    ASSERT_EQ(collides(a, b), expected) << fw::cases::formatCase(c);
    ASSERT_EQ(collides(b, a), expected) << fw::cases::formatCase(c);
    hits += expected ? 1 : 0;
  }
  // Both verdicts occur, so neither a constant answer nor a swapped one could pass.
  EXPECT_GT(hits, 0);
  EXPECT_LT(hits, count);
}

INSTANTIATE_TEST_SUITE_P(EveryFamily, PlacedFamilies, ::testing::Range(0, familyCount()));

TEST(Placed, PlacingIsTheCheckedEntry) {
  Collider nanParam = Collider::sphere({0, 0, 0}, 1.0f);
  nanParam.params[3] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW((void)PlacedCollider::place(nanParam), fw::Error);
  Collider notAffine = Collider::obb({-1, -1, -1}, {1, 1, 1});
  notAffine.world[0][3] = 0.5f;
  EXPECT_THROW((void)PlacedCollider::place(notAffine), fw::Error);
  Collider badLeaf = Collider::bvh({Collider::aabb({1, 1, 1}, {0, 0, 0})});  // min > max
  try {
    (void)PlacedCollider::place(badLeaf);
    FAIL() << "an invalid leaf was placed";
  } catch (const fw::Error& e) {
    EXPECT_NE(std::string(e.what()).find("min > max"), std::string::npos) << e.what();
  }
  glm::dmat4 infinite(1.0);
  infinite[3][0] = std::numeric_limits<double>::infinity();
  EXPECT_THROW((void)PlacedCollider::place(Collider::point({0, 0, 0}), infinite), fw::Error);
}

TEST(Placed, BvhCollidesIffALeafDoes) {
  const Collider far = Collider::sphere({100, 0, 0}, 1.0f);
  const Collider near = Collider::obb({-1, -1, -1}, {1, 1, 1}, glm::rotate(glm::mat4(1.0f), 0.3f, glm::vec3(0, 1, 0)));
  const Collider tree = Collider::bvh({far, Collider::bvh({near})});
  const PlacedCollider placedTree = PlacedCollider::place(tree);
  ASSERT_EQ(placedTree.type(), ShapeType::Bvh);
  ASSERT_EQ(placedTree.leaves().size(), 2u);
  const Collider probeNear = Collider::point({0.5f, 0.5f, 0.5f});
  const Collider probeFar = Collider::point({50, 0, 0});
  EXPECT_TRUE(collides(placedTree, PlacedCollider::place(probeNear)));
  EXPECT_FALSE(collides(placedTree, PlacedCollider::place(probeFar)));
  EXPECT_EQ(collides(placedTree, placedTree), collidesWith(tree, tree));
  const PlacedCollider empty = PlacedCollider::place(Collider::bvh({}));
  EXPECT_FALSE(collides(empty, PlacedCollider::place(probeNear)));
  EXPECT_FALSE(collides(empty, empty));
}

TEST(Placed, BatchGivesTheScalarVerdicts) {
  fw::cases::RandomSource draw(77);
  std::vector<PlacedCollider> placed;
  std::vector<fw::cases::Case> cases;
  for (int i = 0; i < 4000; ++i) {
    cases.push_back(fw::cases::generateCase(draw, i % static_cast<int>(fw::cases::familyNames().size())));
    placed.push_back(PlacedCollider::place(cases.back().a));
    placed.push_back(PlacedCollider::place(cases.back().b));
  }
  std::vector<PlacedPair> pairs;
  for (std::size_t i = 0; i < cases.size(); ++i) pairs.push_back({&placed[2 * i], &placed[2 * i + 1]});
  const auto out = std::make_unique<bool[]>(pairs.size());
  collideBatch(pairs, std::span<bool>(out.get(), pairs.size()));
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    ASSERT_EQ(out[i], collidesWith(cases[i].a, cases[i].b)) << fw::cases::formatCase(cases[i]);
  }
  EXPECT_THROW(collideBatch(pairs, std::span<bool>(out.get(), pairs.size() - 1)), fw::Error);
}

}  // namespace
