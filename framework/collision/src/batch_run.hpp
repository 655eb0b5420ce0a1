// Internal: the batch loop of collideBatch (batch.cpp; the broad phase's narrow stage calls
// collideBatch over its leaves' BoxBatch, kept in node order). Box pairs are
// gathered, 16 at a time, into a structure-of-arrays block for the float filter (batch_kernel.cpp);
// the lanes it cannot decide go, together, through the exact stage (batch_exact.cpp: the scalar
// fast SAT in double, operation for operation), and the lanes that one leaves and every other pair
// type take the scalar collides(), so every verdict is the scalar one.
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

/// Stretches that skip a stage: box pairs sent straight to the scalar test after exact-stage lanes
/// that were mostly left to it (resting contact of exactly parallel boxes: a cross axis with no
/// value either way), and straight to the exact stage after a float block that was mostly left to
/// it (near-parallel boxes: float cannot see their cross axes). Each stretch is 16 pairs, doubling
/// while the probe after it still goes that way, at most 1024.
inline constexpr std::size_t kMinBypass = 16;
inline constexpr std::size_t kMaxBypass = 1024;

/// A stretch that skips a stage (see kMinBypass).
struct Stretch {
  std::size_t left = 0;           ///< pairs of the current stretch still to send
  std::size_t next = kMinBypass;  ///< length of the next stretch
  /// After a probe: a new (longer) stretch when most of the probe went the skipping way.
  void probe(std::size_t skipping, std::size_t of) {
    if (2 * skipping > of) {
      left = next;
      next = std::min(2 * next, kMaxBypass);
    } else {
      next = kMinBypass;
    }
  }
  /// Whether the pair at hand is sent past the stage (and counts it).
  bool take() {
    if (left == 0) return false;
    --left;
    return true;
  }
};

/// The batch loop: takes(i) says whether the filter takes pair i, fill(i, block, lane) writes it
/// into a lane of the float filter, exact(i, block, lane) into a lane of the exact stage, scalar(i)
/// is its scalar verdict. Lanes fill in pair order; each full float block is filtered and its
/// undecided lanes go through the exact stage together (as do each 16 pairs of a stretch straight
/// to it); what that leaves is tested one by one.
template <class Takes, class Fill, class Exact, class Scalar>
void runBatch(std::size_t count, const Takes& takes, const Fill& fill, const Exact& exact, const Scalar& scalar,
              std::span<bool> out, BatchStats* stats) {
  BoxLaneBlock block{};
  ExactLaneBlock exactBlock{};
  std::array<std::size_t, kBlockLanes> pairOfLane{}, pairOfExact{};
  std::size_t lanes = 0, pending = 0;
  Stretch toScalar, toExact;
  BatchStats counts;
  // The exact stage on the queued lanes; a stretch past both stages follows when it left most of
  // the `probe` pairs those lanes came from to the scalar test.
  auto refine = [&](std::size_t probe) __attribute__((noinline)) {
    std::uint32_t decided = 0, overlap = 0;
    refineBoxLanes(exactBlock, pending, decided, overlap);
    std::size_t undecided = 0;
    for (std::size_t l = 0; l < pending; ++l) {
      const std::size_t i = pairOfExact[l];
      if ((decided >> l) & 1u) {
        out[i] = ((overlap >> l) & 1u) != 0;
      } else {
        out[i] = scalar(i);
        ++undecided;
      }
    }
    counts.refined += pending - undecided;
    counts.undecided += undecided;
    toScalar.probe(undecided, probe);
    pending = 0;
  };
  auto queue = [&](std::size_t i) {
    exact(i, exactBlock, pending);
    pairOfExact[pending++] = i;
  };
  auto flush = [&] {
    std::uint32_t decided = 0, overlap = 0;
    filterBoxLanes(block, decided, overlap);
    std::size_t left = 0;
    for (std::size_t l = 0; l < lanes; ++l) {
      const std::size_t i = pairOfLane[l];
      if ((decided >> l) & 1u) {
        out[i] = ((overlap >> l) & 1u) != 0;
      } else {
        queue(i);
        ++left;
      }
    }
    counts.filtered += lanes;
    if (pending > 0) refine(lanes);
    toExact.probe(left, lanes);
    lanes = 0;
  };
  // A pair in a stretch that skips a stage (rare: kept off the float path's branch).
  auto skip = [&](std::size_t i) {
    if (toScalar.take()) {
      ++counts.bypassed;
      out[i] = scalar(i);
      return;
    }
    (void)toExact.take();
    ++counts.exactOnly;
    queue(i);
    if (pending == kBlockLanes || toExact.left == 0) refine(pending);  // a full queue, or the stretch's end
  };
  for (std::size_t i = 0; i < count; ++i) {
    if (!takes(i)) {
      out[i] = scalar(i);
    } else if ((toScalar.left | toExact.left) != 0) {
      skip(i);
    } else {
      fill(i, block, lanes);
      pairOfLane[lanes++] = i;
      if (lanes == kBlockLanes) flush();
    }
  }
  if (pending > 0) refine(pending);
  if (lanes > 0) flush();  // the lanes past `lanes` hold older pairs: their bits are ignored
  if (stats != nullptr) *stats = counts;
}

}  // namespace fw::collision::detail
