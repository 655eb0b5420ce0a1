// The float sphere-box filter of collideBatch: robust.cpp's sphere-box test (intersects(WorldSphere,
// PlacedObb)) in float on 16 pairs at once, compiled by Google Highway for every x86-64 target and
// chosen at run time. A point is the sphere of radius 0 (as robust.cpp tests it).
//
// The tests are robust.cpp's, in the box's face frame: with p = sphere centre - box centre, n_i =
// e_{i+1} x e_{i+2}, det_i = n_i . e_i, T_i = n_i . p (det_i times the edge coordinate of p):
//   slab i:  |T_i| - |det_i| - r |n_i|_1 > 0 proves a separation (the box lies in |n_i . x| <= |det_i|);
//   inside:  |T_i| - |det_i| < 0 on every i proves an overlap (the centre is in the box);
//   clamp:   q = sum_i c_i e_i with c_i = clamp(T_i / det_i, -1, 1) is a box point, so |p - q| < r
//            proves an overlap;
//   plane:   with w = p - q, w . p - sum_i |w . e_i| > r |w| (the centre beyond the box's support
//            plane normal to w) proves a separation, for any w.
//
// Rounding. The exact shapes are the double ones; the lanes hold p rounded once to float (from the
// double difference), the half edges and r rounded to float. With u = 2^-24, gamma_k = k u / (1 - k
// u), a_i = |e_i|_1, a = max_i a_i, P = |p|_1, N_i = a_{i+1} a_{i+2} >= |n_i|_1, every input has
// relative error gamma_1 (an underflowing coordinate adds at most 2^-150 absolute, see the range
// below) and, bounding each computed quantity by the same expression in absolute values:
//   n_i: gamma_4 N_i (in L1);  T_i: gamma_8 N_i P;  det_i: gamma_8 N_i a_i;  |n_i|_1 (which
//   bounds |n_i| from above, so the slab test stays a proof): gamma_6 a^2;  r |n_i|_1: gamma_8 r
//   a^2;  slab value: gamma_12 a^2 (P + a + r).
//   A coefficient c(T, det) = clamp(T / det, -1, 1) moves by at most (|dT| + |ddet|) / min |det|
//   (its partial derivatives are 1 / det and -T / det^2, both at most 1 / |det| where it is not
//   clamped), so c_i is within 10u N_i (P + a_i) / |det_i| + 2u of the exact clamped coefficient
//   (given |det_i| >= 2^-16 N_i (P + a_i), required below), and q within sum_i a_i times that,
//   at most qErr = 10u a_0 a_1 a_2 (3P + sum_i a_i) / min_i |det_i| + 2u sum_i a_i; |p - q| with the float coefficients
//   taken as exact is within gamma_6 (P + 3a) + gamma_3 |p - q| of the exact distance to that box point. The plane
//   value is within gamma_10 |w|_1 (P + 3a + r) for the float w taken as exact, and moves by at most |dw| (P + 3a + r)
//   when w moves by dw (the float w is within 8u (P + 3a) of p - q with its coefficients).
// A lane is decided only past bounds of at least twice those errors: slab 32u a^2 (P + a + r),
// inside 32u a^2 (P + a), clamp 16u (P + 3a + r + |p - q|) + slop, plane (16u |w|_1 + 8u (P + 3a +
// r) + slop) (P + 3a + r), where slop = 2 qErr + 2^-40 (|c_s|_1 + |c_b|_1) also covers the scalar
// test's own coefficients and its rounding, which grows with the world centres, not with p.
//
// Why a decided lane is the scalar verdict. Past these bounds the exact margin exceeds about 2^-19
// of the lane's scale, ~2^30 times the double test's own bounds (robust.cpp), and the scalar test
// decides on the same argument: a proven slab separation is one of its slabs (it may stop earlier,
// at the bounding spheres or another slab, with the same "separated"), a proven inside is its
// "inside", and a proven clamp overlap or plane separation is its own at its clamped point (its q
// and v are within the slop of the float ones; these two need every |det_i| >= 2^-16 N_i (P + a_i)
// and >= 2^-30 a^2 (P + a), far above its clampSafe threshold). Neither test answers "overlap" on a
// separated pair or the reverse, so the first proven verdict is the scalar one.
//
// Range: a in [2^-16, 2^16], P <= 2^16 and r <= 2^16, else undecided; the lane filler (batch_run.hpp)
// puts NaN in r where the double P is nonzero but below 2^-126 (the scalar test would leave its fast
// path there), and a NaN anywhere leaves the lane undecided. Products then stay below 2^100 and the
// bounds above 2^-90, far above the 2^-140 that underflow can add.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "batch_sphere.cpp"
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

