// The generated cases tests/plugin judges plug-ins on: `count` cases of fw::cases::generateCase
// from `seed`, the standard families in turn.
#pragma once

#include "fw/cases/cases.hpp"

#include <cstdint>
#include <vector>

namespace plugin_tests {

/// `count` generated cases, family i % (number of families) for case i.
inline std::vector<fw::cases::Case> generated(std::uint64_t seed, int count) {
  fw::cases::RandomSource draw(seed);
  std::vector<fw::cases::Case> out;
  const int families = static_cast<int>(fw::cases::familyNames().size());
  for (int i = 0; i < count; ++i) out.push_back(fw::cases::generateCase(draw, i % families));
  return out;
}

}  // namespace plugin_tests
