// The float box filter: robust.cpp's 15-axis SAT in the first box's face frame, in float, on 16
// pairs at once, compiled by Google Highway for every x86-64 target (SSE2 .. AVX-512) and chosen at
// run time (HWY_DYNAMIC_DISPATCH).
//
// The algebra is fastSat's (robust.cpp): with t = b - a, n_i = e_{i+1} x e_{i+2}, m_j likewise
// from f, det = n_0 . e_0 (= det[e0 e1 e2], the same for every i in exact arithmetic), T_i = n_i.t,
// R_ij = n_i.f_j, U_j = m_j.t, S_ij = e_i.m_j, detB = m_0.f_0:
//   face n_i: v = |T_i| - (|det| + sum_j |R_ij|)
//   face m_j: v = |U_j| - (|detB| + sum_i |S_ij|)
//   e_i x f_j: v = |T_i2 R_i1j - T_i1 R_i2j| - |det| (|R_i1j| + |R_i2j| + |S_ij1| + |S_ij2|)
// and the boxes are separated iff v > 0 on some axis (exactly; any parallelepipeds).
//
// Rounding. The exact boxes are the double ones; the filter reads t rounded once to float (from
// the double difference: |dt| <= (2^-53 + 2^-24)|t|) and the half edges rounded to float. With
// u = 2^-24 and gamma_k = k u / (1 - k u), every input has relative error gamma_1 (a coordinate
// that underflows adds at most 2^-150 absolute, see the range below), and each product, sum or
// FMA one more rounding. Bounding each computed quantity by the same expression in absolute
// values, with a = max_i |e_i|_1, b = max_j |f_j|_1, D = |t|_1 (|n_i|_1 <= a^2, |m_j|_1 <= b^2):
//   n_i, m_j: gamma_4 (two inputs, a product, an FMA);  T_i: gamma_8 a^2 D;  U_j: gamma_8 b^2 D;
//   R_ij, det: gamma_8 a^2 b, a^3;  S_ij, detB: gamma_8 a b^2, b^3;
//   face n_i value: gamma_14 a^2 (D + a + 3b) (the terms above plus 5 additions);
//   face m_j value: gamma_14 b^2 (D + b + 3a);
//   cross value: x within gamma_18 of |T||R| + |T||R| <= 2 a^4 b D, y within gamma_20 of
//   |det| (2 a^2 b + 2 a b^2) = 2 a^4 b (a + b), so v within gamma_21 2 a^4 b (D + a + b).
// A lane is decided only where |v| exceeds TWICE its error on the deciding axes: the bounds below
// are 64 u a^2 (D + a + 3b), 64 u b^2 (D + b + 3a) and 128 u a^4 b (D + a + b), against errors
// of at most 28u, 28u and 84u of the same expressions (the bound's own 7 roundings cost < 1%).
// Targets without FMA (SSSE3, SSE4) round each product of a MulAdd/MulSub separately: one more
// rounding per cross product and per difference of products, at most 30u, 30u and 92u, still
// below half of each bound.
// Then: v > bound proves exact v > err_float, far above the scalar double test's bound (2^-29
// times smaller), so fastSat separates too; v < -bound on all 15 axes proves an exact overlap
// margin that fastSat's double values also show, so it answers "overlap" too. A decided lane is
// the scalar verdict.
//
// Frame. collides() runs fastSat in the frame of whichever box its canonical order puts first,
// and the filter in the frame of the pair's first box. Face values are the same in both frames;
// a cross value is |det| s in A's frame and |detB| s in B's (s the same exact separation along
// e_i x f_j), with double bounds 48 u_d a^4 b (D + a + b) and 48 u_d b^4 a (D + a + b). From exact
// |v_A| > bound_A / 2 = 64 u a^4 b (D + a + b) and |det| <= a^3 follows |v_B| > 64 u a b |detB|
// (D + a + b), which exceeds twice B's double bound when |detB| > 1.5 * 2^-29 b^3. So lanes are
// decided only where both boxes have |det| >= 2^-18 edgeScale^3 (computed; its error is below
// 2^-21 edgeScale^3): then the scalar test decides on its fast SAT in either frame, as the filter
// did. Flatter boxes (and every other case the filter leaves) go to the scalar test.
//
// Range: a and b in [2^-16, 2^16] and D <= 2^16, else the lane is undecided. Then every product
// (at most six lengths) is below 2^100 (no overflow) and every bound is at least 2^-112, while
// the absolute errors of underflow (2^-149 per operation, a few hundred operations, or an input
// coordinate below float's range, 2^-150 times at most five factors of the lane's own scale) stay
// below 2^-130: far inside the factor two. Degenerate lanes (flat boxes, parallel edges: a cross
// axis with x = y = 0) cannot be proven either way on that axis, so an overlap there is undecided
// and the scalar test (near-parallel stage, GJK) decides it.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "batch_kernel.cpp"
#include <hwy/foreach_target.h>  // re-includes this file once per target (must precede highway.h)

#include <hwy/highway.h>

#include "batch_kernel.hpp"
#include "batch_simd-inl.h"

