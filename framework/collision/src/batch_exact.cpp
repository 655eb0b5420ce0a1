// The exact stage of collideBatch: the lanes the float filter (batch_kernel.cpp) left undecided,
// through robust.cpp's fast SAT (fastSat) in double on several lanes at once, compiled by Google
// Highway for every x86-64 target and chosen at run time.
//
// Why its verdicts are the scalar ones. The lanes hold the exact double boxes in the canonical
// order that collides() gives the pair (batch.cpp), and each lane runs fastSat's arithmetic
// operation for operation: the face normals, determinants and edge scales of prepare(), then
// T_i, R_ij, U_j, S_ij, the 15 axis values and their bounds, with every product, sum and
// difference in the order robust.cpp writes it. IEEE double operations are correctly rounded, and
// this file and robust.cpp are compiled with -ffp-contract=off (CMakeLists.txt), so no product is
// fused into a sum on one side only: every value and bound is bit for bit the scalar one, and so is
// every comparison. A lane is decided where fastSat decides: "separated" when some axis value
// exceeds its bound, "overlap" when every value is below minus its bound, and neither outside
// fastSat's magnitude range. fastSat's first test, the bounding spheres, is left out: where it
// separates, the exact boxes are apart, so this stage either proves "separated" too or leaves the
// lane to the scalar test, which then answers "separated" from the same spheres. The lanes this
// stage leaves (a cross axis of exactly or almost exactly parallel edges, touching within rounding,
// magnitudes out of range) take the scalar test: its near-parallel stage and GJK decide them.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "batch_exact.cpp"
#include <hwy/foreach_target.h>  // re-includes this file once per target (must precede highway.h)

#include <hwy/highway.h>

#include "batch_kernel.hpp"
#include "batch_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace fw::collision::detail {
namespace HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;
using D = hn::CappedTag<double, kBlockLanes>;
using V = hn::Vec<D>;

using V3 = Lanes3<D>;

/// (((|w| + |x|) + |y|) + |z|).
HWY_INLINE V absSum(V w, V x, V y, V z) {
  return hn::Add(hn::Add(hn::Add(hn::Abs(w), hn::Abs(x)), hn::Abs(y)), hn::Abs(z));
}

