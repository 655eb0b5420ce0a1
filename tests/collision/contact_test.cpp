// fw::collision::contact: hand-computed contacts, the exact contact oracle on every generator
// family, and properties without an oracle (mirror symmetry, the verdict, touching after the
// push-out, a grown b is at least as deep, witness points on the surfaces).
#include "contact_checks.hpp"
#include "fw/cases/cases.hpp"
#include "fw/cases/exact_scale.hpp"

#include "fw/collision/collider.hpp"
#include "fw/collision/contact.hpp"
#include "oracle/cgal/contact.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <optional>
#include <string>

namespace {

using fw::cases::Case;
using fw::collision::Collider;
using fw::collision::Contact;
using fw::collision::contact;

using contact_checks::expectVec;
using contact_checks::sameBits;

TEST(ContactHand, AxisAlignedBoxesOverlapAlongTheLeastAxis) {
  const Collider a = Collider::aabb({-1, -1, -1}, {1, 1, 1});
  const Collider b = Collider::aabb({0.5f, -0.5f, -0.5f}, {2.5f, 0.5f, 0.5f});
  const Contact c = contact(a, b);
  ASSERT_TRUE(c.overlap);
  EXPECT_NEAR(c.depth, 0.5, 1e-12);
  expectVec(c.normal, {1, 0, 0});
  EXPECT_NEAR(c.pointA.x, 1.0, 1e-9);
  EXPECT_NEAR(c.pointB.x, 0.5, 1e-9);
  EXPECT_LE(std::abs(c.pointA.y), 0.5 + 1e-9);  // in the contact face
  const Contact m = contact(b, a);
  EXPECT_NEAR(m.depth, 0.5, 1e-12);
  expectVec(m.normal, {-1, 0, 0});
}

TEST(ContactHand, ObbsAreSeparatedByTheirGap) {
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0, 0, 1));
  const Collider a = Collider::obb({-1, -1, -1}, {1, 1, 1}, turn);
  const Collider b = Collider::obb({-1, -1, -1}, {1, 1, 1}, glm::translate(glm::mat4(1.0f), {0, 0, 2.25f}) * turn);
  const Contact c = contact(a, b);
  ASSERT_FALSE(c.overlap);
  EXPECT_NEAR(c.distance, 0.25, 1e-6);
  expectVec(c.normal, {0, 0, 1}, 1e-6);
}

TEST(ContactHand, SpheresOverlapAndSeparateAlongTheirCentres) {
  const Collider a = Collider::sphere({0, 0, 0}, 1.0f);
  const Contact c = contact(a, Collider::sphere({1.5f, 0, 0}, 1.0f));
  ASSERT_TRUE(c.overlap);
  EXPECT_NEAR(c.depth, 0.5, 1e-12);
  expectVec(c.normal, {1, 0, 0});
  expectVec(c.pointA, {1, 0, 0});
  expectVec(c.pointB, {0.5, 0, 0});
  const Contact far = contact(a, Collider::sphere({0, 3, 0}, 0.5f));
  ASSERT_FALSE(far.overlap);
  EXPECT_NEAR(far.distance, 1.5, 1e-12);
  expectVec(far.normal, {0, 1, 0});
  expectVec(far.pointB, {0, 2.5, 0});
}

TEST(ContactHand, CrossedCapsulesOverlapAlongTheCommonPerpendicular) {
  const Collider a = Collider::capsule({-2, 0, 0}, {2, 0, 0}, 1.0f);
  const Collider b = Collider::capsule({0, -2, 1.5f}, {0, 2, 1.5f}, 1.0f);
  const Contact c = contact(a, b);
  ASSERT_TRUE(c.overlap);
  EXPECT_NEAR(c.depth, 0.5, 1e-12);
  expectVec(c.normal, {0, 0, 1});
  expectVec(c.pointA, {0, 0, 1});
  expectVec(c.pointB, {0, 0, 0.5});
  // The cores cross: depth r1 + r2 along the normal of their common plane.
  const Contact crossing = contact(a, Collider::capsule({0, -2, 0}, {0, 2, 0}, 1.0f));
  EXPECT_NEAR(crossing.depth, 2.0, 1e-12);
  EXPECT_NEAR(std::abs(crossing.normal.z), 1.0, 1e-12);
}

