// Shared by the generators: the line writer, circles from a cached table, and a basis around a
// direction.
#pragma once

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

/// Writes lines into space reserved at the end of a vertex vector.
struct LineWriter {
  LineVertex* at = nullptr;  ///< next vertex to write
  std::uint32_t rgba8 = 0;   ///< colour
  std::uint32_t tag = 0;     ///< tag

  /// Grows `out` by 2 * lines vertices and writes from the first new one.
  [[nodiscard]] static LineWriter reserve(std::vector<LineVertex>& out, std::size_t lines, const LineStyle& style) {
    const std::size_t old = out.size();
    out.resize(old + 2 * lines);
    return {out.data() + old, style.rgba8, style.tag};
  }
  /// One line a-b.
  void line(const glm::dvec3& a, const glm::dvec3& b) { line(glm::vec3(a), glm::vec3(b)); }
  /// One line a-b of stored points.
  void line(const glm::vec3& a, const glm::vec3& b) {
    *at++ = {a, rgba8, tag};
    *at++ = {b, rgba8, tag};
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
  /// Lines joining c + r (cos u + sin v) for consecutive table entries.
  void points(const glm::dvec3& c, const glm::dvec3& u, const glm::dvec3& v, double r,
              std::span<const glm::dvec2> table) {
    const glm::dvec3 ur = u * r, vr = v * r;
    glm::vec3 last(c + ur * table[0].x + vr * table[0].y);
    for (std::size_t k = 1; k < table.size(); ++k) {
      const glm::vec3 next(c + ur * table[k].x + vr * table[k].y);
      line(last, next);
      last = next;
    }
  }
};

}  // namespace fw::debug
