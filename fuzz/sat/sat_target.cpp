// libFuzzer target fuzz/sat: the bytes choose a generator family and drive every random choice of
// the case generator (shape types, transforms with shear, parallel faces, near-parallel edges at
// large offsets, touching, nested, flat, singular, bvh), then a few raw bytes may overwrite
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
  const int family = data[0] % static_cast<int>(fw::cases::familyNames().size());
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
  // Keep the exact oracle on sane magnitudes (it is exact for any float, but slow for huge spans).
  const fw::collision::Aabb ba = fw::collision::worldBounds(c.a), bb = fw::collision::worldBounds(c.b);
  for (const fw::collision::Aabb* b : {&ba, &bb}) {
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
