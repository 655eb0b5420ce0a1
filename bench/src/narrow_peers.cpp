#include "narrow_peers.hpp"

#include <BulletCollision/CollisionDispatch/btCollisionObject.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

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

/// The world box of an obb collider (W * box, orthonormal W up to rounding) or of an aabb
/// collider (its world bounds exactly as our placement computes them, fw::collision::toWorld).
WorldBox worldBox(const Collider& c) {
  const glm::dmat4 w(c.world);
  WorldBox out{glm::dvec3(0.0), glm::dmat3(1.0), glm::dvec3(0.0)};
  if (c.type == fw::collision::ShapeType::Aabb) {
    const fw::collision::WorldAabb bounds = fw::collision::toWorld(c.asAabb(), w);
    out.centre = 0.5 * (bounds.min + bounds.max);
    out.half = 0.5 * (bounds.max - bounds.min);
    return out;
  }
  const fw::collision::Obb local = c.asObb();
  out.centre = glm::dvec3(w * glm::dvec4(0.5 * (glm::dvec3(local.min) + glm::dvec3(local.max)), 1.0));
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
  const double scale =
      std::max({glm::length(glm::dvec3(w[0])), glm::length(glm::dvec3(w[1])), glm::length(glm::dvec3(w[2]))});
  return {glm::dvec3(w * glm::dvec4(glm::dvec3(s.centre), 1.0)), static_cast<double>(s.radius) * scale};
}

/// A capsule collider in world form: centre, unit axis, half length, radius.
struct WorldCapsule {
  glm::dvec3 centre;
  glm::dvec3 axis;
  double halfLength = 0;
  double radius = 0;
};

WorldCapsule worldCapsule(const Collider& c) {
  const fw::collision::WorldCapsule w = fw::collision::toWorld(c.asCapsule(), glm::dmat4(c.world));
  const glm::dvec3 d = w.p2 - w.p1;
  const double len = glm::length(d);
  return {0.5 * (w.p1 + w.p2), len > 0 ? d / len : glm::dvec3(0, 0, 1), 0.5 * len, w.radius};
}

/// A rotation whose column `up` is the unit vector `axis` (the other two any orthonormal pair).
glm::dmat3 frameAlong(const glm::dvec3& axis, int up) {
  const glm::dvec3 helper = std::abs(axis.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(helper, axis));
  const glm::dvec3 v = glm::cross(axis, u);
  glm::dmat3 m;
  m[up] = axis;
  m[(up + 1) % 3] = u;
  m[(up + 2) % 3] = v;
  return m;
}

fcl::OBBd fclObb(const WorldBox& b) {
  fcl::OBBd o;
  for (int i = 0; i < 3; ++i)
    for (int r = 0; r < 3; ++r) o.axis(r, i) = b.axes[i][r];
  o.To = fcl::Vector3d(b.centre.x, b.centre.y, b.centre.z);
  o.extent = fcl::Vector3d(b.half.x, b.half.y, b.half.z);
  return o;
}

fcl::Transform3d fclTransform(const glm::dmat3& axes, const glm::dvec3& centre) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  for (int i = 0; i < 3; ++i)
    for (int r = 0; r < 3; ++r) t.linear()(r, i) = axes[i][r];
  t.translation() = fcl::Vector3d(centre.x, centre.y, centre.z);
  return t;
}

