// CGAL's optimal oriented bounding box, to judge fw::collision::fitOBB.
#include "oracle/cgal/oracle.hpp"

#include "fw/base/error.hpp"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/optimal_bounding_box.h>

#include <array>
#include <cmath>
#include <vector>

namespace oracle::cgal {

double optimalBoxVolume(std::span<const glm::vec3> points) {
  using K = CGAL::Simple_cartesian<double>;
  if (points.empty()) throw fw::Error("optimalBoxVolume: no points");
  std::vector<K::Point_3> pts;
  pts.reserve(points.size());
  for (const glm::vec3& p : points) pts.emplace_back(p.x, p.y, p.z);
  std::array<K::Point_3, 8> box;
  CGAL::oriented_bounding_box(pts, box, CGAL::parameters::use_convex_hull(true));
  // CGAL's corner order: 0-1, 0-3 and 0-5 are the three edges from corner 0.
  const K::Vector_3 e1 = box[1] - box[0], e2 = box[3] - box[0], e3 = box[5] - box[0];
  return std::abs(CGAL::scalar_product(CGAL::cross_product(e1, e2), e3));
}

}  // namespace oracle::cgal
