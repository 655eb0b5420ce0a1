// bench_broad's ray rows: one scene per size, random and camera rays, ours (closestHit, and
// closestHits batched) against Embree rtcIntersect1 on the same leaf test; every answer compared
// untimed (ours with Embree's, counted; batched with closestHit, bit for bit, failing otherwise).
#pragma once

#include "broad_peers.hpp"
#include "broad_scene.hpp"

#include "fw/collision/broad_phase.hpp"
#include "fw/collision/ray.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace bench {

/// One ray scene (replace-motion frame 0), both BVHs built once, untimed; random and camera rays.
struct RayData {
  BroadScene scene;                              ///< the objects (replace-motion frame 0)
  std::vector<fw::collision::Ray> rays, camera;  ///< random rays through the cube; a camera's, in row order
  fw::collision::BroadPhase ours;                ///< our tree over the scene
  std::unique_ptr<EmbreeBroad> embree;           ///< Embree's
  std::size_t disagree = 0, hits = 0, cameraDisagree = 0, cameraHits = 0;  ///< untimed comparison counts
};

/// The ray scene of `n` objects (`rayCount` random rays and as many camera rays, from `seed`), its
/// untimed comparisons, and its rows rays/<n>/<implementation> (registered with Google Benchmark;
/// the returned data must outlive the run).
[[nodiscard]] std::unique_ptr<RayData> addRayRows(std::size_t n, std::size_t rayCount, std::uint64_t seed, bool quick);

}  // namespace bench
