// Contact lines against fw::collision::contact's own output: each witness cross is centred on its
// witness point in its colour, the normal arrow runs from pointB along the normal for exactly the
// depth (so it ends on pointA) with four barbs leaning back from the tip, a separated contact draws
// nothing; ColliderShow keeps them after the tree, replaces and removes them, and leaves the
// colliders' lines alone.
#include "fw/debug/contact_lines.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/contact.hpp"
#include "fw/debug/collider_show.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <vector>

namespace {

using fw::collision::Collider;
using fw::collision::Contact;
using namespace fw::debug;

/// float rounding of world positions (every point is rounded to float once).
constexpr double kFloat = 1e-6;

void expectNear(const glm::vec3& got, const glm::dvec3& want, double tolerance = kFloat) {
  EXPECT_LT(glm::length(glm::dvec3(got) - want), tolerance * (1.0 + glm::length(want)))
      << got.x << " " << got.y << " " << got.z << " vs " << want.x << " " << want.y << " " << want.z;
}

/// A rotated box and a sphere sunk into its top face: a face contact with a tilted normal.
std::pair<Collider, Collider> overlappingPair() {
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), 0.4f, glm::normalize(glm::vec3(1, 2, 3)));
  return {Collider::obb({-1, -0.5f, -1}, {1, 0.5f, 1}, turn), Collider::sphere({0.2f, 0.9f, 0.1f}, 0.6f, turn)};
}

TEST(ContactLines, CrossesSitOnTheWitnessesAndTheArrowIsTheDepthAlongTheNormal) {
  const auto [a, b] = overlappingPair();
  const Contact c = fw::collision::contact(a, b);
  ASSERT_TRUE(c.overlap);
  // By hand: the sphere's lowest point is 0.9 - 0.6 = 0.3 above the box's centre plane, the top face
  // is at 0.5: depth 0.2 along the box's turned +y.
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), 0.4f, glm::normalize(glm::vec3(1, 2, 3)));
  EXPECT_NEAR(c.depth, 0.2, 1e-6);
  expectNear(glm::vec3(c.normal), glm::dvec3(turn * glm::vec4(0, 1, 0, 0)), 1e-6);
  const Palette palette;
  const ContactStyle style{0.07, 0.3};
  std::vector<LineVertex> lines;
  appendContact(lines, c, palette, style);
  ASSERT_EQ(lines.size(), 2u * (3 + 3 + 1 + 4));
  for (const LineVertex& v : lines) EXPECT_EQ(v.tag, kContactTag);
  // Crosses: three axis segments of half arm crossHalf centred on the witness, in its colour.
  const std::pair<glm::dvec3, std::uint32_t> crosses[] = {{c.pointA, palette.witnessA}, {c.pointB, palette.witnessB}};
  for (int k = 0; k < 2; ++k) {
    for (int axis = 0; axis < 3; ++axis) {
      const LineVertex& p = lines[static_cast<std::size_t>(6 * k + 2 * axis)];
      const LineVertex& q = lines[static_cast<std::size_t>(6 * k + 2 * axis + 1)];
      glm::dvec3 arm(0.0);
      arm[axis] = style.crossHalf;
      expectNear(p.position, crosses[k].first - arm);
      expectNear(q.position, crosses[k].first + arm);
      EXPECT_EQ(p.rgba8, crosses[k].second);
      EXPECT_EQ(q.rgba8, crosses[k].second);
    }
  }
  // The shaft: from pointB, depth long along the normal, ending on pointA.
  const LineVertex& from = lines[12];
  const LineVertex& tip = lines[13];
  expectNear(from.position, c.pointB);
  expectNear(tip.position, c.pointB + c.depth * c.normal);
  expectNear(tip.position, c.pointA, 1e-5);
  EXPECT_NEAR(glm::length(glm::dvec3(tip.position) - glm::dvec3(from.position)), c.depth, 1e-5);
  EXPECT_EQ(from.rgba8, palette.normal);
  // The head: four barbs from the tip, each headFraction * depth back along the normal and as far
  // across it, in four directions 90 degrees apart.
  std::vector<glm::dvec3> across;
  for (int k = 0; k < 4; ++k) {
    const LineVertex& p = lines[static_cast<std::size_t>(14 + 2 * k)];
    const glm::dvec3 barb = glm::dvec3(lines[static_cast<std::size_t>(15 + 2 * k)].position) - glm::dvec3(p.position);
    expectNear(p.position, glm::dvec3(tip.position));
    EXPECT_NEAR(glm::dot(barb, c.normal), -style.headFraction * c.depth, 1e-5);
    const glm::dvec3 side = barb - glm::dot(barb, c.normal) * c.normal;
    EXPECT_NEAR(glm::length(side), style.headFraction * c.depth, 1e-5);
    across.push_back(side);
  }
  EXPECT_NEAR(glm::dot(across[0], across[1]), -glm::dot(across[0], across[0]), 1e-5);  // opposite
  EXPECT_NEAR(glm::dot(across[0], across[2]), 0.0, 1e-5);                              // square
}

