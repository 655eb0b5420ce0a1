// oracle::embree: Embree 3 over a set of colliders, as ground truth for fw::collision::BroadPhase.
//
// One RTCScene with one user geometry of one primitive per object (objects whose world bounds are
// empty, i.e. empty bvh colliders, are left out: they collide with nothing and are never hit).
//  - bounds callback: fw::collision::worldBounds, padded outward by 1e-6 relative (conservative);
//  - intersect callback: referenceRaycast (reference_ray.hpp), independent of fw::collision::raycast;
//  - rtcCollide(scene, scene): every pair of overlapping primitive bounds (candidates, i < j).
#pragma once

#include "fw/collision/broad_phase.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/ray.hpp"

#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace oracle::embree {

/// Embree's view of a set of objects (not owned: they must outlive it).
class EmbreeScene {
 public:
  /// Builds the Embree scene (fw::Error if Embree fails or an object is invalid).
  explicit EmbreeScene(std::span<const fw::collision::Collider> objects);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  /// Candidate pairs from rtcCollide of the scene with itself: a < b, sorted, unique.
  [[nodiscard]] std::vector<fw::collision::LeafPair> candidatePairs() const;
  /// The first hit along the ray from rtcIntersect1 (id = object index); nullopt on a miss.
  [[nodiscard]] std::optional<fw::collision::RayHit> firstHit(const fw::collision::Ray& ray) const;
  /// rtcOccluded1: does the ray hit anything within [0, tmax]?
  [[nodiscard]] bool occluded(const fw::collision::Ray& ray) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace oracle::embree
