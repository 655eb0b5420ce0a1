#include "broad_step.hpp"

#include "bench_common.hpp"

#include <benchmark/benchmark.h>

namespace bench {
namespace {

/// Times one step peer over the frames 2 .. 2 + iterations of its own world (frames 0 and 1 untimed,
/// as the broad rows' warm-up): the movers' moves and the step, each frame's pair count checked.
template <class Peer>
void runStep(benchmark::State& state, const StepData& d, const char* impl) {
  Peer peer(d.scene);
  std::size_t f = 0;
  const auto verify = [&](std::size_t got) {
    if (f < d.expected.size() && got == d.expected[f]) return true;
    fail(d.label + " " + impl + ": frame " + std::to_string(f) + " has " + std::to_string(got) +
         " pairs, the checked pass had " + (f < d.expected.size() ? std::to_string(d.expected[f]) : "none"));
    state.SkipWithError("pair count differs from the checked pass (see stderr)");
    return false;
  };
  for (; f < 2; ++f) {
    if (!verify(peer.frame(f).size())) return;
  }
  double pairs = 0;
  for (auto _ : state) {
    const std::size_t got = peer.frame(f).size();
    if (!verify(got)) break;
    pairs += static_cast<double>(got);
    ++f;
  }
  state.counters["statics"] = static_cast<double>(d.scene.statics);
  state.counters["movers"] = static_cast<double>(d.scene.base.size());
  state.counters["pairs"] = benchmark::Counter(pairs, benchmark::Counter::kAvgIterations);
}

}  // namespace

std::unique_ptr<StepData> addStepRows(std::size_t statics, std::size_t movers, std::size_t frames, std::uint64_t seed) {
  auto d = std::make_unique<StepData>();
  d->label = "step/" + std::to_string(statics);
  progress(d->label + ": " + std::to_string(statics) + " statics, " + std::to_string(movers) +
           " movers; ours and Bullet compared pair for pair over " + std::to_string(frames + 2) + " frames");
  d->scene = makeStepScene(statics, movers, seed);
  d->expected = checkStepPeers(d->scene, frames + 2);
  const StepData& data = *d;
  const auto add = [&](const std::string& impl, auto fn) {
    benchmark::RegisterBenchmark((d->label + "/" + impl).c_str(), fn)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(static_cast<benchmark::IterationCount>(frames))
        ->MeasureProcessCPUTime();
  };
  add("ours", [&data](benchmark::State& st) { runStep<OursStep>(st, data, "ours"); });
  add("bullet", [&data](benchmark::State& st) { runStep<BulletStep>(st, data, "bullet"); });
  return d;
}

}  // namespace bench
