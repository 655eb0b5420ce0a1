// Hand-made cases per pair type: face, edge and vertex contact, parallel faces, coincident, nested,
// flat, singular matrix, coordinates near 1e4, NaN/Inf rejection. Each expectation is checked both
// against the exact oracle (so the hand-made expectation is itself verified) and against robust.
#include "fw/base/error.hpp"
#include "fw/collision/collider.hpp"
#include "oracle/cgal/oracle.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <limits>

namespace {

using fw::collision::Collider;
using fw::collision::collidesWith;

const glm::mat4 kId(1.0f);
glm::mat4 translate(float x, float y, float z) { return glm::translate(kId, {x, y, z}); }
glm::mat4 rotate(float degrees, glm::vec3 axis) {
  return glm::rotate(kId, glm::radians(degrees), glm::normalize(axis));
}

/// Checks the expected verdict against the oracle and robust, both orders.
void expectVerdictAt(int line, const Collider& a, const Collider& b, bool expected) {
  SCOPED_TRACE(line);
  const oracle::cgal::Verdict v = oracle::cgal::judge(a, b);
  EXPECT_EQ(v.collides, expected) << "oracle disagrees with the hand-made expectation";
  EXPECT_EQ(collidesWith(a, b), expected);
  EXPECT_EQ(collidesWith(b, a), expected);
}

#define expectVerdict(...) expectVerdictAt(__LINE__, __VA_ARGS__)

Collider unitObb(const glm::mat4& w) { return Collider::obb(glm::vec3(-1), glm::vec3(1), w); }

TEST(ObbObb, ParallelFacesTouching) { expectVerdict(unitObb(kId), unitObb(translate(2, 0.5f, 0.25f)), true); }
TEST(ObbObb, ParallelFacesApart) { expectVerdict(unitObb(kId), unitObb(translate(2.001f, 0.5f, 0)), false); }
TEST(ObbObb, EdgeContact) {
  // The second box turned 45 degrees about z: its edge reaches x = 1 + sqrt(2) from its centre.
  const float s = std::sqrt(2.0f);
  expectVerdict(unitObb(kId), unitObb(translate(1 + s - 1e-3f, 0, 0) * rotate(45, {0, 0, 1})), true);
  expectVerdict(unitObb(kId), unitObb(translate(1 + s + 1e-3f, 0, 0) * rotate(45, {0, 0, 1})), false);
}
TEST(ObbObb, EdgeEdgeCrossedSeparatedOnlyByCrossAxis) {
  // Two long bars crossing at right angles, one above the other: only e_i x f_j separates them.
  const Collider a = Collider::obb({-5, -0.1f, -0.1f}, {5, 0.1f, 0.1f}, rotate(45, {0, 0, 1}));
  const Collider b =
      Collider::obb({-5, -0.1f, -0.1f}, {5, 0.1f, 0.1f}, translate(0, 0, 0.25f) * rotate(-45, {0, 0, 1}));
  expectVerdict(a, b, false);
  const Collider c =
      Collider::obb({-5, -0.1f, -0.1f}, {5, 0.1f, 0.1f}, translate(0, 0, 0.15f) * rotate(-45, {0, 0, 1}));
  expectVerdict(a, c, true);
}
TEST(ObbObb, VertexContact) {
  // A corner of the second box pushed into a face of the first.
  const glm::mat4 corner = rotate(54.7356f, glm::cross(glm::vec3(1, 1, 1), glm::vec3(1, 0, 0)));
  expectVerdict(unitObb(kId), unitObb(translate(1 + std::sqrt(3.0f) - 1e-3f, 0, 0) * corner), true);
  expectVerdict(unitObb(kId), unitObb(translate(1 + std::sqrt(3.0f) + 1e-2f, 0, 0) * corner), false);
}
TEST(ObbObb, Coincident) { expectVerdict(unitObb(rotate(30, {1, 2, 3})), unitObb(rotate(30, {1, 2, 3})), true); }
TEST(ObbObb, Nested) { expectVerdict(unitObb(glm::scale(kId, glm::vec3(10))), unitObb(rotate(10, {1, 1, 0})), true); }
TEST(ObbObb, ShearedParallelepipedIsExact) {
  // A shear: x' = x + 2y. Its corner (1 + 2, 1) reaches x = 3, an orthonormal guess would not.
  glm::mat4 shear = kId;
  shear[1][0] = 2.0f;
  expectVerdict(unitObb(shear), Collider::point({2.9f, 0.99f, 0}), true);
  expectVerdict(unitObb(shear), Collider::point({-0.9f, 0.99f, 0}), false);
  expectVerdict(unitObb(shear), unitObb(translate(3.5f, 1.5f, 0)), true);
  expectVerdict(unitObb(shear), unitObb(translate(4.05f, 1.5f, 0)), false);
}
TEST(ObbObb, FlatBoxIsAParallelogram) {
  const Collider flat = Collider::obb({-1, -1, 0}, {1, 1, 0}, rotate(20, {1, 0, 0}));
  expectVerdict(flat, Collider::point({0.5f, 0, 0}), true);
  expectVerdict(flat, Collider::point({0.5f, 0, 0.2f}), false);
  expectVerdict(flat, Collider::obb({-1, -1, 0}, {1, 1, 0}, translate(1.5f, 0, 0) * rotate(20, {1, 0, 0})), true);
  expectVerdict(flat, Collider::obb({-1, -1, 0}, {1, 1, 0}, translate(2.5f, 0, 0) * rotate(20, {1, 0, 0})), false);
}
TEST(ObbObb, SingularMatrixSquashesToAPlane) {
  const glm::mat4 squash = glm::scale(kId, glm::vec3(1, 1, 0));
  expectVerdict(unitObb(squash), Collider::point({0.5f, 0.5f, 0}), true);
  expectVerdict(unitObb(squash), Collider::point({0.5f, 0.5f, 1e-3f}), false);
  expectVerdict(unitObb(squash), Collider::sphere({0.5f, 0.5f, 0.5f}, 0.49f), false);
  expectVerdict(unitObb(squash), Collider::sphere({0.5f, 0.5f, 0.5f}, 0.51f), true);
}
TEST(ObbObb, CoordinatesNear1e4) {
  expectVerdict(unitObb(translate(1e4f, 1e4f, -1e4f)),
                unitObb(translate(1e4f + 2.01f, 1e4f, -1e4f) * rotate(1e-3f, {0, 0, 1})), false);
  expectVerdict(unitObb(translate(1e4f, 1e4f, -1e4f)),
                unitObb(translate(1e4f + 1.99f, 1e4f, -1e4f) * rotate(1e-3f, {0, 0, 1})), true);
}
TEST(AabbAabb, GrowsAsItRotates) {
  // A unit box turned 45 degrees about z has world bounds +-sqrt(2) in x.
  const Collider a = Collider::aabb(glm::vec3(-1), glm::vec3(1), rotate(45, {0, 0, 1}));
  expectVerdict(a, Collider::point({1.4f, 0, 0}), true);
  expectVerdict(a, Collider::point({1.42f, 0, 0}), false);
  expectVerdict(a, Collider::aabb(glm::vec3(1.414f, -1, -1), glm::vec3(3, 1, 1)), true);
}
TEST(AabbObb, FaceContact) {
  expectVerdict(Collider::aabb(glm::vec3(-1), glm::vec3(1)), unitObb(translate(0, 2, 0)), true);
  expectVerdict(Collider::aabb(glm::vec3(-1), glm::vec3(1)), unitObb(translate(0, 2.01f, 0) * rotate(5, {0, 1, 0})),
                false);
}
TEST(SphereSphere, RadiusScalesByLargestColumn) {
  const Collider a = Collider::sphere({0, 0, 0}, 1, glm::scale(kId, glm::vec3(1, 3, 1)));
  expectVerdict(a, Collider::point({2.9f, 0, 0}), true);  // bounding sphere of the ellipsoid: r = 3
  expectVerdict(a, Collider::point({3.1f, 0, 0}), false);
  expectVerdict(a, Collider::sphere({5, 0, 0}, 2), true);  // touching
  expectVerdict(a, Collider::sphere({5.01f, 0, 0}, 2), false);
}
TEST(SphereObb, ClosestPointOnShearedBox) {
  glm::mat4 shear = kId;
  shear[1][0] = 2.0f;                                                             // corner (3, 1, z)
  expectVerdict(unitObb(shear), Collider::sphere({3.5f, 1.5f, 0}, 0.71f), true);  // distance 0.7071 to corner (3, 1)
  expectVerdict(unitObb(shear), Collider::sphere({3.5f, 1.5f, 0}, 0.70f), false);
}
TEST(SphereAabb, EdgeAndVertexContact) {
  const Collider box = Collider::aabb(glm::vec3(0), glm::vec3(1));
  expectVerdict(box, Collider::sphere({2, 2, 0.5f}, 1.414f), false);
  expectVerdict(box, Collider::sphere({2, 2, 0.5f}, 1.415f), true);
  expectVerdict(box, Collider::sphere({2, 2, 2}, 1.7320f), false);
  expectVerdict(box, Collider::sphere({2, 2, 2}, 1.7321f), true);
}
TEST(PointPoint, CoincidentAndApart) {
  expectVerdict(Collider::point({1, 2, 3}), Collider::point({1, 2, 3}), true);
  expectVerdict(Collider::point({1, 2, 3}), Collider::point({1, 2, 3.01f}), false);
}
TEST(CapsuleCapsule, SkewSegments) {
  const Collider a = Collider::capsule({-1, 0, 0}, {1, 0, 0}, 0.25f);
  expectVerdict(a, Collider::capsule({0, -1, 0.6f}, {0, 1, 0.6f}, 0.3f), false);
  expectVerdict(a, Collider::capsule({0, -1, 0.5f}, {0, 1, 0.5f}, 0.3f), true);
  expectVerdict(a, Collider::capsule({1.5f, 0, 0}, {3, 0, 0}, 0.25f), true);  // end caps touch
}
TEST(CapsuleObb, SegmentAgainstEdge) {
  const Collider box = unitObb(rotate(45, {0, 0, 1}));
  const float s = std::sqrt(2.0f);
  expectVerdict(box, Collider::capsule({s + 0.2f, 0, -3}, {s + 0.2f, 0, 3}, 0.19f), false);
  expectVerdict(box, Collider::capsule({s + 0.2f, 0, -3}, {s + 0.2f, 0, 3}, 0.21f), true);
  expectVerdict(box, Collider::capsule({0, 0, 0}, {0, 0, 0}, 0.0f), true);  // degenerate: a point inside
}
TEST(PointObb, SingularMatrixLine) {
  const glm::mat4 line = glm::scale(kId, glm::vec3(1, 0, 0));
  expectVerdict(unitObb(line), Collider::point({0.5f, 0, 0}), true);
  expectVerdict(unitObb(line), Collider::point({0.5f, 1e-4f, 0}), false);
}
TEST(Bvh, CollidesIffALeafDoes) {
  const Collider tree =
      Collider::bvh({unitObb(translate(-3, 0, 0)), Collider::sphere({3, 0, 0}, 1)}, translate(0, 1, 0));
  expectVerdict(tree, Collider::point({0, 1, 0}), false);  // inside the node bounds, between leaves
  expectVerdict(tree, Collider::point({3.5f, 1, 0}), true);
  expectVerdict(tree, Collider::point({-3.5f, 1.5f, 0.5f}), true);
  expectVerdict(Collider::bvh({}), Collider::point({0, 0, 0}), false);  // empty: nothing
  expectVerdict(tree, Collider::bvh({Collider::bvh({Collider::point({3, 1.5f, 0})})}), true);
}
TEST(Validation, NanAndInfAreRejected) {
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  EXPECT_THROW((void)collidesWith(Collider::sphere({nan, 0, 0}, 1), Collider::point({0, 0, 0})), fw::Error);
  EXPECT_THROW((void)collidesWith(Collider::point({0, 0, 0}), Collider::sphere({0, 0, 0}, inf)), fw::Error);
  glm::mat4 w = kId;
  w[3][1] = nan;
  EXPECT_THROW((void)collidesWith(unitObb(w), Collider::point({0, 0, 0})), fw::Error);
  EXPECT_THROW((void)collidesWith(Collider::bvh({Collider::point({inf, 0, 0})}), Collider::point({0, 0, 0})),
               fw::Error);
  EXPECT_THROW((void)oracle::cgal::judge(Collider::point({nan, 0, 0}), Collider::point({0, 0, 0})), fw::Error);
}
/// Float bounds of a set whose exact double bounds are [lo, hi] on every axis: they must contain it
/// (rounded outward) and be tight (within two float steps), finite on every axis.
void expectTightBounds(int line, const fw::collision::Aabb& b, const glm::dvec3& lo, const glm::dvec3& hi) {
  SCOPED_TRACE(line);
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(std::isfinite(b.min[i]) && std::isfinite(b.max[i])) << "axis " << i;
    EXPECT_LE(static_cast<double>(b.min[i]), lo[i]) << "axis " << i;
    EXPECT_GE(static_cast<double>(b.max[i]), hi[i]) << "axis " << i;
    const float loDown = std::nextafter(std::nextafter(static_cast<float>(lo[i]), -INFINITY), -INFINITY);
    const float hiUp = std::nextafter(std::nextafter(static_cast<float>(hi[i]), INFINITY), INFINITY);
    EXPECT_GE(b.min[i], loDown) << "axis " << i;
    EXPECT_LE(b.max[i], hiUp) << "axis " << i;
  }
}

