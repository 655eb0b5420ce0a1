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
#include <cstring>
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
/// appendCylinder over a sink (cylinder_lines.cpp).
void appendCylinder(LineSink& out, const collision::WorldCylinder& cylinder, const LineStyle& style);
/// appendPoint over a sink.
void appendPoint(LineSink& out, const collision::WorldPoint& point, const LineStyle& style);
/// appendForm over a sink.
void appendForm(LineSink& out, const collision::PlacedCollider::Form& form, const LineStyle& style);
/// A non-bvh collider's shape placed by `world` (the world forms PlacedCollider::placeForm makes,
/// a box without the pair tests' preparation), straight to its generator.
void appendShape(LineSink& out, const collision::Collider& shape, const glm::dmat4& world, const LineStyle& style);

/// Two doubles, two floats in one register (the GCC / Clang vector extension: SSE2 on x86-64, NEON
/// on ARM). Arithmetic is lane by lane IEEE, so a pair's results equal the scalar ones bit for bit.
using Double2 = double __attribute__((vector_size(16)));
/// Two floats (a vertex's x and y).
using Float2 = float __attribute__((vector_size(8)));

/// A point as the writer stores it: x and y rounded as a pair, z alone.
struct StoredPoint {
  Float2 xy;  ///< x, y
  float z;    ///< z
};

/// The points c + ur cos + vr sin of a circle's plane, each coordinate (c + ur cos) + vr sin in
/// double (the order of the dvec3 expression) and rounded once.
class CircleMap {
 public:
  /// The map of the circle c + r (cos t u + sin t v).
  CircleMap(const glm::dvec3& c, const glm::dvec3& u, const glm::dvec3& v, double r)
      : cxy_{c.x, c.y}, uxy_{u.x * r, u.y * r}, vxy_{v.x * r, v.y * r}, cz_(c.z), uz_(u.z * r), vz_(v.z * r) {}
  /// The point at (cos t, sin t) = (cs, sn).
  [[nodiscard]] StoredPoint at(double cs, double sn) const {
    const Double2 xy = cxy_ + uxy_ * cs + vxy_ * sn;
    return {__builtin_convertvector(xy, Float2), static_cast<float>(cz_ + uz_ * cs + vz_ * sn)};
  }

 private:
  Double2 cxy_, uxy_, vxy_;
  double cz_, uz_, vz_;
};

/// Writes lines into space taken from a sink.
struct LineWriter {
  LineVertex* at = nullptr;     ///< next vertex to write
  std::uint64_t colourTag = 0;  ///< rgba8 in the low word, tag in the high one (LineVertex's order)

  /// Takes 2 * lines vertices from `out` and writes from the first.
  [[nodiscard]] static LineWriter reserve(LineSink& out, std::size_t lines, const LineStyle& style) {
    static_assert(offsetof(LineVertex, tag) == offsetof(LineVertex, rgba8) + 4, "colour and tag as one word");
    return {out.take(2 * lines), (static_cast<std::uint64_t>(style.tag) << 32) | style.rgba8};
  }
  /// One line a-b.
  void line(const glm::dvec3& a, const glm::dvec3& b) {
    vertex(stored(a));
    vertex(stored(b));
  }
  /// One vertex, field by field (a vertex built whole goes through the stack).
  void vertex(const StoredPoint& p) {
    std::memcpy(&at->position.x, &p.xy, sizeof p.xy);
    at->position.z = p.z;
    std::memcpy(&at->rgba8, &colourTag, sizeof colourTag);  // one 8-byte store
    ++at;
  }
  /// n lines: the circle c + r (cos t u + sin t v).
  void circle(const glm::dvec3& c, const glm::dvec3& u, const glm::dvec3& v, double r, int n) {
    points(CircleMap(c, u, v, r), unitCircle(n).first(static_cast<std::size_t>(n) + 1));
  }
  /// n / 2 lines: the half circle t in [0, pi].
  void halfCircle(const glm::dvec3& c, const glm::dvec3& u, const glm::dvec3& v, double r, int n) {
    points(CircleMap(c, u, v, r), unitCircle(n).first(static_cast<std::size_t>(n / 2) + 1));
  }
  /// n lines: the arc t in [-h, h] where cos h = cosHalf (in [-1, 1]), its (cos, sin) stepped by
  /// rotation from (cosHalf, -sin h) and the last point set exactly to (cosHalf, sin h).
  void symmetricArc(const glm::dvec3& c, const glm::dvec3& u, const glm::dvec3& v, double r, double cosHalf, int n) {
    const double sinHalf = std::sqrt(std::max(0.0, 1.0 - cosHalf * cosHalf));
    const glm::dvec2 turn = arcStep(cosHalf, sinHalf, n);
    const CircleMap map(c, u, v, r);
    glm::dvec2 cs(cosHalf, -sinHalf);
    StoredPoint last = map.at(cs.x, cs.y);
    for (int k = 1; k <= n; ++k) {
      cs = k == n ? glm::dvec2(cosHalf, sinHalf)
                  : glm::dvec2(cs.x * turn.x - cs.y * turn.y, cs.x * turn.y + cs.y * turn.x);
      vertex(last);
      last = map.at(cs.x, cs.y);
      vertex(last);
    }
  }
  /// (cos, sin) of 2 h / n for cos h = cosHalf, sin h = sinHalf >= 0: for n a power of two by
  /// halving h (the half-angle formula on the side of pi / 2 where it does not cancel), else by
  /// atan2, cos and sin.
  [[nodiscard]] static glm::dvec2 arcStep(double cosHalf, double sinHalf, int n) {
    if (n < 2 || (n & (n - 1)) != 0) {
      const double step = 2.0 * std::atan2(sinHalf, cosHalf) / n;
      return {std::cos(step), std::sin(step)};
    }
    glm::dvec2 cs(cosHalf, sinHalf);  // the angle h, halved until it is 2 h / n
    for (int k = n; k > 2; k >>= 1) {
      if (cs.x >= 0.0) {
        const double half = std::sqrt(0.5 * (1.0 + cs.x));
        cs = {half, cs.y / (2.0 * half)};
      } else {
        const double half = std::sqrt(0.5 * (1.0 - cs.x));
        cs = {cs.y / (2.0 * half), half};
      }
    }
    return cs;
  }
  /// A double point rounded to float, as glm::vec3(p) rounds it.
  [[nodiscard]] static StoredPoint stored(const glm::dvec3& p) {
    return {__builtin_convertvector((Double2{p.x, p.y}), Float2), static_cast<float>(p.z)};
  }

 private:
  /// Lines joining the map's points at consecutive table entries, each point computed once.
  void points(const CircleMap& map, std::span<const glm::dvec2> table) {
    StoredPoint last = map.at(table[0].x, table[0].y);
    for (std::size_t k = 1; k < table.size(); ++k) {
      vertex(last);
      last = map.at(table[k].x, table[k].y);
      vertex(last);
    }
  }
};

}  // namespace fw::debug
