// BroadPhase against Embree + oracle::cgal, pairs and rays (see bvh_check.hpp).
#include "oracle/embree/bvh_check.hpp"

#include "oracle/cgal/oracle.hpp"
#include "oracle/embree/embree_scene.hpp"
#include "oracle/embree/reference_ray.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <thread>

namespace oracle::embree {

using fw::collision::Aabb;
using fw::collision::Collider;
using fw::collision::LeafPair;
using fw::collision::Ray;
using fw::collision::RayHit;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::size_t kMaxExamples = 10;

double seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

/// Runs fn(i) for i in [0, n) on `threads` threads; the calling thread reports progress.
template <class Fn>
void parallelFor(std::size_t n, unsigned threads, const char* phase, const Progress& progress, Fn&& fn) {
  std::atomic<std::size_t> next{0}, done{0};
  auto work = [&] {
    constexpr std::size_t kChunk = 64;
    for (;;) {
      const std::size_t begin = next.fetch_add(kChunk);
      if (begin >= n) return;
      const std::size_t end = std::min(n, begin + kChunk);
      for (std::size_t i = begin; i < end; ++i) fn(i);
      done.fetch_add(end - begin);
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  if (progress) {
    // The caller's thread reports every few seconds while the pool works.
    std::thread reporter([&] {
      auto last = Clock::now();
      while (done.load() < n) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (seconds(last) >= 3.0) {
          progress(phase, done.load(), n);
          last = Clock::now();
        }
      }
    });
    work();
    for (auto& t : pool) t.join();
    reporter.join();
    progress(phase, n, n);
  } else {
    work();
    for (auto& t : pool) t.join();
  }
}

double maxAbs(const Aabb& b) {
  if (b.isEmpty()) return 0.0;
  const glm::dvec3 m = glm::max(glm::abs(glm::dvec3(b.min)), glm::abs(glm::dvec3(b.max)));
  return std::max({m.x, m.y, m.z});
}

/// A pair from either list, with its exact verdict.
struct PairEntry {
  LeafPair pair;
  bool inOurs = false;
  bool inCandidates = false;
  cgal::Verdict verdict;
};

/// The union of two sorted pair lists, each pair once, marked with the lists it is in.
std::vector<PairEntry> mergePairs(const std::vector<LeafPair>& ours, const std::vector<LeafPair>& candidates) {
  std::vector<PairEntry> all;
  all.reserve(candidates.size() + ours.size());
  std::size_t i = 0, j = 0;
  while (i < ours.size() || j < candidates.size()) {
    if (j == candidates.size() || (i < ours.size() && ours[i] < candidates[j])) {
      all.push_back({ours[i++], true, false, {}});
    } else if (i == ours.size() || candidates[j] < ours[i]) {
      all.push_back({candidates[j++], false, true, {}});
    } else {
      all.push_back({ours[i], true, true, {}});
      ++i;
      ++j;
    }
  }
  return all;
}

/// Counts the judged pairs into `report`: true pairs, Embree's misses, ours wrong in or out of band.
void tallyPairs(const std::vector<PairEntry>& all, BvhCheckReport& report) {
  for (const PairEntry& e : all) {
    const bool exact = e.verdict.collides;
    if (exact) {
      ++report.truePairs;
      if (!e.inCandidates) ++report.embreeMissed;
    }
    if (e.inOurs == exact) continue;
    if (e.verdict.inBand) {
      ++report.pairsInBand;
      continue;
    }
    (exact ? report.pairsMissing : report.pairsExtra)++;
    if (report.examples.size() < kMaxExamples) {
      std::ostringstream s;
      s << "pair (" << e.pair.a << ", " << e.pair.b << "): ours " << (e.inOurs ? "collides" : "separate") << ", exact "
        << (exact ? "collides" : "separate") << " (not in band, delta " << e.verdict.delta << ")";
      report.examples.push_back(s.str());
    }
  }
}

/// A ray whose two answers disagree beyond the tolerance: the segment up to just past the early
/// hit, against the shape of that hit, to be judged exactly.
struct RayCase {
  std::size_t ray;
  std::uint32_t shape;
  double tSegment;
  bool earlyIsOurs;
  cgal::Verdict verdict;
};

/// The rays whose hits (ours, Embree's) disagree beyond the tolerance; counts our hits into `report`.
std::vector<RayCase> disputedRays(std::span<const Ray> rays, const std::vector<std::optional<RayHit>>& ourHits,
                                  const std::vector<std::optional<RayHit>>& truthHits,
                                  const fw::collision::BroadPhase& tree, BvhCheckReport& report) {
  std::vector<RayCase> disputed;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    const auto& a = ourHits[i];
    const auto& b = truthHits[i];
    if (a) ++report.raysHit;
    if (!a && !b) continue;
    const double dirLength = glm::length(glm::dvec3(rays[i].dir));
    if (a && b) {
      const Aabb both = tree.leafBounds(a->id).unite(tree.leafBounds(b->id));
      const double tol = 1e-4 * std::max(a->t, b->t) + rayDelta(rays[i], std::max(a->t, b->t), both) / dirLength;
      if (std::abs(a->t - b->t) <= tol) continue;
    }
    const double ta = a ? a->t : std::numeric_limits<double>::infinity();
    const double tb = b ? b->t : std::numeric_limits<double>::infinity();
    const bool earlyIsOurs = ta <= tb;
    const RayHit& early = earlyIsOurs ? *a : *b;
    const double late = std::min(earlyIsOurs ? tb : ta, static_cast<double>(rays[i].tmax));
    const double tol = 1e-4 * early.t + rayDelta(rays[i], early.t, tree.leafBounds(early.id)) / dirLength;
    disputed.push_back({i, early.id, std::min(early.t + tol, late), earlyIsOurs, {}});
  }
  return disputed;
}

/// Counts the judged disputed rays into `report`: in band, or a mismatch (and whose).
void tallyRays(const std::vector<RayCase>& disputed, const std::vector<std::optional<RayHit>>& ourHits,
               const std::vector<std::optional<RayHit>>& truthHits, BvhCheckReport& report) {
  for (const RayCase& c : disputed) {
    if (c.verdict.inBand) {
      ++report.raysInBand;
      continue;
    }
    ++report.rayMismatches;
    // The early answer claimed a touch of shape c.shape before c.tSegment; the verdict settles it.
    const bool oursWrong = c.earlyIsOurs != c.verdict.collides;
    if (oursWrong) ++report.rayMismatchesOurs;
    if (report.examples.size() < kMaxExamples) {
      const auto& a = ourHits[c.ray];
      const auto& b = truthHits[c.ray];
      std::ostringstream s;
      s.precision(9);
      s << "ray " << c.ray << ": ours "
        << (a ? "shape " + std::to_string(a->id) + " t " + std::to_string(a->t) : "miss") << ", embree "
        << (b ? "shape " + std::to_string(b->id) + " t " + std::to_string(b->t) : "miss") << "; CGAL says "
        << (oursWrong ? "ours" : "the reference") << " is wrong (segment [0, " << c.tSegment << "] vs shape " << c.shape
        << " " << (c.verdict.collides ? "touches" : "misses") << ")";
      report.examples.push_back(s.str());
    }
  }
}

}  // namespace

