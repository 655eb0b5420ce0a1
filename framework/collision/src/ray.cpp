// Ray casts per shape type; see ray.hpp for the formulation of each.
#include "fw/collision/ray.hpp"

#include "fw/base/error.hpp"
#include "fw/collision/pair_tests.hpp"
#include "tree_walk.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace fw::collision {

void validate(const Ray& ray) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(ray.origin[i]) || !std::isfinite(ray.dir[i])) {
      throw fw::Error("ray: origin or dir has a NaN or infinite component");
    }
  }
  if (!std::isfinite(ray.tmax) || ray.tmax < 0.0f) throw fw::Error("ray: tmax must be finite and >= 0");
  // A zero direction has no ray; one whose squared length underflows in float (|dir| < ~1e-19 per
  // component, e.g. [1e-45, 0, 0]) is refused the same way rather than answered "no hit".
  if (glm::dot(ray.dir, ray.dir) == 0.0f) {
    throw fw::Error("ray: dir is zero or its squared length underflows in float (|dir|^2 == 0)");
  }
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSafeMax = 0x1p100;  // edge magnitudes for which every intermediate stays in range
constexpr double kSafeMin = 0x1p-100;

/// Ray in double: o + t d, t in [0, tmax].
struct DRay {
  glm::dvec3 o;
  glm::dvec3 d;
  double tmax;
};

std::optional<double> accept(double t, double tmax) {
  t = std::max(t, 0.0);
  if (t <= tmax) return t;
  return std::nullopt;
}

/// Ball |x - c| <= r. With f = o - c, a = d.d, b = f.d, c2 = f.f - r^2, the roots are
/// (-b -+ sqrt(b^2 - a c2)) / a; b^2 - a c2 = a (r^2 - |q|^2) with q = f - (b/a) d the closest
/// approach (no cancellation), and the near root is c2 / (-b + sqrt(a h)) (no cancellation either).
std::optional<double> rayBall(const DRay& ray, const glm::dvec3& centre, double radius) {
  const glm::dvec3 f = ray.o - centre;
  const double c2 = glm::dot(f, f) - radius * radius;
  if (c2 <= 0.0) return 0.0;  // starts inside or on the sphere
  const double a = glm::dot(ray.d, ray.d);
  const double b = glm::dot(f, ray.d);
  if (a == 0.0 || b >= 0.0) return std::nullopt;  // no motion, or moving away from outside
  const glm::dvec3 q = f - (b / a) * ray.d;
  const double h = radius * radius - glm::dot(q, q);
  if (h < 0.0) return std::nullopt;
  return accept(c2 / (-b + std::sqrt(a * h)), ray.tmax);
}

/// Cyrus-Beck clipping of the ray against slabs |n . (x - c)| <= h.
struct Slab {
  glm::dvec3 n;
  double h;
};

template <std::size_t N>
std::optional<double> raySlabs(const DRay& ray, const glm::dvec3& centre, const std::array<Slab, N>& slabs, int count) {
  double enter = -kInf, exit = kInf;
  const glm::dvec3 rel = ray.o - centre;
  for (int i = 0; i < count; ++i) {
    const double p = glm::dot(slabs[i].n, rel);
    const double q = glm::dot(slabs[i].n, ray.d);
    const double h = slabs[i].h;
    if (q == 0.0) {
      if (std::abs(p) > h) return std::nullopt;
      continue;
    }
    double t1 = (-h - p) / q, t2 = (h - p) / q;
    if (t1 > t2) std::swap(t1, t2);
    enter = std::max(enter, t1);
    exit = std::min(exit, t2);
    if (enter > exit) return std::nullopt;
  }
  if (exit < 0.0 || enter > ray.tmax) return std::nullopt;
  return std::max(enter, 0.0);
}

