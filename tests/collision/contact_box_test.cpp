// Box-box and capsule-box contacts by closed forms (framework/collision/src/contact_box.cpp):
// hand-computed edge-edge, vertex-vertex and capsule cases, and the generated box and capsule-box
// pairs of every family judged by the exact contact oracle to well inside the band, with the
// mirror, the verdict and penetration() checked beside them.
#include "contact_checks.hpp"
#include "fw/cases/cases.hpp"
#include "fw/cases/exact_scale.hpp"

#include "fw/collision/collider.hpp"
#include "fw/collision/contact.hpp"
#include "oracle/cgal/contact.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace {

using fw::cases::Case;
using fw::collision::Collider;
using fw::collision::Contact;
using fw::collision::contact;
using fw::collision::PlacedCollider;
using fw::collision::ShapeType;

using contact_checks::expectVec;
using contact_checks::sameBits;

const float kQuarterTurn = 0.25f * 3.14159265358979f;

/// A cube of half edge 1 turned 45 degrees about x: its top edge runs along x at z = sqrt(2).
Collider ridgeAlongX() {
  return Collider::obb({-1, -1, -1}, {1, 1, 1}, glm::rotate(glm::mat4(1.0f), kQuarterTurn, {1, 0, 0}));
}

/// The same cube turned about y and lifted by h: its bottom edge runs along y at z = h - sqrt(2).
Collider ridgeAlongY(float h) {
  return Collider::obb(
      {-1, -1, -1}, {1, 1, 1},
      glm::translate(glm::mat4(1.0f), {0, 0, h}) * glm::rotate(glm::mat4(1.0f), kQuarterTurn, {0, 1, 0}));
}

TEST(ContactBox, CrossedEdgesOverlapAlongTheirCommonPerpendicular) {
  const double root2 = std::sqrt(2.0);
  const Contact c = contact(ridgeAlongX(), ridgeAlongY(2.7f));
  ASSERT_TRUE(c.overlap);
  EXPECT_NEAR(c.depth, 2.0 * root2 - 2.7, 1e-6);
  expectVec(c.normal, {0, 0, 1}, 1e-6);
  expectVec(c.pointA, {0, 0, root2}, 1e-6);        // on a's ridge
  expectVec(c.pointB, {0, 0, 2.7 - root2}, 1e-6);  // on b's ridge, inside a
}

TEST(ContactBox, CrossedEdgesApartAreTheirGapApart) {
  const double root2 = std::sqrt(2.0);
  const Contact c = contact(ridgeAlongX(), ridgeAlongY(3.0f));
  ASSERT_FALSE(c.overlap);
  EXPECT_NEAR(c.distance, 3.0 - 2.0 * root2, 1e-6);
  expectVec(c.normal, {0, 0, 1}, 1e-6);
  expectVec(c.pointA, {0, 0, root2}, 1e-6);
  expectVec(c.pointB, {0, 0, 3.0 - root2}, 1e-6);
}

TEST(ContactBox, CornerToCornerIsTheCornersDistance) {
  // No face or edge pair holds the nearest points: the alternating clamps find the corners.
  const Contact c = contact(Collider::aabb({-1, -1, -1}, {1, 1, 1}), Collider::aabb({2, 2, 2}, {3, 3, 3}));
  ASSERT_FALSE(c.overlap);
  EXPECT_NEAR(c.distance, std::sqrt(3.0), 1e-12);
  expectVec(c.pointA, {1, 1, 1}, 1e-12);
  expectVec(c.pointB, {2, 2, 2}, 1e-12);
  expectVec(c.normal, glm::dvec3(1.0) / std::sqrt(3.0), 1e-12);
}

