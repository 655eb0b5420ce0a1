// Internal: what both SIMD stages of collideBatch share (batch_kernel.cpp, batch_exact.cpp), once
// per Highway target: lanes-wide 3-vectors, their cross and dot products (fused for the float filters, glm's order for
// the exact stages), robust.cpp's L1 norm and a mask as lane bits. Include it
// after hwy/highway.h in a file that hwy/foreach_target.h re-includes: Highway's toggle guard below
// compiles it once per target.
#if defined(FW_COLLISION_BATCH_SIMD_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef FW_COLLISION_BATCH_SIMD_INL_H_
#undef FW_COLLISION_BATCH_SIMD_INL_H_
#else
#define FW_COLLISION_BATCH_SIMD_INL_H_
#endif

#include <hwy/highway.h>

#include <cstddef>
#include <cstdint>

HWY_BEFORE_NAMESPACE();
namespace fw::collision::detail {
namespace HWY_NAMESPACE {

namespace hn = hwy::HWY_NAMESPACE;

/// Three lanes-wide coordinates of the tag D.
template <class D>
struct Lanes3 {
  hn::Vec<D> x, y, z;  ///< the coordinates, one lane per pair
};

/// p x q with each component as one product and one fused multiply-subtract (the float filters).
template <class D>
HWY_INLINE Lanes3<D> crossFused(const Lanes3<D>& p, const Lanes3<D>& q) {
  return {hn::MulSub(p.y, q.z, hn::Mul(p.z, q.y)), hn::MulSub(p.z, q.x, hn::Mul(p.x, q.z)),
          hn::MulSub(p.x, q.y, hn::Mul(p.y, q.x))};
}

/// p . q as fused multiply-adds (the float filters).
template <class D>
HWY_INLINE hn::Vec<D> dotFused(const Lanes3<D>& p, const Lanes3<D>& q) {
  return hn::MulAdd(p.x, q.x, hn::MulAdd(p.y, q.y, hn::Mul(p.z, q.z)));
}

/// glm::cross, operation for operation (the exact stages).
template <class D>
HWY_INLINE Lanes3<D> crossExact(const Lanes3<D>& p, const Lanes3<D>& q) {
  return {hn::Sub(hn::Mul(p.y, q.z), hn::Mul(q.y, p.z)), hn::Sub(hn::Mul(p.z, q.x), hn::Mul(q.z, p.x)),
          hn::Sub(hn::Mul(p.x, q.y), hn::Mul(q.x, p.y))};
}

/// glm::dot: (x + y) + z of the products (the exact stages).
template <class D>
HWY_INLINE hn::Vec<D> dotExact(const Lanes3<D>& p, const Lanes3<D>& q) {
  return hn::Add(hn::Add(hn::Mul(p.x, q.x), hn::Mul(p.y, q.y)), hn::Mul(p.z, q.z));
}

/// (|x| + |y|) + |z| on every lane (robust.cpp's norm1, in that order).
template <class D>
HWY_INLINE hn::Vec<D> norm1(const Lanes3<D>& p) {
  return hn::Add(hn::Add(hn::Abs(p.x), hn::Abs(p.y)), hn::Abs(p.z));
}

/// The mask's lanes as bits, lane l at bit shift + l (16 lanes at most).
template <class D>
HWY_INLINE std::uint32_t maskBits(D d, hn::Mask<D> mask, std::size_t shift) {
  std::uint8_t bits[8] = {};
  (void)hn::StoreMaskBits(d, mask, bits);
  return (std::uint32_t{bits[0]} | std::uint32_t{bits[1]} << 8) << shift;
}

/// Runs `vector(block, lane0, decided, overlap)` over the first `lanes` lanes of a block, a vector
/// of d at a time, and keeps only those lanes' bits (the refine stages' partly filled blocks).
template <class D, class Block, class Vector>
HWY_INLINE void runLanes(D d, const Block& block, std::size_t lanes, Vector vector, std::uint32_t* decided,
                         std::uint32_t* overlap) {
  const std::size_t step = hn::Lanes(d);
  std::uint32_t decidedBits = 0, overlapBits = 0;
  for (std::size_t lane0 = 0; lane0 < lanes; lane0 += step) vector(block, lane0, decidedBits, overlapBits);
  const std::uint32_t used = lanes >= 32 ? ~0u : (1u << lanes) - 1u;
  *decided = decidedBits & used;
  *overlap = overlapBits & used;
}

}  // namespace HWY_NAMESPACE
}  // namespace fw::collision::detail
HWY_AFTER_NAMESPACE();

#endif  // FW_COLLISION_BATCH_SIMD_INL_H_ toggle
