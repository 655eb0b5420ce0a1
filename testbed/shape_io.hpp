// Shapes and rays files for `testbed pairs` and `testbed raycast` (docs/formats.md): one SHAPE per line
// (numbered from 0 in file order; blank lines are skipped and not numbered), one
// {"origin": [x,y,z], "dir": [x,y,z], "tmax": t} per line (tmax optional: the largest float).
// Only the file reading is here: each line is decoded by the one shape codec
// (fw/collision/shape_codec.hpp), whose message names the JSON pointer; this adds FILE:LINE.
#pragma once

#include "fw/collision/collider.hpp"
#include "fw/collision/ray.hpp"

#include <string>
#include <vector>

namespace testbed::shape_io {

/// Reads a whole file of shapes; throws testbed::UsageError "FILE:LINE: /pointer: problem".
[[nodiscard]] std::vector<fw::collision::Collider> readShapes(const std::string& path);
/// Reads a whole file of rays; throws testbed::UsageError "FILE:LINE: /pointer: problem".
[[nodiscard]] std::vector<fw::collision::Ray> readRays(const std::string& path);

}  // namespace testbed::shape_io
