// `testbed bvh-check --objects N --rays R --seed S`: builds a random scene of mixed shapes (spheres,
// aabbs, obbs incl. sheared and flat ones, capsules, points, small bvh colliders; see
// fw/cases/random_scene.hpp), then compares fw::collision::BroadPhase with Embree + the exact
// CGAL oracle (oracle/embree/bvh_check.hpp): pairs missing, pairs extra, ray hits differing, each
// outside and inside the band of docs/collision.md. Exit 1 on any mismatch outside the band.
// --skip-oracle only times our BVH (build, refit, self pairs, rays) for large scenes.
#include "oracle/embree/bvh_check.hpp"
#include "command.hpp"
#include "fw/cases/random_scene.hpp"
#include "fw/collision/broad_phase.hpp"
#include "options.hpp"

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int timingOnly(const std::vector<fw::collision::Collider>& objects, const std::vector<fw::collision::Ray>& rays) {
  auto t = Clock::now();
  auto tree = fw::collision::BroadPhase::build(objects);
  const double build = since(t);
  t = Clock::now();
  tree.refit();
  const double refit = since(t);
  t = Clock::now();
  const auto pairs = tree.selfPairs();
  const double pairTime = since(t);
  t = Clock::now();
  std::size_t hits = 0;
  for (const auto& r : rays) hits += tree.closestHit(r) ? 1 : 0;
  const double rayTime = since(t);
  std::printf("objects %zu: build %.3f s, refit %.3f s, %zu nodes, depth %d\n", objects.size(), build, refit,
              tree.nodes().size(), tree.depth());
  std::printf("self pairs: %zu in %.3f s\n", pairs.size(), pairTime);
  std::printf("rays: %zu, %zu hits in %.3f s (%.2f us/ray)\n", rays.size(), hits, rayTime,
              rays.empty() ? 0.0 : 1e6 * rayTime / static_cast<double>(rays.size()));
  return testbed::kExitOk;
}

/// The command line of `testbed bvh-check`.
struct BvhCheckArgs {
  std::size_t objects = 1000;
  std::size_t rays = 10000;
  std::uint64_t seed = 1;
  unsigned threads = 0;
  bool skipOracle = false;
};

int runBvhCheck(const BvhCheckArgs& args) {
  const auto n = args.objects;
  const auto r = args.rays;
  const auto seed = args.seed;
  const auto threads = args.threads;

  const auto objects = fw::cases::randomScene(n, seed);
  const auto rays = fw::cases::randomRays(r, seed, objects);
  if (args.skipOracle) return timingOnly(objects, rays);

  auto last = Clock::now();
  const auto progress = [&](const char* phase, std::size_t done, std::size_t total) {
    if (done < total && since(last) < 2.0) return;
    last = Clock::now();
    std::fprintf(stderr, "bvh-check: %s %zu/%zu\n", phase, done, total);
  };
  const auto rep = oracle::embree::checkBvh(objects, rays, progress, threads);
  std::printf("scene: %zu objects, %zu rays, seed %llu\n", rep.objects, rep.rays,
              static_cast<unsigned long long>(seed));
  std::printf("ours: build %.3f s, self pairs %.3f s, rays %.3f s\n", rep.buildSeconds, rep.pairSeconds,
              rep.raySeconds);
  std::printf(
      "pairs: %zu ours, %zu true (exact), %zu Embree candidates; %zu missing, %zu extra outside the band, "
      "%zu in band; %zu true pairs Embree did not propose\n",
      rep.ourPairs, rep.truePairs, rep.candidates, rep.pairsMissing, rep.pairsExtra, rep.pairsInBand, rep.embreeMissed);
  std::printf("rays: %zu hit; %zu differing outside the band (%zu ours wrong), %zu in band\n", rep.raysHit,
              rep.rayMismatches, rep.rayMismatchesOurs, rep.raysInBand);
  for (const auto& e : rep.examples) std::printf("  %s\n", e.c_str());
  std::printf("%zu mismatches outside the band\n", rep.mismatches());
  return rep.mismatches() == 0 ? testbed::kExitOk : testbed::kExitCheckFailed;
}

/// `testbed bvh-check`: its line in `testbed --help` and its own --help.
const testbed::CommandText kHelp{
    "bvh-check", "BVH pairs and ray hits against Embree + the exact oracle",
    "--objects N --rays R --seed S [--threads T] [--skip-oracle]",
    R"(Compares the BVH's pairs and ray hits on a random scene with Embree + the exact CGAL oracle.
Prints agreement; exit 1 on a mismatch outside the band of docs/collision.md.)"};

}  // namespace

void testbed::addBvhCheckCommand(CLI::App& program, int& exitStatus) {
  const auto [cmd, args] = addCommand(program, kHelp, exitStatus, &runBvhCheck);
  cmd->add_option("--objects", args->objects, "objects in the random scene")
      ->type_name("N")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{0}, std::size_t{50'000'000}));
  cmd->add_option("--rays", args->rays, "random rays")
      ->type_name("R")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{0}, std::size_t{500'000'000}));
  addSeedOption(*cmd, args->seed, "random seed");
  cmd->add_option("--threads", args->threads, "threads for the oracle (0: all cores)")
      ->type_name("T")
      ->capture_default_str()
      ->check(CLI::Range(0u, 1024u));
  cmd->add_flag("--skip-oracle", args->skipOracle, "only time our BVH (build, refit, self pairs, rays)");
}
