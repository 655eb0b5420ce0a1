// The one JSON codec of fw::collision: SHAPE JSON <-> Collider and ray JSON <-> Ray, as
// docs/formats.md ("Collision case format", "Rays file") defines them:
//   SHAPE = {"type": "point"|"sphere"|"aabb"|"obb"|"capsule"|"bvh"|"hull", "params": [...],
//            "world": [16 numbers, column-major], "children": [SHAPE, ...],
//            "points": [[x,y,z], ...]}                  (points: a hull's, at least 4, built by qhull)
//   RAY   = {"origin": [x,y,z], "dir": [x,y,z], "tmax": t}        (tmax optional: the largest float)
// Decoding validates everything collision::validate checks (finite floats, affine matrices,
// radii >= 0, min <= max, children only on a bvh) and reports the first problem as fw::Error in the
// one error dialect of fw::json, naming the JSON pointer:
//   /b/children/3/params/2: expected a finite number, got a string
// Types are case-insensitive ("oobb" is an obb); unknown keys are ignored. A ray's dir must have a
// squared length that is a normal float (>= FLT_MIN, ~1.2e-38): a zero or underflowing direction is
// bad input. No recursion on the input's depth: trees are walked with an explicit stack, JSON
// pointers are printed only for a problem, so a SHAPE nested 100,000 levels deep decodes in linear
// time and memory (nlohmann's own parser is iterative too).
//
// shape_json.hpp has the same decoders over an already parsed nlohmann::json value, for modules
// that parse larger documents (the scene loader, the case files).
#pragma once

#include "fw/collision/collider.hpp"
#include "fw/collision/ray.hpp"

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>

namespace fw::collision {

/// What a decoder accepts beyond the SHAPE of docs/formats.md (the defaults are exactly the case format).
struct ShapeOptions {
  /// |x| limit on params and world entries; 0: any number that is finite as a float.
  double maxMagnitude = 0.0;
  /// Deepest bvh allowed to have children (the root is depth 0); 0: no limit.
  std::size_t maxDepth = 0;
  /// A bvh must say "children" (the scene format); the case format reads a missing one as empty.
  bool bvhNeedsChildren = false;
  /// Fits an aabb/obb written without params (or as the string "AABB"/"OBB"), or a hull without
  /// points (or "HULL"), to a mesh: returns the collider (params or hull, and a frame as world);
  /// empty: such shapes are errors. Returning nullopt leaves the box at zero params, the hull
  /// without points (the caller has reported why it cannot fit).
  std::function<std::optional<Collider>(ShapeType)> fitBox;
};

/// One SHAPE JSON text; throws fw::Error "POINTER: expected ..., got ..." (or "not JSON: ...").
[[nodiscard]] Collider decodeShape(std::string_view text, const ShapeOptions& options = {});
/// One ray JSON text; throws fw::Error naming the field.
[[nodiscard]] Ray decodeRay(std::string_view text);

/// One line of JSON (no newline) that decodes back to the same floats (9 significant digits);
/// "children" only on a bvh. Iterative: any depth.
[[nodiscard]] std::string encodeShape(const Collider& collider);
/// Appends encodeShape(collider) to `out`.
void appendShape(std::string& out, const Collider& collider);
/// One line of JSON for a ray ({"origin", "dir", "tmax"}), 9 significant digits.
[[nodiscard]] std::string encodeRay(const Ray& ray);

}  // namespace fw::collision