TEST(WorldBounds, ExactOnEveryAxisAndUniteChildren) {
  using fw::collision::worldBounds;
  // Worked by hand: the box [-1, 1]^3 at (-3, 0, 0) and the ball of radius 1 at (3, 0, 0.5).
  const Collider tree = Collider::bvh({unitObb(translate(-3, 0, 0)), Collider::sphere({3, 0, 0.5f}, 1)});
  expectTightBounds(__LINE__, worldBounds(tree), {-4, -1, -1}, {4, 1, 1.5});
  // A box turned 45 degrees about z and moved by (1, 2, 3): x and y reach about +-sqrt(2), z stays
  // +-1; exactly, the min/max over its 8 corners (in double from the float matrix).
  const glm::mat4 turned = translate(1, 2, 3) * rotate(45, {0, 0, 1});
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (int k = 0; k < 8; ++k) {
    const glm::dvec4 corner((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1, 1);
    const glm::dvec3 p(glm::dmat4(turned) * corner);
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  EXPECT_NEAR(hi.x - 1, std::sqrt(2.0), 1e-6);
  expectTightBounds(__LINE__, worldBounds(unitObb(turned)), lo, hi);
  // A sheared box (x' = x + 2y): x in [-3, 3], y and z in [-1, 1].
  glm::mat4 shear = kId;
  shear[1][0] = 2.0f;
  expectTightBounds(__LINE__, worldBounds(unitObb(shear)), {-3, -1, -1}, {3, 1, 1});
  // A capsule scaled by (1, 3, 1): ends (0, +-3, 0), radius 3 (largest column).
  expectTightBounds(__LINE__, worldBounds(Collider::capsule({0, -1, 0}, {0, 1, 0}, 1, glm::scale(kId, {1, 3, 1}))),
                    {-3, -6, -3}, {3, 6, 3});
  // A point: a degenerate box; an empty bvh: the empty box.
  expectTightBounds(__LINE__, worldBounds(Collider::point({0.1f, -0.2f, 0.3f})), {0.1f, -0.2f, 0.3f},
                    {0.1f, -0.2f, 0.3f});
  EXPECT_TRUE(worldBounds(Collider::bvh({})).isEmpty());
}

}  // namespace