/// Segment p1-p2 swept by a ball of `radius`: the two end balls and the lateral cylinder.
std::optional<double> rayCapsule(const DRay& ray, const glm::dvec3& p1, const glm::dvec3& p2, double radius) {
  const glm::dvec3 ba = p2 - p1;
  const double len2 = glm::dot(ba, ba);
  if (len2 == 0.0) return rayBall(ray, p1, radius);
  const glm::dvec3 oa = ray.o - p1;
  {  // inside: the distance from the origin to the segment is at most the radius
    const double s = std::clamp(glm::dot(oa, ba) / len2, 0.0, 1.0);
    const glm::dvec3 e = oa - s * ba;
    if (glm::dot(e, e) <= radius * radius) return 0.0;
  }
  std::optional<double> best;
  auto consider = [&](std::optional<double> t) {
    if (t && (!best || *t < *best)) best = t;
  };
  consider(rayBall(ray, p1, radius));
  consider(rayBall(ray, p2, radius));
  // Lateral surface: the components of oa and d across the axis.
  const glm::dvec3 oaP = oa - (glm::dot(oa, ba) / len2) * ba;
  const glm::dvec3 dP = ray.d - (glm::dot(ray.d, ba) / len2) * ba;
  const double a = glm::dot(dP, dP);
  const double c = glm::dot(oaP, oaP) - radius * radius;
  const double b = glm::dot(oaP, dP);
  if (a > 0.0 && c > 0.0 && b < 0.0) {
    const glm::dvec3 q = oaP - (b / a) * dP;
    const double h = radius * radius - glm::dot(q, q);
    if (h >= 0.0) {
      const double t = c / (-b + std::sqrt(a * h));
      const double y = glm::dot(oa + t * ray.d, ba);
      if (y >= 0.0 && y <= len2) consider(accept(t, ray.tmax));
    }
  }
  return best;
}

