// Collision case files (docs/formats.md, "Collision cases"): parsing, writing, and the generator of
// random and adversarial families used by `testbed collide --generate`, the tests and the fuzzer.
#pragma once

#include "fw/collision/collider.hpp"

#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fw::cases {

/// One case: two colliders, the exact scale it is judged at and (for generated cases) the family
/// that made it. The scale rule (docs/collision.md, "Scale invariance"): a case with scale k is the
/// pair with every world coordinate times 2^k (fw/cases/exact_scale.hpp, applyScale), judged by the
/// oracle's verdict and band of the pair as written (k = 0).
struct Case {
  fw::collision::Collider a;
  fw::collision::Collider b;
  std::string family;  ///< "" when the file does not say
  int scale = 0;       ///< "scale": k: implementations answer the pair scaled by 2^k (0: as written)
  std::string impl;    ///< "impl": the implementation a regression line expects to be wrong ("" none)
};

/// The keys a case line may hold: a, b, family, scale, and those the testbed adds to the lines it
/// writes (impl, impl_spec, answer, source_index); any other key is warned about.
[[nodiscard]] const std::vector<std::string>& caseKeys();
/// Parses one JSON line (through the shape codec); throws fw::Error "/a/params/2: expected ..."
/// naming the JSON pointer (the caller adds the file and line). A "scale" must be an integer k with
/// which 2^k scales both shapes exactly. Unknown keys of the case and of its shapes are appended to
/// `warnings` ("/a/eulerAngle: unknown key (ignored)") when it is given.
[[nodiscard]] Case parseCase(std::string_view line, std::vector<std::string>* warnings = nullptr);
/// One JSON line (no newline) that parses back to the same floats (9 significant digits) and scale.
[[nodiscard]] std::string formatCase(const Case& c);
/// "point-obb" style name of the unordered pair of types (lower type first).
[[nodiscard]] std::string pairName(const Case& c);

/// The project's one seeded random source: a seeded engine (mt19937_64), or a byte string (the
/// fuzzers) that is read from the front and then continues with an engine seeded by a hash of the
/// bytes (so rejection loops terminate). Every generator (the case families, the random scenes and
/// rays, the fuzz targets, the randomised tests) draws through it.
class RandomSource {
 public:
  /// How many random bits a unit() draw carries: 32 (the case generator's, kept so that generated
  /// files stay the same) or 53 (a full double mantissa: the random scenes').
  enum class Resolution : std::uint8_t { Bits32, Bits53 };

  /// Draws from mt19937_64 seeded with `seed`.
  explicit RandomSource(std::uint64_t seed, Resolution resolution = Resolution::Bits32)
      : engine_(seed), resolution_(resolution) {}
  /// Draws from `bytes` (which must outlive this source), then from an engine seeded by their hash.
  explicit RandomSource(std::span<const std::uint8_t> bytes, Resolution resolution = Resolution::Bits32)
      : bytes_(bytes), fromBytes_(true), resolution_(resolution) {}
  [[nodiscard]] std::uint32_t bits();                  ///< 32 random bits
  [[nodiscard]] std::uint8_t byte();                   ///< 8 random bits (one input byte while they last)
  [[nodiscard]] double unit();                         ///< in [0, 1), with the draw's resolution
  [[nodiscard]] double uniform(double lo, double hi);  ///< in [lo, hi)
  [[nodiscard]] int index(int n);                      ///< in [0, n)
  [[nodiscard]] bool chance(double p);                 ///< true with probability p
  [[nodiscard]] double normal();                       ///< standard normal (Box-Muller on two unit() draws)

 private:
  [[nodiscard]] std::uint64_t engineBits();  ///< 64 bits from the engine (reseeded from the bytes when they run out)
  std::mt19937_64 engine_{0};
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
  bool fromBytes_ = false;
  Resolution resolution_ = Resolution::Bits32;
};

