// A cylinder's wireframe (wireframes.hpp, appendCylinder): its two rim ellipses and the side lines
// where view rays from the eye graze its lateral surface.
//
// In the cylinder's frame q = p1 + s a + x u + y v (a = p2 - p1; u, v the disk's half axes) the
// lateral surface is x^2 + y^2 = 1 and its normal at (cos t, sin t) is F^-T (0, cos t, sin t) with
// F = [a u v]. A view ray from the eye e grazes there when that normal is orthogonal to q - e, that
// is cos t E_y + sin t E_z = 1 for E = F^-1 (e - p1): the angles atan2(E_z, E_y) +- acos(1 / |E_yz|),
// when the eye is outside the infinite cylinder (|E_yz| > 1). A flat cylinder (F singular) draws its
// rims only.
#include "circle.hpp"

#include <cmath>

namespace fw::debug {

void appendCylinder(LineSink& out, const collision::WorldCylinder& c, const LineStyle& style) {
  const int n = circleSegments(style.segments);
  {
    LineWriter w = LineWriter::reserve(out, static_cast<std::size_t>(2 * n), style);
    w.circle(c.p1, c.u, c.v, 1.0, n);
    w.circle(c.p2, c.u, c.v, 1.0, n);
  }
  const glm::dmat3 f(c.p2 - c.p1, c.u, c.v);
  const double size = glm::length(c.p2 - c.p1) * glm::length(c.u) * glm::length(c.v);
  if (!(std::abs(glm::determinant(f)) > 1e-12 * size)) return;
  const glm::dvec3 e = glm::inverse(f) * (style.eye - c.p1);
  const double reach = std::hypot(e.y, e.z);
  if (!(reach > 1.0)) return;  // the eye is inside the lateral surface: no side lines
  const double toward = std::atan2(e.z, e.y), half = std::acos(1.0 / reach);
  LineWriter w = LineWriter::reserve(out, 2, style);
  for (const double t : {toward + half, toward - half}) {
    const glm::dvec3 o = c.u * std::cos(t) + c.v * std::sin(t);
    w.line(c.p1 + o, c.p2 + o);
  }
}

void appendCylinder(std::vector<LineVertex>& out, const collision::WorldCylinder& cylinder, const LineStyle& style) {
  appendThrough(out, [&](LineSink& sink) { appendCylinder(sink, cylinder, style); });
}

}  // namespace fw::debug
