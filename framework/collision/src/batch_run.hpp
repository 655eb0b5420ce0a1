// Internal: the batch loop of collideBatch (batch.cpp; the broad phase's narrow stage calls
// collideBatch over its leaves' BoxBatch, kept in node order). Box pairs are
// gathered, 16 at a time, into a structure-of-arrays block for the float filter (batch_kernel.cpp);
// the lanes it cannot decide and every other pair type take the scalar collides(), so every
// verdict is the scalar one.
#pragma once

#include "batch_kernel.hpp"

#include "fw/collision/batch.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace fw::collision::detail {

/// BoxBatch::Box::kind.
enum BoxKind : std::uint32_t { kNotBox = 0, kAabbBox = 1, kObbBox = 2 };

/// The compact box of a placed collider: an obb's parallelepiped, an aabb as the box with axis
/// half edges (asBox), kind kNotBox for the rest.
[[nodiscard]] BoxBatch::Box compactBox(const PlacedCollider& collider);

/// Whether the filter takes the pair: two boxes, not both aabbs (two aabbs are an interval test,
/// and their parallel edges would leave every overlap undecided).
[[nodiscard]] inline bool filterTakes(std::uint32_t a, std::uint32_t b) {
  return a != kNotBox && b != kNotBox && (a == kObbBox || b == kObbBox);
}

/// A double rounded to float, clamped first so that magnitudes beyond float's range stay finite
/// (2^30 is already far outside the filter's range: such a lane is undecided).
[[nodiscard]] inline float toFilterFloat(double x) { return static_cast<float>(std::clamp(x, -0x1p30, 0x1p30)); }

/// Writes the pair into lane `lane` of the block (t from the double centres, then rounded).
inline void fillLane(BoxLaneBlock& block, std::size_t lane, const BoxBatch::Box& a, const BoxBatch::Box& b) {
  for (int k = 0; k < 3; ++k) block.field[k][lane] = toFilterFloat(b.centre[k] - a.centre[k]);
  for (int k = 0; k < 9; ++k) {
    block.field[3 + k][lane] = a.halfEdges[k];
    block.field[12 + k][lane] = b.halfEdges[k];
  }
}

/// Box pairs sent straight to the scalar test after a block whose lanes were mostly undecided:
/// 16, doubling while the probe blocks stay mostly undecided, at most kMaxBypass. Near-parallel
/// resting contact (face on face: the cross axes are degenerate) leaves most lanes undecided, and
/// there the filter would only add its cost to the scalar one.
inline constexpr std::size_t kMinBypass = 16;
inline constexpr std::size_t kMaxBypass = 1024;

/// The batch loop: takes(i) says whether the filter takes pair i, fill(i, block, lane) writes it
/// into a lane, scalar(i) is its scalar verdict. Lanes fill in pair order; each full block is
/// filtered, its undecided lanes tested one by one.
template <class Takes, class Fill, class Scalar>
void runBatch(std::size_t count, const Takes& takes, const Fill& fill, const Scalar& scalar, std::span<bool> out,
              BatchStats* stats) {
  BoxLaneBlock block{};
  std::array<std::size_t, kBlockLanes> pairOfLane{};
  std::size_t lanes = 0, bypass = 0, nextBypass = kMinBypass;
  BatchStats counts;
  auto flush = [&] {
    std::uint32_t decided = 0, overlap = 0;
    filterBoxLanes(block, decided, overlap);
    std::size_t undecided = 0;
    for (std::size_t l = 0; l < lanes; ++l) {
      const std::size_t i = pairOfLane[l];
      if ((decided >> l) & 1u) {
        out[i] = ((overlap >> l) & 1u) != 0;
      } else {
        out[i] = scalar(i);
        ++undecided;
      }
    }
    counts.filtered += lanes;
    counts.undecided += undecided;
    if (2 * undecided > lanes) {
      bypass = nextBypass;
      nextBypass = std::min(2 * nextBypass, kMaxBypass);
    } else {
      nextBypass = kMinBypass;
    }
    lanes = 0;
  };
  for (std::size_t i = 0; i < count; ++i) {
    if (!takes(i)) {
      out[i] = scalar(i);
    } else if (bypass > 0) {
      --bypass;
      ++counts.bypassed;
      out[i] = scalar(i);
    } else {
      fill(i, block, lanes);
      pairOfLane[lanes++] = i;
      if (lanes == kBlockLanes) flush();
    }
  }
  if (lanes > 0) flush();  // the lanes past `lanes` hold older pairs: their bits are ignored
  if (stats != nullptr) *stats = counts;
}

}  // namespace fw::collision::detail
