// The shape codec over an already parsed nlohmann::json value (see shape_codec.hpp), for modules
// that read larger documents with fw::json (the scene loader, case files): problems go to the
// caller's fw::json::Reader, under the caller's JSON pointer, in the one error dialect.
// Include only from code that links fw::json (nlohmann is not a public dependency of fw::collision).
#pragma once

#include "fw/base/json_reader.hpp"
#include "fw/collision/shape_codec.hpp"

#include <functional>
#include <optional>

namespace fw::collision {

/// Called on every SHAPE object of a tree before it is decoded (the scene checks its own keys,
/// e.g. "visible", and warns about typos).
using ShapeNodeHook = std::function<void(const json::Json& node, const json::Path& path)>;

/// Decodes the SHAPE `value` at `path`; records every problem in `reader` and returns nullopt if
/// there was one.
[[nodiscard]] std::optional<Collider> readShape(json::Reader& reader, const json::Json& value, const json::Path& path,
                                                const ShapeOptions& options = {}, const ShapeNodeHook& onNode = {});
/// Decodes the ray `value` at `path`; records problems in `reader`, nullopt if there was one.
[[nodiscard]] std::optional<Ray> readRay(json::Reader& reader, const json::Json& value, const json::Path& path);

/// Parses `text` as JSON, throwing fw::Error "not JSON: ..." (nlohmann's parser is iterative: any depth).
[[nodiscard]] json::Json parseJson(std::string_view text);

}  // namespace fw::collision
