// fw::collision::contactManifold judged on every generator family: each point's pair lies on or
// inside both shapes within the band (the exact oracle, the point as a point collider), the deepest
// point is as deep as contact() within the band, each pair is apart by its depth along contact()'s
// normal, the points' pairs are distinct, the feature ids stay while b sinks a little deeper (which
// changes no clipping), contactManifold(b, a) mirrors contactManifold(a, b) bit for bit, and
// penetrationManifold(a, b) is contactManifold(a, b) for an overlapping pair and none for a separated one.
#include "contact_checks.hpp"
#include "fw/cases/cases.hpp"

#include "fw/collision/collider.hpp"
#include "fw/collision/contact.hpp"
#include "oracle/cgal/contact.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace {

using fw::cases::Case;
using fw::collision::Collider;
using fw::collision::Manifold;
using fw::collision::PlacedCollider;

Manifold manifoldOf(const Collider& a, const Collider& b) {
  return fw::collision::contactManifold(PlacedCollider::place(a), PlacedCollider::place(b));
}

/// The exact signed separation of the point p from collider c (<= 0: inside or on it); for a
/// cylinder the lower end of the oracle's bracket (the circumscribed prism's: docs/collision.md,
/// "Cylinders"), since a point on the surface lies outside the inscribed one.
double pointSeparation(const glm::dvec3& p, const Collider& c) {
  const oracle::cgal::ExactContact e = oracle::cgal::exactContact(Collider::point(glm::vec3(p)), c);
  return e.separation - e.bracket;
}

/// The feature ids of a manifold, sorted.
std::vector<std::uint32_t> features(const Manifold& m) {
  std::vector<std::uint32_t> out;
  for (int i = 0; i < m.count; ++i) out.push_back(m.points[i].feature);
  std::sort(out.begin(), out.end());
  return out;
}

/// The reference and incident face ids of a face manifold (the low 6 bits of every feature id).
std::uint32_t faces(const Manifold& m) { return m.count > 0 ? m.points[0].feature & 63u : 0u; }

/// Whether two manifolds are the same bit for bit.
bool sameBits(const Manifold& x, const Manifold& y) {
  if (!contact_checks::sameBits(x.contact, y.contact) || x.count != y.count) return false;
  for (int i = 0; i < x.count; ++i) {
    const fw::collision::ManifoldPoint &p = x.points[i], &q = y.points[i];
    if (p.pointA != q.pointA || p.pointB != q.pointB || std::memcmp(&p.depth, &q.depth, sizeof(double)) != 0 ||
        p.feature != q.feature)
      return false;
  }
  return true;
}

/// The checks of one case; returns whether it was a face contact (more than one point).
bool checkCase(const Case& k, const std::string& name) {
  const Manifold m = manifoldOf(k.a, k.b);
  EXPECT_TRUE(contact_checks::sameBits(m.contact, fw::collision::contact(k.a, k.b))) << name;
  // penetrationManifold: contactManifold's answer bit for bit when they overlap, none when apart
  // (the boxes' separating-axis test stops early: it must never call an overlapping pair apart).
  const std::optional<Manifold> p =
      fw::collision::penetrationManifold(PlacedCollider::place(k.a), PlacedCollider::place(k.b));
  EXPECT_EQ(p.has_value(), m.contact.overlap) << name << ": " << fw::cases::formatCase(k);
  if (p) {
    EXPECT_TRUE(sameBits(*p, m)) << name << ": " << fw::cases::formatCase(k);
  }
  if (!m.contact.overlap) {
    EXPECT_EQ(m.count, 0) << name;
    return false;
  }
  const Manifold mirror = manifoldOf(k.b, k.a);
  EXPECT_EQ(mirror.count, m.count) << name << ": " << fw::cases::formatCase(k);
  for (int i = 0; i < std::min(m.count, mirror.count); ++i) {
    EXPECT_EQ(mirror.points[i].pointA, m.points[i].pointB) << name;
    EXPECT_EQ(mirror.points[i].pointB, m.points[i].pointA) << name;
    EXPECT_EQ(mirror.points[i].depth, m.points[i].depth) << name;
  }
  const double delta = oracle::cgal::judge(k.a, k.b).delta;
  double deepest = 0.0;
  for (int i = 0; i < m.count; ++i) {
    const fw::collision::ManifoldPoint& q = m.points[i];
    deepest = std::max(deepest, q.depth);
    EXPECT_LE(glm::length(q.pointA - q.pointB - q.depth * m.contact.normal), 2.0 * delta) << name;
    EXPECT_LE(pointSeparation(q.pointA, k.a), 2.0 * delta) << name << ": " << fw::cases::formatCase(k);
    EXPECT_LE(pointSeparation(q.pointB, k.b), 2.0 * delta) << name << ": " << fw::cases::formatCase(k);
    for (int j = 0; j < i; ++j)
      EXPECT_TRUE(q.pointA != m.points[j].pointA || q.pointB != m.points[j].pointB) << name << ": " << i << ", " << j;
  }
  EXPECT_NEAR(deepest, m.contact.depth, 2.0 * delta) << name << ": " << fw::cases::formatCase(k);
  if (m.count < 2) return false;
  // b sunk deeper along the normal by a twentieth of the band: no clipping changes, so every
  // point of the manifold stays (more may appear) while the reference and incident faces stay.
  Case deeper = k;
  deeper.b.world = glm::translate(glm::mat4(1.0f), glm::vec3(-0.05 * delta * m.contact.normal)) * k.b.world;
  const Manifold moved = manifoldOf(deeper.a, deeper.b);
  if (moved.count >= m.count && moved.count <= 4 && faces(moved) == faces(m)) {
    const std::vector<std::uint32_t> before = features(m), after = features(moved);
    EXPECT_TRUE(std::includes(after.begin(), after.end(), before.begin(), before.end()))
        << name << ": " << fw::cases::formatCase(k);
  }
  return true;
}