TEST(ContactLines, SeparatedDrawsNothingAndZeroDepthHasNoHead) {
  const Collider a = Collider::sphere({0, 0, 0}, 1.0f), b = Collider::sphere({3, 0, 0}, 1.0f);
  const Contact apart = fw::collision::contact(a, b);
  ASSERT_FALSE(apart.overlap);
  std::vector<LineVertex> lines;
  appendContact(lines, apart, Palette{});
  EXPECT_TRUE(lines.empty());
  const Contact touching = fw::collision::contact(a, Collider::sphere({2, 0, 0}, 1.0f));
  ASSERT_TRUE(touching.overlap);
  appendContact(lines, touching, Palette{});
  EXPECT_EQ(lines.size(), 2u * (3 + 3 + 1));  // depth 0: the shaft is a point, no barbs
  expectNear(lines[12].position, touching.pointB);
  expectNear(lines[13].position, touching.pointB);
}

TEST(ContactLines, AcrossAxesAreUnitAndSquare) {
  for (const glm::dvec3& n : {glm::dvec3(0, 0, 1), glm::dvec3(1, 0, 0), glm::normalize(glm::dvec3(1, -2, 0.5))}) {
    const auto [u, v] = acrossAxes(n);
    EXPECT_NEAR(glm::length(u), 1.0, 1e-12);
    EXPECT_NEAR(glm::length(v), 1.0, 1e-12);
    EXPECT_NEAR(glm::dot(u, n), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(v, n), 0.0, 1e-12);
    EXPECT_NEAR(glm::dot(u, v), 0.0, 1e-12);
  }
}

TEST(ColliderShowContacts, ContactsFollowTheTreeAreReplacedAndRemovedAndLeaveCollidersAlone) {
  const auto [a, b] = overlappingPair();
  ColliderShow show;
  show.set(0, a);
  show.set(1, b);
  show.update();
  const std::vector<LineVertex> before(show.vertices().begin(), show.vertices().end());
  const LineRange beforeRanges[] = {show.range(0), show.range(1)};
  const Contact c = fw::collision::contact(a, b);
  const Contact apart = fw::collision::contact(a, Collider::point({9, 9, 9}));
  const Contact both[] = {c, apart};
  show.setContacts(both);
  show.update();
  std::vector<LineVertex> expected;
  appendContact(expected, c, Palette{});
  const LineRange r = show.contactRange();
  ASSERT_EQ(r.count, expected.size());  // the separated one draws nothing
  EXPECT_EQ(r.first, show.treeRange().end());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(show.vertices()[r.first + i].position, expected[i].position);
    EXPECT_EQ(show.vertices()[r.first + i].rgba8, expected[i].rgba8);
  }
  // The colliders' lines are the same, after the contacts.
  for (std::uint32_t id : {0u, 1u}) {
    const LineRange now = show.range(id), was = beforeRanges[id];
    ASSERT_EQ(now.count, was.count);
    EXPECT_GE(now.first, r.end());
    for (std::uint32_t k = 0; k < now.count; ++k)
      EXPECT_EQ(show.vertices()[now.first + k].position, before[was.first + k].position);
  }
  // Removed: the buffer is the colliders' again.
  show.setContacts({});
  show.update();
  EXPECT_EQ(show.contactRange().count, 0u);
  ASSERT_EQ(show.vertices().size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i) EXPECT_EQ(show.vertices()[i].position, before[i].position);
}

}  // namespace
