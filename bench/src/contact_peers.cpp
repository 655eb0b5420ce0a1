// The peers' contact computations (see contact_peers.hpp).
#include "contact_peers.hpp"

#include <benchmark/benchmark.h>

#include <array>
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