TEST(ContactHand, SphereInsideABoxLeavesThroughTheNearestFace) {
  const Collider box = Collider::obb({-2, -1, -3}, {2, 1, 3});
  const Contact c = contact(box, Collider::sphere({0.5f, 0.75f, 0}, 0.5f));
  ASSERT_TRUE(c.overlap);
  EXPECT_NEAR(c.depth, 0.75, 1e-12);  // 1 - 0.75 + 0.5
  expectVec(c.normal, {0, 1, 0});
  expectVec(c.pointA, {0.5, 1, 0}, 1e-9);
  expectVec(c.pointB, {0.5, 0.25, 0}, 1e-9);
}

TEST(ContactHand, BvhAnswersWithItsDeepestLeafPair) {
  const Collider tree = Collider::bvh({Collider::sphere({0, 0, 0}, 1.0f), Collider::sphere({3, 0, 0}, 1.0f)});
  const Contact c = contact(tree, Collider::sphere({3, 1.5f, 0}, 1.0f));
  ASSERT_TRUE(c.overlap);
  EXPECT_NEAR(c.depth, 0.5, 1e-12);
  const Contact none = contact(Collider::bvh({}), tree);
  EXPECT_FALSE(none.overlap);
  EXPECT_TRUE(std::isinf(none.distance));
}

/// Judges `count` cases of every generator family against the contact oracle; the overlap flag
/// must be the verdict, contact(b, a) the mirror of contact(a, b).
TEST(ContactOracle, EveryFamilyIsRightOutsideTheBand) {
  fw::cases::RandomSource draw(2401);
  int judged = 0, colliding = 0;
  for (const auto& [name, family] : fw::cases::generatedFamilies()) {
    // The cylinder families few times: their oracle hulls two prisms per pair (cylinder_test.cpp has more).
    const int count = name.rfind("cylinder_", 0) == 0 ? 6 : 60;
    for (int i = 0; i < count; ++i) {
      const Case k = fw::cases::generateCase(draw, family);
      const Contact c = fw::cases::contactAtScale(k);
      const Case scaled = fw::cases::applyScale(k);
      ASSERT_EQ(c.overlap, fw::collision::collidesWith(scaled.a, scaled.b)) << fw::cases::formatCase(k);
      ASSERT_TRUE(sameBits(contact(scaled.b, scaled.a), fw::collision::mirrored(contact(scaled.a, scaled.b))))
          << fw::cases::formatCase(k);
      const oracle::cgal::ContactJudgement j = oracle::cgal::judgeContact(k.a, k.b, c);
      EXPECT_FALSE(j.wrong) << name << ": " << fw::cases::formatCase(k) << "\n  separation " << c.separation()
                            << " exact " << j.exact.separation << " normal excess " << j.normalExcess << " delta "
                            << j.exact.verdict.delta;
      ++judged;
      colliding += c.overlap ? 1 : 0;
    }
  }
  // Not all one kind: the check must have judged both depths and distances.
  EXPECT_GT(colliding, judged / 5);
  EXPECT_LT(colliding, judged * 4 / 5);
}

// The judge is not blind: a tilted normal or a wrong depth on a plain pair is wrong.
TEST(ContactOracle, JudgesATiltedNormalAndAWrongDepthWrong) {
  const Collider a = Collider::obb({-1, -1, -1}, {1, 1, 1});
  const Collider b = Collider::obb({-1, -1, -1}, {1, 1, 1}, glm::translate(glm::mat4(1.0f), {1.5f, 0.25f, 0}));
  const Contact c = contact(a, b);
  EXPECT_FALSE(oracle::cgal::judgeContact(a, b, c).wrong);
  Contact tilted = c;
  tilted.normal = glm::normalize(c.normal + glm::dvec3(0, 0.01, 0));
  EXPECT_TRUE(oracle::cgal::judgeContact(a, b, tilted).wrong);
  Contact deeper = c;
  deeper.depth += 1e-3;
  EXPECT_TRUE(oracle::cgal::judgeContact(a, b, deeper).wrong);
  Contact flipped = c;
  flipped.overlap = false;
  EXPECT_TRUE(oracle::cgal::judgeContact(a, b, flipped).verdictWrong);
}

