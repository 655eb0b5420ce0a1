// The batched box path for streaming users: a compact, float form of many placed colliders built
// once per frame (BoxBatch), and collideBatch over index pairs into it.
//
// Box pairs (obb-obb, aabb-obb; an aabb is the box with axis half edges) go through a vectorised
// float filter (Google Highway, the best SIMD target of the running CPU) that decides a lane only
// where its rounding bound proves the verdict of the exact double boxes; its undecided lanes go
// through the exact stage, the scalar test's fast SAT in double run on several lanes at once with
// the same operations (near-parallel boxes end there); what that leaves and every other pair type
// takes the scalar collides(), and so do the box pairs that follow a block of mostly undecided
// lanes (a short, growing stretch). Over a BoxBatch, sphere-obb and point-obb pairs go through a
// float sphere-box filter of the same kind (over placed pairs, the scalar test), its undecided lanes
// through an exact stage (the scalar sphere-box test in
// double on several lanes, operation for operation; after a float block that was mostly left to it,
// a stretch of sphere pairs goes straight to it) and what that leaves through the scalar test.
// So out[i] == collides(a, b) for every pair.
#pragma once

#include "fw/collision/placed.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace fw::collision {

/// Two colliders of a BoxBatch (or two slots of a BroadPhase's node order), by index.
struct IndexPair {
  std::uint32_t a = 0;  ///< index of the first collider
  std::uint32_t b = 0;  ///< index of the second collider
};

/// Which stage decided how many box pairs of a batched call: the float filter, the exact stage (the
/// scalar fast SAT in double, on several lanes at once) or the scalar test, and how many pairs
/// skipped a stage (near-parallel stretches skip the float filter, resting contact of exactly
/// parallel boxes both). Box pairs = filtered + exactOnly + bypassed; the float filter decided
/// filtered + exactOnly - refined - undecided. For reports: the verdicts do not depend on it.
struct BatchStats {
  std::size_t filtered = 0;  ///< box pairs that went through the float filter
  std::size_t exactOnly =
      0;  ///< box pairs sent straight to the exact stage (after float blocks that left over a quarter undecided)
  std::size_t refined = 0;         ///< pairs the exact stage decided (left by the float filter, or sent straight to it)
  std::size_t undecided = 0;       ///< pairs the exact stage left to collides()
  std::size_t bypassed = 0;        ///< box pairs sent straight to collides() (after mostly undecided exact lanes)
  std::size_t sphereFiltered = 0;  ///< sphere-obb and point-obb pairs that went through the sphere filter
  std::size_t sphereExactOnly =
      0;  ///< sphere pairs sent straight to the exact stage (after mostly undecided float blocks)
  std::size_t sphereRefined = 0;    ///< sphere pairs the exact sphere-box stage decided
  std::size_t sphereUndecided = 0;  ///< sphere pairs both left to the scalar sphere-box test
};

/// The compact form of placed colliders for the filters: 64 bytes per collider (the double centre,
/// the three half edges or the radius in float, its kind), so that a streamed pair reads two cache
/// lines.
class BoxBatch {
 public:
  /// One collider as the filter reads it.
  struct alignas(64) Box {
    double centre[3] = {0.0, 0.0, 0.0};  ///< world centre (double: the filter subtracts centres first)
    float halfEdges[9] = {};             ///< e0, e1, e2 (x, y, z each), rounded to float; a sphere: [0] = radius
    std::uint32_t kind = 0;              ///< 0: scalar only, 1: aabb, 2: obb, 3: sphere or point (radius 0)
  };

  BoxBatch() = default;
  /// The batch of `colliders`, which must outlive it (the scalar fallback reads them).
  explicit BoxBatch(std::span<const PlacedCollider> colliders) { assign(colliders); }
  /// Rebuilds the batch from `colliders` (reusing its storage: call it every frame).
  void assign(std::span<const PlacedCollider> colliders) { assign(colliders, {}); }
  /// Rebuilds the batch with colliders[order[k]] at index k (a gather, so that pairs found in that
  /// order read close boxes: the broad phase's node order); an empty `order` is the identity. Both
  /// spans must outlive the batch.
  void assign(std::span<const PlacedCollider> colliders, std::span<const std::uint32_t> order);

  /// Number of colliders in the batch.
  [[nodiscard]] std::size_t size() const { return boxes_.size(); }
  /// The colliders the batch was built from.
  [[nodiscard]] std::span<const PlacedCollider> colliders() const { return colliders_; }
  /// The collider at index k of the batch.
  [[nodiscard]] const PlacedCollider& collider(std::size_t k) const {
    return order_.empty() ? colliders_[k] : colliders_[order_[k]];
  }
  /// The compact boxes, one per index.
  [[nodiscard]] std::span<const Box> boxes() const { return boxes_; }
  /// The exact double form of each index, for the exact stages: a box's half edges (e0, e1, e2: x,
  /// y, z each), a sphere's radius in [0] (0 for a point).
  [[nodiscard]] std::span<const std::array<double, 9>> exactShapes() const { return exact_; }

 private:
  std::vector<Box> boxes_;
  std::vector<std::array<double, 9>> exact_;  // read only for the lanes the float filter leaves
  std::span<const PlacedCollider> colliders_;
  std::span<const std::uint32_t> order_;
};

/// The batched door over a BoxBatch: out[i] = collides(colliders[pairs[i].a],
/// colliders[pairs[i].b]) with the colliders of `batch`: the fastest path for many pairs. fw::Error
/// if the spans differ in size or an index is out of range.
/// @param batch  the colliders, placed and compacted once per frame
/// @param pairs  the pairs to test, as indices into `batch`
/// @param out    one verdict slot per pair
/// @param stats  optional: receives the filter's counts
void collideBatch(const BoxBatch& batch, std::span<const IndexPair> pairs, std::span<bool> out,
                  BatchStats* stats = nullptr);

/// collideBatch(pairs, out) of placed.hpp, also reporting the filter's counts into `stats`.
/// @param pairs  the pairs to test (their colliders outlive the call)
/// @param out    one verdict slot per pair
/// @param stats  receives the filter's counts (may be null)
void collideBatch(std::span<const PlacedPair> pairs, std::span<bool> out, BatchStats* stats);

}  // namespace fw::collision