double rayDelta(const Ray& ray, double t, const Aabb& bounds) {
  const glm::dvec3 o(ray.origin), e = glm::dvec3(ray.origin) + t * glm::dvec3(ray.dir);
  const glm::dvec3 m = glm::max(glm::abs(o), glm::abs(e));
  return 1e-5 * (std::max({m.x, m.y, m.z, maxAbs(bounds)}) + 1.0);
}

BvhCheckReport checkBvh(std::span<const Collider> objects, std::span<const Ray> rays, const Progress& progress,
                        unsigned threads) {
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  BvhCheckReport report;
  report.objects = objects.size();
  report.rays = rays.size();

  // ---- ours
  auto start = Clock::now();
  const fw::collision::BroadPhase tree = fw::collision::BroadPhase::build(objects);
  report.buildSeconds = seconds(start);
  start = Clock::now();
  const std::vector<LeafPair> ours = tree.selfPairs();
  report.pairSeconds = seconds(start);
  report.ourPairs = ours.size();
  std::vector<std::optional<RayHit>> ourHits(rays.size());
  start = Clock::now();
  for (std::size_t i = 0; i < rays.size(); ++i) ourHits[i] = tree.closestHit(rays[i]);
  report.raySeconds = seconds(start);

  // ---- Embree candidates, judged exactly
  const EmbreeScene embree(objects);
  const std::vector<LeafPair> candidates = embree.candidatePairs();
  report.candidates = candidates.size();
  std::vector<PairEntry> all = mergePairs(ours, candidates);
  parallelFor(all.size(), threads, "judging pairs (CGAL)", progress,
              [&](std::size_t k) { all[k].verdict = cgal::judge(objects[all[k].pair.a], objects[all[k].pair.b]); });
  tallyPairs(all, report);

  // ---- rays
  std::vector<std::optional<RayHit>> truthHits(rays.size());
  parallelFor(rays.size(), threads, "casting reference rays (Embree)", progress,
              [&](std::size_t i) { truthHits[i] = embree.firstHit(rays[i]); });
  std::vector<RayCase> disputed = disputedRays(rays, ourHits, truthHits, tree, report);
  parallelFor(disputed.size(), threads, "judging disputed rays (CGAL)", progress, [&](std::size_t k) {
    RayCase& c = disputed[k];
    c.verdict = cgal::judge(segmentCollider(rays[c.ray], c.tSegment), objects[c.shape]);
  });
  tallyRays(disputed, ourHits, truthHits, report);
  return report;
}

}  // namespace oracle::embree
