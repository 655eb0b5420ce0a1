// The overlay tests' reference: where each collider's wireframe must be, built from the collision
// module's own world forms (fw::world::World::placed) and the analytic shapes (docs/debugger.md,
// "Shapes"), never from the debugger's vertices; their projection to pixels; and which points of
// the scene are hidden from the eye, by ray tests against every triangle of the scene's meshes.
#pragma once

#include "fw/collision/placed.hpp"
#include "fw/scene/scene.hpp"
#include "fw/world/world.hpp"
#include "oracle/cgal/live_check.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <set>
#include <utility>
#include <variant>
#include <vector>

namespace overlay_test {

/// A polyline of one collider: consecutive points are joined.
struct Curve {
  std::uint32_t id = 0;            ///< the world's instance id
  std::vector<glm::dvec3> points;  ///< world points
  bool mustBeLit = true;           ///< drawn whole (false: a superset of what is drawn, e.g. a capsule's cap arcs)
  bool edge = false;               ///< a straight box edge (the depth-mode checks use these)
};

/// What the camera makes of the world: clip-from-world and the image size.
struct View {
  glm::dmat4 clip{1.0};
  glm::dvec3 eye{0.0};
  double width = 0.0, height = 0.0;
  double pixelsPerRadian = 1.0;

  View(const fw::scene::Camera& camera, std::uint32_t w, std::uint32_t h)
      : clip(glm::dmat4(camera.projection(float(w) / float(h)) * camera.view())),
        eye(camera.position),
        width(w),
        height(h),
        pixelsPerRadian(double(h) / (double(camera.fovYDegrees) * std::numbers::pi / 180.0)) {}

  /// Pixel position (x right, y down; pixel (i, j) covers [i, i+1] x [j, j+1]).
  [[nodiscard]] glm::dvec2 project(const glm::dvec3& p) const {
    const glm::dvec4 c = clip * glm::dvec4(p, 1.0);
    return {(c.x / c.w + 1.0) * 0.5 * width, (c.y / c.w + 1.0) * 0.5 * height};
  }
};

/// An orthonormal basis across the unit vector n: Duff et al. 2017, "Building an orthonormal
/// basis, revisited" (the convention docs/debugger.md gives for a capsule's side lines).
inline std::array<glm::dvec3, 2> basisAcross(const glm::dvec3& n) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double b = n.x * n.y * a;
  return {glm::dvec3{1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x}, glm::dvec3{b, sign + n.y * n.y * a, -n.y}};
}

/// Points c + r (cos t u + sin t v) for t from t0 to t1, `n` + 1 of them.
inline std::vector<glm::dvec3> arc(const glm::dvec3& c, double r, const glm::dvec3& u, const glm::dvec3& v, double t0,
                                   double t1, int n = 96) {
  std::vector<glm::dvec3> out;
  for (int k = 0; k <= n; ++k) {
    const double t = t0 + (t1 - t0) * k / n;
    out.push_back(c + r * (std::cos(t) * u + std::sin(t) * v));
  }
  return out;
}

/// The grazing circle of a ball seen from `eye` (none from inside): centre c + n r^2 / D, radius
/// r sqrt(D^2 - r^2) / D, across n = (eye - c) / D.
inline void silhouette(std::vector<Curve>& out, std::uint32_t id, const glm::dvec3& c, double r, const glm::dvec3& eye,
                       bool mustBeLit) {
  const double d = glm::length(eye - c);
  if (d <= r) return;
  const glm::dvec3 n = (eye - c) / d;
  const auto [u, v] = basisAcross(n);
  out.push_back(
      {id, arc(c + n * (r * r / d), r * std::sqrt(d * d - r * r) / d, u, v, 0.0, 2 * std::numbers::pi), mustBeLit});
}

/// The 12 edges of the parallelepiped with `corners` (bit i of an index choosing the side along axis i).
inline void boxEdges(std::vector<Curve>& out, std::uint32_t id, const std::array<glm::dvec3, 8>& corners) {
  for (int k = 0; k < 8; ++k) {
    for (int i = 0; i < 3; ++i) {
      if (!((k >> i) & 1)) out.push_back({id, {corners[k], corners[k | (1 << i)]}, true, true});
    }
  }
}

