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

constexpr double kWidth = 240.0, kHeight = 180.0, kMargin = 10.0;

/// The lines of both shapes (tags 0 and 1), for an eye along `direction` far from `centre`.
std::vector<fw::debug::LineVertex> caseLines(const fw::collision::Collider& a, const fw::collision::Collider& b,
                                             glm::dvec3 eye) {
  std::vector<fw::debug::LineVertex> lines;
  fw::debug::LineStyle style;
  style.eye = eye;
  style.segments = 24;
  style.pixelsPerRadian = 400.0;
  for (const auto* shape : {&a, &b}) {
    style.tag = shape == &a ? 0 : 1;
    fw::debug::appendPlaced(lines, fw::collision::PlacedCollider::place(*shape), style);
  }
  return lines;
}

}  // namespace

std::string wireframeSvg(const fw::collision::Collider& a, const fw::collision::Collider& b) {
  const glm::dvec3 direction = glm::normalize(glm::dvec3(1.0, 0.8, 1.4));
  const glm::dvec3 right = glm::normalize(glm::cross(glm::dvec3(0, 1, 0), direction));
  const glm::dvec3 up = glm::cross(direction, right);
  // A first pass from far away finds the extent; the second draws with the eye at a sane distance.
  std::vector<fw::debug::LineVertex> lines = caseLines(a, b, direction * 1e6);
  glm::dvec3 lo(INFINITY), hi(-INFINITY);
  for (const auto& v : lines) {
    lo = glm::min(lo, glm::dvec3(v.position));
    hi = glm::max(hi, glm::dvec3(v.position));
  }
  const glm::dvec3 centre = lines.empty() ? glm::dvec3(0) : (lo + hi) * 0.5;
  const double radius = lines.empty() ? 1.0 : std::max(glm::length(hi - lo) * 0.5, 1e-6);
  lines = caseLines(a, b, centre + direction * (radius * 8.0));
  double minX = INFINITY, maxX = -INFINITY, minY = INFINITY, maxY = -INFINITY;
  std::vector<glm::dvec2> flat;
  for (const auto& v : lines) {
    const glm::dvec3 p = glm::dvec3(v.position) - centre;
    flat.emplace_back(glm::dot(p, right), -glm::dot(p, up));
    minX = std::min(minX, flat.back().x), maxX = std::max(maxX, flat.back().x);
    minY = std::min(minY, flat.back().y), maxY = std::max(maxY, flat.back().y);
  }
  const double span = std::max({maxX - minX, (maxY - minY) * kWidth / kHeight, 1e-12});
  const double scale = (kWidth - 2 * kMargin) / span;
  const double ox = kWidth / 2 - (minX + maxX) / 2 * scale, oy = kHeight / 2 - (minY + maxY) / 2 * scale;
  std::string paths[2];
  for (std::size_t i = 0; i + 1 < flat.size(); i += 2) {
    std::string& d = paths[lines[i].tag == 0 ? 0 : 1];
    for (std::size_t end = 0; end < 2; ++end) {
      d.append(end == 0 ? "M" : "L").append(number(ox + flat[i + end].x * scale, 5));
      d.append(" ").append(number(oy + flat[i + end].y * scale, 5));
    }
  }
  return "<svg class=\"wire\" viewBox=\"0 0 240 180\" width=\"240\" height=\"180\" role=\"img\" aria-label=\"the "
         "two shapes\"><rect width=\"240\" height=\"180\" fill=\"#0f1115\"/><path d=\"" +
         paths[0] + "\" stroke=\"#5aa7ff\" fill=\"none\" stroke-width=\"1\"/><path d=\"" + paths[1] +
         "\" stroke=\"#ffa94d\" fill=\"none\" stroke-width=\"1\"/><text x=\"6\" y=\"14\" fill=\"#5aa7ff\" "
         "font-size=\"11\">a</text><text x=\"18\" y=\"14\" fill=\"#ffa94d\" font-size=\"11\">b</text><text x=\"6\" "
         "y=\"174\" fill=\"#889\" font-size=\"10\">" +
         number(span, 3) + " m across</text></svg>";
}

}  // namespace testbed::report
