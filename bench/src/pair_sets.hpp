// The narrow-phase pair sets, made from one random source (fw::cases::Draw) and stored in shuffled
// order, so that streaming a set front to back shows the branch predictor no pattern.
//
// Pair types: obb-obb (two boxes) and sphere-obb. Sets (the box frames are rotations, except in
// `sheared`, which only our implementations can take: FCL and Bullet boxes are orthonormal):
//  - random:       the second shape's centre at t (rA + rB) from the first's, t in [0, 1.2]
//                  (r = the bounding-sphere radius), a random direction;
//  - separated:    t in [0.75, 1.3]: mostly separated;
//  - overlapping:  t in [0, 0.3]: mostly overlapping;
//  - near_parallel: obb-obb: the second box turned by 1e-6 .. 1e-2 rad from the first and face to
//                  face along one of its axes with a relative gap of 0, +-1e-5 or +-1e-3;
//                  sphere-obb: the sphere tangent to a face (same gaps), anywhere over the face;
//  - sheared:      as random, with box frames R1 * S * R2 (S a non-uniform scale in [0.5, 1.5]).
#pragma once

#include "fw/collision/collider.hpp"

#include <cstdint>
#include <string_view>
#include <vector>

namespace bench {

/// Which shapes a pair holds.
enum class PairType : std::uint8_t { ObbObb, SphereObb };
/// Which placement family a set comes from (see above).
enum class PairSet : std::uint8_t { Random, Separated, Overlapping, NearParallel, Sheared };
inline constexpr int kPairTypeCount = 2;
inline constexpr int kPairSetCount = 5;

/// "obb-obb" / "sphere-obb".
[[nodiscard]] std::string_view pairTypeName(PairType type);
/// "random", "separated", "overlapping", "near_parallel", "sheared".
[[nodiscard]] std::string_view pairSetName(PairSet set);
/// False for sets FCL and Bullet cannot represent (sheared boxes).
[[nodiscard]] bool peersCanTake(PairSet set);

/// Two colliders, a first (the sphere of a sphere-obb pair), as stored in the streamed buffer.
struct ColliderPair {
  fw::collision::Collider a;  ///< first shape
  fw::collision::Collider b;  ///< second shape
};

/// `count` pairs of the set, shuffled, from `seed` (the same on every run).
[[nodiscard]] std::vector<ColliderPair> makePairSet(PairType type, PairSet set, std::size_t count, std::uint64_t seed);

}  // namespace bench
