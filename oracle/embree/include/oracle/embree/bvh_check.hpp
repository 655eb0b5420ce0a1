// The whole BVH comparison: fw::collision::BroadPhase against Embree + the exact CGAL oracle.
//
// Pairs: ours = BroadPhase::build(objects).selfPairs(); truth = Embree's rtcCollide candidates kept
// where oracle::cgal::judge says they collide. Every pair in either set is judged; a disagreement
// with the exact verdict is "in band" when the verdict's band flag is set (docs/collision.md), else a
// mismatch. A pair we report that Embree never proposed but CGAL confirms is counted separately
// (Embree's bounds missed it) and is not our mismatch.
//
// Rays: ours = closestHit, truth = EmbreeScene::firstHit. They agree when both miss, or both hit
// with |t1 - t2| <= 1e-4 max(t1, t2) + delta / |dir| (delta of docs/collision.md). Otherwise the earlier
// answer claims "the segment [0, t_early + tol] touches shape k": CGAL judges that segment against
// shape k; in band when the verdict's band flag is set, else a mismatch (the verdict says who erred).
#pragma once

#include "fw/collision/broad_phase.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/ray.hpp"

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace oracle::embree {

/// What a comparison found.
struct BvhCheckReport {
  std::size_t objects = 0;            ///< objects in the scene
  std::size_t candidates = 0;         ///< Embree candidate pairs (bounds overlap)
  std::size_t truePairs = 0;          ///< candidates (and our extra pairs) that CGAL says collide
  std::size_t ourPairs = 0;           ///< pairs our BVH reported
  std::size_t pairsMissing = 0;       ///< true pairs we did not report, outside the band
  std::size_t pairsExtra = 0;         ///< pairs we reported that do not collide, outside the band
  std::size_t pairsInBand = 0;        ///< disagreements inside the band
  std::size_t embreeMissed = 0;       ///< true pairs Embree never proposed (not ours to blame)
  std::size_t rays = 0;               ///< rays cast
  std::size_t raysHit = 0;            ///< rays our BVH says hit something
  std::size_t rayMismatches = 0;      ///< ray answers differing outside the band
  std::size_t rayMismatchesOurs = 0;  ///< ... of which CGAL says ours is the wrong one
  std::size_t raysInBand = 0;         ///< ray answers differing inside the band
  double buildSeconds = 0.0;          ///< our BVH build time
  double pairSeconds = 0.0;           ///< our selfPairs time
  double raySeconds = 0.0;            ///< our closestHit time, all rays
  std::vector<std::string> examples;  ///< the first few mismatches, described

  /// Mismatches outside the band (pairs and rays).
  [[nodiscard]] std::size_t mismatches() const { return pairsMissing + pairsExtra + rayMismatches; }
};

/// Progress for long runs: a phase name and how far it is (done of total).
using Progress = std::function<void(const char* phase, std::size_t done, std::size_t total)>;

/// Runs the comparison (threads: 0 = hardware concurrency, for the oracle's judging).
[[nodiscard]] BvhCheckReport checkBvh(std::span<const fw::collision::Collider> objects,
                                      std::span<const fw::collision::Ray> rays, const Progress& progress = {},
                                      unsigned threads = 0);

/// The band half-width delta = 1e-5 (M + 1) of docs/collision.md for a ray segment [0, t] and a box.
[[nodiscard]] double rayDelta(const fw::collision::Ray& ray, double t, const fw::collision::Aabb& bounds);

}  // namespace oracle::embree
