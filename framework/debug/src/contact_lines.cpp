// The lines of a contact (see fw/debug/contact_lines.hpp).
#include "fw/debug/contact_lines.hpp"

#include <cmath>

namespace fw::debug {
namespace {

void line(std::vector<LineVertex>& out, const glm::dvec3& p, const glm::dvec3& q, std::uint32_t rgba8) {
  out.push_back({glm::vec3(p), rgba8, kContactTag});
  out.push_back({glm::vec3(q), rgba8, kContactTag});
}

void cross(std::vector<LineVertex>& out, const glm::dvec3& centre, double half, std::uint32_t rgba8) {
  for (int axis = 0; axis < 3; ++axis) {
    glm::dvec3 d(0.0);
    d[axis] = half;
    line(out, centre - d, centre + d, rgba8);
  }
}

}  // namespace

std::pair<glm::dvec3, glm::dvec3> acrossAxes(const glm::dvec3& n) {
  // The world axis least along n, made perpendicular: never near zero for a unit n.
  const glm::dvec3 a = std::abs(n.x) <= std::abs(n.y) && std::abs(n.x) <= std::abs(n.z) ? glm::dvec3(1, 0, 0)
                       : std::abs(n.y) <= std::abs(n.z)                                 ? glm::dvec3(0, 1, 0)
                                                                                        : glm::dvec3(0, 0, 1);
  const glm::dvec3 u = glm::normalize(a - glm::dot(a, n) * n);
  return {u, glm::cross(n, u)};
}

void appendContact(std::vector<LineVertex>& out, const collision::Contact& contact, const Palette& palette,
                   const ContactStyle& style) {
  if (!contact.overlap) return;
  cross(out, contact.pointA, style.crossHalf, palette.witnessA);
  cross(out, contact.pointB, style.crossHalf, palette.witnessB);
  const glm::dvec3 tip = contact.pointB + contact.depth * contact.normal;
  line(out, contact.pointB, tip, palette.normal);
  if (!(contact.depth > 0.0)) return;
  const double head = style.headFraction * contact.depth;
  const auto [u, v] = acrossAxes(contact.normal);
  for (const glm::dvec3& side : {u, -u, v, -v})
    line(out, tip, tip - head * contact.normal + head * side, palette.normal);
}

}  // namespace fw::debug
