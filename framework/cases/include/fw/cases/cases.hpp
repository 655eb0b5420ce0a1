// Collision case files (DESIGN.md "Collision case format"): parsing, writing, and the generator of
// random and adversarial families used by `testbed collide --generate`, the tests and the fuzzer.
#pragma once

#include "fw/collision/collider.hpp"

#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fw::cases {

/// One case: two colliders and (for generated cases) the family that made it.
struct Case {
  fw::collision::Collider a;
  fw::collision::Collider b;
  std::string family;  ///< "" when the file does not say
};

/// Parses one JSON line (through the shape codec); throws fw::Error "/a/params/2: expected ..."
/// naming the JSON pointer (the caller adds the file and line).
[[nodiscard]] Case parseCase(std::string_view line);
/// One JSON line (no newline) that parses back to the same floats (9 significant digits).
[[nodiscard]] std::string formatCase(const Case& c);
/// "point-obb" style name of the unordered pair of types (lower type first).
[[nodiscard]] std::string pairName(const Case& c);

/// A source of random choices: a seeded engine, or a byte string (the fuzzer) that is read from
/// the front and then continues with an engine seeded by a hash of the bytes.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : engine_(seed) {}
  explicit Draw(std::span<const std::uint8_t> bytes) : bytes_(bytes), fromBytes_(true) {}
  [[nodiscard]] std::uint32_t bits();                   ///< 32 random bits
  [[nodiscard]] double unit();                          ///< in [0, 1)
  [[nodiscard]] double uniform(double lo, double hi);   ///< in [lo, hi)
  [[nodiscard]] int index(int n);                       ///< in [0, n)
  [[nodiscard]] bool chance(double p);                  ///< true with probability p

 private:
  std::mt19937_64 engine_{0};
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
  bool fromBytes_ = false;
};

/// The generator's families, in order: random, parallel_faces, near_parallel_edges, touching,
/// nested, flat, singular, large_coordinates, bvh.
[[nodiscard]] const std::vector<std::string>& familyNames();
/// One case of family `family` (index into familyNames()).
[[nodiscard]] Case generateCase(Draw& draw, int family);

}  // namespace fw::cases
