// The narrow-phase pair sets, made from one random source (fw::cases::RandomSource) and stored in shuffled
// order, so that streaming a set front to back shows the branch predictor no pattern.
//
// Pair types: obb-obb, sphere-obb, aabb-obb and capsule-obb, the obb always the second shape; and
// hull-hull, two hulls of 12-32 random points (each set draws its pairs' shapes from a pool of
// 512 hulls, each pair placing its two by frames of its own).
// Every set means the same for every pair type (r = a shape's bounding-sphere radius: the box's
// corner distance, the sphere's radius, the capsule's half length + radius):
//  - random:       the second shape's centre at t (rA + rB) from the first's, t in [0, 1.2], a
//                  random direction;
//  - separated:    t in [0.75, 1.3]: mostly separated;
//  - overlapping:  t in [0, 0.3]: mostly overlapping;
//  - near_parallel: face-touching with a relative gap of 0, +-1e-5 or +-1e-3: obb-obb and aabb-obb:
//                  the obb turned by 1e-6 .. 1e-2 rad from the first box's axes and face to face
//                  along one of them, centre distance (hA + hB) (1 + gap) on that axis;
//                  sphere-obb: the sphere at r (1 + gap) from a face, anywhere over the face;
//                  capsule-obb: the capsule's segment over a face, tilted 1e-6 .. 1e-2 rad away
//                  from it, its lower end at r (1 + gap) from the face; hull-hull: a face of b
//                  turned to face a face of a (then by 1e-6 .. 1e-2 rad), their centroids
//                  over each other, b's lowest point at (1 + gap) of a's support along the face;
//  - sheared:      the random set's pairs, draw for draw and index for index (the same centres,
//                  sizes, rotations, radii), with only every box frame R replaced by R * H, H a
//                  shear (unit diagonal, three off-diagonal terms in [-0.5, 0.5]: volume kept).
//                  Only our implementations take it (FCL's and Bullet's boxes are orthonormal);
//                  sheared / random compares like with like. (A sheared box reaches further than
//                  its unsheared self, so a few more pairs collide than in random.)
// An aabb collider is the world bounds of Wm * box; its Wm is a rotation (R * H when sheared), so
// its world box is wider than the local one; rA is the unsheared world box's corner distance.
#pragma once

#include "fw/collision/collider.hpp"

#include <cstdint>
#include <string_view>
#include <vector>

namespace bench {

/// Which shapes a pair holds (the second is an obb, except in hull-hull).
enum class PairType : std::uint8_t { ObbObb, SphereObb, AabbObb, CapsuleObb, HullHull };
/// Which placement family a set comes from (see above).
enum class PairSet : std::uint8_t { Random, Separated, Overlapping, NearParallel, Sheared };
inline constexpr int kPairTypeCount = 5;
inline constexpr int kPairSetCount = 5;

/// "obb-obb", "sphere-obb", "aabb-obb", "capsule-obb", "hull-hull".
[[nodiscard]] std::string_view pairTypeName(PairType type);
/// "random", "separated", "overlapping", "near_parallel", "sheared".
[[nodiscard]] std::string_view pairSetName(PairSet set);
/// False for sets FCL and Bullet cannot represent (sheared boxes).
[[nodiscard]] bool peersCanTake(PairSet set);

/// Two colliders, a first (sphere, aabb, capsule, obb or hull) and an obb (or a hull), as stored
/// in the streamed buffer.
struct ColliderPair {
  fw::collision::Collider a;  ///< first shape
  fw::collision::Collider b;  ///< second shape (an obb; a hull in hull-hull)
};

/// `count` pairs of the set, shuffled, from `seed` (the same on every run).
[[nodiscard]] std::vector<ColliderPair> makePairSet(PairType type, PairSet set, std::size_t count, std::uint64_t seed);

}  // namespace bench
