// The contact rows of bench_narrow: each computes the whole contact (depth, normal, points), not
// just the verdict.
//  - ours:   fw::collision::contact (row contact), penetration (row penetration: separated pairs
//            answer their verdict alone, as Bullet's detector does), contactManifold (row
//            manifold, box pairs) and penetrationManifold (row penetration_manifold: likewise) on
//            colliders placed once outside the timed loop;
//  - Bullet: btBoxBoxDetector with every manifold point kept (obb-obb, aabb-obb: its box-box
//            clipping computes up to 4 points, depths and the normal in any case);
//  - FCL:    GJKSolver_libccd<double>::shapeIntersect with contact output (capsule-obb, and
//            hull-hull on fcl::Convex shapes: libccd's MPR penetration, ccdMPRPenetration, for the
//            depth, normal and point); without it for the hull-hull verdict row (fcl).
// The conversions are those of narrow_peers.hpp.
#pragma once

#include "fw/collision/contact.hpp"
#include "narrow_peers.hpp"

#include <fcl/geometry/shape/convex.h>

#include <memory>
#include <span>
#include <utility>

namespace bench {

/// One of our contact computations on the placed colliders of the robust row (shared, not placed
/// twice); pair i's "verdict" is whether it reports a contact (robust's verdict in each case).
/// @tparam Answer  a stateless functor (a, b) -> bool that runs the computation
template <class Answer>
class OursPlacedPeer {
 public:
  explicit OursPlacedPeer(std::shared_ptr<const OursRobustPeer> placed) : placed_(std::move(placed)) {}
  [[nodiscard]] std::size_t size() const { return placed_->size(); }
  /// The computation on pair i.
  [[nodiscard]] bool test(std::size_t i) const {
    const auto colliders = placed_->colliders();
    return Answer{}(colliders[2 * i], colliders[2 * i + 1]);
  }

 private:
  std::shared_ptr<const OursRobustPeer> placed_;
};

/// fw::collision::contact; its overlap flag.
struct ContactAnswer {
  bool operator()(const fw::collision::PlacedCollider& a, const fw::collision::PlacedCollider& b) const {
    return fw::collision::contact(a, b).overlap;
  }
};
/// fw::collision::penetration (the contact of an overlapping pair, nothing for a separated one, as
/// Bullet's box-box detector answers); whether it has one.
struct PenetrationAnswer {
  bool operator()(const fw::collision::PlacedCollider& a, const fw::collision::PlacedCollider& b) const {
    return fw::collision::penetration(a, b).has_value();
  }
};
/// fw::collision::contactManifold (the contact and, face to face, up to 4 clipped points); its
/// contact's overlap flag.
struct ManifoldAnswer {
  bool operator()(const fw::collision::PlacedCollider& a, const fw::collision::PlacedCollider& b) const {
    return fw::collision::contactManifold(a, b).contact.overlap;
  }
};

/// fw::collision::penetrationManifold (the manifold of an overlapping pair, nothing for a separated
/// one: what Bullet's box-box detector answers); whether it has one.
struct PenetrationManifoldAnswer {
  bool operator()(const fw::collision::PlacedCollider& a, const fw::collision::PlacedCollider& b) const {
    return fw::collision::penetrationManifold(a, b).has_value();
  }
};

using OursContactPeer = OursPlacedPeer<ContactAnswer>;                          ///< row contact
using OursPenetrationPeer = OursPlacedPeer<PenetrationAnswer>;                  ///< row penetration
using OursManifoldPeer = OursPlacedPeer<ManifoldAnswer>;                        ///< row manifold
using OursPenetrationManifoldPeer = OursPlacedPeer<PenetrationManifoldAnswer>;  ///< row penetration_manifold

/// Bullet's box-box detector with its manifold kept (obb-obb, aabb-obb).
struct BulletBoxContactPair : BulletBoxPair {
  using BulletBoxPair::BulletBoxPair;
  /// True when the detector reports a contact point; every point, normal and depth is stored.
  [[nodiscard]] bool test() const;
};

/// FCL's capsule-box contact through libccd (capsule-obb).
struct FclCapsuleBoxContactPair : FclCapsuleBoxPair {
  using FclCapsuleBoxPair::FclCapsuleBoxPair;
  /// True when FCL reports an intersection; its contact (depth, normal, point) is computed.
  [[nodiscard]] bool test() const;
};

/// FCL's convex-convex intersection through libccd (hull-hull): each hull an fcl::Convex of its
/// local vertices and triangles (one per hull shape of the set, shared), placed by its frame.
struct FclHullPair {
  explicit FclHullPair(const ColliderPair& pair);
  /// True when FCL reports an intersection (no contact computed).
  [[nodiscard]] bool test() const;
  std::shared_ptr<const fcl::Convexd> a, b;
  fcl::Transform3d worldA = fcl::Transform3d::Identity();
  fcl::Transform3d worldB = fcl::Transform3d::Identity();
};

/// FCL's convex-convex contact through libccd (hull-hull).
struct FclHullContactPair : FclHullPair {
  using FclHullPair::FclHullPair;
  /// True when FCL reports an intersection; its contact (depth, normal, point) is computed.
  [[nodiscard]] bool test() const;
};

using BulletBoxContactPeer = Peer<BulletBoxContactPair>;          ///< Bullet's box-box manifolds
using FclCapsuleBoxContactPeer = Peer<FclCapsuleBoxContactPair>;  ///< FCL's capsule-box contacts
using FclHullPeer = Peer<FclHullPair>;                            ///< FCL's hull-hull verdicts
using FclHullContactPeer = Peer<FclHullContactPair>;              ///< FCL's hull-hull contacts

}  // namespace bench
