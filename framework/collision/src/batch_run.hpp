// Internal: the batch loop of collideBatch (batch.cpp; the broad phase's narrow stage calls
// collideBatch over its leaves' BoxBatch, kept in node order). Box pairs are
// gathered, 16 at a time, into a structure-of-arrays block for the float filter (batch_kernel.cpp);
// the lanes it cannot decide go, together, through the exact stage (batch_exact.cpp: the scalar
// fast SAT in double, operation for operation), and the lanes that one leaves and every other pair
// type take the scalar collides(), so every verdict is the scalar one. Sphere-obb and point-obb
// pairs have their own float filter (batch_sphere.cpp), whose undecided lanes take the scalar
// sphere-box test.
#pragma once

#include "batch_kernel.hpp"

#include "fw/collision/batch.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

namespace fw::collision::detail {

/// BoxBatch::Box::kind.
enum BoxKind : std::uint32_t { kNotBox = 0, kAabbBox = 1, kObbBox = 2, kSphereLike = 3 };

/// The compact box of a placed collider: an obb's parallelepiped, an aabb as the box with axis
/// half edges (asBox), a sphere or a point (radius 0) as its centre and float radius (halfEdges[0]),
/// kind kNotBox for the rest.
[[nodiscard]] BoxBatch::Box compactBox(const PlacedCollider& collider);

/// Which stage takes a pair first.
enum class PairPath : std::uint8_t {
  Scalar,  ///< collides() alone
  Box,     ///< the float box filter: two boxes, not both aabbs (two aabbs are an interval test,
           ///< and their parallel edges would leave every overlap undecided)
  Sphere,  ///< the float sphere-box filter: a sphere or point and an obb
};

/// The path of a pair of kinds.
[[nodiscard]] inline PairPath pathOf(std::uint32_t a, std::uint32_t b) {
  const bool boxA = a == kAabbBox || a == kObbBox, boxB = b == kAabbBox || b == kObbBox;
  if (boxA && boxB && (a == kObbBox || b == kObbBox)) return PairPath::Box;
  if ((a == kSphereLike && b == kObbBox) || (a == kObbBox && b == kSphereLike)) return PairPath::Sphere;
  return PairPath::Scalar;
}

/// A double rounded to float, clamped first so that magnitudes beyond float's range stay finite
/// (2^30 is already far outside the filter's range: such a lane is undecided); a NaN stays NaN. The
/// max-then-min form compiles to two branch-free instructions.
[[nodiscard]] inline float toFilterFloat(double x) {
  return static_cast<float>(std::min(std::max(x, -0x1p30), 0x1p30));
}

/// Writes the pair into lane `lane` of the block (t from the double centres, then rounded).
inline void fillLane(BoxLaneBlock& block, std::size_t lane, const BoxBatch::Box& a, const BoxBatch::Box& b) {
  for (int k = 0; k < 3; ++k) block.field[k][lane] = toFilterFloat(b.centre[k] - a.centre[k]);
  for (int k = 0; k < 9; ++k) {
    block.field[3 + k][lane] = a.halfEdges[k];
    block.field[12 + k][lane] = b.halfEdges[k];
  }
}

/// Writes a sphere-box pair (either order) into lane `lane` of the sphere block (kSphereFields).
inline void fillSphereLane(SphereLaneBlock& block, std::size_t lane, const BoxBatch::Box& a, const BoxBatch::Box& b) {
  const bool sphereFirst = a.kind == kSphereLike;
  const BoxBatch::Box& sphere = sphereFirst ? a : b;
  const BoxBatch::Box& box = sphereFirst ? b : a;
  double scale = 0.0, centre = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double p = sphere.centre[k] - box.centre[k];
    block.field[k][lane] = toFilterFloat(p);
    scale += std::abs(p);
    centre += std::abs(box.centre[k]);
  }
  const double centres = 2.0 * centre + scale;  // >= |sphere centre|_1 + |box centre|_1 (by far, with rounding)
  for (int k = 0; k < 9; ++k) block.field[3 + k][lane] = box.halfEdges[k];
  const bool tiny = scale != 0.0 && scale < 0x1p-126;  // the scalar test would leave its fast path
  block.field[12][lane] = tiny ? std::numeric_limits<float>::quiet_NaN() : sphere.halfEdges[0];
  block.field[13][lane] = static_cast<float>(std::min(centres, 0x1p120));  // past float's range: undecided
}
/// Writes a sphere-box pair into lane `lane` of the exact sphere block (kSphereExactFields): the box's
/// double half edges `edges`, the exact radius, both double centres.
inline void fillSphereExactLane(SphereExactBlock& block, std::size_t lane, const double* boxCentre, const double* edges,
                                const double* sphereCentre, double radius) {
  for (int k = 0; k < 9; ++k) block.field[k][lane] = edges[k];
  block.field[9][lane] = radius;
  for (int k = 0; k < 3; ++k) {
    block.field[10 + k][lane] = boxCentre[k];
    block.field[13 + k][lane] = sphereCentre[k];
  }
}

