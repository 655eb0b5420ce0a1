#include "narrow_peers.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>

#include <algorithm>

namespace bench {

namespace {

using fw::collision::Collider;

/// A box collider in world form: centre, unit axes (columns), half extents.
struct WorldBox {
  glm::dvec3 centre;
  glm::dmat3 axes;
  glm::dvec3 half;
};

WorldBox worldBox(const Collider& c) {
  const fw::collision::Obb local = c.asObb();
  const glm::dmat4 w(c.world);
  WorldBox out;
  const glm::dvec3 lc = 0.5 * (glm::dvec3(local.min) + glm::dvec3(local.max));
  out.centre = glm::dvec3(w * glm::dvec4(lc, 1.0));
  for (int i = 0; i < 3; ++i) {
    const glm::dvec3 col(w[i]);
    const double len = glm::length(col);
    out.axes[i] = col / len;
    out.half[i] = 0.5 * (static_cast<double>(local.max[i]) - static_cast<double>(local.min[i])) * len;
  }
  return out;
}

/// A sphere collider in world form.
struct WorldSphere {
  glm::dvec3 centre;
  double radius = 0;
};

/// World centre and radius of a sphere collider.
WorldSphere worldSphere(const Collider& c) {
  const fw::collision::Sphere s = c.asSphere();
  const glm::dmat4 w(c.world);
  const double scale = std::max({glm::length(glm::dvec3(w[0])), glm::length(glm::dvec3(w[1])), glm::length(glm::dvec3(w[2]))});
  return {glm::dvec3(w * glm::dvec4(glm::dvec3(s.centre), 1.0)), static_cast<double>(s.radius) * scale};
}

fcl::OBBd fclObb(const WorldBox& b) {
  fcl::OBBd o;
  for (int i = 0; i < 3; ++i)
    for (int r = 0; r < 3; ++r) o.axis(r, i) = b.axes[i][r];
  o.To = fcl::Vector3d(b.centre.x, b.centre.y, b.centre.z);
  o.extent = fcl::Vector3d(b.half.x, b.half.y, b.half.z);
  return o;
}

fcl::Transform3d fclTransform(const WorldBox& b) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  for (int i = 0; i < 3; ++i)
    for (int r = 0; r < 3; ++r) t.linear()(r, i) = b.axes[i][r];
  t.translation() = fcl::Vector3d(b.centre.x, b.centre.y, b.centre.z);
  return t;
}

btTransform bulletTransform(const WorldBox& b) {
  const auto f = [](double v) { return static_cast<btScalar>(v); };
  // btMatrix3x3 takes rows; column i of ours is axis i.
  const btMatrix3x3 basis(f(b.axes[0].x), f(b.axes[1].x), f(b.axes[2].x),  //
                          f(b.axes[0].y), f(b.axes[1].y), f(b.axes[2].y),  //
                          f(b.axes[0].z), f(b.axes[1].z), f(b.axes[2].z));
  return btTransform(basis, btVector3(f(b.centre.x), f(b.centre.y), f(b.centre.z)));
}

btVector3 bulletVector(const glm::dvec3& v) {
  return btVector3(static_cast<btScalar>(v.x), static_cast<btScalar>(v.y), static_cast<btScalar>(v.z));
}

/// A box shape of exactly these half extents (margin 0; setMargin keeps the extents with margin).
void setBox(btBoxShape& shape, const WorldBox& b) {
  shape = btBoxShape(bulletVector(b.half));
  shape.setMargin(0.0f);
}

}  // namespace

FclObbPeer::FclObbPeer(std::span<const ColliderPair> pairs) {
  pairs_.reserve(pairs.size());
  for (const ColliderPair& p : pairs) pairs_.push_back({fclObb(worldBox(p.a)), fclObb(worldBox(p.b))});
}

FclSphereBoxPeer::FclSphereBoxPeer(std::span<const ColliderPair> pairs) {
  pairs_.resize(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto [c, r] = worldSphere(pairs[i].a);
    const WorldBox b = worldBox(pairs[i].b);
    Pair& out = pairs_[i];
    out.sphere = fcl::Sphered(r);
    out.sphereWorld.translation() = fcl::Vector3d(c.x, c.y, c.z);
    out.box = fcl::Boxd(2.0 * b.half.x, 2.0 * b.half.y, 2.0 * b.half.z);
    out.boxWorld = fclTransform(b);
  }
}

BulletBoxPeer::BulletBoxPeer(std::span<const ColliderPair> pairs) {
  pairs_.resize(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const WorldBox a = worldBox(pairs[i].a), b = worldBox(pairs[i].b);
    setBox(pairs_[i].a, a);
    setBox(pairs_[i].b, b);
    pairs_[i].worldA = bulletTransform(a);
    pairs_[i].worldB = bulletTransform(b);
  }
}

namespace {

/// Records whether the detector produced any contact point.
struct AnyContact : btDiscreteCollisionDetectorInterface::Result {
  bool hit = false;
  void setShapeIdentifiersA(int, int) override {}
  void setShapeIdentifiersB(int, int) override {}
  void addContactPoint(const btVector3&, const btVector3&, btScalar) override { hit = true; }
};

}  // namespace

bool BulletBoxPeer::test(std::size_t i) const {
  const Pair& p = pairs_[i];
  btBoxBoxDetector detector(&p.a, &p.b);
  btDiscreteCollisionDetectorInterface::ClosestPointInput input;
  input.m_transformA = p.worldA;
  input.m_transformB = p.worldB;
  AnyContact result;
  detector.getClosestPoints(input, result, nullptr);
  return result.hit;
}

BulletSphereBoxPeer::BulletSphereBoxPeer(std::span<const ColliderPair> pairs) {
  pairs_.resize(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto [c, r] = worldSphere(pairs[i].a);
    const WorldBox b = worldBox(pairs[i].b);
    setBox(pairs_[i].box, b);
    pairs_[i].boxWorld = bulletTransform(b);
    pairs_[i].centre = bulletVector(c);
    pairs_[i].radius = static_cast<btScalar>(r);
  }
  // The algorithm object only carries getSphereDistance here: a manifold is passed in so that its
  // constructor needs no dispatcher; the wrappers it is constructed with are not kept.
  manifold_ = std::make_unique<btPersistentManifold>();
  btCollisionAlgorithmConstructionInfo info;
  btSphereShape sphere(1.0f);
  btBoxShape box(btVector3(1, 1, 1));
  btCollisionObject sphereObject, boxObject;
  const btTransform identity = btTransform::getIdentity();
  const btCollisionObjectWrapper sw(nullptr, &sphere, &sphereObject, identity, -1, -1);
  const btCollisionObjectWrapper bw(nullptr, &box, &boxObject, identity, -1, -1);
  algorithm_ = std::make_unique<btSphereBoxCollisionAlgorithm>(manifold_.get(), info, &sw, &bw, false);
}

BulletSphereBoxPeer::~BulletSphereBoxPeer() = default;

}  // namespace bench