/// The four tests of the lanes from `lane0` (see above), their bits ORed into decided and overlap.
HWY_INLINE void sphereVector(const SphereLaneBlock& block, std::size_t lane0, std::uint32_t& decided,
                             std::uint32_t& overlapBits) {
  const D d;
  auto load = [&](std::size_t k) HWY_ATTR { return hn::Load(d, &block.field[k][lane0]); };
  const V3 p{load(0), load(1), load(2)};
  const V3 e[3] = {{load(3), load(4), load(5)}, {load(6), load(7), load(8)}, {load(9), load(10), load(11)}};
  const V r = load(12);
  const V centres = load(13);
  const V edge[3] = {norm1(e[0]), norm1(e[1]), norm1(e[2])};  // a_i = |e_i|_1
  const V a = hn::Max(hn::Max(edge[0], edge[1]), edge[2]);
  const V dist = norm1(p);
  const V u = hn::Set(d, 0x1p-24f);
  const V scale = hn::Mul(hn::Mul(a, a), hn::Add(dist, a));  // a^2 (P + a)
  const V boundIn = hn::Mul(hn::Set(d, 32.0f * 0x1p-24f), scale);
  const V boundSlab = hn::Mul(hn::Set(d, 32.0f * 0x1p-24f), hn::MulAdd(hn::Mul(a, a), r, scale));
  hn::Mask<D> separated = hn::Lt(a, hn::Zero(d));  // all false
  hn::Mask<D> inside = hn::Not(separated);
  hn::Mask<D> conditioned = inside;
  V minDet = hn::Set(d, 0x1p100f);
  V3 q{hn::Zero(d), hn::Zero(d), hn::Zero(d)};
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    const V3 n = crossFused(e[i1], e[i2]);
    const V det = dotFused(n, e[i]);
    const V absDet = hn::Abs(det);
    const V T = dotFused(n, p);
    const V gap = hn::Sub(hn::Abs(T), absDet);
    separated = hn::Or(separated, hn::Gt(hn::NegMulAdd(r, norm1(n), gap), boundSlab));  // |n|_1 >= |n|
    inside = hn::And(inside, hn::Lt(gap, hn::Neg(boundIn)));
    // N_i (P + a_i), N_i = a_i1 a_i2 >= |n_i|_1: the coefficient's error is 10u N_i (P + a_i) / |det_i| + 2u.
    const V reach = hn::Mul(hn::Mul(edge[i1], edge[i2]), hn::Add(dist, edge[i]));
    conditioned = hn::And(conditioned, hn::And(hn::Ge(absDet, hn::Mul(hn::Set(d, 0x1p-16f), reach)),
                                               hn::Ge(absDet, hn::Mul(hn::Set(d, 0x1p-30f), scale))));
    minDet = hn::Min(minDet, absDet);
    const V c = hn::Clamp(hn::Div(T, det), hn::Set(d, -1.0f), hn::Set(d, 1.0f));
    q = {hn::MulAdd(c, e[i].x, q.x), hn::MulAdd(c, e[i].y, q.y), hn::MulAdd(c, e[i].z, q.z)};
  }
  // qErr = sum_i a_i (10u N_i (P + a_i) / |det_i| + 2u) <= 10u a_0 a_1 a_2 (3P + sum_i a_i) / min_i |det_i|
  // + 2u sum_i a_i (a_i N_i = a_0 a_1 a_2).
  const V edges = hn::Add(hn::Add(edge[0], edge[1]), edge[2]);
  const V volume = hn::Mul(hn::Mul(edge[0], edge[1]), edge[2]);
  const V qErr = hn::MulAdd(hn::Mul(hn::Set(d, 10.0f * 0x1p-24f), volume),
                            hn::Div(hn::MulAdd(hn::Set(d, 3.0f), dist, edges), minDet), hn::Mul(hn::Add(u, u), edges));
  const V3 w{hn::Sub(p.x, q.x), hn::Sub(p.y, q.y), hn::Sub(p.z, q.z)};
  const V length = hn::Sqrt(dotFused(w, w));
  const V size = hn::Add(hn::MulAdd(hn::Set(d, 3.0f), a, dist), r);  // P + 3a + r
  // The clamped point within r: overlap.
  const V slop = hn::MulAdd(hn::Set(d, 0x1p-40f), centres, hn::Add(qErr, qErr));
  const V boundQ = hn::MulAdd(hn::Set(d, 16.0f * 0x1p-24f), hn::Add(size, length), slop);
  const hn::Mask<D> reaches = hn::And(conditioned, hn::Lt(hn::Sub(length, r), hn::Neg(boundQ)));
  // The centre beyond the box's support plane normal to w by more than r |w|: separated. The
  // scalar's v is within 2 qErr + 2u (P + 3a) + slop of w, which moves the value by at most that
  // times P + 3a + r.
  const V support =
      hn::Add(hn::Add(hn::Abs(dotFused(w, e[0])), hn::Abs(dotFused(w, e[1]))), hn::Abs(dotFused(w, e[2])));
  const V beyond = hn::NegMulAdd(r, length, hn::Sub(dotFused(w, p), support));
  const V moved = hn::MulAdd(hn::Set(d, 8.0f * 0x1p-24f), size, slop);
  const V boundV = hn::Mul(hn::MulAdd(hn::Set(d, 16.0f * 0x1p-24f), norm1(w), moved), size);
  separated = hn::Or(separated, hn::And(conditioned, hn::Gt(beyond, boundV)));
  const V lo = hn::Set(d, 0x1p-16f), hi = hn::Set(d, 0x1p16f);
  const hn::Mask<D> inRange = hn::And(hn::And(hn::Ge(a, lo), hn::Le(a, hi)), hn::And(hn::Le(dist, hi), hn::Le(r, hi)));
  const hn::Mask<D> overlapping = hn::AndNot(separated, hn::And(hn::Or(inside, reaches), inRange));
  decided |= maskBits(d, hn::Or(hn::And(separated, inRange), overlapping), lane0);
  overlapBits |= maskBits(d, overlapping, lane0);
}