/// fastSat on the lanes from `lane0` (see above), their bits ORed into decided and overlap.
HWY_INLINE void exactVector(const ExactLaneBlock& block, std::size_t lane0, std::uint32_t& decided,
                            std::uint32_t& overlapBits) {
  const D d;
  auto load = [&](std::size_t k) HWY_ATTR { return hn::Load(d, &block.field[k][lane0]); };
  const V3 t{load(0), load(1), load(2)};
  const V3 e[3] = {{load(3), load(4), load(5)}, {load(6), load(7), load(8)}, {load(9), load(10), load(11)}};
  const V3 f[3] = {{load(12), load(13), load(14)}, {load(15), load(16), load(17)}, {load(18), load(19), load(20)}};
  // prepare(): n_i = e_{i+1} x e_{i+2}, dets_i = n_i . e_i, edgeScale = max_i |e_i|_1.
  const V3 n[3] = {crossExact(e[1], e[2]), crossExact(e[2], e[0]), crossExact(e[0], e[1])};
  const V3 m[3] = {crossExact(f[1], f[2]), crossExact(f[2], f[0]), crossExact(f[0], f[1])};
  const V a = hn::Max(hn::Max(norm1(e[0]), norm1(e[1])), norm1(e[2]));
  const V b = hn::Max(hn::Max(norm1(f[0]), norm1(f[1])), norm1(f[2]));
  const V dist = norm1(t);
  // fastSat's range: a, b in [2^-150, 2^150], D <= 2^150 and D zero or at least 2^-150.
  const V lo = hn::Set(d, 0x1p-150), hi = hn::Set(d, 0x1p150);
  const hn::Mask<D> inRange =
      hn::And(hn::And(hn::And(hn::Ge(a, lo), hn::Le(a, hi)), hn::And(hn::Ge(b, lo), hn::Le(b, hi))),
              hn::And(hn::Le(dist, hi), hn::Or(hn::Ge(dist, lo), hn::Eq(dist, hn::Zero(d)))));

  constexpr double kU = 0x1p-53;
  const V three = hn::Set(d, 3.0);
  hn::Mask<D> separated = hn::Lt(three, hn::Zero(d));  // all false
  hn::Mask<D> overlap = hn::Not(separated);
  auto axis = [&](V value, V bound) HWY_ATTR {
    separated = hn::Or(separated, hn::Gt(value, bound));
    overlap = hn::And(overlap, hn::Lt(value, hn::Neg(bound)));
  };
  // Faces of A: boundA = 16 u a a (D + a + 3 b).
  const V boundA = hn::Mul(hn::Mul(hn::Mul(hn::Set(d, 16.0 * kU), a), a), hn::Add(hn::Add(dist, a), hn::Mul(three, b)));
  V T[3], R[3][3];
  V det = hn::Zero(d);
  for (int i = 0; i < 3; ++i) {
    const V detI = dotExact(n[i], e[i]);
    if (i == 0) det = detI;
    T[i] = dotExact(n[i], t);
    for (int j = 0; j < 3; ++j) R[i][j] = dotExact(n[i], f[j]);
    axis(hn::Sub(hn::Abs(T[i]), absSum(detI, R[i][0], R[i][1], R[i][2])), boundA);
  }
  // Faces of B: boundB = 16 u b b (D + b + 3 a).
  const V boundB = hn::Mul(hn::Mul(hn::Mul(hn::Set(d, 16.0 * kU), b), b), hn::Add(hn::Add(dist, b), hn::Mul(three, a)));
  V S[3][3];
  for (int j = 0; j < 3; ++j) {
    const V U = dotExact(m[j], t);
    for (int i = 0; i < 3; ++i) S[i][j] = dotExact(e[i], m[j]);
    axis(hn::Sub(hn::Abs(U), absSum(dotExact(m[j], f[j]), S[0][j], S[1][j], S[2][j])), boundB);
  }
  // The nine cross axes, scaled by |det|: boundX = 48 u a a a a b (D + a + b).
  const V absDet = hn::Abs(det);
  const V boundX = hn::Mul(hn::Mul(hn::Mul(hn::Mul(hn::Mul(hn::Mul(hn::Set(d, 48.0 * kU), a), a), a), a), b),
                           hn::Add(hn::Add(dist, a), b));
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const V x = hn::Sub(hn::Mul(T[i2], R[i1][j]), hn::Mul(T[i1], R[i2][j]));
      const V sum =
          hn::Add(hn::Add(hn::Add(hn::Abs(R[i1][j]), hn::Abs(R[i2][j])), hn::Abs(S[i][j1])), hn::Abs(S[i][j2]));
      axis(hn::Sub(hn::Abs(x), hn::Mul(absDet, sum)), boundX);
    }
  }
  const hn::Mask<D> overlapping = hn::AndNot(separated, hn::And(overlap, inRange));
  decided |= maskBits(d, hn::Or(hn::And(separated, inRange), overlapping), lane0);
  overlapBits |= maskBits(d, overlapping, lane0);
}

/// refineBoxLanes for this target.
void RefineBoxLanes(const ExactLaneBlock* block, std::size_t lanes, std::uint32_t* decided, std::uint32_t* overlap) {
  runLanes(D(), *block, lanes, exactVector, decided, overlap);
}

}  // namespace HWY_NAMESPACE
}  // namespace fw::collision::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace fw::collision::detail {

HWY_EXPORT(RefineBoxLanes);

void refineBoxLanes(const ExactLaneBlock& block, std::size_t lanes, std::uint32_t& decided, std::uint32_t& overlap) {
  HWY_DYNAMIC_DISPATCH(RefineBoxLanes)(&block, lanes, &decided, &overlap);
}

}  // namespace fw::collision::detail
#endif
