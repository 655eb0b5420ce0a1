// The narrow-phase peers, each holding its own representation of a pair set (converted once,
// outside the timed loop) and answering one pair by index:
//  - FCL 0.7:    OBB-OBB and AABB-OBB with fcl::OBBd::overlap (its SAT, obbDisjoint; the aabb is an
//                OBBd with identity axes); sphere-box with fcl::detail::sphereBoxIntersect (no
//                contact output); capsule-box with GJKSolver_libccd<double>::shapeIntersect
//                (FCL 0.7 has no capsule-box primitive: libccd's MPR, ccdMPRIntersect, with FCL's
//                default tolerance eps^(7/8) ~ 2e-14 and at most 500 iterations);
//  - Bullet 3.24 (single precision, as Debian builds it): box-box and aabb-box with btBoxBoxDetector
//                (any contact point = collides); sphere-box with btSphereBoxCollisionAlgorithm::
//                getSphereDistance (max contact distance 0); capsule-box with btGjkPairDetector
//                (btVoronoiSimplexSolver + btGjkEpaPenetrationDepthSolver, what btConvexConvex-
//                Algorithm runs, with its maximum distance = the margins, i.e. no contact
//                breaking threshold): distance <= 0 = collides. Box margins are 0, so the shapes are
//                exactly the boxes given; a btCapsuleShape's margin is its radius (GJK on the
//                segment, minus the radius), so it is exactly the capsule given. Bullet's GJK stops
//                at a relative error of 1e-6 in the squared distance (REL_ERROR2).
// Boxes must have orthonormal frames up to rounding (the pair sets' rotations); sheared sets are
// not converted. Conversion: obb centre = W * local centre, axis i = column i of W / its length,
// half extent i = local half extent * that length; aabb = the world bounds of W * box in double
// exactly as our placement computes them (fw::collision::toWorld: centre + |W| * half extents),
// identity axes; sphere and capsule radius = r * largest column length, capsule ends = W * p1, W * p2.
#pragma once

#include "pair_sets.hpp"

#include "fw/collision/batch.hpp"

#include "fw/collision/placed.hpp"

#include <BulletCollision/CollisionDispatch/btBoxBoxDetector.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btSphereBoxCollisionAlgorithm.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBB.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>
#include <fcl/narrowphase/detail/primitive_shape_algorithm/sphere_box.h>

#include <algorithm>
#include <memory>
#include <span>
#include <vector>

namespace bench {

/// Our dispatcher, robust or legacy, on the pair set as it is (validation included, as users call it).
class OursPeer {
 public:
  OursPeer(std::span<const ColliderPair> pairs, fw::collision::Algorithm impl) : pairs_(pairs), impl_(impl) {}
  [[nodiscard]] std::size_t size() const { return pairs_.size(); }
  /// Verdict of pair i.
  [[nodiscard]] bool test(std::size_t i) const { return fw::collision::collidesWith(pairs_[i].a, pairs_[i].b, impl_); }

 private:
  std::span<const ColliderPair> pairs_;
  fw::collision::Algorithm impl_;
};

/// Our robust test on colliders placed once outside the timed loop (PlacedCollider: validated,
/// exact double world form), through fw::collision::collides: no validation or placement per pair.
class OursRobustPeer {
 public:
  explicit OursRobustPeer(std::span<const ColliderPair> pairs);
  [[nodiscard]] std::size_t size() const { return batch_.size(); }
  /// Verdict of pair i.
  [[nodiscard]] bool test(std::size_t i) const { return fw::collision::collides(placed_[2 * i], placed_[2 * i + 1]); }
  /// The placed pairs in collideBatch's form, in set order.
  [[nodiscard]] std::span<const fw::collision::PlacedPair> batchPairs() const { return batch_; }
  /// Every placed collider: pair i is colliders 2i and 2i + 1.
  [[nodiscard]] std::span<const fw::collision::PlacedCollider> colliders() const { return placed_; }

 private:
  std::vector<fw::collision::PlacedCollider> placed_;
  std::vector<fw::collision::PlacedPair> batch_;
};

/// Our batched test over the placed pairs of an OursRobustPeer, one chunk of `chunk` consecutive
/// pairs per call: fw::collision::collideBatch on PlacedPairs, or (compact) on index pairs into a
/// BoxBatch built once outside the timed loop (the streaming users' form, batch.hpp).
class OursBatchPeer {
 public:
  /// Runs every chunk once, keeping the verdicts for the agreement pass.
  OursBatchPeer(const OursRobustPeer& placed, std::size_t chunk, bool compact);
  [[nodiscard]] std::size_t chunks() const { return (pairs_.size() + chunk_ - 1) / chunk_; }
  /// Pairs in chunk c.
  [[nodiscard]] std::size_t chunkPairs(std::size_t c) const { return std::min(chunk_, pairs_.size() - c * chunk_); }
  /// Tests chunk c (into a scratch buffer).
  void run(std::size_t c) const { run(c, scratch_.get()); }
  /// The scratch buffer (for benchmark::DoNotOptimize).
  [[nodiscard]] const bool* scratch() const { return scratch_.get(); }
  /// Verdict of pair i from the constructor's full pass.
  [[nodiscard]] bool fullVerdict(std::size_t i) const { return verdicts_[i]; }
  /// The filter's counts over the constructor's full pass (which stage decided how many pairs).
  [[nodiscard]] const fw::collision::BatchStats& stats() const { return stats_; }

