// The wireframe generators (docs/debugger.md, "Shapes"): every point is computed in double from
// the collision module's world form and rounded to float once, when it is stored.
#include "fw/debug/wireframes.hpp"

#include "circle.hpp"

#include "fw/base/error.hpp"

#include <cmath>
#include <optional>
#include <type_traits>
#include <variant>

namespace fw::debug {

namespace {

using glm::dvec3;

/// Where a sphere's silhouette lies: the circle of centre `centre` and `radius` in the plane
/// through it with normal `normal` (towards the eye).
struct Silhouette {
  dvec3 centre{0.0};
  dvec3 normal{0.0};
  double radius = 0.0;
};

/// The silhouette of the ball (c, r) seen from `eye`, or false when the eye is inside or on it.
/// Note: with D = |eye - c| and n = (eye - c) / D, the grazing points q satisfy (q - c).(eye - q) = 0
/// and |q - c| = r, so (q - c).n = r^2 / D: the circle of centre c + n r^2 / D and radius
/// r sqrt(D^2 - r^2) / D, whose points are at sqrt(D^2 - r^2) from the eye.
bool silhouetteOf(const dvec3& c, double r, const dvec3& eye, Silhouette& out) {
  const dvec3 toEye = eye - c;
  const double d2 = glm::dot(toEye, toEye);
  if (!(d2 > r * r)) return false;
  const double d = std::sqrt(d2);
  out.normal = toEye / d;
  out.centre = c + out.normal * (r * r / d);
  out.radius = r * std::sqrt(d2 - r * r) / d;
  return true;
}

}  // namespace

std::span<const glm::dvec2> unitCircle(int n) {
  thread_local std::vector<glm::dvec2> table;
  thread_local int made = 0;
  if (made != n) {
    constexpr double kTwoPi = 6.283185307179586476925286766559;
    table.resize(static_cast<std::size_t>(n) + 1);
    for (int k = 0; k < n; ++k) table[k] = {std::cos(kTwoPi * k / n), std::sin(kTwoPi * k / n)};
    table[n] = table[0];  // the circle closes exactly
    made = n;
  }
  return table;
}

namespace {

// Note: the generators are inlined into appendShape (and their sink versions), so that the world
// form toWorld makes stays in registers (a form stored in parts and loaded whole stalls the load).

/// appendBox over a sink, inlined.
[[gnu::always_inline]] inline void boxLines(LineSink& out, const collision::WorldObb& box, const LineStyle& style) {
  const std::array<dvec3, 8> corners = box.corners();
  std::array<StoredPoint, 8> stored;  // each corner rounded once, written three times
  for (int k = 0; k < 8; ++k) stored[k] = LineWriter::stored(corners[k]);
  LineWriter w = LineWriter::reserve(out, 12, style);
  for (int k = 0; k < 8; ++k) {
    for (int i = 0; i < 3; ++i) {
      if ((k >> i) & 1) continue;
      w.vertex(stored[k]);
      w.vertex(stored[k | (1 << i)]);
    }
  }
}

/// appendSphereSilhouette over a sink.
[[gnu::always_inline]] inline void sphereSilhouette(LineSink& out, const collision::WorldSphere& sphere,
                                                    const LineStyle& style) {
  Silhouette s;
  if (!silhouetteOf(sphere.centre, sphere.radius, style.eye, s)) return;
  const int n = circleSegments(style.segments);
  const Basis b = basisAround(s.normal);
  LineWriter w = LineWriter::reserve(out, static_cast<std::size_t>(n), style);
  w.circle(s.centre, b.u, b.v, s.radius, n);
}

/// appendSphere over a sink, inlined.
[[gnu::always_inline]] inline void sphereLines(LineSink& out, const collision::WorldSphere& sphere,
                                               const LineStyle& style) {
  const int n = circleSegments(style.segments);
  LineWriter w = LineWriter::reserve(out, 3 * static_cast<std::size_t>(n), style);
  const dvec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  w.circle(sphere.centre, x, y, sphere.radius, n);
  w.circle(sphere.centre, y, z, sphere.radius, n);
  w.circle(sphere.centre, z, x, sphere.radius, n);
  sphereSilhouette(out, sphere, style);
}

/// The unit axis p1 -> p2 of a capsule, or nullopt when it has no length (it is then a sphere).
std::optional<dvec3> unitAxis(const collision::WorldCapsule& capsule) {
  const dvec3 axis = capsule.p2 - capsule.p1;
  const double length = std::sqrt(glm::dot(axis, axis));
  if (!(length > 0.0)) return std::nullopt;
  return axis / length;
}

/// capsuleSilhouette for a capsule of unit axis `a` (p1 -> p2).
void capsuleSilhouetteAlong(LineSink& out, const collision::WorldCapsule& capsule, const dvec3& a,
                            const LineStyle& style);

/// appendCapsule over a sink, inlined.
[[gnu::always_inline]] inline void capsuleLines(LineSink& out, const collision::WorldCapsule& capsule,
                                                const LineStyle& style) {
  const std::optional<dvec3> axis = unitAxis(capsule);
  if (!axis) {
    sphereLines(out, {capsule.p1, capsule.radius}, style);
    return;
  }
  const dvec3 a = *axis;
  const Basis b = basisAround(a);
  const double r = capsule.radius;
  const int n = circleSegments(style.segments);
  // Per end: its ring and two half meridians; then four side lines.
  LineWriter w = LineWriter::reserve(out, 2 * (static_cast<std::size_t>(n) + n) + 4, style);
  w.circle(capsule.p1, b.u, b.v, r, n);
  w.circle(capsule.p2, b.u, b.v, r, n);
  w.halfCircle(capsule.p1, b.u, -a, r, n);
  w.halfCircle(capsule.p1, b.v, -a, r, n);
  w.halfCircle(capsule.p2, b.u, a, r, n);
  w.halfCircle(capsule.p2, b.v, a, r, n);
  for (const dvec3& side : {b.u, -b.u, b.v, -b.v}) w.line(capsule.p1 + side * r, capsule.p2 + side * r);
  capsuleSilhouetteAlong(out, capsule, a, style);
}

/// The part of the end sphere's silhouette that lies on the cap {q : (q - end).outward >= 0}: an
/// arc of the circle symmetric about the projection of `outward` onto its plane.
void appendCapArc(LineSink& out, const dvec3& end, const dvec3& outward, double r, const LineStyle& style) {
  Silhouette s;
  if (!silhouetteOf(end, r, style.eye, s)) return;
  const int n = circleSegments(style.segments);
  // q = centre + radius (cos t U + sin t V), U along outward's projection: (q - end).outward =
  // offset + radius cos t |projection|, so the cap is cos t >= -offset / (radius |projection|).
  const dvec3 projected = outward - s.normal * glm::dot(outward, s.normal);
  const double along = std::sqrt(glm::dot(projected, projected));
  const double offset = glm::dot(s.centre - end, outward);
  const double reach = s.radius * along;
  const Basis b =
      along > 1e-12 ? Basis{projected / along, glm::cross(s.normal, projected / along)} : basisAround(s.normal);
  if (reach <= std::abs(offset)) {  // the circle lies on one side of the cap's plane
    if (offset < 0.0) return;
    LineWriter w = LineWriter::reserve(out, static_cast<std::size_t>(n), style);
    w.circle(s.centre, b.u, b.v, s.radius, n);
    return;
  }
  LineWriter w = LineWriter::reserve(out, static_cast<std::size_t>(n / 2), style);
  w.symmetricArc(s.centre, b.u, b.v, s.radius, -offset / reach, n / 2);
}

void capsuleSilhouetteAlong(LineSink& out, const collision::WorldCapsule& capsule, const dvec3& a,
                            const LineStyle& style) {
  const double r = capsule.radius;
  // The side lines: in the plane across the axis the eye is at e' (distance d); the grazing
  // offsets o satisfy (o - e').o = 0 and |o| = r: o = r (cos t e'/d +- sin t w), cos t = r / d.
  const dvec3 rel = style.eye - capsule.p1;
  const dvec3 across = rel - a * glm::dot(rel, a);
  const double d = std::sqrt(glm::dot(across, across));
  if (d > r) {
    const dvec3 toward = across / d;
    const dvec3 sideways = glm::cross(a, toward);
    const double c = r / d, s = std::sqrt(1.0 - c * c);
    LineWriter w = LineWriter::reserve(out, 2, style);
    for (const double sign : {1.0, -1.0}) {
      const dvec3 o = (toward * c + sideways * (sign * s)) * r;
      w.line(capsule.p1 + o, capsule.p2 + o);
    }
  }
  appendCapArc(out, capsule.p1, -a, r, style);
  appendCapArc(out, capsule.p2, a, r, style);
}

/// appendCapsuleSilhouette over a sink.
void capsuleSilhouette(LineSink& out, const collision::WorldCapsule& capsule, const LineStyle& style) {
  const std::optional<dvec3> axis = unitAxis(capsule);
  if (!axis) {
    sphereSilhouette(out, {capsule.p1, capsule.radius}, style);
    return;
  }
  capsuleSilhouetteAlong(out, capsule, *axis, style);
}

}  // namespace

void appendBox(LineSink& out, const collision::WorldObb& box, const LineStyle& style) { boxLines(out, box, style); }

void appendSphere(LineSink& out, const collision::WorldSphere& sphere, const LineStyle& style) {
  sphereLines(out, sphere, style);
}

void appendCapsule(LineSink& out, const collision::WorldCapsule& capsule, const LineStyle& style) {
  capsuleLines(out, capsule, style);
}

double pointHalfArm(double distance, const LineStyle& style) {
  return distance * std::tan(style.pointPixels / style.pixelsPerRadian);
}

void appendPoint(LineSink& out, const collision::WorldPoint& point, const LineStyle& style) {
  const dvec3 toEye = style.eye - point.position;
  const double h = pointHalfArm(std::sqrt(glm::dot(toEye, toEye)), style);
  LineWriter w = LineWriter::reserve(out, 3, style);
  for (int i = 0; i < 3; ++i) {
    dvec3 arm(0.0);
    arm[i] = h;
    w.line(point.position - arm, point.position + arm);
  }
}

/// A hull: its edges.
void appendHull(LineSink& out, const collision::PlacedHull& hull, const LineStyle& style) {
  const auto& edges = hull.hull->shape->edges;
  LineWriter w = LineWriter::reserve(out, edges.size(), style);
  for (const auto& e : edges) w.line(hull.hull->vertices[e[0]], hull.hull->vertices[e[1]]);
}

void appendForm(LineSink& out, const collision::PlacedCollider::Form& form, const LineStyle& style) {
  std::visit(
      [&](const auto& shape) {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, collision::WorldPoint>)
          appendPoint(out, shape, style);
        else if constexpr (std::is_same_v<T, collision::WorldSphere>)
          appendSphere(out, shape, style);
        else if constexpr (std::is_same_v<T, collision::WorldAabb>)
          appendBox(out, collision::asBox(shape), style);
        else if constexpr (std::is_same_v<T, collision::PlacedObb>)
          appendBox(out, shape.box, style);
        else if constexpr (std::is_same_v<T, collision::PlacedHull>)
          appendHull(out, shape, style);
        else if constexpr (std::is_same_v<T, collision::WorldCylinder>)
          appendCylinder(out, shape, style);
        else
          appendCapsule(out, shape, style);
      },
      form);
}

