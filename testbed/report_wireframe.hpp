// The report's pictures of a collision case: the two shapes' wireframes (fw::debug's generators,
// the collider debugger's lines) projected orthographically and written as a small inline SVG.
#pragma once

#include <string>

#include "fw/collision/collider.hpp"

namespace testbed::report {

/// An inline <svg> of `a` (blue) and `b` (orange) seen from one fixed oblique direction, fitted to
/// its frame, with a legend; the markup is ours (no user text inside).
[[nodiscard]] std::string wireframeSvg(const fw::collision::Collider& a, const fw::collision::Collider& b);

}  // namespace testbed::report