// A box resting across the edge of a sheared box's top face: the top face is the parallelogram
// x in [-0.5, 1.5] (the unit cube sheared by x += 0.5 z), so the contact region is the rectangle
// x in [1, 1.5], |y| <= 0.5 at depth 0.1, clipped perpendicular to the face (an oblique clip along
// the sheared edge would put the x = 1.5 side at 1.5 - 0.5 depth).
TEST(ManifoldHand, BoxAcrossAShearedFacesEdgeIsClippedToTheTrueParallelogram) {
  glm::mat4 shear(1.0f);
  shear[2][0] = 0.5f;  // x += 0.5 z
  const Collider floor = Collider::obb({-1, -1, -1}, {1, 1, 1}, shear);
  // An obb (not an aabb, which would come first in the canonical order and win the tie between the
  // two parallel faces): the floor's top face is the reference face.
  const Collider box = Collider::obb({1.0f, -0.5f, 0.9f}, {3.0f, 0.5f, 2.0f});
  for (const bool swapped : {false, true}) {
    const Manifold m = swapped ? manifoldOf(box, floor) : manifoldOf(floor, box);
    ASSERT_TRUE(m.contact.overlap);
    ASSERT_EQ(m.count, 4) << swapped;
    std::vector<std::pair<double, double>> corners;
    for (int i = 0; i < m.count; ++i) {
      const glm::dvec3 onFloor = swapped ? m.points[i].pointB : m.points[i].pointA;
      const glm::dvec3 onBox = swapped ? m.points[i].pointA : m.points[i].pointB;
      EXPECT_NEAR(m.points[i].depth, 0.1, 1e-6);
      EXPECT_NEAR(onFloor.z, 1.0, 1e-6);
      EXPECT_NEAR(onBox.z, 0.9, 1e-6);
      EXPECT_NEAR(glm::length(glm::dvec2(onFloor) - glm::dvec2(onBox)), 0.0, 1e-6);
      corners.emplace_back(std::round(onFloor.x * 1e6) / 1e6, std::round(onFloor.y * 1e6) / 1e6);
      EXPECT_EQ(m.points[i].feature & 7u, 5u) << swapped;  // the reference face: the floor's +z face
    }
    std::sort(corners.begin(), corners.end());
    const std::vector<std::pair<double, double>> expected = {{1.0, -0.5}, {1.0, 0.5}, {1.5, -0.5}, {1.5, 0.5}};
    EXPECT_EQ(corners, expected) << swapped;
  }
}

TEST(ManifoldOracle, EveryFamilysManifoldsLieInBothShapesMirrorAndKeepTheirFeatures) {
  fw::cases::RandomSource draw(2404);
  int faceContacts = 0, overlapping = 0;
  for (const auto& [name, family] : fw::cases::generatedFamilies()) {
    if (name == "tiny_scale" || name == "huge_scale") continue;  // the float point colliders lose them
    for (int i = 0; i < 60; ++i) {
      const Case k = fw::cases::generateCase(draw, family);
      overlapping += fw::collision::contact(k.a, k.b).overlap;
      faceContacts += checkCase(k, name);
    }
  }
  EXPECT_GT(faceContacts, 20);
  EXPECT_GT(overlapping, 200);
}

}  // namespace
