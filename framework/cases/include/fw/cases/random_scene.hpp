// Random scenes of mixed shapes and rays, as `testbed bvh-check` and tests/bvh use them (drawn
// through fw::cases::RandomSource at 53-bit resolution: the one random source).
//
// Objects: spheres, aabbs, obbs (rotated; a third sheared by R1 * S * R2; some flat), capsules,
// points and small bvh colliders (0-4 children with their own matrices), sizes log-normal around
// 0.5 with 0.2% huge (x10) and 2% tiny (x1e-3), spread uniformly in a cube sized so that an object
// overlaps about two others; 3% come as face-touching twins of axis-aligned boxes.
// Rays: from random points (a fifth from object centres, so they start inside), some aimed at an
// object, some exactly at a corner of an object's bounds (grazing), direction lengths 0.1 .. 10,
// tmax across the scene.
#pragma once

#include "fw/collision/collider.hpp"
#include "fw/collision/ray.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace fw::cases {

/// `count` random objects from `seed` (the same on every run and machine with this library).
[[nodiscard]] std::vector<fw::collision::Collider> randomScene(std::size_t count, std::uint64_t seed);
/// `count` random rays through the scene of `objects` from `seed`.
[[nodiscard]] std::vector<fw::collision::Ray> randomRays(std::size_t count, std::uint64_t seed,
                                                         std::span<const fw::collision::Collider> objects);

}  // namespace fw::cases
