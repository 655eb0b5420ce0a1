// Reference ray casts by bisection on "the segment [0, t] touches the shape" (GJK decision).
#include "oracle/embree/reference_ray.hpp"

#include "fw/base/error.hpp"

#include <algorithm>

namespace oracle::embree {

using fw::collision::Collider;
using fw::collision::ConvexHull;
using fw::collision::ShapeType;

ConvexHull hullOf(const Collider& leaf, const glm::dmat4& world) {
  using namespace fw::collision;
  switch (leaf.type) {
    case ShapeType::Point: return toHull(toWorld(leaf.asPoint(), world));
    case ShapeType::Sphere: return toHull(toWorld(leaf.asSphere(), world));
    case ShapeType::Aabb: return toHull(toWorld(leaf.asAabb(), world));
    case ShapeType::Obb: return toHull(toWorld(leaf.asObb(), world));
    case ShapeType::Capsule: return toHull(toWorld(leaf.asCapsule(), world));
    case ShapeType::Hull: return toHull(toWorld(leaf.hull, world));
    case ShapeType::Cylinder: return toHull(toWorld(leaf.asCylinder(), world));
    case ShapeType::Bvh: break;
  }
  throw fw::Error("oracle::embree::hullOf: a bvh is not a leaf");
}

namespace {

bool touches(const ConvexHull& shape, const glm::dvec3& o, const glm::dvec3& d, double t) {
  ConvexHull segment;
  segment.points[0] = o;
  segment.points[1] = o + t * d;
  segment.count = t > 0.0 ? 2 : 1;
  segment.radius = 0.0;
  return fw::collision::hullsWithin(segment, shape);
}

std::optional<double> leafCast(const ConvexHull& shape, const glm::dvec3& o, const glm::dvec3& d, double tmax) {
  if (!touches(shape, o, d, tmax)) return std::nullopt;
  if (touches(shape, o, d, 0.0)) return 0.0;
  double lo = 0.0, hi = tmax;  // invariant: [0, lo] misses, [0, hi] touches
  for (int i = 0; i < 200 && hi - lo > 1e-13 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (touches(shape, o, d, mid) ? hi : lo) = mid;
  }
  return hi;
}

void castTree(const Collider& c, const glm::dmat4& w, const glm::dvec3& o, const glm::dvec3& d, double& limit,
              std::optional<double>& best) {
  if (c.type == ShapeType::Bvh) {
    for (const Collider& child : c.children) castTree(child, w * glm::dmat4(child.world), o, d, limit, best);
    return;
  }
  const auto t = leafCast(hullOf(c, w), o, d, limit);
  if (t && (!best || *t < *best)) {
    best = t;
    limit = *t;
  }
}

}  // namespace

std::optional<double> referenceRaycast(const Collider& collider, const glm::dvec3& origin, const glm::dvec3& dir,
                                       double tmax) {
  std::optional<double> best;
  double limit = tmax;
  castTree(collider, glm::dmat4(collider.world), origin, dir, limit, best);
  return best;
}

Collider segmentCollider(const fw::collision::Ray& ray, double t) {
  const glm::dvec3 end = glm::dvec3(ray.origin) + t * glm::dvec3(ray.dir);
  return Collider::capsule(ray.origin, glm::vec3(end), 0.0f);
}

}  // namespace oracle::embree