HWY_BEFORE_NAMESPACE();
namespace fw::collision::detail {
namespace HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;
using D = hn::CappedTag<float, kBlockLanes>;
using V = hn::Vec<D>;

using V3 = Lanes3<D>;

/// The 15 axes of the lanes from `lane0` (see above), their bits ORed into decided and overlap.
HWY_INLINE void filterVector(const BoxLaneBlock& block, std::size_t lane0, std::uint32_t& decided,
                             std::uint32_t& overlapBits) {
  const D d;
  auto load = [&](std::size_t k) HWY_ATTR { return hn::Load(d, &block.field[k][lane0]); };
  const V3 t{load(0), load(1), load(2)};
  const V3 e[3] = {{load(3), load(4), load(5)}, {load(6), load(7), load(8)}, {load(9), load(10), load(11)}};
  const V3 f[3] = {{load(12), load(13), load(14)}, {load(15), load(16), load(17)}, {load(18), load(19), load(20)}};
  const V3 n[3] = {crossFused(e[1], e[2]), crossFused(e[2], e[0]), crossFused(e[0], e[1])};
  const V3 m[3] = {crossFused(f[1], f[2]), crossFused(f[2], f[0]), crossFused(f[0], f[1])};
  const V absDet = hn::Abs(dotFused(n[0], e[0]));
  const V absDetB = hn::Abs(dotFused(m[0], f[0]));
  const V a = hn::Max(hn::Max(norm1(e[0]), norm1(e[1])), norm1(e[2]));
  const V b = hn::Max(hn::Max(norm1(f[0]), norm1(f[1])), norm1(f[2]));
  const V dist = norm1(t);

  const V u = hn::Set(d, 0x1p-24f);
  const V three = hn::Set(d, 3.0f);
  const V boundA =
      hn::Mul(hn::Mul(hn::Set(d, 64.0f * 0x1p-24f), hn::Mul(a, a)), hn::Add(dist, hn::MulAdd(three, b, a)));
  const V boundB =
      hn::Mul(hn::Mul(hn::Set(d, 64.0f * 0x1p-24f), hn::Mul(b, b)), hn::Add(dist, hn::MulAdd(three, a, b)));
  const V a2 = hn::Mul(a, a);
  const V boundX =
      hn::Mul(hn::Mul(hn::Mul(hn::Set(d, 128.0f), u), hn::Mul(hn::Mul(a2, a2), b)), hn::Add(dist, hn::Add(a, b)));

  hn::Mask<D> separated = hn::Lt(boundA, hn::Zero(d));  // all false
  hn::Mask<D> overlap = hn::Not(separated);
  auto axis = [&](V value, V bound) HWY_ATTR {
    separated = hn::Or(separated, hn::Gt(value, bound));
    overlap = hn::And(overlap, hn::Lt(value, hn::Neg(bound)));
  };
  V T[3], absR[3][3], R[3][3], absS[3][3];
  for (int i = 0; i < 3; ++i) {
    T[i] = dotFused(n[i], t);
    for (int j = 0; j < 3; ++j) {
      R[i][j] = dotFused(n[i], f[j]);
      absR[i][j] = hn::Abs(R[i][j]);
    }
    axis(hn::Sub(hn::Abs(T[i]), hn::Add(hn::Add(absDet, absR[i][0]), hn::Add(absR[i][1], absR[i][2]))), boundA);
  }
  for (int j = 0; j < 3; ++j) {
    const V U = dotFused(m[j], t);
    for (int i = 0; i < 3; ++i) absS[i][j] = hn::Abs(dotFused(e[i], m[j]));
    axis(hn::Sub(hn::Abs(U), hn::Add(hn::Add(absDetB, absS[0][j]), hn::Add(absS[1][j], absS[2][j]))), boundB);
  }
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const V x = hn::MulSub(T[i2], R[i1][j], hn::Mul(T[i1], R[i2][j]));
      const V y = hn::Mul(absDet, hn::Add(hn::Add(absR[i1][j], absR[i2][j]), hn::Add(absS[i][j1], absS[i][j2])));
      axis(hn::Sub(hn::Abs(x), y), boundX);
    }
  }
  // Lanes out of the filter's range (or with a non-finite input), or with a box too flat for the
  // frame argument above, are neither.
  const V lo = hn::Set(d, 0x1p-16f), hi = hn::Set(d, 0x1p16f);
  const V flat = hn::Set(d, 0x1p-18f);
  const hn::Mask<D> conditioned =
      hn::And(hn::Ge(absDet, hn::Mul(flat, hn::Mul(a2, a))), hn::Ge(absDetB, hn::Mul(flat, hn::Mul(hn::Mul(b, b), b))));
  const hn::Mask<D> inRange =
      hn::And(hn::And(hn::And(hn::Ge(a, lo), hn::Le(a, hi)), hn::And(hn::Ge(b, lo), hn::Le(b, hi))),
              hn::And(hn::Le(dist, hi), conditioned));
  const hn::Mask<D> overlapping = hn::AndNot(separated, hn::And(overlap, inRange));
  decided |= maskBits(d, hn::Or(hn::And(separated, inRange), overlapping), lane0);
  overlapBits |= maskBits(d, overlapping, lane0);
}

/// filterBoxLanes for this target.
void FilterBoxLanes(const BoxLaneBlock* block, std::uint32_t* decided, std::uint32_t* overlap) {
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  std::uint32_t decidedBits = 0, overlapBits = 0;
  for (std::size_t lane0 = 0; lane0 < kBlockLanes; lane0 += lanes)
    filterVector(*block, lane0, decidedBits, overlapBits);
  *decided = decidedBits;
  *overlap = overlapBits;
}

}  // namespace HWY_NAMESPACE
}  // namespace fw::collision::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace fw::collision::detail {

HWY_EXPORT(FilterBoxLanes);

void filterBoxLanes(const BoxLaneBlock& block, std::uint32_t& decided, std::uint32_t& overlap) {
  HWY_DYNAMIC_DISPATCH(FilterBoxLanes)(&block, &decided, &overlap);
}

}  // namespace fw::collision::detail
#endif
