// The contact rows of bench_narrow: each computes the whole contact (depth, normal, points), not
// just the verdict.
//  - ours:   fw::collision::contact (row contact), penetration (row penetration: separated pairs
//            answer their verdict alone, as Bullet's detector does) and contactManifold (row
//            manifold, box pairs) on colliders placed once outside the timed loop;
//  - Bullet: btBoxBoxDetector with every manifold point kept (obb-obb, aabb-obb: its box-box
//            clipping computes up to 4 points, depths and the normal in any case);
//  - FCL:    GJKSolver_libccd<double>::shapeIntersect with contact output (capsule-obb: libccd's
//            MPR penetration, ccdMPRPenetration, for the depth, normal and point).
// The conversions are those of narrow_peers.hpp.
#pragma once

#include "fw/collision/contact.hpp"
#include "narrow_peers.hpp"

#include <memory>
#include <span>
#include <utility>

namespace bench {

/// Our contact on the placed colliders of the robust row (shared, not placed twice); pair i's
/// "verdict" is its overlap flag.
class OursContactPeer {
 public:
  explicit OursContactPeer(std::shared_ptr<const OursRobustPeer> placed) : placed_(std::move(placed)) {}
  [[nodiscard]] std::size_t size() const { return placed_->size(); }
  /// The contact of pair i (its overlap flag is robust's verdict).
  [[nodiscard]] bool test(std::size_t i) const {
    const auto colliders = placed_->colliders();
    return fw::collision::contact(colliders[2 * i], colliders[2 * i + 1]).overlap;
  }

 private:
  std::shared_ptr<const OursRobustPeer> placed_;
};

/// Our penetration (the contact of an overlapping pair, the verdict alone for a separated one, as
/// Bullet's box-box detector answers) on the placed colliders of the robust row.
class OursPenetrationPeer {
 public:
  explicit OursPenetrationPeer(std::shared_ptr<const OursRobustPeer> placed) : placed_(std::move(placed)) {}
  [[nodiscard]] std::size_t size() const { return placed_->size(); }
  /// Whether pair i has a contact (robust's verdict).
  [[nodiscard]] bool test(std::size_t i) const {
    const auto colliders = placed_->colliders();
    return fw::collision::penetration(colliders[2 * i], colliders[2 * i + 1]).has_value();
  }

 private:
  std::shared_ptr<const OursRobustPeer> placed_;
};

/// Our manifold (contactManifold: the contact and, face to face, up to 4 clipped points) on the
/// placed colliders of the robust row; pair i's "verdict" is its contact's overlap flag.
class OursManifoldPeer {
 public:
  explicit OursManifoldPeer(std::shared_ptr<const OursRobustPeer> placed) : placed_(std::move(placed)) {}
  [[nodiscard]] std::size_t size() const { return placed_->size(); }
  /// The manifold of pair i (its overlap flag is robust's verdict).
  [[nodiscard]] bool test(std::size_t i) const {
    const auto colliders = placed_->colliders();
    return fw::collision::contactManifold(colliders[2 * i], colliders[2 * i + 1]).contact.overlap;
  }

 private:
  std::shared_ptr<const OursRobustPeer> placed_;
};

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

using BulletBoxContactPeer = Peer<BulletBoxContactPair>;          ///< Bullet's box-box manifolds
using FclCapsuleBoxContactPeer = Peer<FclCapsuleBoxContactPair>;  ///< FCL's capsule-box contacts

}  // namespace bench