void appendShape(LineSink& out, const collision::Collider& shape, const glm::dmat4& world, const LineStyle& style) {
  switch (shape.type) {
    case collision::ShapeType::Point: return appendPoint(out, collision::toWorld(shape.asPoint(), world), style);
    case collision::ShapeType::Sphere: return sphereLines(out, collision::toWorld(shape.asSphere(), world), style);
    case collision::ShapeType::Aabb:
      return boxLines(out, collision::asBox(collision::toWorld(shape.asAabb(), world)), style);
    case collision::ShapeType::Obb: return boxLines(out, collision::toWorld(shape.asObb(), world), style);
    case collision::ShapeType::Capsule: return capsuleLines(out, collision::toWorld(shape.asCapsule(), world), style);
    case collision::ShapeType::Hull: return appendHull(out, collision::toWorld(shape.hull, world), style);
    case collision::ShapeType::Cylinder:
      return appendCylinder(out, collision::toWorld(shape.asCylinder(), world), style);
    case collision::ShapeType::Bvh: break;
  }
  throw fw::Error("appendShape: a bvh collider has no single shape (draw its leaves)");
}

// The public generators: the sink versions over a std::vector.

void appendBox(std::vector<LineVertex>& out, const collision::WorldObb& box, const LineStyle& style) {
  appendThrough(out, [&](LineSink& sink) { appendBox(sink, box, style); });
}

