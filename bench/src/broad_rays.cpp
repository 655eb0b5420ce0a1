// bench_broad's ray rows (broad_rays.hpp).
#include "broad_rays.hpp"

#include "bench_common.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <string>

namespace bench {
namespace {

using fw::collision::BroadPhase;

/// Do two ray answers agree (both miss, or the same t up to rounding)?
bool sameHit(const std::optional<fw::collision::RayHit>& a, const std::optional<fw::collision::RayHit>& b) {
  if (!a || !b) return !a && !b;
  return a->id == b->id || std::abs(a->t - b->t) <= 1e-5 * std::max({1.0, a->t, b->t});
}

/// Rays per iteration of the batched rows (closestHits over that many consecutive rays).
constexpr std::size_t kRayBatch = 64;

/// Every ray's answer of ours against Embree's (counted in `disagree`), and closestHits against
/// closestHit bit for bit (a difference fails the program); returns the hit count.
std::size_t compareRays(const RayData& r, const std::vector<fw::collision::Ray>& rays, std::size_t& disagree,
                        const std::string& label) {
  std::vector<std::optional<fw::collision::RayHit>> batch(rays.size());
  r.ours.closestHits(rays, batch);
  std::size_t hits = 0;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const auto a = r.ours.closestHit(rays[i]);
    hits += a ? 1 : 0;
    if (!sameHit(a, r.embree->closestHit(rays[i]))) ++disagree;
    const bool same = a.has_value() == batch[i].has_value() && (!a || (a->id == batch[i]->id && a->t == batch[i]->t));
    if (!same) fail(label + ": closestHits differs from closestHit on ray " + std::to_string(i));
  }
  return hits;
}

}  // namespace

/// The ray scene of `n` objects, every answer of ours compared with Embree's, and its rows: random
/// rays one at a time (ours, embree) and batched (ours_batch), camera rays likewise (*_camera).
std::unique_ptr<RayData> addRayRows(std::size_t n, std::size_t rayCount, std::uint64_t seed, bool quick) {
  auto r = std::make_unique<RayData>();
  progress("rays/" + std::to_string(n) + ": building both BVHs, comparing " + std::to_string(rayCount) +
           " random and camera ray answers");
  r->scene = makeBroadScene(n, Motion::Replace, 1, seed + 1000);
  r->rays = makeRays(r->scene, rayCount, seed);
  r->camera = makeCameraRays(r->scene, std::max(8, static_cast<int>(std::sqrt(static_cast<double>(rayCount)))));
  r->ours = BroadPhase::build(r->scene.objects);
  r->embree = std::make_unique<EmbreeBroad>(r->scene.objects, false);
  (void)r->embree->frame();
  const std::string label = "rays/" + std::to_string(n);
  r->hits = compareRays(*r, r->rays, r->disagree, label);
  r->cameraHits = compareRays(*r, r->camera, r->cameraDisagree, label + " camera");
  progress("  " + std::to_string(r->hits) + " + " + std::to_string(r->cameraHits) + " hits, " +
           std::to_string(r->disagree) + " + " + std::to_string(r->cameraDisagree) + " answers differ");
  RayData& rd = *r;
  const auto add = [&](const std::string& impl, auto fn) {
    benchmark::RegisterBenchmark(("rays/" + std::to_string(n) + "/" + impl).c_str(), fn)
        ->Unit(benchmark::kNanosecond)
        ->MinTime(quick ? 0.001 : 0.5)
        ->MeasureProcessCPUTime();
  };
  const auto counters = [&rd](benchmark::State& st, bool camera, std::size_t perIteration) {
    const std::size_t count = camera ? rd.camera.size() : rd.rays.size();
    st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations() * perIteration));
    st.counters["objects"] = static_cast<double>(rd.scene.objects.size());
    st.counters["hit_fraction"] = static_cast<double>(camera ? rd.cameraHits : rd.hits) / static_cast<double>(count);
    st.counters["disagree"] = static_cast<double>(camera ? rd.cameraDisagree : rd.disagree);
    st.counters["rays_per_iteration"] = static_cast<double>(perIteration);
  };
  for (const bool camera : {false, true}) {
    const std::vector<fw::collision::Ray>& rays = camera ? rd.camera : rd.rays;
    const std::string tail = camera ? "_camera" : "";
    const auto loop = [&rays, counters, camera](benchmark::State& st, auto&& cast) {
      std::size_t i = 0, hits = 0;
      for (auto _ : st) {
        hits += cast(rays[i]) ? 1 : 0;
        if (++i == rays.size()) i = 0;
      }
      benchmark::DoNotOptimize(hits);
      counters(st, camera, 1);
    };
    add("ours" + tail, [&rd, loop](benchmark::State& st) {
      loop(st, [&rd](const fw::collision::Ray& ray) { return rd.ours.closestHit(ray).has_value(); });
    });
    add("embree" + tail, [&rd, loop](benchmark::State& st) {
      loop(st, [&rd](const fw::collision::Ray& ray) { return rd.embree->closestHit(ray).has_value(); });
    });
    add("ours_batch" + tail, [&rd, &rays, counters, camera](benchmark::State& st) {
      std::vector<std::optional<fw::collision::RayHit>> out(kRayBatch);
      const std::size_t chunks = rays.size() / kRayBatch;
      std::size_t c = 0, hits = 0;
      for (auto _ : st) {
        rd.ours.closestHits(std::span(rays).subspan(c * kRayBatch, kRayBatch), out);
        hits += out[0] ? 1 : 0;
        if (++c == chunks) c = 0;
      }
      benchmark::DoNotOptimize(hits);
      counters(st, camera, kRayBatch);
    });
  }
  return r;
}

}  // namespace bench
