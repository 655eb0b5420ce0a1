// The peers' contact computations (see contact_peers.hpp).
#include "contact_peers.hpp"

#include <benchmark/benchmark.h>

#include <array>
#include <map>
#include <vector>

namespace bench {
namespace {

/// Keeps every contact point Bullet reports (the box-box detector adds up to 4 per call).
struct Manifold : btDiscreteCollisionDetectorInterface::Result {
  struct Point {
    btVector3 normal, point;
    btScalar depth;
  };
  std::array<Point, 8> points{};
  int count = 0;
  void setShapeIdentifiersA(int, int) override {}
  void setShapeIdentifiersB(int, int) override {}
  void addContactPoint(const btVector3& normal, const btVector3& point, btScalar depth) override {
    if (count < static_cast<int>(points.size())) points[static_cast<std::size_t>(count++)] = {normal, point, depth};
  }
};

const fcl::detail::GJKSolver_libccd<double> gSolver;  // FCL's defaults

/// The fcl::Convex of a hull shape, made once per shape (the sets share a pool of shapes).
std::shared_ptr<const fcl::Convexd> convexOf(const std::shared_ptr<const fw::collision::HullShape>& shape) {
  static std::map<const fw::collision::HullShape*, std::shared_ptr<const fcl::Convexd>> made;
  auto& convex = made[shape.get()];
  if (convex == nullptr) {
    auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
    for (const glm::vec3& v : shape->vertices) vertices->emplace_back(v.x, v.y, v.z);
    auto faces = std::make_shared<std::vector<int>>();
    for (const auto& f : shape->faces) faces->insert(faces->end(), {3, int(f[0]), int(f[1]), int(f[2])});
    convex = std::make_shared<const fcl::Convexd>(vertices, static_cast<int>(shape->faces.size()), faces);
  }
  return convex;
}

/// A collider's frame (a rotation and a translation) as FCL's transform.
fcl::Transform3d fclFrame(const glm::mat4& world) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = world[c][r];
    t.translation()(r) = world[3][r];
  }
  return t;
}

}  // namespace

bool BulletBoxContactPair::test() const {
  Manifold manifold;
  detect(manifold);
  benchmark::DoNotOptimize(manifold.points);
  return manifold.count > 0;
}

bool FclCapsuleBoxContactPair::test() const {
  thread_local std::vector<fcl::ContactPoint<double>> contacts;  // reused: no allocation per call
  contacts.clear();
  const bool hit = gSolver.shapeIntersect(capsule, capsuleWorld, box, boxWorld, &contacts);
  benchmark::DoNotOptimize(contacts.data());
  return hit;
}

}  // namespace bench

namespace bench {

FclHullPair::FclHullPair(const ColliderPair& pair)
    : a(convexOf(pair.a.hull)),
      b(convexOf(pair.b.hull)),
      worldA(fclFrame(pair.a.world)),
      worldB(fclFrame(pair.b.world)) {}

bool FclHullPair::test() const { return gSolver.shapeIntersect(*a, worldA, *b, worldB, nullptr); }

bool FclHullContactPair::test() const {
  thread_local std::vector<fcl::ContactPoint<double>> contacts;  // reused: no allocation per call
  contacts.clear();
  const bool hit = gSolver.shapeIntersect(*a, worldA, *b, worldB, &contacts);
  benchmark::DoNotOptimize(contacts.data());
  return hit;
}

}  // namespace bench
