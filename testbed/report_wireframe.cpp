// The report's wireframe pictures of collision cases (report_wireframe.hpp).
#include "report_wireframe.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fw/collision/placed.hpp"
#include "fw/debug/wireframes.hpp"
#include "report_model.hpp"

namespace testbed::report {
namespace {

constexpr double kWidth = 240.0, kHeight = 180.0, kMargin = 20.0;
/// A shape drawn smaller than this (pixels) also gets a ring around it, so that it can be found.
constexpr double kTinyPixels = 6.0;
constexpr const char* kColours[2] = {"#5aa7ff", "#ffa94d"};

/// The placed shapes and their world bounds.
struct Shapes {
  fw::collision::PlacedCollider placed[2];
  fw::collision::Aabb bounds[2];
};

Shapes placeBoth(const fw::collision::Collider& a, const fw::collision::Collider& b) {
  Shapes s{{fw::collision::PlacedCollider::place(a), fw::collision::PlacedCollider::place(b)}, {}};
  (void)fw::collision::PlacedCollider::place(a, glm::dmat4(1.0), s.bounds[0]);
  (void)fw::collision::PlacedCollider::place(b, glm::dmat4(1.0), s.bounds[1]);
  return s;
}

}  // namespace

std::string wireframeSvg(const fw::collision::Collider& a, const fw::collision::Collider& b) {
  const glm::dvec3 direction = glm::normalize(glm::dvec3(1.0, 0.8, 1.4));
  const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), direction));
  const glm::dvec3 up = glm::cross(direction, right);
  const Shapes shapes = placeBoth(a, b);
  // The eye is placed from both world boxes (a point's cross scales with the eye's distance).
  const glm::dvec3 lo = glm::min(glm::dvec3(shapes.bounds[0].min), glm::dvec3(shapes.bounds[1].min));
  const glm::dvec3 hi = glm::max(glm::dvec3(shapes.bounds[0].max), glm::dvec3(shapes.bounds[1].max));
  const glm::dvec3 centre = (lo + hi) * 0.5;
  const double radius = std::max(glm::length(hi - lo) * 0.5, 1e-6);
  fw::debug::LineStyle style;
  style.eye = centre + direction * (radius * 8.0);
  style.segments = 24;
  style.pixelsPerRadian = 400.0;
  const auto project = [&](glm::dvec3 p) { return glm::dvec2(glm::dot(p - centre, right), -glm::dot(p - centre, up)); };
  std::vector<glm::dvec2> flat[2];
  for (int k = 0; k < 2; ++k) {
    std::vector<fw::debug::LineVertex> lines;
    fw::debug::appendPlaced(lines, shapes.placed[k], style);
    for (const auto& v : lines) flat[k].push_back(project(glm::dvec3(v.position)));
  }
  // The projected box of the bounds' corners and of every line fits the frame.
  double minX = INFINITY, maxX = -INFINITY, minY = INFINITY, maxY = -INFINITY;
  const auto include = [&](glm::dvec2 p) {
    minX = std::min(minX, p.x), maxX = std::max(maxX, p.x), minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
  };
  for (int corner = 0; corner < 8; ++corner)
    include(project({corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z}));
  for (const auto& side : flat)
    for (const glm::dvec2 p : side) include(p);
  const double span = std::max({maxX - minX, (maxY - minY) * kWidth / kHeight, 1e-12});
  const double scale = (kWidth - 2 * kMargin) / span;
  const double ox = kWidth / 2 - (minX + maxX) / 2 * scale, oy = kHeight / 2 - (minY + maxY) / 2 * scale;
  std::string svg =
      "<svg class=\"wire\" viewBox=\"0 0 240 180\" width=\"240\" height=\"180\" role=\"img\" "
      "aria-label=\"the two shapes\"><rect width=\"240\" height=\"180\" fill=\"#0f1115\"/>";
  for (int k = 0; k < 2; ++k) {
    std::string d;
    glm::dvec2 low(INFINITY), high(-INFINITY);
    for (std::size_t i = 0; i < flat[k].size(); ++i) {
      const glm::dvec2 p(ox + flat[k][i].x * scale, oy + flat[k][i].y * scale);
      low = glm::min(low, p), high = glm::max(high, p);
      d.append(i % 2 == 0 ? "M" : "L").append(number(p.x, 5)).append(" ").append(number(p.y, 5));
    }
    svg.append("<path d=\"").append(d).append("\" stroke=\"").append(kColours[k]).append("\" fill=\"none\"/>");
    if (!flat[k].empty() && std::max(high.x - low.x, high.y - low.y) < kTinyPixels) {
      const glm::dvec2 mid = (low + high) * 0.5;
      svg.append("<circle cx=\"").append(number(mid.x, 5)).append("\" cy=\"").append(number(mid.y, 5));
      svg.append("\" r=\"6\" stroke=\"").append(kColours[k]).append("\" fill=\"none\" stroke-dasharray=\"2 2\"/>");
    }
  }
  return svg +
         "<text x=\"6\" y=\"14\" fill=\"#5aa7ff\" font-size=\"11\">a</text><text x=\"18\" y=\"14\" "
         "fill=\"#ffa94d\" font-size=\"11\">b</text><text x=\"6\" y=\"174\" fill=\"#889\" "
         "font-size=\"10\">" +
         number(span, 3) + " m across; dashed ring: a tiny shape</text></svg>";
}

}  // namespace testbed::report