void appendAabb(std::vector<LineVertex>& out, const collision::WorldAabb& box, const LineStyle& style) {
  appendThrough(out, [&](LineSink& sink) { appendBox(sink, collision::asBox(box), style); });
}

void appendSphere(std::vector<LineVertex>& out, const collision::WorldSphere& sphere, const LineStyle& style) {
  appendThrough(out, [&](LineSink& sink) { appendSphere(sink, sphere, style); });
}

void appendSphereSilhouette(std::vector<LineVertex>& out, const collision::WorldSphere& sphere,
                            const LineStyle& style) {
  appendThrough(out, [&](LineSink& sink) { sphereSilhouette(sink, sphere, style); });
}

void appendCapsule(std::vector<LineVertex>& out, const collision::WorldCapsule& capsule, const LineStyle& style) {
  appendThrough(out, [&](LineSink& sink) { appendCapsule(sink, capsule, style); });
}

void appendCapsuleSilhouette(std::vector<LineVertex>& out, const collision::WorldCapsule& capsule,
                             const LineStyle& style) {
  appendThrough(out, [&](LineSink& sink) { capsuleSilhouette(sink, capsule, style); });
}

void appendPoint(std::vector<LineVertex>& out, const collision::WorldPoint& point, const LineStyle& style) {
  appendThrough(out, [&](LineSink& sink) { appendPoint(sink, point, style); });
}

void appendForm(std::vector<LineVertex>& out, const collision::PlacedCollider::Form& form, const LineStyle& style) {
  appendThrough(out, [&](LineSink& sink) { appendForm(sink, form, style); });
}

void appendPlaced(std::vector<LineVertex>& out, const collision::PlacedCollider& placed, const LineStyle& style) {
  appendThrough(out, [&](LineSink& sink) {
    if (placed.type() != collision::ShapeType::Bvh) {
      appendForm(sink, placed.form(), style);
      return;
    }
    for (const collision::PlacedCollider& leaf : placed.leaves()) appendForm(sink, leaf.form(), style);
  });
}

}  // namespace fw::debug