/// filterSphereLanes for this target.
void FilterSphereLanes(const SphereLaneBlock* block, std::uint32_t* decided, std::uint32_t* overlap) {
  const D d;
  const std::size_t lanes = hn::Lanes(d);
  std::uint32_t decidedBits = 0, overlapBits = 0;
  for (std::size_t lane0 = 0; lane0 < kBlockLanes; lane0 += lanes)
    sphereVector(*block, lane0, decidedBits, overlapBits);
  *decided = decidedBits;
  *overlap = overlapBits;
}

// ---- the exact stage: robust.cpp's sphere-box test in double, operation for operation ----------
//
// Its verdicts are the scalar ones for the reason batch_exact.cpp gives for boxes: the same IEEE
// operations in the same order (this file and robust.cpp are compiled with -ffp-contract=off), so
// every value, bound and comparison is the scalar one, and a lane is decided where the scalar test
// decides before GJK. Its first test, the bounding spheres, is left out: where it separates, every
// other test either proves "separated" too or leaves the lane to the scalar test, which then
// answers from the same spheres.

using DD = hn::CappedTag<double, kBlockLanes>;
using VD = hn::Vec<DD>;
using VD3 = Lanes3<DD>;

HWY_INLINE VD3 subD(const VD3& p, const VD3& q) { return {hn::Sub(p.x, q.x), hn::Sub(p.y, q.y), hn::Sub(p.z, q.z)}; }

