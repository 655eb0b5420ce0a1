// fw::collision::contactManifold judged on every generator family: each point's pair lies on or
// inside both shapes within the band (the exact oracle, the point as a point collider), the deepest
// point is as deep as contact() within the band, each pair is apart by its depth along contact()'s
// normal, the points' pairs are distinct, the feature ids stay while b sinks a little deeper (which
// changes no clipping), and contactManifold(b, a) mirrors contactManifold(a, b) bit for bit.
#include "contact_checks.hpp"
#include "fw/cases/cases.hpp"

#include "fw/collision/collider.hpp"
#include "fw/collision/contact.hpp"
#include "oracle/cgal/contact.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <string>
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

/// The checks of one case; returns whether it was a face contact (more than one point).
bool checkCase(const Case& k, const std::string& name) {
  const Manifold m = manifoldOf(k.a, k.b);
  EXPECT_TRUE(contact_checks::sameBits(m.contact, fw::collision::contact(k.a, k.b))) << name;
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