TEST(ContactManifold, BoxRestingOnABoxFaceTouchesAtItsFourBottomCorners) {
  const Collider floor = Collider::aabb({-2, -2, -1}, {2, 2, 1});
  const glm::mat4 placeB =
      glm::translate(glm::mat4(1.0f), {0.25f, 0, 0.9f}) * glm::rotate(glm::mat4(1.0f), 0.3f, {0, 0, 1});
  const Collider box = Collider::obb({-0.5f, -0.5f, 0}, {0.5f, 0.5f, 1}, placeB);
  const fw::collision::Manifold m = fw::collision::contactManifold(fw::collision::PlacedCollider::place(floor),
                                                                   fw::collision::PlacedCollider::place(box));
  ASSERT_TRUE(m.contact.overlap);
  ASSERT_EQ(m.count, 4);
  expectVec(m.contact.normal, {0, 0, 1}, 1e-9);
  for (int i = 0; i < m.count; ++i) {
    EXPECT_NEAR(m.points[i].depth, 0.1, 1e-6);
    EXPECT_NEAR(m.points[i].pointA.z, 1.0, 1e-6);
    EXPECT_NEAR(m.points[i].pointB.z, 0.9, 1e-6);
    // A bottom corner of b: sqrt(0.5) from its axis.
    EXPECT_NEAR(glm::length(glm::dvec2(m.points[i].pointB) - glm::dvec2(0.25, 0)), std::sqrt(0.5), 1e-6);
    for (int j = 0; j < i; ++j) EXPECT_NE(m.points[i].feature, m.points[j].feature);
  }
}

TEST(ContactManifold, OverhangingBoxIsClippedToTheReferenceFace) {
  const Collider floor = Collider::aabb({-1, -1, -1}, {1, 1, 1});
  const Collider box = Collider::obb({0.5f, -0.5f, 0.95f}, {2.5f, 0.5f, 2});
  const fw::collision::Manifold m = fw::collision::contactManifold(fw::collision::PlacedCollider::place(floor),
                                                                   fw::collision::PlacedCollider::place(box));
  ASSERT_EQ(m.count, 4);
  for (int i = 0; i < m.count; ++i) {
    EXPECT_NEAR(m.points[i].depth, 0.05, 1e-6);
    EXPECT_LE(m.points[i].pointA.x, 1.0 + 1e-9);  // inside the floor's top face
    EXPECT_GE(m.points[i].pointA.x, 0.5 - 1e-9);
  }
}

TEST(ContactManifold, EveryPointLiesOnBothSurfacesAtItsDepth) {
  fw::cases::RandomSource draw(2403);
  int faceContacts = 0;
  for (const auto& [name, family] : fw::cases::generatedFamilies()) {
    if (name == "tiny_scale" || name == "huge_scale") continue;
    for (int i = 0; i < 80; ++i) {
      const Case k = fw::cases::generateCase(draw, family);
      const fw::collision::Manifold m = fw::collision::contactManifold(fw::collision::PlacedCollider::place(k.a),
                                                                       fw::collision::PlacedCollider::place(k.b));
      if (m.count < 2) continue;
      ++faceContacts;
      const double delta = oracle::cgal::judge(k.a, k.b).delta;
      for (int p = 0; p < m.count; ++p) {
        const fw::collision::ManifoldPoint& q = m.points[p];
        EXPECT_GE(q.depth, -2.0 * delta);
        EXPECT_LE(q.depth, m.contact.depth + 2.0 * delta) << fw::cases::formatCase(k);
        EXPECT_LE(glm::length(q.pointA - q.pointB - q.depth * m.contact.normal), 2.0 * delta);
        const double onA = oracle::cgal::exactContact(Collider::point(glm::vec3(q.pointA)), k.a).separation;
        const double onB = oracle::cgal::exactContact(Collider::point(glm::vec3(q.pointB)), k.b).separation;
        EXPECT_LE(std::abs(onA), 2.0 * delta) << name << ": " << fw::cases::formatCase(k);
        EXPECT_LE(std::abs(onB), 2.0 * delta) << name << ": " << fw::cases::formatCase(k);
      }
    }
  }
  EXPECT_GT(faceContacts, 10);
}