/// The generator's families, in order: random, parallel_faces, near_parallel_edges, touching,
/// nested, flat, singular, large_coordinates, bvh. These are the ones `collide --generate` cycles
/// through and the differential tests hold to 0 wrong outside the band.
[[nodiscard]] const std::vector<std::string>& familyNames();
/// The extreme families, numbered after familyNames() (generateCase(random, familyNames().size() + k)):
///   huge_magnitudes  params up to +-3e38 and world scales up to 3e38 (every number a finite float);
///   deep_nesting     a bvh chain hundreds to thousands of levels deep around a leaf.
/// Kept out of familyNames() (and so out of `collide --generate` and the 0-wrong assertions) until
/// robust and the oracle are right over the whole float range and at any depth (docs/collision.md,
/// "Extreme inputs"); the fuzz targets draw them.
[[nodiscard]] const std::vector<std::string>& extremeFamilyNames();
/// The scaled families, numbered after the extreme ones (generateCase(random, familyNames().size() +
/// extremeFamilyNames().size() + k)): a case of a random standard family with "scale": k,
///   tiny_scale  k in [-124, -20] (world coordinates down to about 1e-37);
///   huge_scale  k in [20, 124] (up to about 1e37),
/// |k| halved until 2^k scales the pair exactly. `collide --generate` cycles through familyNames()
/// and then these; a judge answers them scaled and judges them at unit scale (exact_scale.hpp).
[[nodiscard]] const std::vector<std::string>& scaledFamilyNames();
/// The hull families, numbered after the scaled ones (generateCase(random, familyNames().size() +
/// extremeFamilyNames().size() + scaledFamilyNames().size() + k)), each a hull collider against
/// another shape:
///   hull_random      a random hull (4 to 24 points, sheared) against any leaf or hull, near it;
///   hull_faces       two hulls, or a hull and a box, face to face, tilted by 1e-6 .. 1e-2 rad, gaps
///                    of -1e-2 .. 1e-2 of their size (near-parallel faces);
///   hull_edges       two wedges whose ridges cross, gaps of -1e-2 .. 1e-2 (edge to edge);
///   hull_deep        deep overlaps: a small shape inside a hull, or two hulls over each other;
///   hull_grazing     a shape moved along a direction until its support point meets the hull's,
///                    +-1e-6 .. 1e-4 (grazing contacts);
///   hull_degenerate  hulls of duplicated points, nearly flat or needle-like point sets, hulls under
///                    rank-2 and rank-1 matrices (flat and collinear in the world).
[[nodiscard]] const std::vector<std::string>& hullFamilyNames();
/// The cylinder families, numbered after the hull ones, each a cylinder against another shape:
///   cylinder_random   a random cylinder (sheared: elliptic) against any leaf or cylinder, near it;
///   cylinder_caps     a cylinder standing on its cap on a box face or another cap, tilted by
///                     1e-6 .. 1e-2 rad, gaps of -1e-2 .. 1e-2 of its size;
///   cylinder_rims     a cylinder tipped over onto its rim, on a box face or a box edge, at such gaps;
///   cylinder_sides    two cylinders, or a cylinder and a capsule, side by side with nearly parallel
///                     axes (lateral line contact), at such gaps;
///   cylinder_deep     deep overlaps: a shape well inside a large cylinder;
///   cylinder_grazing  a shape moved along a direction until its support point meets the
///                     cylinder's, +-1e-6 .. 1e-4.
[[nodiscard]] const std::vector<std::string>& cylinderFamilyNames();
/// The families of `collide --generate`, in its cycle order: familyNames(), scaledFamilyNames(),
/// hullFamilyNames(), then cylinderFamilyNames(), each with its generateCase number.
[[nodiscard]] const std::vector<std::pair<std::string, int>>& generatedFamilies();
/// One case of family `family`: an index into familyNames(), or past it into extremeFamilyNames(),
/// scaledFamilyNames(), hullFamilyNames() and then cylinderFamilyNames().
[[nodiscard]] Case generateCase(RandomSource& random, int family);

}  // namespace fw::cases
