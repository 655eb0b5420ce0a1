// bench_world: the collision step's checks outside the timing (its timed rows, fw::world::World::step()
// against Bullet's btCollisionWorld::performDiscreteCollisionDetection with the same exact filter,
// are bench_broad's `step` rows; the scene and both peers: step_peers.hpp).
//
// By default it runs both peers over --frames frames of N statics and M movers and compares their
// pairs frame by frame (a difference exits 1). --rss-only N builds a world of N colliders (a
// hundredth movers), steps it --frames times, prints how much the world grew the resident set and
// exits (run it under /usr/bin/time -v for the peak RSS, which also holds the bench's own scene
// copies).
#include "bench_common.hpp"
#include "step_peers.hpp"

#include <cstdio>
#include <string>

namespace {

/// The process's resident set now (VmRSS of /proc/self/status), in KiB; 0 if unreadable.
std::size_t residentKiB() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (f == nullptr) return 0;
  char line[256];
  std::size_t kib = 0;
  while (std::fgets(line, sizeof line, f) != nullptr) {
    if (std::sscanf(line, "VmRSS: %zu kB", &kib) == 1) break;
  }
  std::fclose(f);
  return kib;
}

/// A world of `n` colliders (n / 100 movers) stepped `frames` times: how much it grew the resident set.
void measureResident(std::size_t n, std::size_t frames, std::uint64_t seed) {
  const bench::StepScene s = bench::makeStepScene(n - n / 100, n / 100, seed);
  const fw::scene::Scene scene = bench::asScene(s);
  const std::size_t before = residentKiB();
  fw::world::World world(scene);
  std::size_t begun = 0;
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t k = 0; k < s.base.size(); ++k) {
      world.setWorld(static_cast<fw::world::InstanceId>(s.statics + k), s.moverWorld(k, f));
    }
    begun += world.step().begin.size();
  }
  const std::size_t grown = residentKiB() - before;
  std::printf(
      "%zu colliders stepped (%zu contacts begun); the world grew the resident set by %zu KiB = %.0f bytes per "
      "collider\n",
      n, begun, grown, 1024.0 * static_cast<double>(grown) / static_cast<double>(n));
}

}  // namespace

int main(int argc, char** argv) {
  const int status = bench::guarded("bench_world", [&] {
    bench::Flags flags(
        argc, argv,
        "bench_world [flags]: World::step() against btCollisionWorld::performDiscreteCollisionDetection, "
        "pair for pair (the timing: bench_broad's step rows)",
        {{"statics", "static colliders (default 10000)"},
         {"movers", "movers (default 100)"},
         {"frames", "frames checked (default 50), or stepped with --rss-only (default 10)"},
         {"seed", "scene seed (default 21)"},
         {"rss-only", "build a world of N colliders (N/100 movers), step --frames times, exit"}});
    const std::uint64_t seed = flags.number("seed", 21);
    if (const std::uint64_t n = flags.number("rss-only", 0); n != 0) {
      measureResident(n, flags.number("frames", 10), seed);
      return;
    }
    const std::size_t statics = flags.number("statics", 10000), movers = flags.number("movers", 100);
    const std::size_t frames = flags.number("frames", 50);
    bench::progress("building " + std::to_string(statics) + " statics and " + std::to_string(movers) + " movers");
    const bench::StepScene s = bench::makeStepScene(statics, movers, seed);
    std::size_t total = 0;
    for (const std::size_t count : bench::checkStepPeers(s, frames)) total += count;
    bench::progress("checked " + std::to_string(frames) + " frames, " + std::to_string(total) + " pairs in all");
  });
  if (status != 0) return status;
  return bench::failureCount() == 0 ? 0 : 1;
}
