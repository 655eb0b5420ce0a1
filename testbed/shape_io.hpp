// Shapes and rays files for `testbed pairs` and `testbed raycast` (DESIGN.md): one SHAPE per line
// (numbered from 0 in file order; blank lines are skipped and not numbered), one
// {"origin": [x,y,z], "dir": [x,y,z], "tmax": t} per line (tmax optional: the largest float).
// A SHAPE is parsed by fw::cases::parseCase (fw/cases/cases.hpp), the one SHAPE parser.
#pragma once

#include "fw/collision/collider.hpp"
#include "fw/collision/ray.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace testbed::shape_io {

/// One SHAPE JSON object, validated (NaN/Inf after float conversion, min > max, ...); throws
/// std::runtime_error naming the problem.
[[nodiscard]] fw::collision::Collider parseShape(std::string_view line);
/// One ray JSON object, validated; throws std::runtime_error naming the problem.
[[nodiscard]] fw::collision::Ray parseRay(std::string_view line);

/// Reads a whole file of shapes / rays; throws testbed::UsageError "FILE:LINE: problem".
[[nodiscard]] std::vector<fw::collision::Collider> readShapes(const std::string& path);
[[nodiscard]] std::vector<fw::collision::Ray> readRays(const std::string& path);

}  // namespace testbed::shape_io