/// The reference curves of one placed non-bvh form (docs/debugger.md's table of shapes).
inline void formCurves(std::vector<Curve>& out, std::uint32_t id, const fw::collision::PlacedCollider::Form& form,
                       const View& view, double pointPixels) {
  using namespace fw::collision;
  constexpr double kTau = 2 * std::numbers::pi;
  if (const auto* box = std::get_if<PlacedObb>(&form)) return boxEdges(out, id, box->box.corners());
  if (const auto* aabb = std::get_if<WorldAabb>(&form)) {
    std::array<glm::dvec3, 8> corners{};
    for (int k = 0; k < 8; ++k) {
      for (int i = 0; i < 3; ++i) corners[k][i] = ((k >> i) & 1) ? aabb->max[i] : aabb->min[i];
    }
    return boxEdges(out, id, corners);
  }
  if (const auto* point = std::get_if<WorldPoint>(&form)) {
    // A cross whose half arm subtends pointPixels at the eye.
    const double h = glm::length(view.eye - point->position) * std::tan(pointPixels / view.pixelsPerRadian);
    for (int i = 0; i < 3; ++i) {
      glm::dvec3 arm(0.0);
      arm[i] = h;
      out.push_back({id, {point->position - arm, point->position + arm}});
    }
    return;
  }
  if (const auto* s = std::get_if<WorldSphere>(&form)) {
    const glm::dvec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    for (const auto& [u, v] : {std::pair{x, y}, std::pair{y, z}, std::pair{z, x}}) {
      out.push_back({id, arc(s->centre, s->radius, u, v, 0.0, kTau)});
    }
    return silhouette(out, id, s->centre, s->radius, view.eye, true);
  }
  const auto& c = std::get<WorldCapsule>(form);
  const glm::dvec3 axis = glm::normalize(c.p2 - c.p1);
  const auto [u, v] = basisAcross(axis);
  for (const auto& [end, outward] : {std::pair{c.p1, -axis}, std::pair{c.p2, axis}}) {
    out.push_back({id, arc(end, c.radius, u, v, 0.0, kTau)});                    // the ring
    out.push_back({id, arc(end, c.radius, u, outward, 0.0, std::numbers::pi)});  // the half meridians
    out.push_back({id, arc(end, c.radius, v, outward, 0.0, std::numbers::pi)});
    silhouette(out, id, end, c.radius, view.eye, false);  // holds the cap's silhouette arc
  }
  for (const glm::dvec3& side : {u, -u, v, -v}) out.push_back({id, {c.p1 + side * c.radius, c.p2 + side * c.radius}});
  // The grazing side lines: o = r (cos t e'/d +- sin t w), cos t = r / d.
  const glm::dvec3 toEye = view.eye - c.p1;
  const glm::dvec3 across = toEye - axis * glm::dot(toEye, axis);
  const double d = glm::length(across);
  if (d <= c.radius) return;
  const glm::dvec3 e = across / d, w = glm::cross(axis, e);
  const double cosT = c.radius / d, sinT = std::sqrt(1.0 - cosT * cosT);
  for (const double sign : {1.0, -1.0}) {
    const glm::dvec3 o = c.radius * (cosT * e + sign * sinT * w);
    out.push_back({id, {c.p1 + o, c.p2 + o}});
  }
}

/// Every collider's reference curves (a bvh: each placed leaf's).
inline std::vector<Curve> referenceCurves(const fw::world::World& world, const View& view, double pointPixels = 6.0) {
  std::vector<Curve> out;
  for (const fw::world::InstanceId id : world.colliders()) {
    const fw::collision::PlacedCollider placed = world.placed(id);
    if (placed.type() != fw::collision::ShapeType::Bvh) {
      formCurves(out, id, placed.form(), view, pointPixels);
      continue;
    }
    for (const fw::collision::PlacedCollider& leaf : placed.leaves())
      formCurves(out, id, leaf.form(), view, pointPixels);
  }
  return out;
}

/// The pairs the step must find: every pair with a mover that the exact oracle says collide.
/// `inBand` counts the pairs in the oracle's band (the scene should have none).
inline std::set<std::pair<std::uint32_t, std::uint32_t>> oraclePairs(const fw::world::World& world, int& inBand) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  for (const oracle::cgal::JudgedPair& p : oracle::cgal::judgeMoverPairs(world)) {
    inBand += p.verdict.inBand;
    if (p.verdict.collides) out.insert({p.a, p.b});
  }
  return out;
}

/// A world triangle.
using Triangle = std::array<glm::dvec3, 3>;

/// Every triangle of every instance's mesh, placed by the instance's world matrix.
inline std::vector<Triangle> sceneTriangles(const fw::scene::Scene& scene) {
  std::vector<Triangle> out;
  for (const fw::scene::Technique& t : scene.techniques) {
    for (const fw::scene::Instance& instance : t.instances) {
      const fw::MeshData& mesh = scene.model(instance.model).mesh;
      const glm::dmat4 world(instance.world);
      for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        Triangle tri;
        for (int k = 0; k < 3; ++k)
          tri[k] = glm::dvec3(world * glm::dvec4(glm::dvec3(mesh.positions[mesh.indices[i + k]]), 1.0));
        out.push_back(tri);
      }
    }
  }
  return out;
}

/// True when the segment from `eye` to `p` crosses a triangle before p (Moller-Trumbore, in double).
inline bool hidden(const glm::dvec3& eye, const glm::dvec3& p, const std::vector<Triangle>& triangles) {
  const glm::dvec3 dir = p - eye;
  for (const Triangle& tri : triangles) {
    const glm::dvec3 e1 = tri[1] - tri[0], e2 = tri[2] - tri[0];
    const glm::dvec3 q = glm::cross(dir, e2);
    const double det = glm::dot(e1, q);
    if (std::abs(det) < 1e-300) continue;
    const glm::dvec3 s = eye - tri[0];
    const double a = glm::dot(s, q) / det;
    if (a < 0.0 || a > 1.0) continue;
    const glm::dvec3 r = glm::cross(s, e1);
    const double b = glm::dot(dir, r) / det;
    if (b < 0.0 || a + b > 1.0) continue;
    const double t = glm::dot(e2, r) / det;  // along eye -> p
    if (t > 0.0 && t < 1.0 - 1e-9) return true;
  }
  return false;
}

/// The distance from p to the segment ab.
inline double distanceToSegment(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + ab * t));
}

}  // namespace overlay_test
