// legacy (the course's algorithms) against the exact oracle: it is right where its assumptions hold
// and wrong, outside the band, exactly where the course's algorithms are known to fail. These tests
// assert both, so the comparison stays honest.
#include "fw/cases/cases.hpp"

#include "fw/collision/collider.hpp"
#include "oracle/cgal/oracle.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

namespace {

using fw::collision::Algorithm;
using fw::collision::Collider;
using fw::collision::collidesWith;

const glm::mat4 kId(1.0f);

bool legacyWrong(const Collider& a, const Collider& b) {
  const oracle::cgal::Verdict v = oracle::cgal::judge(a, b);
  return !v.inBand && collidesWith(a, b, Algorithm::Legacy) != v.collides;
}

glm::mat4 shearXY() {
  glm::mat4 s = kId;
  s[1][0] = 2.0f;
  return s;
}

/// a and b touch (the exact oracle says so), robust finds it, legacy gets it wrong.
void expectContactOnlyLegacyMisses(const Collider& a, const Collider& b) {
  EXPECT_TRUE(oracle::cgal::judge(a, b).collides);
  EXPECT_TRUE(legacyWrong(a, b));
  EXPECT_TRUE(collidesWith(a, b, Algorithm::Robust));
}

TEST(Legacy, SphereObbClampingFailsUnderShear) {
  // Clamping in the (assumed orthonormal) frame of a sheared box misses its real closest point.
  const Collider box = Collider::obb(glm::vec3(-1), glm::vec3(1), shearXY());
  const Collider sphere = Collider::sphere({1.5f, 0, 0}, 0.3f);  // 0.224 from the slanted face
  expectContactOnlyLegacyMisses(box, sphere);
}

TEST(Legacy, ObbObbSatFailsUnderShear) {
  // Legacy uses the sheared box's edge directions as its face normals.
  fw::cases::RandomSource draw(5);
  int wrong = 0, robustWrong = 0;
  for (int i = 0; i < 3000; ++i) {
    const Collider a = Collider::obb(glm::vec3(-1), glm::vec3(1), shearXY());
    const glm::mat4 w =
        glm::translate(kId, glm::vec3(draw.uniform(-4, 4), draw.uniform(-3, 3), draw.uniform(-2.5, 2.5))) *
        glm::rotate(kId, static_cast<float>(draw.uniform(0, 6.28)),
                    glm::normalize(glm::vec3(draw.uniform(-1, 1), draw.uniform(-1, 1), 1)));
    const Collider b = Collider::obb(glm::vec3(-0.5f), glm::vec3(0.5f), w);
    wrong += legacyWrong(a, b);
    const oracle::cgal::Verdict v = oracle::cgal::judge(a, b);
    robustWrong += !v.inBand && collidesWith(a, b) != v.collides;
  }
  EXPECT_GT(wrong, 0) << "legacy should fail on sheared boxes";
  EXPECT_EQ(robustWrong, 0);
}

TEST(Legacy, ObbObbFailsOnSingularMatrix) {
  // The inverse of a singular world matrix does not exist: legacy cannot move the other box into
  // the flat box's space, and misses a flat box lying deep inside a cube.
  const Collider flat = Collider::obb(glm::vec3(-1), glm::vec3(1), glm::scale(kId, glm::vec3(1, 1, 0)));
  const Collider cube = Collider::obb(glm::vec3(-1.5f), glm::vec3(1.5f), kId);
  expectContactOnlyLegacyMisses(flat, cube);
}

TEST(Legacy, RightOnAxisAlignedAndRigidCases) {
  // Where the course's assumptions hold (orthonormal frames, non-degenerate boxes), it is right.
  fw::cases::RandomSource draw(11);
  int wrong = 0, total = 0;
  for (int i = 0; i < 3000; ++i) {
    const glm::mat4 ra = glm::rotate(kId, static_cast<float>(draw.uniform(0, 6.28)),
                                     glm::normalize(glm::vec3(1, draw.uniform(-1, 1), 0.5)));
    const glm::mat4 rb =
        glm::translate(kId, glm::vec3(draw.uniform(-2.5, 2.5), draw.uniform(-2.5, 2.5), draw.uniform(-2.5, 2.5))) *
        glm::rotate(kId, static_cast<float>(draw.uniform(0, 6.28)),
                    glm::normalize(glm::vec3(0.3, 1, draw.uniform(-1, 1))));
    const Collider a = Collider::obb(glm::vec3(-1), glm::vec3(1), ra);
    const Collider b =
        i % 2 ? Collider::obb(glm::vec3(-0.7f), glm::vec3(0.7f), rb) : Collider::sphere({0, 0, 0}, 0.8f, rb);
    wrong += legacyWrong(a, b);
    ++total;
  }
  EXPECT_EQ(wrong, 0) << "of " << total;
}

TEST(Legacy, WrongCountsOnTheGeneratorFamilies) {
  // Recorded per family (the numbers go into the test's XML properties), asserting that legacy is
  // wrong somewhere on the shear families and that robust never is.
  int legacyTotal = 0, robustTotal = 0;
  for (int family = 0; family < 9; ++family) {
    fw::cases::RandomSource draw(500 + static_cast<std::uint64_t>(family));
    int wrong = 0;
    for (int i = 0; i < 600; ++i) {
      const fw::cases::Case c = fw::cases::generateCase(draw, family);
      const oracle::cgal::Verdict v = oracle::cgal::judge(c.a, c.b);
      if (v.inBand) continue;
      wrong += collidesWith(c.a, c.b, Algorithm::Legacy) != v.collides;
      const bool robustWrong = collidesWith(c.a, c.b, Algorithm::Robust) != v.collides;
      EXPECT_FALSE(robustWrong) << "robust is wrong: " << fw::cases::formatCase(c);
      robustTotal += robustWrong;
    }
    RecordProperty(fw::cases::familyNames()[static_cast<std::size_t>(family)], wrong);
    legacyTotal += wrong;
  }
  EXPECT_GT(legacyTotal, 0);
  EXPECT_EQ(robustTotal, 0);
}

}  // namespace
