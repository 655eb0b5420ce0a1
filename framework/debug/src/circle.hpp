// Shared by the generators: the line sink and writer, circles from a cached table, and a basis
// around a direction.
#pragma once

#include "fw/collision/collider.hpp"
#include "fw/debug/line_vertex.hpp"
#include "fw/debug/wireframes.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

namespace fw::debug {

/// Two unit vectors orthogonal to each other and to a third.
struct Basis {
  glm::dvec3 u{0.0};  ///< first
  glm::dvec3 v{0.0};  ///< second
};

/// An orthonormal basis of the plane across the unit vector `n` (Duff et al., "Building an
/// orthonormal basis, revisited": no branch but the sign, no loss of precision near the poles).
[[nodiscard]] inline Basis basisAround(const glm::dvec3& n) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double b = n.x * n.y * a;
  return {{1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x}, {b, sign + n.y * n.y * a, -n.y}};
}

/// The segments per full circle: style.segments made even, at least 4 and at most 1024.
[[nodiscard]] inline int circleSegments(int segments) { return std::clamp(segments + (segments & 1), 4, 1024); }

/// (cos, sin) of 2 pi k / n for k = 0 .. n, computed once per thread for the last n asked.
[[nodiscard]] std::span<const glm::dvec2> unitCircle(int n);

/// A vertex vector written through a cursor: vertices [0, size()) are the lines written, the
/// vector's elements past them are spare room. Past its capacity it doubles, so that a vector
/// reused across frames is value-initialised only when it grows (a resize per shape zeroed every
/// vertex before writing it).
class LineSink {
 public:
  /// Writes after the first `from` vertices of `buffer` (from <= buffer.size()).
  LineSink(std::vector<LineVertex>& buffer, std::size_t from) : buffer_(&buffer), used_(from) {}
  /// Room for `vertices` more vertices, which the caller must all write.
  [[nodiscard]] LineVertex* take(std::size_t vertices) {
    const std::size_t need = used_ + vertices;
    if (need > buffer_->size()) {
      buffer_->resize(need <= buffer_->capacity() ? need : std::max(need, 2 * buffer_->size()));
    }
    LineVertex* at = buffer_->data() + used_;
    used_ += vertices;
    return at;
  }
  /// Vertices written (the first `from` included).
  [[nodiscard]] std::size_t size() const { return used_; }
  /// The vertices written.
  [[nodiscard]] std::span<const LineVertex> written() const { return {buffer_->data(), used_}; }

 private:
  std::vector<LineVertex>* buffer_;
  std::size_t used_;
};

/// Runs `fill(sink)` over a sink appending to `out`, then cuts `out` to what it wrote: the public
/// generators over a std::vector.
template <class Fill>
void appendThrough(std::vector<LineVertex>& out, Fill&& fill) {
  LineSink sink(out, out.size());
  fill(sink);
  out.resize(sink.size());
}

/// The generators of wireframes.hpp over a sink (the public ones run these through appendThrough).
void appendBox(LineSink& out, const collision::WorldObb& box, const LineStyle& style);
/// appendSphere over a sink.
void appendSphere(LineSink& out, const collision::WorldSphere& sphere, const LineStyle& style);
/// appendCapsule over a sink.
void appendCapsule(LineSink& out, const collision::WorldCapsule& capsule, const LineStyle& style);
/// appendPoint over a sink.
void appendPoint(LineSink& out, const collision::WorldPoint& point, const LineStyle& style);
/// appendForm over a sink.
void appendForm(LineSink& out, const collision::PlacedCollider::Form& form, const LineStyle& style);
/// A non-bvh collider's shape placed by `world` (the world forms PlacedCollider::placeForm makes,
/// a box without the pair tests' preparation), straight to its generator.
void appendShape(LineSink& out, const collision::Collider& shape, const glm::dmat4& world, const LineStyle& style);

/// Writes lines into space taken from a sink.
struct LineWriter {
  LineVertex* at = nullptr;  ///< next vertex to write
  std::uint32_t rgba8 = 0;   ///< colour
  std::uint32_t tag = 0;     ///< tag

  /// Takes 2 * lines vertices from `out` and writes from the first.
  [[nodiscard]] static LineWriter reserve(LineSink& out, std::size_t lines, const LineStyle& style) {
    return {out.take(2 * lines), style.rgba8, style.tag};
  }
  /// One line a-b.
  void line(const glm::dvec3& a, const glm::dvec3& b) { line(glm::vec3(a), glm::vec3(b)); }
  /// One line a-b of stored points.
  void line(const glm::vec3& a, const glm::vec3& b) {
    vertex(a.x, a.y, a.z);
    vertex(b.x, b.y, b.z);
  }
  /// One vertex, field by field (a vertex built whole goes through the stack).
  void vertex(float x, float y, float z) {
    at->position.x = x;
    at->position.y = y;
    at->position.z = z;
    at->rgba8 = rgba8;
    at->tag = tag;
    ++at;
  }
  /// n lines: the circle c + r (cos t u + sin t v).
  void circle(const glm::dvec3& c, const glm::dvec3& u, const glm::dvec3& v, double r, int n) {
    points(c, u, v, r, unitCircle(n).first(static_cast<std::size_t>(n) + 1));
  }
  /// n / 2 lines: the half circle t in [0, pi].
  void halfCircle(const glm::dvec3& c, const glm::dvec3& u, const glm::dvec3& v, double r, int n) {
    points(c, u, v, r, unitCircle(n).first(static_cast<std::size_t>(n / 2) + 1));
  }
  /// n lines: the arc t in [-h, h] where cos h = cosHalf (in [-1, 1]), its (cos, sin) stepped by
  /// rotation from (cosHalf, -sin h) and the last point set exactly to (cosHalf, sin h).
  void symmetricArc(const glm::dvec3& c, const glm::dvec3& u, const glm::dvec3& v, double r, double cosHalf, int n) {
    const double sinHalf = std::sqrt(std::max(0.0, 1.0 - cosHalf * cosHalf));
    const double step = 2.0 * std::atan2(sinHalf, cosHalf) / n;
    const glm::dvec2 turn(std::cos(step), std::sin(step));
    const glm::dvec3 ur = u * r, vr = v * r;
    glm::dvec2 cs(cosHalf, -sinHalf);
    glm::vec3 last(c + ur * cs.x + vr * cs.y);
    for (int k = 1; k <= n; ++k) {
      cs = k == n ? glm::dvec2(cosHalf, sinHalf)
                  : glm::dvec2(cs.x * turn.x - cs.y * turn.y, cs.x * turn.y + cs.y * turn.x);
      const glm::vec3 next(c + ur * cs.x + vr * cs.y);
      line(last, next);
      last = next;
    }
  }

 private:
  /// Lines joining c + r (cos u + sin v) for consecutive table entries, each point computed once
  /// per coordinate as (c + ur cos) + vr sin (the order of the dvec3 expression) and rounded once.
  void points(const glm::dvec3& c, const glm::dvec3& u, const glm::dvec3& v, double r,
              std::span<const glm::dvec2> table) {
    const glm::dvec3 ur = u * r, vr = v * r;
    const auto at = [&](std::size_t k, int i) {
      return static_cast<float>(c[i] + ur[i] * table[k].x + vr[i] * table[k].y);
    };
    float x = at(0, 0), y = at(0, 1), z = at(0, 2);
    for (std::size_t k = 1; k < table.size(); ++k) {
      vertex(x, y, z);
      x = at(k, 0);
      y = at(k, 1);
      z = at(k, 2);
      vertex(x, y, z);
    }
  }
};

}  // namespace fw::debug
