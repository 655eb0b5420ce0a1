// Checks shared by the contact tests (contact_test.cpp, contact_box_test.cpp, ...).
#pragma once

#include "fw/cases/cases.hpp"
#include "fw/collision/contact.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

namespace contact_checks {

/// Each coordinate of `got` within `tol` of `want`.
inline void expectVec(const glm::dvec3& got, const glm::dvec3& want, double tol = 1e-12) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

/// Whether two contacts are the same bit for bit.
inline bool sameBits(const fw::collision::Contact& x, const fw::collision::Contact& y) {
  return x.overlap == y.overlap && std::memcmp(&x.depth, &y.depth, sizeof(double)) == 0 &&
         std::memcmp(&x.distance, &y.distance, sizeof(double)) == 0 && x.normal == y.normal && x.pointA == y.pointA &&
         x.pointB == y.pointB;
}

/// The cases of a recorded file in tests/collision/data (one case per line; fw::Error on a bad one).
inline std::vector<fw::cases::Case> recordedCases(const std::string& name) {
  std::ifstream in(std::string(COLLISION_TEST_DATA) + "/" + name);
  EXPECT_TRUE(in.good()) << name;
  std::vector<fw::cases::Case> cases;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) cases.push_back(fw::cases::parseCase(line));
  }
  return cases;
}

}  // namespace contact_checks
