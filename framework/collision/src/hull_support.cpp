// The support vertices of two placed hulls (hull_support.hpp), compiled by Google Highway for
// every x86-64 target and chosen at run time (HWY_DYNAMIC_DISPATCH), as batch_kernel.cpp is.
//
// The vertices are read as they are stored (glm::dvec3, packed) and split into coordinate lanes
// (LoadInterleaved3). Up to four lanes of dot products at a time, in two independent
// accumulators, keep the largest value and its index without a branch; the lanes are reduced at
// the end, the lowest index of equal values winning. The file is compiled without FMA contraction
// (CMakeLists.txt), so every target computes glm::dot's products and sums and picks the same vertex. A count that is
// not a multiple of the block ends with a block overlapping the one before (a vertex seen twice changes nothing).
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "hull_support.cpp"
#include <hwy/foreach_target.h>  // re-includes this file once per target (must precede highway.h)

#include <hwy/highway.h>

#include "hull_support.hpp"

#include <array>
#include <cmath>
#include <cstddef>

HWY_BEFORE_NAMESPACE();
namespace fw::collision::detail {
namespace HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;
using D = hn::CappedTag<double, 4>;
using V = hn::Vec<D>;

/// The index of the largest of v . d over the n vertices at `v` (x, y, z each, packed: glm::dvec3).
HWY_INLINE std::size_t argmax(const double* HWY_RESTRICT v, std::size_t n, double dx, double dy, double dz) {
  const D t;
  const std::size_t lanes = hn::Lanes(t);
  if (n < 2 * lanes) {  // too few for the two accumulators: one at a time, without a branch
    std::size_t best = 0;
    double m = v[0] * dx + v[1] * dy + v[2] * dz;
    for (std::size_t i = 1; i < n; ++i) {
      const double x = v[3 * i] * dx + v[3 * i + 1] * dy + v[3 * i + 2] * dz;
      best = x > m ? i : best;
      m = x > m ? x : m;
    }
    return best;
  }
  const V vx = hn::Set(t, dx), vy = hn::Set(t, dy), vz = hn::Set(t, dz);
  const auto dot = [&](std::size_t i) {  // glm::dot's order: (x dx + y dy) + z dz
    V x, y, z;
    hn::LoadInterleaved3(t, v + 3 * i, x, y, z);
    return hn::Add(hn::Add(hn::Mul(x, vx), hn::Mul(y, vy)), hn::Mul(z, vz));
  };
  V m0 = dot(0), m1 = dot(lanes);
  V at0 = hn::Iota(t, 0.0), at1 = hn::Iota(t, static_cast<double>(lanes));
  const auto offer = [&](std::size_t i) {
    const V v0 = dot(i), v1 = dot(i + lanes);
    at0 = hn::IfThenElse(hn::Gt(v0, m0), hn::Iota(t, static_cast<double>(i)), at0);
    at1 = hn::IfThenElse(hn::Gt(v1, m1), hn::Iota(t, static_cast<double>(i + lanes)), at1);
    m0 = hn::Max(m0, v0);
    m1 = hn::Max(m1, v1);
  };
  std::size_t i = 2 * lanes;
  for (; i + 2 * lanes <= n; i += 2 * lanes) offer(i);
  if (i < n) offer(n - 2 * lanes);  // the last ones, overlapping some seen (a repeat changes nothing)
  // The lanes reduced without a branch: the larger value, the lower index of equals.
  const auto second = hn::Or(hn::Gt(m1, m0), hn::And(hn::Eq(m1, m0), hn::Lt(at1, at0)));
  const V m = hn::Max(m0, m1), at = hn::IfThenElse(second, at1, at0);
  const auto top = hn::Eq(m, hn::MaxOfLanes(t, m));
  const V lowest = hn::MinOfLanes(t, hn::IfThenElse(top, at, hn::Set(t, HUGE_VAL)));
  return static_cast<std::size_t>(hn::GetLane(lowest));
}

void SupportIndices(const double* HWY_RESTRICT a, std::size_t countA, const double* HWY_RESTRICT b, std::size_t countB,
                    const double* HWY_RESTRICT d, std::size_t* HWY_RESTRICT out) {
  out[0] = argmax(a, countA, d[0], d[1], d[2]);
  out[1] = argmax(b, countB, -d[0], -d[1], -d[2]);
}

}  // namespace HWY_NAMESPACE
}  // namespace fw::collision::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace fw::collision::detail {

HWY_EXPORT(SupportIndices);

SupportPair supportPair(std::span<const glm::dvec3> a, std::span<const glm::dvec3> b, const glm::dvec3& d) {
  static_assert(sizeof(glm::dvec3) == 3 * sizeof(double), "glm::dvec3 is three packed doubles");
  const std::array<double, 3> direction{d.x, d.y, d.z};
  std::array<std::size_t, 2> out{};
  HWY_DYNAMIC_DISPATCH(SupportIndices)(&a[0].x, a.size(), &b[0].x, b.size(), direction.data(), out.data());
  return {out[0], out[1]};
}

}  // namespace fw::collision::detail
#endif
