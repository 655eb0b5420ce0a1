// The narrow-phase peers, each holding its own representation of a pair set (converted once,
// outside the timed loop) and answering one pair by index:
//  - FCL 0.7:    OBB-OBB with fcl::OBBd::overlap (its SAT, obbDisjoint); sphere-box with
//                fcl::detail::sphereBoxIntersect (no contact output);
//  - Bullet 3.24 (single precision, as Debian builds it): box-box with btBoxBoxDetector (any
//                contact point = collides); sphere-box with btSphereBoxCollisionAlgorithm::
//                getSphereDistance (max contact distance 0). Box margins are 0, so the shapes are
//                exactly the boxes given.
// Boxes must have orthonormal frames up to rounding (the pair sets' rotations); sheared sets are
// not converted. Conversion: centre = W * local centre, axis i = column i of W / its length,
// half extent i = local half extent * that length, sphere radius = r * largest column length.
#pragma once

#include "pair_sets.hpp"

#include <BulletCollision/CollisionDispatch/btBoxBoxDetector.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btSphereBoxCollisionAlgorithm.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBB.h>
#include <fcl/narrowphase/detail/primitive_shape_algorithm/sphere_box.h>

#include <memory>
#include <span>
#include <vector>

namespace bench {

/// Our dispatcher, robust or legacy, on the pair set as it is (validation included, as users call it).
class OursPeer {
 public:
  OursPeer(std::span<const ColliderPair> pairs, fw::collision::Impl impl) : pairs_(pairs), impl_(impl) {}
  [[nodiscard]] std::size_t size() const { return pairs_.size(); }
  /// Verdict of pair i.
  [[nodiscard]] bool test(std::size_t i) const { return fw::collision::collidesWith(pairs_[i].a, pairs_[i].b, impl_); }

 private:
  std::span<const ColliderPair> pairs_;
  fw::collision::Impl impl_;
};

/// Our robust pair test without the validation collidesWith does first: collidesWithPlaced with
/// the float world matrices converted to double in the loop (what the speed issue splits out).
class OursPlacedPeer {
 public:
  explicit OursPlacedPeer(std::span<const ColliderPair> pairs) : pairs_(pairs) {}
  [[nodiscard]] std::size_t size() const { return pairs_.size(); }
  /// Verdict of pair i.
  [[nodiscard]] bool test(std::size_t i) const {
    const ColliderPair& p = pairs_[i];
    return fw::collision::collidesWithPlaced(p.a, glm::dmat4(p.a.world), p.b, glm::dmat4(p.b.world),
                                             fw::collision::Impl::Robust);
  }

 private:
  std::span<const ColliderPair> pairs_;
};

/// FCL's OBB overlap over obb-obb pairs.
class FclObbPeer {
 public:
  explicit FclObbPeer(std::span<const ColliderPair> pairs);
  [[nodiscard]] std::size_t size() const { return pairs_.size(); }
  /// Verdict of pair i.
  [[nodiscard]] bool test(std::size_t i) const { return pairs_[i].a.overlap(pairs_[i].b); }

 private:
  struct Pair {
    fcl::OBBd a, b;
  };
  std::vector<Pair> pairs_;
};

/// FCL's sphere-box intersection over sphere-obb pairs.
class FclSphereBoxPeer {
 public:
  explicit FclSphereBoxPeer(std::span<const ColliderPair> pairs);
  [[nodiscard]] std::size_t size() const { return pairs_.size(); }
  /// Verdict of pair i.
  [[nodiscard]] bool test(std::size_t i) const {
    const Pair& p = pairs_[i];
    return fcl::detail::sphereBoxIntersect<double>(p.sphere, p.sphereWorld, p.box, p.boxWorld, nullptr);
  }

 private:
  struct Pair {
    fcl::Sphered sphere{1.0};
    fcl::Boxd box{1.0, 1.0, 1.0};
    fcl::Transform3d sphereWorld = fcl::Transform3d::Identity();
    fcl::Transform3d boxWorld = fcl::Transform3d::Identity();
  };
  std::vector<Pair> pairs_;
};

/// Bullet's box-box detector over obb-obb pairs.
class BulletBoxPeer {
 public:
  explicit BulletBoxPeer(std::span<const ColliderPair> pairs);
  [[nodiscard]] std::size_t size() const { return pairs_.size(); }
  /// Verdict of pair i.
  [[nodiscard]] bool test(std::size_t i) const;

 private:
  struct Pair {
    btBoxShape a{btVector3(1, 1, 1)}, b{btVector3(1, 1, 1)};
    btTransform worldA, worldB;
  };
  std::vector<Pair> pairs_;
};

/// Bullet's sphere-box collision algorithm over sphere-obb pairs.
class BulletSphereBoxPeer {
 public:
  explicit BulletSphereBoxPeer(std::span<const ColliderPair> pairs);
  ~BulletSphereBoxPeer();
  BulletSphereBoxPeer(const BulletSphereBoxPeer&) = delete;
  BulletSphereBoxPeer& operator=(const BulletSphereBoxPeer&) = delete;
  [[nodiscard]] std::size_t size() const { return pairs_.size(); }
  /// Verdict of pair i.
  [[nodiscard]] bool test(std::size_t i) const {
    const Pair& p = pairs_[i];
    const btCollisionObjectWrapper box(nullptr, &p.box, nullptr, p.boxWorld, -1, -1);
    btVector3 onBox, normal;
    btScalar depth = 0;
    return algorithm_->getSphereDistance(&box, onBox, normal, depth, p.centre, p.radius, 0.0f);
  }

 private:
  struct Pair {
    btBoxShape box{btVector3(1, 1, 1)};
    btTransform boxWorld;
    btVector3 centre;
    btScalar radius = 0;
  };
  std::vector<Pair> pairs_;
  std::unique_ptr<btPersistentManifold> manifold_;  // given so the algorithm never asks a dispatcher
  std::unique_ptr<btSphereBoxCollisionAlgorithm> algorithm_;
};

}  // namespace bench
