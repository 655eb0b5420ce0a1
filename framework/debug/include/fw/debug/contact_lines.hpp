// The lines of a contact (fw::collision::contact): where two colliders touch and how deep, drawn
// over their wireframes (docs/debugger.md, "Contacts").
#pragma once

#include "fw/collision/contact.hpp"
#include "fw/debug/line_vertex.hpp"
#include "fw/debug/palette.hpp"

#include <vector>

namespace fw::debug {

/// The tag of contact lines (no collider has it).
inline constexpr std::uint32_t kContactTag = 0xFFFFFFFEu;

/// How contacts are drawn.
struct ContactStyle {
  double crossHalf = 0.05;     ///< half arm of the cross at each witness point, in world units
  double headFraction = 0.25;  ///< the arrowhead's length over the arrow's (its barbs lean 45 degrees)
};

/// Appends the lines of a colliding contact, tagged kContactTag (a separated one: nothing):
/// a three-axis cross at pointA (palette.witnessA) and at pointB (palette.witnessB), and the normal
/// as an arrow (palette.normal) from pointB to pointB + depth * normal (which is pointA), whose
/// length is the depth: its shaft, then four barbs from the tip back by headFraction of the length
/// and out as far, along two axes across the normal (no head when the depth is 0).
void appendContact(std::vector<LineVertex>& out, const collision::Contact& contact, const Palette& palette,
                   const ContactStyle& style = {});

/// Two unit vectors across unit `n` and across each other (u x v = n).
[[nodiscard]] std::pair<glm::dvec3, glm::dvec3> acrossAxes(const glm::dvec3& n);

}  // namespace fw::debug