/// The parallelepiped centre + sum s_i e_i, |s_i| <= 1 (any rank).
std::optional<double> rayParallelepiped(const DRay& ray, const glm::dvec3& centre, const std::array<glm::dvec3, 3>& e) {
  // The in-plane slabs of a flat box reach four edge lengths (|m x e| |e|): safe for edges in
  // [2^-100, 2^100]. Outside it (finite floats make edges of ~1e77 or ~1e-76), the box and the ray
  // (origin relative to the centre, and dir) are scaled by one exact power of two: t is unchanged.
  double m = 0.0;
  for (const glm::dvec3& v : e) m = std::max({m, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (std::isfinite(m) && (m > kSafeMax || (m < kSafeMin && m > 0.0))) {
    const double s = std::ldexp(1.0, -std::ilogb(m));
    const DRay scaled{(ray.o - centre) * s, ray.d * s, ray.tmax};
    return rayParallelepiped(scaled, glm::dvec3(0.0), {e[0] * s, e[1] * s, e[2] * s});
  }
  auto support = [&](const glm::dvec3& n) {
    return std::abs(glm::dot(n, e[0])) + std::abs(glm::dot(n, e[1])) + std::abs(glm::dot(n, e[2]));
  };
  const std::array<glm::dvec3, 3> n = {glm::cross(e[1], e[2]), glm::cross(e[2], e[0]), glm::cross(e[0], e[1])};
  const std::array<double, 3> len = {glm::length(e[0]), glm::length(e[1]), glm::length(e[2])};
  const double det = glm::dot(e[0], n[0]);
  const double volumeScale = len[0] * len[1] * len[2];
  std::array<Slab, 4> slabs{};
  int count = 0;
  for (int i = 0; i < 3; ++i) {
    if (glm::dot(n[i], n[i]) > 0.0) slabs[count++] = {n[i], support(n[i])};
  }
  if (volumeScale > 0.0 && std::abs(det) > 1e-10 * volumeScale) return raySlabs(ray, centre, slabs, count);
  // Flat (rank 2): the plane normal m, largest of the cross products, plus the in-plane edge normals.
  // The cross products are then all that one normal up to rounding, and their slabs are rounding-thin:
  // intersecting several of them can come out empty (t intervals of width ~1e-17 that miss each other by
  // ~1e-16), so the flat box keeps only the m slab of them.
  count = 0;
  int mi = 0;
  for (int i = 1; i < 3; ++i) {
    if (glm::dot(n[i], n[i]) > glm::dot(n[mi], n[mi])) mi = i;
  }
  const double sumLen = len[0] + len[1] + len[2];
  if (glm::length(n[mi]) > 1e-10 * sumLen * sumLen) {
    const glm::dvec3 m = n[mi];
    slabs[count++] = {m, support(m)};
    for (int k = 0; k < 3; ++k) {
      const glm::dvec3 inPlane = glm::cross(m, e[k]);
      if (glm::dot(inPlane, inPlane) > 0.0) slabs[count++] = {inPlane, support(inPlane)};
    }
    return raySlabs(ray, centre, slabs, count);
  }
  // Rank 1 (a segment along the longest edge) or rank 0 (a point).
  int li = 0;
  for (int i = 1; i < 3; ++i) {
    if (len[i] > len[li]) li = i;
  }
  if (len[li] == 0.0) return rayBall(ray, centre, 0.0);
  const glm::dvec3 u = e[li] / len[li];
  const double half = std::abs(glm::dot(e[0], u)) + std::abs(glm::dot(e[1], u)) + std::abs(glm::dot(e[2], u));
  return rayCapsule(ray, centre - half * u, centre + half * u, 0.0);
}

std::optional<double> rayAabb(const DRay& ray, const WorldAabb& box) {
  // Slabs against min/max directly (the exact bounds, no centre rounding).
  double enter = -kInf, exit = kInf;
  for (int i = 0; i < 3; ++i) {
    if (ray.d[i] == 0.0) {
      if (ray.o[i] < box.min[i] || ray.o[i] > box.max[i]) return std::nullopt;
      continue;
    }
    double t1 = (box.min[i] - ray.o[i]) / ray.d[i], t2 = (box.max[i] - ray.o[i]) / ray.d[i];
    if (t1 > t2) std::swap(t1, t2);
    enter = std::max(enter, t1);
    exit = std::min(exit, t2);
  }
  if (enter > exit || exit < 0.0 || enter > ray.tmax) return std::nullopt;
  return std::max(enter, 0.0);
}

/// The first t of the ray in a triangle (Moller-Trumbore, both sides), for a flattened hull.
std::optional<double> rayTriangle(const DRay& ray, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a, e2 = c - a, p = glm::cross(ray.d, e2);
  const double det = glm::dot(e1, p);
  if (det == 0.0) return std::nullopt;
  const glm::dvec3 s = ray.o - a;
  const double u = glm::dot(s, p) / det;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(ray.d, q) / det;
  const double t = glm::dot(e2, q) / det;
  if (u < 0.0 || v < 0.0 || u + v > 1.0 || t < 0.0 || t > ray.tmax) return std::nullopt;
  return t;
}

/// A hull: the ray clipped by every face plane (normals from the triangles, turned outward from the
/// vertices' centroid); a hull that a singular matrix flattened (a face of zero area) is the union of
/// its triangles instead.
std::optional<double> rayHull(const DRay& ray, const PlacedHull& placed) {
  const std::vector<glm::dvec3>& v = placed.hull->vertices;
  const auto& faces = placed.hull->shape->faces;
  double enter = 0.0, exit = ray.tmax;
  bool flat = false;
  glm::dvec3 centroid(0.0);
  for (const glm::dvec3& p : v) centroid += p;
  centroid /= static_cast<double>(v.size());
  for (const auto& f : faces) {
    glm::dvec3 n = glm::cross(v[f[1]] - v[f[0]], v[f[2]] - v[f[0]]);
    if (glm::dot(n, v[f[0]] - centroid) < 0.0) n = -n;  // outward in the world (a mirroring matrix flips it)
    const double e2 =
        std::max(glm::dot(v[f[1]] - v[f[0]], v[f[1]] - v[f[0]]), glm::dot(v[f[2]] - v[f[0]], v[f[2]] - v[f[0]]));
    if (!(glm::dot(n, n) > 1e-24 * e2 * e2)) flat = true;
    const double denom = glm::dot(n, ray.d), dist = glm::dot(n, ray.o - v[f[0]]);
    if (denom == 0.0) {
      if (dist > 0.0) exit = -1.0;
      continue;
    }
    const double t = -dist / denom;
    if (denom < 0.0)
      enter = std::max(enter, t);
    else
      exit = std::min(exit, t);
  }
  if (!flat) return enter <= exit ? std::optional<double>(enter) : std::nullopt;
  std::optional<double> best;
  for (const auto& f : faces) {
    const std::optional<double> t = rayTriangle(ray, v[f[0]], v[f[1]], v[f[2]]);
    if (t && (!best || *t < *best)) best = t;
  }
  return best;
}

/// A cylinder p1 + s (p2 - p1) + x u + y v (s in [0, 1], x^2 + y^2 <= 1): the ray in those
/// coordinates (F = [p2 - p1, u, v] inverted) meets the slab 0 <= s <= 1 and the unit circular
/// cylinder x^2 + y^2 <= 1 (a quadratic in t); the entry into both. A cylinder that a singular
/// matrix flattened has no interior in those coordinates: it is answered as a miss.
std::optional<double> rayCylinder(const DRay& ray, const WorldCylinder& c) {
  const glm::dmat3 f(c.p2 - c.p1, c.u, c.v);
  const double det = glm::determinant(f);
  const double size = glm::length(c.p2 - c.p1) * glm::length(c.u) * glm::length(c.v);
  if (!(std::abs(det) > 1e-12 * size)) return std::nullopt;
  const glm::dmat3 inv = glm::inverse(f);
  const glm::dvec3 o = inv * (ray.o - c.p1), d = inv * ray.d;
  double enter = 0.0, exit = ray.tmax;
  if (d.x == 0.0) {
    if (o.x < 0.0 || o.x > 1.0) return std::nullopt;
  } else {
    const double t0 = -o.x / d.x, t1 = (1.0 - o.x) / d.x;
    enter = std::max(enter, std::min(t0, t1));
    exit = std::min(exit, std::max(t0, t1));
  }
  const double a = d.y * d.y + d.z * d.z, b = o.y * d.y + o.z * d.z, q = o.y * o.y + o.z * o.z - 1.0;
  if (a == 0.0) {
    if (q > 0.0) return std::nullopt;
  } else {
    const double disc = b * b - a * q;
    if (disc < 0.0) return std::nullopt;
    // The roots of a t^2 + 2 b t + q without cancellation: k = -(b + sign(b) sqrt(disc)).
    const double k = -(b + std::copysign(std::sqrt(disc), b));
    const double r0 = k / a, r1 = k != 0.0 ? q / k : r0;
    enter = std::max(enter, std::min(r0, r1));
    exit = std::min(exit, std::max(r0, r1));
  }
  return enter <= exit ? std::optional<double>(enter) : std::nullopt;
}

std::optional<double> castPlaced(const Collider& c, const glm::dmat4& w, const DRay& ray) {
  switch (c.type) {
    case ShapeType::Point: return rayBall(ray, toWorld(c.asPoint(), w).position, 0.0);
    case ShapeType::Sphere: {
      const WorldSphere s = toWorld(c.asSphere(), w);
      return rayBall(ray, s.centre, s.radius);
    }
    case ShapeType::Aabb: return rayAabb(ray, toWorld(c.asAabb(), w));
    case ShapeType::Obb: {
      const WorldObb b = toWorld(c.asObb(), w);
      return rayParallelepiped(ray, b.centre, b.halfEdges);
    }
    case ShapeType::Capsule: {
      const WorldCapsule s = toWorld(c.asCapsule(), w);
      return rayCapsule(ray, s.p1, s.p2, s.radius);
    }
    case ShapeType::Hull: return rayHull(ray, toWorld(c.hull, w));
    case ShapeType::Cylinder: return rayCylinder(ray, toWorld(c.asCylinder(), w));
    case ShapeType::Bvh: {
      // Every leaf in depth-first order (explicit stack: any depth), the limit shrinking to the
      // closest hit so far; a leaf is never a bvh, so castPlaced goes one level down at most.
      std::optional<double> best;
      DRay r = ray;
      detail::forEachLeaf(c, w, [&](const Collider& leaf, const glm::dmat4& wl) {
        const std::optional<double> t = castPlaced(leaf, wl, r);
        if (t && (!best || *t < *best)) {
          best = t;
          r.tmax = *t;
        }
      });
      return best;
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> rayBoxEntry(const Aabb& box, const glm::dvec3& o, const glm::dvec3& d, double tmax) {
  if (box.isEmpty()) return std::nullopt;
  double enter = -kInf, exit = kInf;
  for (int i = 0; i < 3; ++i) {
    // A tiny outward pad (relative to the coordinates involved) keeps the test conservative.
    const double pad = 1e-12 * (std::abs(static_cast<double>(box.min[i])) + std::abs(static_cast<double>(box.max[i])) +
                                std::abs(o[i]));
    const double lo = static_cast<double>(box.min[i]) - pad, hi = static_cast<double>(box.max[i]) + pad;
    if (d[i] == 0.0) {
      if (o[i] < lo || o[i] > hi) return std::nullopt;
      continue;
    }
    double t1 = (lo - o[i]) / d[i], t2 = (hi - o[i]) / d[i];
    if (t1 > t2) std::swap(t1, t2);
    enter = std::max(enter, t1);
    exit = std::min(exit, t2);
  }
  enter -= 1e-9 * std::abs(enter);
  exit += 1e-9 * std::abs(exit);
  if (enter > exit || exit < 0.0 || enter > tmax) return std::nullopt;
  return std::max(enter, 0.0);
}

std::optional<double> raycast(const Collider& collider, const glm::dmat4& world, const Ray& ray) {
  const DRay r{glm::dvec3(ray.origin), glm::dvec3(ray.dir), static_cast<double>(ray.tmax)};
  return castPlaced(collider, world, r);
}

std::optional<double> raycast(const Collider& collider, const Ray& ray) {
  return raycast(collider, glm::dmat4(collider.world), ray);
}

}  // namespace fw::collision
