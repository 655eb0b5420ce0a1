// What the debugger tests share: placing matrices (rotated, non-uniformly scaled, sheared,
// mirrored), the float-rounding tolerance, and the check that lines are the 12 edges of a box
// given by its 8 corners.
#pragma once

#include "fw/debug/line_vertex.hpp"

#include <gtest/gtest.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <span>
#include <string>
#include <vector>

namespace debug_test {

/// A named placing matrix.
struct Placing {
  std::string name;
  glm::mat4 world{1.0f};
};

/// Translated, rotated, non-uniformly scaled, sheared and mirrored matrices.
inline std::vector<Placing> placings() {
  const glm::mat4 rotate = glm::rotate(glm::mat4(1.0f), 0.7f, glm::normalize(glm::vec3(1, 2, 3)));
  glm::mat4 shear(1.0f);
  shear[1][0] = 0.8f;   // x += 0.8 y
  shear[2][1] = -0.5f;  // y -= 0.5 z
  const glm::mat4 mirror = glm::scale(glm::mat4(1.0f), glm::vec3(-1.0f, 1.0f, 1.0f));
  const glm::mat4 move = glm::translate(glm::mat4(1.0f), glm::vec3(3.0f, -2.0f, 5.0f));
  return {{"identity", glm::mat4(1.0f)},
          {"translated", move},
          {"rotated", move * rotate},
          {"scaled", move * rotate * glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 0.5f, 1.5f))},
          {"sheared", move * rotate * shear},
          {"mirrored", move * mirror * rotate},
          {"mirrored_sheared", mirror * shear * rotate * move}};
}

/// How far a stored float point may be from the exact one of magnitude up to `scale`.
inline double floatTolerance(double scale) { return 4e-7 * (scale + 1.0); }

/// The largest |coordinate| among points.
template <class P>
double magnitude(std::span<const P> points) {
  double m = 0.0;
  for (const P& p : points) m = std::max({m, std::abs(double(p.x)), std::abs(double(p.y)), std::abs(double(p.z))});
  return m;
}

/// Expects `lines` to be exactly the 12 edges of the box with `corners` (bit i of a corner's index
/// choosing the side along axis i): every edge (corner k to corner k | 1 << i) is matched by its own
/// line, in either direction, within float rounding (edges of a flat box may coincide: any of the
/// equal lines will do).
inline void expectBoxEdges(std::span<const fw::debug::LineVertex> lines, const std::array<glm::dvec3, 8>& corners) {
  ASSERT_EQ(lines.size(), 24u);
  const double tol = floatTolerance(magnitude(std::span<const glm::dvec3>(corners)));
  const auto near = [&](const glm::vec3& v, const glm::dvec3& c) { return glm::length(glm::dvec3(v) - c) <= tol; };
  std::array<bool, 12> used{};
  for (int k = 0; k < 8; ++k) {
    for (int i = 0; i < 3; ++i) {
      if ((k >> i) & 1) continue;
      const glm::dvec3 &a = corners[k], &b = corners[k | (1 << i)];
      bool found = false;
      for (std::size_t l = 0; l < 12 && !found; ++l) {
        const auto& p = lines[2 * l].position;
        const auto& q = lines[2 * l + 1].position;
        if (!used[l] && ((near(p, a) && near(q, b)) || (near(p, b) && near(q, a)))) found = used[l] = true;
      }
      EXPECT_TRUE(found) << "no line for the edge from corner " << k << " along axis " << i;
    }
  }
}

/// The 8 corners of an axis-aligned box, bit i choosing max along axis i.
inline std::array<glm::dvec3, 8> boxCorners(const glm::dvec3& lo, const glm::dvec3& hi) {
  std::array<glm::dvec3, 8> out{};
  for (int k = 0; k < 8; ++k) {
    for (int i = 0; i < 3; ++i) out[k][i] = ((k >> i) & 1) ? hi[i] : lo[i];
  }
  return out;
}

}  // namespace debug_test