/// The collider moved by t (its top-level world matrix, in float).
Collider moved(Collider c, const glm::dvec3& t) {
  c.world = glm::translate(glm::mat4(1.0f), glm::vec3(t)) * c.world;
  return c;
}

/// The collider grown to a superset of itself (radius or box extents times 1.1), nullopt for a point.
std::optional<Collider> grown(Collider c) {
  switch (c.type) {
    case fw::collision::ShapeType::Sphere: c.params[3] *= 1.1f; return c;
    case fw::collision::ShapeType::Capsule: c.params[6] *= 1.1f; return c;
    case fw::collision::ShapeType::Aabb:
    case fw::collision::ShapeType::Obb:
      for (int i = 0; i < 3; ++i) {
        const float centre = 0.5f * (c.params[i] + c.params[i + 3]), half = 0.55f * (c.params[i + 3] - c.params[i]);
        c.params[i] = std::min(c.params[i], centre - half);
        c.params[i + 3] = std::max(c.params[i + 3], centre + half);
      }
      return c;
    default: return std::nullopt;
  }
}

/// How far 0 lies outside the oracle's interval [separation - bracket, separation] (the bracket is a
/// cylinder's, 0 for exact shapes).
double offBracket(const oracle::cgal::ExactContact& e) {
  if (e.separation < 0.0) return -e.separation;
  return std::max(0.0, e.separation - e.bracket);
}

TEST(ContactProperties, PushingOutTouchesGrowingDeepensWitnessesOnTheSurfaces) {
  fw::cases::RandomSource draw(2402);
  int checked = 0;
  for (const auto& [name, family] : fw::cases::generatedFamilies()) {
    if (name == "tiny_scale" || name == "huge_scale") continue;
    // The cylinder families few times: their oracle hulls two prisms per pair (cylinder_test.cpp has more).
    const int count = name.rfind("cylinder_", 0) == 0 ? 4 : 40;
    for (int i = 0; i < count; ++i) {
      const Case k = fw::cases::generateCase(draw, family);
      const Contact c = contact(k.a, k.b);
      if (!c.overlap || !(c.depth > 0.0) || k.b.type == fw::collision::ShapeType::Bvh) continue;
      const double delta = oracle::cgal::judge(k.a, k.b).delta;
      // Pushed out by depth along the normal: touching, within the band (a bvh's other leaf pairs
      // may still overlap: only leaf pairs are pushed).
      if (k.a.type != fw::collision::ShapeType::Bvh) {
        const double out = offBracket(oracle::cgal::exactContact(k.a, moved(k.b, c.depth * c.normal)));
        EXPECT_LE(out, 2.0 * delta) << name << ": " << fw::cases::formatCase(k);
      }
      // b grown (a superset): at least as deep (the depth is monotone under inclusion).
      if (const std::optional<Collider> big = grown(k.b)) {
        EXPECT_GE(contact(k.a, *big).depth, c.depth - 2.0 * delta) << fw::cases::formatCase(k);
      }
      // Each witness point on its shape's surface: a point there is within the band of touching.
      if (k.a.type != fw::collision::ShapeType::Bvh) {
        const double onA = offBracket(oracle::cgal::exactContact(Collider::point(glm::vec3(c.pointA)), k.a));
        EXPECT_LE(onA, 2.0 * delta) << "pointA " << fw::cases::formatCase(k);
      }
      const double onB = offBracket(oracle::cgal::exactContact(Collider::point(glm::vec3(c.pointB)), k.b));
      EXPECT_LE(onB, 2.0 * delta) << "pointB " << fw::cases::formatCase(k);
      // And they are depth apart along the normal.
      EXPECT_LE(glm::length(c.pointA - c.pointB - c.depth * c.normal), 2.0 * delta);
      ++checked;
    }
  }
  EXPECT_GT(checked, 100);
}

}  // namespace