TEST(ContactBox, CapsuleAboveAFaceAndBesideAnEdge) {
  const Collider box = Collider::aabb({-1, -1, -1}, {1, 1, 1});
  const Contact above = contact(box, Collider::capsule({-0.5f, 0, 1.5f}, {0.5f, 0, 1.5f}, 0.25f));
  ASSERT_FALSE(above.overlap);
  EXPECT_NEAR(above.distance, 0.25, 1e-7);
  expectVec(above.normal, {0, 0, 1}, 1e-12);
  EXPECT_NEAR(above.pointA.z, 1.0, 1e-12);
  EXPECT_NEAR(above.pointB.z, 1.25, 1e-7);
  EXPECT_LE(std::abs(above.pointA.x), 0.5 + 1e-12);  // under the segment
  // Parallel to the box's edge (1, y, 1): the nearest points are across that edge, along (1, 0, 1).
  const Contact beside = contact(box, Collider::capsule({2, -1, 2}, {2, 1, 2}, 0.5f));
  ASSERT_FALSE(beside.overlap);
  EXPECT_NEAR(beside.distance, std::sqrt(2.0) - 0.5, 1e-7);
  expectVec(beside.normal, glm::dvec3(1, 0, 1) / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(beside.pointA.x, 1.0, 1e-12);
  EXPECT_NEAR(beside.pointA.z, 1.0, 1e-12);
  // Sunk into the top face by 0.5: the capsule's lowest line is 0.5 below it.
  const Contact sunk = contact(box, Collider::capsule({-0.5f, 0, 1.0f}, {0.5f, 0, 1.0f}, 1.0f));
  ASSERT_TRUE(sunk.overlap);
  EXPECT_NEAR(sunk.depth, 1.0, 1e-7);
  expectVec(sunk.normal, {0, 0, 1}, 1e-12);
  EXPECT_NEAR(sunk.pointB.z, 0.0, 1e-7);
}

bool boxOrCapsule(const Collider& c) {
  return c.type == ShapeType::Aabb || c.type == ShapeType::Obb || c.type == ShapeType::Capsule;
}

/// Box-box and capsule-box pairs of every family: separation within 1e-4 delta of the exact one
/// (outside 0.2 delta of touching, where the verdict may zero it), the normal's excess within the
/// band, the verdict robust's, the mirror bit-exact, penetration() the contact or nothing.
TEST(ContactBox, GeneratedBoxAndCapsulePairsAreExactToWellInsideTheBand) {
  fw::cases::RandomSource draw(2403);
  int judged = 0, colliding = 0, tight = 0;
  for (const auto& [name, family] : fw::cases::generatedFamilies()) {
    for (int i = 0; i < 600; ++i) {
      const Case k = fw::cases::generateCase(draw, family);
      if (!boxOrCapsule(k.a) || !boxOrCapsule(k.b) ||
          (k.a.type == ShapeType::Capsule && k.b.type == ShapeType::Capsule))
        continue;
      const Case scaled = fw::cases::applyScale(k);
      const Contact c = fw::cases::contactAtScale(k);
      ASSERT_EQ(c.overlap, fw::collision::collidesWith(scaled.a, scaled.b)) << fw::cases::formatCase(k);
      const Contact ab = contact(scaled.a, scaled.b);
      ASSERT_TRUE(sameBits(contact(scaled.b, scaled.a), fw::collision::mirrored(ab))) << fw::cases::formatCase(k);
      const std::optional<Contact> p =
          fw::collision::penetration(PlacedCollider::place(scaled.a), PlacedCollider::place(scaled.b));
      ASSERT_EQ(p.has_value(), ab.overlap) << fw::cases::formatCase(k);
      if (p) {
        EXPECT_TRUE(sameBits(*p, ab)) << fw::cases::formatCase(k);
      }
      const oracle::cgal::ContactJudgement j = oracle::cgal::judgeContact(k.a, k.b, c);
      EXPECT_FALSE(j.wrong) << name << ": " << fw::cases::formatCase(k);
      const double delta = j.exact.verdict.delta;
      if (std::abs(j.exact.separation) > 0.2 * delta) {
        EXPECT_LE(std::abs(c.separation() - j.exact.separation), 1e-4 * delta)
            << name << ": " << fw::cases::formatCase(k) << "\n  separation " << c.separation() << " exact "
            << j.exact.separation;
        ++tight;
      }
      ++judged;
      colliding += c.overlap ? 1 : 0;
    }
  }
  EXPECT_GT(judged, 1000);
  EXPECT_GT(tight, judged / 2);
  EXPECT_GT(colliding, judged / 5);
  EXPECT_LT(colliding, judged * 4 / 5);
}

}  // namespace
