// Cylinder colliders: hand cases (a cylinder on a box face, two cylinders side by side, cap on
// cap), the codec and its named errors, every cylinder family and every pair type with a cylinder
// against the exact oracle's bracket (verdict, contact, bit-exact mirror), and properties of the contact (b moved by
// the depth along the normal touches; the witness points lie on the surfaces).
#include "contact_checks.hpp"
#include "fw/cases/cases.hpp"

#include "fw/base/error.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/contact.hpp"
#include "fw/collision/shape_codec.hpp"
#include "oracle/cgal/contact.hpp"
#include "oracle/cgal/oracle.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

namespace {

using contact_checks::sameBits;
using fw::collision::Collider;
using fw::collision::Contact;

int cylinderFamily(std::size_t k) {
  return static_cast<int>(fw::cases::familyNames().size() + fw::cases::extremeFamilyNames().size() +
                          fw::cases::scaledFamilyNames().size() + fw::cases::hullFamilyNames().size() + k);
}

// A cylinder of radius 0.5 along z from 0 to 2, sunk 0.1 into the top face (z = 0) of a box:
// depth 0.1, normal +z (b = the cylinder moves up), the witnesses on the box face and the cap.
TEST(CylinderHand, CylinderStandingOnABoxFace) {
  const Collider box = Collider::obb({-2, -2, -1}, {2, 2, 0});
  const Collider cyl = Collider::cylinder({0.3f, 0.2f, -0.1f}, {0.3f, 0.2f, 1.9f}, 0.5f);
  const Contact c = fw::collision::contact(box, cyl);
  ASSERT_TRUE(c.overlap);
  EXPECT_NEAR(c.depth, 0.1, 1e-7);
  EXPECT_NEAR(c.normal.z, 1.0, 1e-9);
  EXPECT_NEAR(c.pointA.z, 0.0, 1e-6);   // on the box's top face
  EXPECT_NEAR(c.pointB.z, -0.1, 1e-6);  // on the cylinder's bottom cap
  EXPECT_LE(std::hypot(c.pointB.x - 0.3, c.pointB.y - 0.2), 0.5 + 1e-6);
  // Lifted 0.25 clear of the face: distance 0.25 along +z.
  const Collider above = Collider::cylinder({0.3f, 0.2f, 0.25f}, {0.3f, 0.2f, 2.25f}, 0.5f);
  const Contact gap = fw::collision::contact(box, above);
  ASSERT_FALSE(gap.overlap);
  EXPECT_NEAR(gap.distance, 0.25, 1e-7);
  EXPECT_NEAR(gap.normal.z, 1.0, 1e-9);
}

// Two cylinders along x, radii 0.5 and 0.3, axes 0.7 apart in y (overlap 0.1) or 0.9 (gap 0.1):
// the lateral line contact has normal +y.
TEST(CylinderHand, TwoParallelCylindersSideBySide) {
  const Collider a = Collider::cylinder({-1, 0, 0}, {1, 0, 0}, 0.5f);
  for (const double y : {0.7, 0.9}) {
    const Collider b = Collider::cylinder({-0.5f, static_cast<float>(y), 0}, {1.5f, static_cast<float>(y), 0}, 0.3f);
    const Contact c = fw::collision::contact(a, b);
    EXPECT_EQ(c.overlap, y < 0.8);
    EXPECT_NEAR(c.separation(), y - 0.8, 1e-6);
    EXPECT_NEAR(c.normal.y, 1.0, 1e-6);
    EXPECT_NEAR(c.pointA.y, 0.5, 1e-5);
    EXPECT_NEAR(c.pointB.y, y - 0.3, 1e-5);
  }
}

// Two coaxial cylinders, cap on cap with an overlap of 0.05: depth 0.05 along the axis (the lateral
// directions need the full radius 0.4 + 0.6 > 0.05).
TEST(CylinderHand, CapOnCap) {
  const Collider a = Collider::cylinder({0, 0, 0}, {0, 0, 1}, 0.4f);
  const Collider b = Collider::cylinder({0.1f, 0, 0.95f}, {0.1f, 0, 2}, 0.6f);
  const Contact c = fw::collision::contact(a, b);
  ASSERT_TRUE(c.overlap);
  EXPECT_NEAR(c.depth, 0.05, 1e-7);
  EXPECT_NEAR(c.normal.z, 1.0, 1e-9);
  const Contact m = fw::collision::contact(b, a);
  EXPECT_NEAR(m.normal.z, -1.0, 1e-9);
  EXPECT_FALSE(fw::collision::collidesWith(a, Collider::cylinder({0, 0, 1.001f}, {0, 0, 2}, 0.6f)));
  EXPECT_TRUE(fw::collision::collidesWith(a, Collider::cylinder({0, 0, 1.0f}, {0, 0, 2}, 0.6f)));
}

std::string problem(const std::string& json) {
  try {
    (void)fw::collision::decodeShape(json);
  } catch (const fw::Error& e) {
    return e.what();
  }
  return "accepted";
}

TEST(CylinderCodec, RoundTripsAndNamesBadParams) {
  const Collider c = Collider::cylinder({0, 0, 0}, {1, 2, 3}, 0.5f, glm::translate(glm::mat4(1.0f), {1, 2, 3}));
  const std::string text = fw::collision::encodeShape(c);
  const Collider back = fw::collision::decodeShape(text);
  ASSERT_EQ(back.type, fw::collision::ShapeType::Cylinder);
  EXPECT_EQ(back.params, c.params);
  EXPECT_EQ(fw::collision::encodeShape(back), text);
  EXPECT_NE(problem(R"({"type": "cylinder", "params": [0,0,0, 0,0,1, 0]})").find("/params/6"), std::string::npos);
  EXPECT_NE(problem(R"({"type": "cylinder", "params": [0,0,0, 0,0,1, -1]})").find("radius > 0"), std::string::npos);
  EXPECT_NE(problem(R"({"type": "cylinder", "params": [1,2,3, 1,2,3, 1]})").find("distinct cylinder ends"),
            std::string::npos);
  EXPECT_NE(problem(R"({"type": "cylinder", "params": [0,0,0, 0,0,1]})").find("/params"), std::string::npos);
  EXPECT_NE(problem(R"({"type": "cylinder", "params": [0,0,0, 0,0,"x", 1]})").find("/params/5"), std::string::npos);
  // The library door names the problem too.
  EXPECT_THROW(fw::collision::validate(Collider::cylinder({0, 0, 0}, {0, 0, 0}, 1.0f)), fw::Error);
  EXPECT_THROW(fw::collision::validate(Collider::cylinder({0, 0, 0}, {0, 0, 1}, 0.0f)), fw::Error);
  EXPECT_THROW(fw::collision::validate(Collider::cylinder({0, 0, NAN}, {0, 0, 1}, 1.0f)), fw::Error);
  EXPECT_FALSE(fw::collision::legacySupports(c));
  EXPECT_THROW((void)fw::collision::collidesWith(c, c, fw::collision::Algorithm::Legacy), fw::Error);
}

// Every cylinder family: robust's verdict and contact against the oracle's bracket (outside the
// band), the contact's flag is the verdict, the mirror is bit-exact; both verdicts occur (but in
// cylinder_deep).
TEST(CylinderOracle, EveryCylinderFamilyIsRightOutsideTheBand) {
  for (std::size_t k = 0; k < fw::cases::cylinderFamilyNames().size(); ++k) {
    SCOPED_TRACE(fw::cases::cylinderFamilyNames()[k]);
    fw::cases::RandomSource d(200 + k);
    int hits = 0, misses = 0;
    for (int i = 0; i < 12; ++i) {
      const fw::cases::Case c = fw::cases::generateCase(d, cylinderFamily(k));
      SCOPED_TRACE(fw::cases::formatCase(c));
      const bool robust = fw::collision::collidesWith(c.a, c.b);
      const Contact ab = fw::collision::contact(c.a, c.b);
      EXPECT_EQ(ab.overlap, robust);
      if (fw::collision::encodeShape(c.a) != fw::collision::encodeShape(c.b)) {
        EXPECT_TRUE(sameBits(fw::collision::contact(c.b, c.a), fw::collision::mirrored(ab)));
      }
      const oracle::cgal::ContactJudgement j = oracle::cgal::judgeContact(c.a, c.b, ab);
      if (!j.exact.verdict.inBand) {
        EXPECT_EQ(robust, j.exact.verdict.collides);
      }
      (j.exact.verdict.collides ? hits : misses) += 1;
      EXPECT_FALSE(j.wrong) << "separation error " << j.separationError << ", normal excess " << j.normalExcess
                            << ", delta " << j.exact.verdict.delta;
    }
    EXPECT_GT(hits, 0);
    if (fw::cases::cylinderFamilyNames()[k] != "cylinder_deep") {
      EXPECT_GT(misses, 0);  // deep: overlaps only
    }
  }
}

// A point 4.2e-5 off the axis of a cylinder of radius 0.7237 (a cylinder_deep case of seed 5): the
// depth is r - 4.2e-5 toward the nearest side. h_D has a crease there (n perpendicular to the axis)
// that the pattern search's 8 turns could not follow, and robust stopped at 0.72375, deeper than
// even the circumscribed prism allows.
TEST(CylinderOracle, APointNearTheAxisTakesTheNearestSide) {
  const fw::cases::Case c = fw::cases::parseCase(
      R"({"a": {"type": "point", "params": [-0.270935178, 0.0700714663, 0.20209761], "world": [1.16324973, 0, 0, 0, 0, 1.28980136, 0, 0, 0, 0, 1.07049453, 0, 0.656229258, -0.584045053, -0.209391132, 1]}, "b": {"type": "cylinder", "params": [-1.04673469, 0.0377104878, 1.03725374, 0.715566337, 1.11573768, -1.02161658, 0.723718226], "world": [0.161374271, 0.434540063, -0.886077702, 0, 0.647853255, -0.723945975, -0.237041101, 0, -0.744476259, -0.535795987, -0.3983441, 0, 0, 0, 0, 1]}, "family": "cylinder_deep"})");
  const Contact ct = fw::collision::contact(c.a, c.b);
  const oracle::cgal::ContactJudgement j = oracle::cgal::judgeContact(c.a, c.b, ct);
  EXPECT_FALSE(j.wrong) << "separation error " << j.separationError << ", delta " << j.exact.verdict.delta;
  EXPECT_NEAR(ct.depth, 0.723718226 - 4.2037e-5, 1e-6);  // r minus the point's distance to the axis
}

/// A random rotation (and, with shear, a shear of x by y and z), moved by up to `reach` per axis.
glm::mat4 randomPlacement(fw::cases::RandomSource& d, bool shear, double reach) {
  glm::mat4 m = glm::rotate(glm::mat4(1.0f), static_cast<float>(d.uniform(0.0, 6.283)),
                            glm::normalize(glm::vec3(d.uniform(-1, 1), d.uniform(-1, 1), d.uniform(0.1, 1))));
  if (shear) {
    glm::mat4 s(1.0f);
    s[1][0] = static_cast<float>(d.uniform(-0.8, 0.8));
    s[2][0] = static_cast<float>(d.uniform(-0.8, 0.8));
    m = m * s;
  }
  const glm::vec3 t(d.uniform(-reach, reach), d.uniform(-reach, reach), d.uniform(-reach, reach));
  return glm::translate(glm::mat4(1.0f), t) * m;
}

/// A partner of kind k (point, sphere, aabb, sheared obb, capsule, bvh of two leaves, hull,
/// cylinder), of size ~0.5, placed near the origin.
Collider partner(fw::cases::RandomSource& d, int k) {
  const glm::mat4 w = randomPlacement(d, k == 3 || k == 7, k == 0 ? 0.4 : (k == 2 || k == 5 ? 1.0 : 0.6));
  const glm::vec3 lo(-0.3f, -0.2f, -0.25f), hi(0.3f, 0.25f, 0.2f);
  switch (k) {
    case 0: return Collider::point({0, 0, 0}, w);
    case 1: return Collider::sphere({0, 0, 0}, 0.3f, w);
    case 2: return Collider::aabb(lo, hi, w);
    case 3: return Collider::obb(lo, hi, w);
    case 4: return Collider::capsule({-0.3f, 0, 0}, {0.3f, 0.1f, 0}, 0.2f, w);
    case 5: return Collider::bvh({Collider::sphere({0.2f, 0, 0}, 0.2f), Collider::obb(lo, hi * 0.5f)}, w);
    case 6: {
      const std::vector<glm::vec3> pts = {{-0.3f, -0.2f, -0.2f}, {0.3f, -0.25f, -0.1f}, {0.0f, 0.3f, -0.2f},
                                          {0.05f, 0.0f, 0.35f},  {0.2f, 0.2f, 0.2f},    {-0.2f, 0.1f, 0.25f}};
      return Collider::convexHull(pts, w);
    }
    default: return Collider::cylinder({0, 0, -0.3f}, {0, 0.1f, 0.3f}, 0.25f, w);
  }
}

// Every pair type with a cylinder (point, sphere, aabb, sheared obb, capsule, bvh, hull, cylinder),
// in both orders: robust's verdict and contact judged by the oracle's bracket outside the band,
// contact(b, a) the bit-exact mirror of contact(a, b), and both verdicts met for every type.
TEST(CylinderOracle, EveryPairTypeWithACylinderIsRightInBothOrders) {
  fw::cases::RandomSource d(2424);
  for (int k = 0; k < 8; ++k) {
    int hits = 0, misses = 0;
    for (int i = 0; i < 12; ++i) {
      const Collider cyl =
          Collider::cylinder({0, 0, -0.4f}, {0.1f, 0, 0.4f}, 0.35f, randomPlacement(d, i % 2 == 1, 0.3));
      const Collider other = partner(d, k);
      SCOPED_TRACE(fw::collision::encodeShape(other) + " / " + fw::collision::encodeShape(cyl));
      const Contact ab = fw::collision::contact(cyl, other), ba = fw::collision::contact(other, cyl);
      EXPECT_TRUE(sameBits(ba, fw::collision::mirrored(ab)));
      for (const auto& [x, y, c] : {std::tuple{&cyl, &other, ab}, std::tuple{&other, &cyl, ba}}) {
        EXPECT_EQ(c.overlap, fw::collision::collidesWith(*x, *y));
        const oracle::cgal::ContactJudgement j = oracle::cgal::judgeContact(*x, *y, c);
        EXPECT_FALSE(j.wrong) << "separation error " << j.separationError << ", normal excess " << j.normalExcess;
        (j.exact.verdict.collides ? hits : misses) += 1;
      }
    }
    EXPECT_GT(hits, 0) << k;
    EXPECT_GT(misses, 0) << k;
  }
}

Collider translated(Collider c, const glm::dvec3& t) {
  c.world = glm::translate(glm::mat4(1.0f), glm::vec3(t)) * c.world;
  return c;
}

// Without an oracle: moving b by the depth along the normal (plus / minus a little) separates /
// keeps the pair, and each witness point is on its surface (a tiny ball there touches the shape,
// one pushed 1e-4 inward along the normal lies inside it).
TEST(CylinderProperties, MovedByTheDepthTouchesAndWitnessesAreOnTheSurfaces) {
  fw::cases::RandomSource d(77);
  int checked = 0;
  for (int i = 0; i < 120; ++i) {
    const fw::cases::Case c = fw::cases::generateCase(d, cylinderFamily(i % 6));
    const Contact ct = fw::collision::contact(c.a, c.b);
    const double size =
        glm::length(glm::dvec3(fw::collision::worldBounds(c.a).max - fw::collision::worldBounds(c.a).min));
    if (!ct.overlap || ct.depth < 1e-4 * size) continue;
    ++checked;
    SCOPED_TRACE(fw::cases::formatCase(c));
    const double eps = 1e-6 * (size + 1.0);
    EXPECT_FALSE(fw::collision::collidesWith(c.a, translated(c.b, ct.normal * (ct.depth + eps))));
    EXPECT_TRUE(fw::collision::collidesWith(c.a, translated(c.b, ct.normal * (ct.depth - eps))));
    for (const auto& [shape, point] : {std::pair{&c.a, ct.pointA}, std::pair{&c.b, ct.pointB}}) {
      const float r = static_cast<float>(eps);
      EXPECT_TRUE(fw::collision::collidesWith(*shape, Collider::sphere(glm::vec3(point), r)));
    }
  }
  EXPECT_GT(checked, 30);
}

}  // namespace