/// intersects(WorldSphere, PlacedObb) on the lanes from `lane0`, short of its bounding spheres and GJK.
HWY_INLINE void sphereExactVector(const SphereExactBlock& block, std::size_t lane0, std::uint32_t& decided,
                                  std::uint32_t& overlapBits) {
  const DD d;
  auto load = [&](std::size_t k) HWY_ATTR { return hn::Load(d, &block.field[k][lane0]); };
  const VD3 e[3] = {{load(0), load(1), load(2)}, {load(3), load(4), load(5)}, {load(6), load(7), load(8)}};
  const VD r = load(9);
  const VD3 cb{load(10), load(11), load(12)}, cs{load(13), load(14), load(15)};
  constexpr double kU = 0x1p-53;
  const VD a = hn::Max(hn::Max(norm1(e[0]), norm1(e[1])), norm1(e[2]));  // prepare()'s edgeScale
  const VD3 p = subD(cs, cb);
  const VD P = norm1(p);
  const VD lo = hn::Set(d, 0x1p-150), hi = hn::Set(d, 0x1p150);
  const hn::Mask<DD> fast =
      hn::And(hn::And(hn::And(hn::Ge(a, lo), hn::Le(a, hi)), hn::And(hn::Le(P, hi), hn::Le(r, hi))),
              hn::Or(hn::Ge(P, lo), hn::Eq(P, hn::Zero(d))));
  const VD boundT = hn::Mul(hn::Mul(hn::Mul(hn::Set(d, 10.0 * kU), a), a), hn::Add(P, a));
  const VD aaaa = hn::Mul(hn::Mul(hn::Mul(hn::Mul(hn::Set(d, 8.0 * kU), a), a), a), a);
  hn::Mask<DD> slab = hn::Lt(a, hn::Zero(d));  // all false
  hn::Mask<DD> inside = hn::Not(slab), clampSafe = hn::Not(slab);
  VD3 q = cb;
  for (int i = 0; i < 3; ++i) {
    const VD3 n = crossExact(e[(i + 1) % 3], e[(i + 2) % 3]);  // prepare()'s normals and dets
    const VD det = dotExact(n, e[i]);
    const VD T = dotExact(n, p);
    const VD slack = hn::Sub(hn::Sub(hn::Abs(T), hn::Abs(det)), boundT);
    const VD nLength2 = hn::Add(hn::Mul(dotExact(n, n), hn::Set(d, 1.0 + 8.0 * kU)), aaaa);
    slab = hn::Or(slab,
                  hn::And(hn::Gt(slack, hn::Zero(d)), hn::Gt(hn::Mul(hn::Mul(slack, slack), hn::Set(d, 1.0 - 4.0 * kU)),
                                                             hn::Mul(hn::Mul(r, r), nLength2))));
    inside = hn::And(inside, hn::Lt(slack, hn::Mul(hn::Set(d, -2.0), boundT)));
    clampSafe = hn::And(clampSafe, hn::Gt(hn::Abs(det), boundT));
    const VD c = hn::Clamp(hn::Div(T, det), hn::Set(d, -1.0), hn::Set(d, 1.0));
    q = {hn::Add(q.x, hn::Mul(c, e[i].x)), hn::Add(q.y, hn::Mul(c, e[i].y)), hn::Add(q.z, hn::Mul(c, e[i].z))};
  }
  const VD slop = hn::Mul(hn::Set(d, 8.0 * kU), hn::Add(hn::Add(norm1(cb), norm1(cs)), hn::Mul(hn::Set(d, 3.0), a)));
  const VD3 v = subD(cs, q);
  const VD length = hn::Sqrt(dotExact(v, v));
  const hn::Mask<DD> reaches =
      hn::Le(hn::Add(hn::Mul(length, hn::Set(d, 1.0 + 4.0 * kU)), slop), hn::Mul(r, hn::Set(d, 1.0 - 4.0 * kU)));
  const VD reach = hn::Add(hn::Add(hn::Abs(dotExact(v, e[0])), hn::Abs(dotExact(v, e[1]))), hn::Abs(dotExact(v, e[2])));
  const VD v1 = norm1(v);
  const VD beyond = hn::Sub(hn::Sub(dotExact(v, p), reach), hn::Mul(r, length));
  const VD bound = hn::Mul(hn::Mul(hn::Set(d, 16.0 * kU), v1), hn::Add(hn::Add(P, hn::Mul(hn::Set(d, 3.0), a)), r));
  const hn::Mask<DD> plane = hn::And(hn::Ge(v1, hn::Set(d, 0x1p-300)), hn::Gt(beyond, bound));
  // The scalar order: a slab, then inside, then (clamp-safe) the clamped point, then its plane.
  const hn::Mask<DD> overlapping = hn::And(fast, hn::AndNot(slab, hn::Or(inside, hn::And(clampSafe, reaches))));
  const hn::Mask<DD> separated =
      hn::And(fast, hn::Or(slab, hn::AndNot(hn::Or(inside, reaches), hn::And(clampSafe, plane))));
  decided |= maskBits(d, hn::Or(separated, overlapping), lane0);
  overlapBits |= maskBits(d, overlapping, lane0);
}

/// refineSphereLanes for this target.
void RefineSphereLanes(const SphereExactBlock* block, std::size_t lanes, std::uint32_t* decided,
                       std::uint32_t* overlap) {
  runLanes(DD(), *block, lanes, sphereExactVector, decided, overlap);
}

}  // namespace HWY_NAMESPACE
}  // namespace fw::collision::detail
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace fw::collision::detail {

HWY_EXPORT(FilterSphereLanes);
HWY_EXPORT(RefineSphereLanes);

void filterSphereLanes(const SphereLaneBlock& block, std::uint32_t& decided, std::uint32_t& overlap) {
  HWY_DYNAMIC_DISPATCH(FilterSphereLanes)(&block, &decided, &overlap);
}

void refineSphereLanes(const SphereExactBlock& block, std::size_t lanes, std::uint32_t& decided,
                       std::uint32_t& overlap) {
  HWY_DYNAMIC_DISPATCH(RefineSphereLanes)(&block, lanes, &decided, &overlap);
}

}  // namespace fw::collision::detail
#endif
