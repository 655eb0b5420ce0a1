// Box fitting: both fits contain every point; fitOBB's volume is never above fitAABB's, and is
// compared with CGAL's optimal oriented bounding box (the ratio is recorded and bounded).
#include "fw/collision/fit.hpp"
#include "fw/base/error.hpp"
#include "fw/cases/cases.hpp"
#include "oracle/cgal/oracle.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <vector>

namespace {

using fw::collision::FittedBox;

double volume(const FittedBox& b) {
  const glm::dvec3 d = glm::dvec3(b.max) - glm::dvec3(b.min);
  return d.x * d.y * d.z;
}

bool contains(const FittedBox& b, const glm::vec3& p) {
  const glm::dvec3 q = glm::inverse(glm::dmat3(glm::dmat4(b.frame))) * (glm::dvec3(p) - glm::dvec3(b.frame[3]));
  const double eps = 1e-5;
  return q.x >= b.min.x - eps && q.y >= b.min.y - eps && q.z >= b.min.z - eps && q.x <= b.max.x + eps &&
         q.y <= b.max.y + eps && q.z <= b.max.z + eps;
}

/// Points of a rotated, non-uniformly scaled box-ish cloud.
std::vector<glm::vec3> cloud(unsigned seed, int n) {
  fw::cases::RandomSource rng(seed);
  const auto u = [](fw::cases::RandomSource& d) { return static_cast<float>(d.uniform(-1.0, 1.0)); };
  const glm::mat4 m =
      glm::rotate(glm::mat4(1.0f), 0.3f + static_cast<float>(seed), glm::normalize(glm::vec3(1, 2, 3 + seed))) *
      glm::scale(glm::mat4(1.0f), glm::vec3(3, 1, 0.5f));
  std::vector<glm::vec3> out;
  for (int i = 0; i < n; ++i) out.push_back(glm::vec3(m * glm::vec4(u(rng), u(rng), u(rng), 1)) + glm::vec3(5, -2, 1));
  return out;
}

TEST(Fit, AabbIsPerAxisMinMax) {
  const std::vector<glm::vec3> pts = {{0, 1, 2}, {-1, 5, 0}, {3, -2, 1}};
  const FittedBox b = fw::collision::fitAABB(pts);
  EXPECT_EQ(b.min, glm::vec3(-1, -2, 0));
  EXPECT_EQ(b.max, glm::vec3(3, 5, 2));
  EXPECT_EQ(b.frame, glm::mat4(1.0f));
}

TEST(Fit, ObbContainsEveryPointAndIsNoLargerThanAabb) {
  for (unsigned seed = 0; seed < 8; ++seed) {
    const std::vector<glm::vec3> pts = cloud(seed, 500);
    const FittedBox obb = fw::collision::fitOBB(pts);
    for (const glm::vec3& p : pts) ASSERT_TRUE(contains(obb, p));
    EXPECT_LE(volume(obb), volume(fw::collision::fitAABB(pts)));
    // A rotation: orthonormal columns (R^T R = I entry by entry; a determinant of 1 would let a
    // shear through) and no reflection (det = +1).
    const glm::dmat3 r = glm::dmat3(glm::dmat4(obb.frame));
    const glm::dmat3 rtr = glm::transpose(r) * r;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j)
        EXPECT_NEAR(rtr[i][j], i == j ? 1.0 : 0.0, 1e-5) << "R^T R (" << i << ", " << j << ")";
    }
    EXPECT_NEAR(glm::determinant(r), 1.0, 1e-5);
    // The last row of the frame is affine.
    EXPECT_EQ(glm::vec4(obb.frame[0][3], obb.frame[1][3], obb.frame[2][3], obb.frame[3][3]), glm::vec4(0, 0, 0, 1));
  }
}

TEST(Fit, ObbVolumeIsCloseToCgalOptimum) {
  double worst = 1.0;
  for (unsigned seed = 0; seed < 8; ++seed) {
    const std::vector<glm::vec3> pts = cloud(seed, 400);
    const double ours = volume(fw::collision::fitOBB(pts));
    const double optimal = oracle::cgal::optimalBoxVolume(pts);
    worst = std::max(worst, ours / optimal);
  }
  RecordProperty("worst_volume_ratio", std::to_string(worst));
  std::printf("fitOBB / CGAL optimal volume, worst of 8 clouds: %.4f\n", worst);
  EXPECT_LE(worst, 1.10);
}

TEST(Fit, RejectsEmptyAndNonFinite) {
  EXPECT_THROW((void)fw::collision::fitAABB({}), fw::Error);
  const std::vector<glm::vec3> bad = {{0, 0, 0}, {std::numeric_limits<float>::quiet_NaN(), 0, 0}};
  EXPECT_THROW((void)fw::collision::fitOBB(bad), fw::Error);
}

}  // namespace
