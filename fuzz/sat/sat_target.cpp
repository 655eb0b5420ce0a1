// libFuzzer target fuzz/sat: the bytes choose a generator family and drive every random choice of
// the case generator (shape types, transforms with shear, parallel faces, near-parallel edges at
// large offsets, touching, nested, flat, singular, bvh, and the extreme families: magnitudes up to
// the float limit, bvh chains thousands of levels deep), then a few raw bytes may overwrite
// parameters or matrix entries with arbitrary floats. Aborts when robust disagrees with the exact
// oracle outside the band; invalid inputs must throw fw::Error (never be answered).
#include "fw/cases/cases.hpp"

#include "fw/collision/collider.hpp"
#include "fw/base/error.hpp"
#include "oracle/cgal/oracle.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  // data[0] picks the family: below 252 one of the standard families (as always), 252 .. 255 the
  // extreme ones (huge magnitudes, deep nesting; fw/cases/cases.hpp).
  const int standard = static_cast<int>(fw::cases::familyNames().size());
  const int family = data[0] < 252 ? data[0] % standard
                                   : standard + (data[0] - 252) % static_cast<int>(fw::cases::extremeFamilyNames().size());
  const int overwrites = data[1] % 4;
  fw::cases::Draw draw(std::span<const std::uint8_t>(data + 2, size - 2));
  fw::cases::Case c = fw::cases::generateCase(draw, family);
  // Raw overwrites from the tail of the input: any float, in a param or a world entry of a leaf.
  std::size_t tail = size;
  for (int k = 0; k < overwrites && tail >= 2 + 6; ++k) {
    tail -= 6;
    float value;
    std::memcpy(&value, data + tail, 4);
    fw::collision::Collider& target = (data[tail + 4] & 1) ? c.b : c.a;
    if (target.type == fw::collision::ShapeType::Bvh) continue;
    const int slot = data[tail + 5] % 19;
    if (slot < 7) target.params[static_cast<std::size_t>(slot)] = value;
    else target.world[(slot - 7) / 3][(slot - 7) % 3] = value;
  }
  bool robust = false;
  try {
    robust = fw::collision::collidesWith(c.a, c.b);
  } catch (const fw::Error&) {
    return 0;  // rejected invalid input (NaN, Inf, min > max, negative radius): right
  }
  // Keep the exact oracle on sane magnitudes (it is exact for any float, but slow for huge spans);
  // beyond them (the huge_magnitudes family) only crashes, hangs, UB and asymmetry are caught, until
  // robust and the oracle's band are right over the whole float range (issue 12 point 2, 3).
  // FUZZ_EXTREME_CHECKS=1 judges those too (for when issue 12's float-range fixes have landed).
  static const bool extremeChecks = std::getenv("FUZZ_EXTREME_CHECKS") != nullptr;
  const fw::collision::Aabb ba = fw::collision::worldBounds(c.a), bb = fw::collision::worldBounds(c.b);
  for (const fw::collision::Aabb* b : {&ba, &bb}) {
    if (extremeChecks) break;
    if (!b->isEmpty() && (glm::any(glm::greaterThan(glm::abs(b->min), glm::vec3(1e6f))) ||
                          glm::any(glm::greaterThan(glm::abs(b->max), glm::vec3(1e6f))))) {
      return 0;
    }
  }
  const oracle::cgal::Verdict v = oracle::cgal::judge(c.a, c.b);
  if (robust != v.collides && !v.inBand) {
    std::fprintf(stderr, "robust %d, oracle %d outside the band (delta %g):\n%s\n", robust, v.collides, v.delta,
                 fw::cases::formatCase(c).c_str());
    std::abort();
  }
  if (fw::collision::collidesWith(c.b, c.a) != robust) {
    std::fprintf(stderr, "asymmetric answer:\n%s\n", fw::cases::formatCase(c).c_str());
    std::abort();
  }
  return 0;
}
