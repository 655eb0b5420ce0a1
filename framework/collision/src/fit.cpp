// Box fitting: the course's per-axis fit and a tight oriented fit (PCA, refined by rotating about
// each principal axis).
#include "fw/collision/fit.hpp"

#include "fw/base/error.hpp"

#include <Eigen/Eigenvalues>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <limits>
#include <string>

namespace fw::collision {
namespace {

void checkPoints(std::span<const glm::vec3> points, const char* who) {
  if (points.empty()) throw fw::Error(std::string(who) + ": no points to fit a box to");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const glm::vec3& p = points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      throw fw::Error(std::string(who) + ": point " + std::to_string(i) +
                      " is not finite (NaN or Inf in the vertex data)");
    }
  }
}

struct Extent {
  glm::dvec3 min{std::numeric_limits<double>::infinity()};
  glm::dvec3 max{-std::numeric_limits<double>::infinity()};
  [[nodiscard]] double volume() const {
    const glm::dvec3 d = max - min;
    return d.x * d.y * d.z;
  }
};

/// Extent of the points in the frame whose columns are the orthonormal axes `r`.
Extent extentIn(std::span<const glm::vec3> points, const glm::dmat3& r) {
  Extent e;
  const glm::dmat3 rt = glm::transpose(r);
  for (const glm::vec3& p : points) {
    const glm::dvec3 q = rt * glm::dvec3(p);
    e.min = glm::min(e.min, q);
    e.max = glm::max(e.max, q);
  }
  return e;
}

/// The axes `r` turned by `angle` about their column `axis`.
glm::dmat3 turned(const glm::dmat3& r, int axis, double angle) {
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  const double c = std::cos(angle), s = std::sin(angle);
  glm::dmat3 out = r;
  out[u] = c * r[u] + s * r[v];
  out[v] = -s * r[u] + c * r[v];
  return out;
}

}  // namespace

FittedBox fitAABB(std::span<const glm::vec3> points) {
  checkPoints(points, "fitAABB");
  FittedBox box;
  box.min = box.max = points[0];
  for (const glm::vec3& p : points) {
    box.min = glm::min(box.min, p);
    box.max = glm::max(box.max, p);
  }
  return box;
}

FittedBox fitOBB(std::span<const glm::vec3> points) {
  const FittedBox aabb = fitAABB(points);

  // PCA: eigenvectors of the covariance of the points.
  glm::dvec3 mean(0.0);
  for (const glm::vec3& p : points) mean += glm::dvec3(p);
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const glm::vec3& p : points) {
    const glm::dvec3 d = glm::dvec3(p) - mean;
    const Eigen::Vector3d e(d.x, d.y, d.z);
    cov += e * e.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  glm::dmat3 best(1.0);
  if (solver.info() == Eigen::Success) {
    const Eigen::Matrix3d v = solver.eigenvectors();
    for (int c = 0; c < 3; ++c) best[c] = glm::normalize(glm::dvec3(v(0, c), v(1, c), v(2, c)));
    best[2] = glm::normalize(glm::cross(best[0], best[1]));  // a proper rotation
    best[1] = glm::cross(best[2], best[0]);
  }
  Extent bestExtent = extentIn(points, best);

  // Refine: about each axis in turn, search the turn angle coarsely then finely (a box's volume is
  // periodic in the angle with period 90 degrees).
  constexpr double kQuarter = 1.5707963267948966;
  for (int pass = 0; pass < 2; ++pass) {
    for (int axis = 0; axis < 3; ++axis) {
      double step = kQuarter / 30.0, centre = 0.0;
      for (int level = 0; level < 3; ++level) {
        glm::dmat3 levelBest = best;
        Extent levelExtent = bestExtent;
        double levelAngle = centre;
        for (int k = -15; k <= 15; ++k) {
          const double angle = centre + k * step;
          const glm::dmat3 r = turned(best, axis, angle);
          const Extent e = extentIn(points, r);
          if (e.volume() < levelExtent.volume()) {
            levelExtent = e;
            levelBest = r;
            levelAngle = angle;
          }
        }
        if (levelAngle != centre) {
          best = levelBest;
          bestExtent = levelExtent;
        }
        centre = 0.0;
        step /= 15.0;
      }
    }
  }

  const glm::dvec3 ad = glm::dvec3(aabb.max) - glm::dvec3(aabb.min);
  if (!(bestExtent.volume() < ad.x * ad.y * ad.z)) return aabb;  // never worse than the aabb

  FittedBox out;
  glm::mat4 frame(1.0f);
  for (int c = 0; c < 3; ++c) frame[c] = glm::vec4(glm::vec3(best[c]), 0.0f);
  out.frame = frame;
  // The frame is stored in float: recompute the extent in the float frame, rounded outward, so that
  // every point is inside the stored box.
  const glm::dmat3 stored{glm::dvec3(frame[0]), glm::dvec3(frame[1]), glm::dvec3(frame[2])};
  const glm::dmat3 inv = glm::inverse(stored);
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const glm::vec3& p : points) {
    const glm::dvec3 q = inv * glm::dvec3(p);
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
  }
  const double pad = 1e-6 * (glm::length(hi) + glm::length(lo) + 1e-30);
  for (int i = 0; i < 3; ++i) {
    out.min[i] = std::nextafter(static_cast<float>(lo[i] - pad), -std::numeric_limits<float>::infinity());
    out.max[i] = std::nextafter(static_cast<float>(hi[i] + pad), std::numeric_limits<float>::infinity());
  }
  const glm::dvec3 od = glm::dvec3(out.max) - glm::dvec3(out.min);
  if (!(od.x * od.y * od.z <= ad.x * ad.y * ad.z)) return aabb;
  return out;
}

}  // namespace fw::collision