btTransform bulletTransform(const glm::dmat3& axes, const glm::dvec3& centre) {
  const auto f = [](double v) { return static_cast<btScalar>(v); };
  // btMatrix3x3 takes rows; column i of ours is axis i.
  const btMatrix3x3 basis(f(axes[0].x), f(axes[1].x), f(axes[2].x),  //
                          f(axes[0].y), f(axes[1].y), f(axes[2].y),  //
                          f(axes[0].z), f(axes[1].z), f(axes[2].z));
  return btTransform(basis, btVector3(f(centre.x), f(centre.y), f(centre.z)));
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

OursRobustPeer::OursRobustPeer(std::span<const ColliderPair> pairs) {
  placed_.reserve(2 * pairs.size());
  for (const ColliderPair& p : pairs) {
    placed_.push_back(fw::collision::PlacedCollider::place(p.a));
    placed_.push_back(fw::collision::PlacedCollider::place(p.b));
  }
  batch_.reserve(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) batch_.push_back({&placed_[2 * i], &placed_[2 * i + 1]});
}

OursBatchPeer::OursBatchPeer(const OursRobustPeer& placed, std::size_t chunk, bool compact)
    : pairs_(placed.batchPairs()),
      chunk_(chunk),
      compact_(compact),
      scratch_(new bool[chunk]),
      verdicts_(new bool[pairs_.size()]) {
  if (compact_) {
    boxes_.assign(placed.colliders());
    indices_.reserve(pairs_.size());
    for (std::uint32_t i = 0; i < pairs_.size(); ++i) indices_.push_back({2 * i, 2 * i + 1});
  }
  for (std::size_t c = 0; c < chunks(); ++c) {
    fw::collision::BatchStats chunkStats;
    run(c, verdicts_.get() + c * chunk_, &chunkStats);
    stats_.filtered += chunkStats.filtered;
    stats_.exactOnly += chunkStats.exactOnly;
    stats_.refined += chunkStats.refined;
    stats_.undecided += chunkStats.undecided;
    stats_.bypassed += chunkStats.bypassed;
    stats_.sphereFiltered += chunkStats.sphereFiltered;
    stats_.sphereExactOnly += chunkStats.sphereExactOnly;
    stats_.sphereRefined += chunkStats.sphereRefined;
    stats_.sphereUndecided += chunkStats.sphereUndecided;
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

/// Records the signed distance the GJK detector reports (negative: penetration depth).
struct ClosestDistance : btDiscreteCollisionDetectorInterface::Result {
  bool hit = false;
  btScalar distance = 0;
  void setShapeIdentifiersA(int, int) override {}
  void setShapeIdentifiersB(int, int) override {}
  void addContactPoint(const btVector3&, const btVector3&, btScalar depth) override {
    if (!hit || depth < distance) distance = depth;
    hit = true;
  }
};

/// Bullet's sphere-box algorithm object, which only carries getSphereDistance here: a manifold is
/// passed in so that its constructor needs no dispatcher; the wrappers it is built with are not kept.
struct SphereBoxAlgorithm {
  SphereBoxAlgorithm() {
    btCollisionAlgorithmConstructionInfo info;
    btSphereShape sphere(1.0f);
    btBoxShape box(btVector3(1, 1, 1));
    btCollisionObject sphereObject, boxObject;
    const btTransform identity = btTransform::getIdentity();
    const btCollisionObjectWrapper sw(nullptr, &sphere, &sphereObject, identity, -1, -1);
    const btCollisionObjectWrapper bw(nullptr, &box, &boxObject, identity, -1, -1);
    algorithm = std::make_unique<btSphereBoxCollisionAlgorithm>(&manifold, info, &sw, &bw, false);
  }
  btPersistentManifold manifold;
  std::unique_ptr<btSphereBoxCollisionAlgorithm> algorithm;
};

// The stateless solvers the peers share (made before main, as any Bullet or FCL user would once).
SphereBoxAlgorithm gSphereBox;
btGjkEpaPenetrationDepthSolver gEpa;
const fcl::detail::GJKSolver_libccd<double> gFclSolver;  // FCL's defaults

}  // namespace

FclObbPair::FclObbPair(const ColliderPair& pair) : a(fclObb(worldBox(pair.a))), b(fclObb(worldBox(pair.b))) {}

FclSphereBoxPair::FclSphereBoxPair(const ColliderPair& pair) {
  const auto [c, r] = worldSphere(pair.a);
  const WorldBox b = worldBox(pair.b);
  sphere = fcl::Sphered(r);
  sphereWorld.translation() = fcl::Vector3d(c.x, c.y, c.z);
  box = fcl::Boxd(2.0 * b.half.x, 2.0 * b.half.y, 2.0 * b.half.z);
  boxWorld = fclTransform(b.axes, b.centre);
}

FclCapsuleBoxPair::FclCapsuleBoxPair(const ColliderPair& pair) {
  const WorldCapsule c = worldCapsule(pair.a);
  capsule = fcl::Capsuled(c.radius, 2.0 * c.halfLength);
  capsuleWorld = fclTransform(frameAlong(c.axis, 2), c.centre);
  const WorldBox b = worldBox(pair.b);
  box = fcl::Boxd(2.0 * b.half.x, 2.0 * b.half.y, 2.0 * b.half.z);
  boxWorld = fclTransform(b.axes, b.centre);
}

bool FclCapsuleBoxPair::test() const { return gFclSolver.shapeIntersect(capsule, capsuleWorld, box, boxWorld); }

BulletBoxPair::BulletBoxPair(const ColliderPair& pair) {
  const WorldBox wa = worldBox(pair.a), wb = worldBox(pair.b);
  setBox(a, wa);
  setBox(b, wb);
  worldA = bulletTransform(wa.axes, wa.centre);
  worldB = bulletTransform(wb.axes, wb.centre);
}

void BulletBoxPair::detect(btDiscreteCollisionDetectorInterface::Result& result) const {
  btBoxBoxDetector detector(&a, &b);
  btDiscreteCollisionDetectorInterface::ClosestPointInput input;
  input.m_transformA = worldA;
  input.m_transformB = worldB;
  detector.getClosestPoints(input, result, nullptr);
}

bool BulletBoxPair::test() const {
  AnyContact result;
  detect(result);
  return result.hit;
}

BulletSphereBoxPair::BulletSphereBoxPair(const ColliderPair& pair) {
  const auto [c, r] = worldSphere(pair.a);
  const WorldBox b = worldBox(pair.b);
  setBox(box, b);
  boxWorld = bulletTransform(b.axes, b.centre);
  centre = bulletVector(c);
  radius = static_cast<btScalar>(r);
}

bool BulletSphereBoxPair::test() const {
  const btCollisionObjectWrapper boxWrapper(nullptr, &box, nullptr, boxWorld, -1, -1);
  btVector3 onBox, normal;
  btScalar depth = 0;
  return gSphereBox.algorithm->getSphereDistance(&boxWrapper, onBox, normal, depth, centre, radius, 0.0f);
}

BulletCapsuleBoxPair::BulletCapsuleBoxPair(const ColliderPair& pair) {
  const WorldBox b = worldBox(pair.b);
  setBox(box, b);
  boxWorld = bulletTransform(b.axes, b.centre);
  const WorldCapsule c = worldCapsule(pair.a);
  capsule = btCapsuleShape(static_cast<btScalar>(c.radius), static_cast<btScalar>(2.0 * c.halfLength));
  capsuleWorld = bulletTransform(frameAlong(c.axis, 1), c.centre);
}

bool BulletCapsuleBoxPair::test() const {
  btVoronoiSimplexSolver simplex;
  btGjkPairDetector detector(&capsule, &box, &simplex, &gEpa);
  btDiscreteCollisionDetectorInterface::ClosestPointInput input;
  input.m_transformA = capsuleWorld;
  input.m_transformB = boxWorld;
  // What btConvexConvexAlgorithm sets (margins + contact breaking threshold, squared), with a
  // threshold of 0: GJK gives up on the segment once it is proven farther than the radius.
  const btScalar margins = capsule.getMargin() + box.getMargin();
  input.m_maximumDistanceSquared = margins * margins;
  ClosestDistance result;
  detector.getClosestPoints(input, result, nullptr);
  return result.hit && result.distance <= 0;
}

}  // namespace bench