/// Stretches that skip a stage: box pairs sent straight to the scalar test after exact-stage lanes
/// that were mostly left to it (resting contact of exactly parallel boxes: a cross axis with no
/// value either way), and straight to the exact stage after a float block that left more than a
/// quarter of its lanes to it (near-parallel boxes: float cannot see their cross axes; a box lane
/// through the exact stage costs about what a float lane and its filter do, and the float filter
/// that decides only half of a block saves less than it costs); sphere pairs straight to their exact
/// stage after a float block mostly left to it. Each stretch is 16 pairs, doubling while the probe
/// after it still goes that way, at most 1024.
inline constexpr std::size_t kMinBypass = 16;
inline constexpr std::size_t kMaxBypass = 1024;

/// A stretch that skips a stage (see kMinBypass).
struct Stretch {
  std::size_t numerator = 1;      ///< a stretch follows a probe that sent more than numerator / denominator
  std::size_t denominator = 2;    ///< of its pairs the skipping way
  std::size_t left = 0;           ///< pairs of the current stretch still to send
  std::size_t next = kMinBypass;  ///< length of the next stretch
  /// After a probe: a new (longer) stretch when more than the share went the skipping way.
  void probe(std::size_t skipping, std::size_t of) {
    if (denominator * skipping > numerator * of) {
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

/// The sphere-box lanes of a batched call: filled in pair order, filtered 16 at a time; the lanes
/// the float filter leaves go through the exact sphere-box stage, and what that leaves takes the
/// scalar sphere-box test. After a float block that was mostly left to the exact stage, a stretch of
/// pairs (see Stretch) goes straight to it (spheres resting on faces: float cannot see them; the
/// exact stage costs about what the float lane and its filter do).
struct SphereLanes {
  SphereLaneBlock block{};
  SphereExactBlock exactBlock{};
  std::array<std::size_t, kBlockLanes> pairOfLane{}, pairOfExact{};
  std::size_t lanes = 0, pending = 0;
  Stretch toExact;

  /// Sphere pair i into its lane (the source: see runBatch), testing a block when it is full.
  template <class Source>
  void add(std::size_t i, std::span<bool> out, Source& source, BatchStats& counts) {
    if (toExact.take()) {
      ++counts.sphereExactOnly;
      queue(i, source);
      if (pending == kBlockLanes || toExact.left == 0) refine(out, source, counts);
      return;
    }
    source.fillSphere(i, block, lanes);
    pairOfLane[lanes++] = i;
    if (lanes == kBlockLanes) flush(out, source, counts);
  }

  /// Tests what is left (the end of a call).
  template <class Source>
  void finish(std::span<bool> out, Source& source, BatchStats& counts) {
    if (pending > 0) refine(out, source, counts);
    if (lanes > 0) flush(out, source, counts);
  }

 private:
  template <class Source>
  void queue(std::size_t i, Source& source) {
    source.fillSphereExact(i, exactBlock, pending);
    pairOfExact[pending++] = i;
  }

  /// Filters the filled lanes, writing each decided pair's verdict; the rest go to the exact stage.
  template <class Source>
  void flush(std::span<bool> out, Source& source, BatchStats& counts) {
    std::uint32_t decided = 0, overlap = 0;
    filterSphereLanes(block, decided, overlap);
    for (std::size_t l = 0; l < lanes; ++l) {
      const std::size_t i = pairOfLane[l];
      if ((decided >> l) & 1u) {
        out[i] = ((overlap >> l) & 1u) != 0;
      } else {
        queue(i, source);
      }
    }
    counts.sphereFiltered += lanes;
    toExact.probe(pending, lanes);
    lanes = 0;
    if (pending > 0) refine(out, source, counts);
  }

  /// The exact stage on the queued lanes; what it leaves takes the scalar sphere-box test.
  template <class Source>
  void refine(std::span<bool> out, Source& source, BatchStats& counts) {
    std::uint32_t decided = 0, overlap = 0;
    refineSphereLanes(exactBlock, pending, decided, overlap);
    for (std::size_t l = 0; l < pending; ++l) {
      const std::size_t i = pairOfExact[l];
      const bool certain = ((decided >> l) & 1u) != 0;
      out[i] = certain ? ((overlap >> l) & 1u) != 0 : source.sphereScalar(i);
      counts.sphereRefined += certain ? 1 : 0;
      counts.sphereUndecided += certain ? 0 : 1;
    }
    pending = 0;
  }
};

/// The batch loop over a pair source (batch.cpp has two: placed pairs, and index pairs into a
/// BoxBatch), which gives:
///   path(i): pair i's PairPath;
///   fillBox(i, block, lane): pair i into a lane of the float box filter;
///   fillExact(i, block, lane): into a lane of the exact box stage;
///   fillSphere(i, block, lane), fillSphereExact(i, block, lane): likewise for the sphere filter
///   and its exact stage;
///   sphereScalar(i): a sphere pair's scalar verdict; scalar(i): any pair's.
/// Lanes fill in pair order; each full float block is filtered and its undecided lanes go through
/// the exact stage together (as do each 16 pairs of a stretch straight to it); what that leaves is
/// tested one by one. Sphere pairs fill the sphere block.
template <class Source>
void runBatch(std::size_t count, Source& source, std::span<bool> out, BatchStats* stats) {
  BoxLaneBlock block{};
  ExactLaneBlock exactBlock{};
  SphereLanes spheres;
  std::array<std::size_t, kBlockLanes> pairOfLane{}, pairOfExact{};
  std::size_t lanes = 0, pending = 0;
  Stretch toScalar, toExact{1, 4};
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
        out[i] = source.scalar(i);
        ++undecided;
      }
    }
    counts.refined += pending - undecided;
    counts.undecided += undecided;
    toScalar.probe(undecided, probe);
    pending = 0;
  };
  auto queue = [&](std::size_t i) {
    source.fillExact(i, exactBlock, pending);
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
      out[i] = source.scalar(i);
      return;
    }
    (void)toExact.take();
    ++counts.exactOnly;
    queue(i);
    if (pending == kBlockLanes || toExact.left == 0) refine(pending);  // a full queue, or the stretch's end
  };
  for (std::size_t i = 0; i < count; ++i) {
    const PairPath path = source.path(i);
    if (path == PairPath::Sphere) {
      spheres.add(i, out, source, counts);
    } else if (path == PairPath::Scalar) {
      out[i] = source.scalar(i);
    } else if ((toScalar.left | toExact.left) != 0) {
      skip(i);
    } else {
      source.fillBox(i, block, lanes);
      pairOfLane[lanes++] = i;
      if (lanes == kBlockLanes) flush();
    }
  }
  if (pending > 0) refine(pending);
  if (lanes > 0) flush();  // the lanes past `lanes` hold older pairs: their bits are ignored
  spheres.finish(out, source, counts);
  if (stats != nullptr) *stats = counts;
}

}  // namespace fw::collision::detail
