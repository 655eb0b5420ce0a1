// The broad-phase peers. Each frame every peer starts from the objects' current world matrices,
// computes what it needs (bounds: fw::collision::worldBounds, rounded outward; double matrices; one
// fw::collision::PlacedCollider per object, as ours keeps per leaf) and ends with the same exact
// filter as ours (its candidate pairs through fw::collision::collideBatch, robust), so that the
// pair counts must be equal and the times compare the broad phases:
//  - BruteForce:  every pair's bounds, then the filter (O(n^2); run up to 10k objects);
//  - BulletDbvt:  btDbvtBroadphase (Bullet 3.24, its dynamic AABB tree): setAabb per proxy and
//                 calculateOverlappingPairs; its pair cache keeps stale pairs (it removes them
//                 lazily), so its pairs are first filtered against the current boxes;
//  - EmbreeBroad: an Embree 3 user geometry of one primitive per object (one device, one thread,
//                 made once), recommitted each frame (a rebuild, or RTC_BUILD_QUALITY_REFIT), then
//                 rtcCollide of the scene with itself. Rays: rtcIntersect1 with fw::collision::raycast
//                 as the primitive test (the same leaf test as ours, so rays time the traversal).
// oracle::embree::EmbreeScene is the ground truth the tests use (reference ray test, padded bounds,
// a device per scene); it is used here only to check frame 0's pairs, not timed.
#pragma once

#include "fw/collision/aabb.hpp"
#include "fw/collision/broad_phase.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/placed.hpp"
#include "fw/collision/ray.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace bench {

/// Per-frame placement every peer computes first: float bounds, double matrices, placed colliders.
struct Placement {
  std::vector<fw::collision::Aabb> bounds;            ///< worldBounds of each object
  std::vector<glm::dmat4> world;                      ///< its world matrix in double
  std::vector<fw::collision::PlacedCollider> placed;  ///< it, placed (validated) once

  /// Recomputes all three from the objects' current matrices (reusing the arrays), on up to
  /// `threads` threads (TBB; 1: the caller only).
  void update(std::span<const fw::collision::Collider> objects, int threads = 1);
  /// The timed exact filter: the candidates that collide, in order (collideBatch, robust: the
  /// same test and the same batch as BroadPhase's), in chunks on up to `threads` threads (TBB).
  [[nodiscard]] const std::vector<fw::collision::LeafPair>& filter(std::span<const fw::collision::LeafPair> candidates,
                                                                   int threads = 1);
  /// The reference verdict for the untimed checks, one pair at a time through the checked door
  /// (collidesWith, robust; each object placed by its own world matrix), independent of the batch.
  [[nodiscard]] bool collide(std::span<const fw::collision::Collider> objects, std::uint32_t a, std::uint32_t b) const {
    return fw::collision::collidesWith(objects[a], objects[b], fw::collision::Algorithm::Robust);
  }

 private:
  std::vector<fw::collision::PlacedPair> batch_;
  std::unique_ptr<bool[]> verdicts_;
  std::size_t capacity_ = 0;
  std::vector<fw::collision::LeafPair> kept_;
};

/// All pairs: bounds overlap (the candidates), then the exact filter. Returns the colliding pairs
/// (a < b, sorted).
[[nodiscard]] std::vector<fw::collision::LeafPair> bruteForcePairs(std::span<const fw::collision::Collider> objects,
                                                                   Placement& placement);

/// Bullet's dynamic AABB tree broadphase over the objects (proxies made at their current bounds).
/// Not copyable (it owns Bullet's state).
class BulletDbvt {
 public:
  explicit BulletDbvt(std::span<const fw::collision::Collider> objects);
  ~BulletDbvt();
  /// One frame: bounds from the current matrices, setAabb, calculateOverlappingPairs, filters.
  /// Returns the colliding pairs (a < b, unsorted).
  [[nodiscard]] const std::vector<fw::collision::LeafPair>& frame();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Embree's BVH over the objects, recommitted per frame. Not copyable (it owns Embree's state).
class EmbreeBroad {
 public:
  /// refit: RTC_BUILD_QUALITY_REFIT (topology kept) instead of a rebuild per commit; threads: the
  /// device's (its parallel build) and the placement's thread count (1 unless the many-cores rows).
  EmbreeBroad(std::span<const fw::collision::Collider> objects, bool refit, int threads = 1);
  ~EmbreeBroad();
  /// One frame: bounds from the current matrices, commit, rtcCollide, the exact filter.
  /// Returns the colliding pairs (a < b, unsorted).
  [[nodiscard]] const std::vector<fw::collision::LeafPair>& frame();
  /// rtcIntersect1 against the placement of the last frame() (id = object index).
  [[nodiscard]] std::optional<fw::collision::RayHit> closestHit(const fw::collision::Ray& ray) const;

  struct State;

 private:
  std::unique_ptr<State> state_;
};

}  // namespace bench
