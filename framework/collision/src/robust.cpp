// The robust pair tests: exact shapes in double precision, correct outside the band.
#include "fw/collision/pair_tests.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace fw::collision {

ConvexHull toHull(const WorldPoint& s) {
  ConvexHull h;
  h.points[0] = s.position;
  h.count = 1;
  return h;
}

ConvexHull toHull(const WorldSphere& s) {
  ConvexHull h;
  h.points[0] = s.centre;
  h.count = 1;
  h.radius = s.radius;
  return h;
}

ConvexHull toHull(const WorldAabb& s) {
  ConvexHull h;
  for (int k = 0; k < 8; ++k) {
    h.points[k] = {(k & 1) ? s.max.x : s.min.x, (k & 2) ? s.max.y : s.min.y, (k & 4) ? s.max.z : s.min.z};
  }
  h.count = 8;
  return h;
}

ConvexHull toHull(const WorldObb& s) {
  ConvexHull h;
  h.points = s.corners();
  h.count = 8;
  return h;
}

ConvexHull toHull(const WorldCapsule& s) {
  ConvexHull h;
  h.points[0] = s.p1;
  h.points[1] = s.p2;
  h.count = 2;
  h.radius = s.radius;
  return h;
}

// Closed intervals overlap on x, y and z.
bool intersects(const WorldAabb& a, const WorldAabb& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y &&
         a.min.z <= b.max.z && b.min.z <= a.max.z;
}

// min <= p <= max on each axis.
bool intersects(const WorldPoint& p, const WorldAabb& b) {
  return glm::all(glm::lessThanEqual(b.min, p.position)) && glm::all(glm::lessThanEqual(p.position, b.max));
}

// The closest point of an axis-aligned box to c is clamp(c, min, max); collide iff it lies within r.
bool intersects(const WorldSphere& s, const WorldAabb& b) {
  const glm::dvec3 q = glm::clamp(s.centre, b.min, b.max);
  const glm::dvec3 d = s.centre - q;
  return glm::dot(d, d) <= s.radius * s.radius;
}

// |c1 - c2| <= r1 + r2, squared.
bool intersects(const WorldSphere& a, const WorldSphere& b) {
  const glm::dvec3 d = a.centre - b.centre;
  const double r = a.radius + b.radius;
  return glm::dot(d, d) <= r * r;
}

namespace {

double norm1(const glm::dvec3& v) { return std::abs(v.x) + std::abs(v.y) + std::abs(v.z); }

/// sin^2 of the angle between u and v is at least 1e-6 (and neither is zero).
bool wellConditioned(const glm::dvec3& u, const glm::dvec3& v, const glm::dvec3& cross) {
  return glm::dot(cross, cross) >= 1e-6 * glm::dot(u, u) * glm::dot(v, v) && glm::dot(cross, cross) > 0.0;
}

constexpr double kSafeMax = 0x1p100;  // magnitudes for which every intermediate stays in range
constexpr double kSafeMin = 0x1p-100;
constexpr int kRescale = 2;

/// The SAT of intersects(WorldObb, WorldObb); nullopt-like -1 when it cannot decide an overlap.
/// Returns 0 (separated, certain), 1 (overlap, all axes well-conditioned), -1 (ask GJK), kRescale
/// (magnitudes outside the safe range: scale first).
int satParallelepipeds(const WorldObb& a, const WorldObb& b) {
  const glm::dvec3 t = b.centre - a.centre;
  const std::array<glm::dvec3, 3>& e = a.halfEdges;
  const std::array<glm::dvec3, 3>& f = b.halfEdges;
  // Magnitude of every projected quantity, for the rounding bound of a separation.
  const double size = norm1(t) + norm1(e[0]) + norm1(e[1]) + norm1(e[2]) + norm1(f[0]) + norm1(f[1]) +
                      norm1(f[2]) + norm1(a.centre) + norm1(b.centre);
  // Products below reach six lengths (sqrt(|n|^2 |e|^2)): safe for sizes in [2^-100, 2^100] only.
  if (!(size <= kSafeMax) || (size < kSafeMin && size > 0.0)) return kRescale;
  bool decisive = true;
  auto separates = [&](const glm::dvec3& axis) {
    const double ra = std::abs(glm::dot(e[0], axis)) + std::abs(glm::dot(e[1], axis)) + std::abs(glm::dot(e[2], axis));
    const double rb = std::abs(glm::dot(f[0], axis)) + std::abs(glm::dot(f[1], axis)) + std::abs(glm::dot(f[2], axis));
    return std::abs(glm::dot(t, axis)) - (ra + rb) > 1e-12 * size * norm1(axis);
  };
  // The face normals of a, then of b (the cross product of a face's two edges).
  for (const std::array<glm::dvec3, 3>* edges : {&e, &f}) {
    const std::array<glm::dvec3, 3>& g = *edges;
    for (int i = 0; i < 3; ++i) {
      const glm::dvec3& u = g[(i + 1) % 3];
      const glm::dvec3& v = g[(i + 2) % 3];
      const glm::dvec3 n = glm::cross(u, v);
      if (separates(n)) return 0;
      decisive = decisive && wellConditioned(u, v, n) &&
                 std::abs(glm::dot(n, g[i])) >= 1e-3 * std::sqrt(glm::dot(n, n) * glm::dot(g[i], g[i]));
    }
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const glm::dvec3 n = glm::cross(e[i], f[j]);
      if (separates(n)) return 0;
      decisive = decisive && wellConditioned(e[i], f[j], n);
    }
  }
  return decisive ? 1 : -1;
}

/// The box scaled by s (a power of two: exact, unless a coordinate falls below 2^-1022 * s).
WorldObb scaledBox(const WorldObb& box, double s) {
  WorldObb out{box.centre * s, {box.halfEdges[0] * s, box.halfEdges[1] * s, box.halfEdges[2] * s}};
  return out;
}

/// Largest |coordinate| of the two boxes' centres and half edges.
double maxMagnitude(const WorldObb& a, const WorldObb& b) {
  double m = 0.0;
  for (const WorldObb* box : {&a, &b}) {
    for (const glm::dvec3& v : {box->centre, box->halfEdges[0], box->halfEdges[1], box->halfEdges[2]}) {
      m = std::max({m, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    }
  }
  return m;
}

}  // namespace

bool intersects(const WorldObb& a, const WorldObb& b) {
  int sat = satParallelepipeds(a, b);
  if (sat == kRescale) {
    // World coordinates far outside [2^-100, 2^100] (finite floats reach ~1e77 and ~1e-76): the
    // verdict is invariant under an exact power-of-two scale that brings the largest to [1, 2).
    const double m = maxMagnitude(a, b);
    if (m > 0.0 && std::isfinite(m)) {
      const double s = std::ldexp(1.0, -std::ilogb(m));
      const WorldObb as = scaledBox(a, s), bs = scaledBox(b, s);
      sat = satParallelepipeds(as, bs);
      if (sat == 0 || sat == 1) return sat == 1;
      return hullsWithin(toHull(as), toHull(bs));
    }
    sat = -1;
  }
  if (sat >= 0) return sat == 1;
  return hullsWithin(toHull(a), toHull(b));
}

bool intersects(const WorldAabb& a, const WorldObb& b) {
  WorldObb box;
  box.centre = (a.min + a.max) * 0.5;
  const glm::dvec3 half = (a.max - a.min) * 0.5;
  box.halfEdges = {glm::dvec3(half.x, 0, 0), glm::dvec3(0, half.y, 0), glm::dvec3(0, 0, half.z)};
  return intersects(box, b);
}

}  // namespace fw::collision