 private:
  std::span<const fw::collision::PlacedPair> pairs_;
  std::size_t chunk_;
  bool compact_;
  fw::collision::BoxBatch boxes_;                  // compact: the placed colliders' boxes
  std::vector<fw::collision::IndexPair> indices_;  // compact: pair i = (2i, 2i + 1)
  std::unique_ptr<bool[]> scratch_;
  std::unique_ptr<bool[]> verdicts_;
  fw::collision::BatchStats stats_;

  void run(std::size_t c, bool* out, fw::collision::BatchStats* stats = nullptr) const {
    const std::size_t first = c * chunk_, count = chunkPairs(c);
    if (compact_) {
      fw::collision::collideBatch(boxes_, std::span(indices_).subspan(first, count), std::span<bool>(out, count),
                                  stats);
    } else {
      fw::collision::collideBatch(pairs_.subspan(first, count), std::span<bool>(out, count), stats);
    }
  }
};

/// A peer over a pair set: one Record per pair, converted once outside the timed loop by
/// Record(const ColliderPair&), pair i answered by record i's test().
template <class Record>
class Peer {
 public:
  explicit Peer(std::span<const ColliderPair> pairs) {
    records_.reserve(pairs.size());
    for (const ColliderPair& p : pairs) records_.emplace_back(p);
  }
  [[nodiscard]] std::size_t size() const { return records_.size(); }
  /// Verdict of pair i.
  [[nodiscard]] bool test(std::size_t i) const { return records_[i].test(); }

 private:
  std::vector<Record> records_;
};

/// FCL's OBB overlap (obb-obb, aabb-obb).
struct FclObbPair {
  explicit FclObbPair(const ColliderPair& pair);
  [[nodiscard]] bool test() const { return a.overlap(b); }
  fcl::OBBd a, b;
};

/// FCL's sphere-box intersection (sphere-obb).
struct FclSphereBoxPair {
  explicit FclSphereBoxPair(const ColliderPair& pair);
  [[nodiscard]] bool test() const {
    return fcl::detail::sphereBoxIntersect<double>(sphere, sphereWorld, box, boxWorld, nullptr);
  }
  fcl::Sphered sphere{1.0};
  fcl::Boxd box{1.0, 1.0, 1.0};
  fcl::Transform3d sphereWorld = fcl::Transform3d::Identity();
  fcl::Transform3d boxWorld = fcl::Transform3d::Identity();
};

/// FCL's capsule-box intersection: libccd's MPR through GJKSolver_libccd (capsule-obb).
struct FclCapsuleBoxPair {
  explicit FclCapsuleBoxPair(const ColliderPair& pair);
  [[nodiscard]] bool test() const;
  fcl::Transform3d boxWorld = fcl::Transform3d::Identity();
  fcl::Transform3d capsuleWorld = fcl::Transform3d::Identity();
  fcl::Boxd box{1.0, 1.0, 1.0};
  fcl::Capsuled capsule{1.0, 1.0};  // along its local z axis
};

/// Bullet's box-box detector (obb-obb, aabb-obb).
struct BulletBoxPair {
  explicit BulletBoxPair(const ColliderPair& pair);
  [[nodiscard]] bool test() const;
  /// Runs the detector, handing every contact point to `result`.
  void detect(btDiscreteCollisionDetectorInterface::Result& result) const;
  btBoxShape a{btVector3(1, 1, 1)}, b{btVector3(1, 1, 1)};
  btTransform worldA, worldB;
};

/// Bullet's sphere-box collision algorithm (sphere-obb).
struct BulletSphereBoxPair {
  explicit BulletSphereBoxPair(const ColliderPair& pair);
  [[nodiscard]] bool test() const;
  btBoxShape box{btVector3(1, 1, 1)};
  btTransform boxWorld;
  btVector3 centre;
  btScalar radius = 0;
};

/// Bullet's GJK pair detector, with EPA for penetration (capsule-obb).
struct BulletCapsuleBoxPair {
  explicit BulletCapsuleBoxPair(const ColliderPair& pair);
  [[nodiscard]] bool test() const;
  btCapsuleShape capsule{1.0f, 1.0f};  // along its local y axis
  btBoxShape box{btVector3(1, 1, 1)};
  btTransform capsuleWorld, boxWorld;
};

using FclObbPeer = Peer<FclObbPair>;                      ///< FCL over obb-obb and aabb-obb pairs
using FclSphereBoxPeer = Peer<FclSphereBoxPair>;          ///< FCL over sphere-obb pairs
using FclCapsuleBoxPeer = Peer<FclCapsuleBoxPair>;        ///< FCL over capsule-obb pairs
using BulletBoxPeer = Peer<BulletBoxPair>;                ///< Bullet over obb-obb and aabb-obb pairs
using BulletSphereBoxPeer = Peer<BulletSphereBoxPair>;    ///< Bullet over sphere-obb pairs
using BulletCapsuleBoxPeer = Peer<BulletCapsuleBoxPair>;  ///< Bullet over capsule-obb pairs

}  // namespace bench
