// Box fitting: both fits contain every point; fitOBB's volume is never above fitAABB's, and is
// compared with CGAL's optimal oriented bounding box (the ratio is recorded and bounded).
#include "fw/cases/cases.hpp"
#include "fw/collision/fit.hpp"
#include "fw/base/error.hpp"
#include "oracle/cgal/oracle.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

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
  fw::cases::Draw rng(seed);
  const auto u = [](fw::cases::Draw& d) { return static_cast<float>(d.uniform(-1.0, 1.0)); };
  const glm::mat4 m = glm::rotate(glm::mat4(1.0f), 0.3f + static_cast<float>(seed), glm::normalize(glm::vec3(1, 2, 3 + seed))) *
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
    // A rotation: orthonormal columns.
    const glm::mat3 r(obb.frame);
    EXPECT_NEAR(glm::determinant(r), 1.0f, 1e-4f);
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
