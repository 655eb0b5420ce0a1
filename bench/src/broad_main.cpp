// bench_broad: the broad phase per frame (ms) for 1k, 10k and 100k boxes under two motions, ours
// (fw::collision::BroadPhase) against brute force (up to 10k), Bullet's btDbvtBroadphase and Embree
// (rtcCollide), every one ending with the same exact filter; and rays per second, ours (closestHit)
// against Embree (rtcIntersect1) on the same scene. See broad_scene.hpp and broad_peers.hpp.
//
// Every timed frame's pair count is compared with the count our build + selfPairs gave for that
// frame in the untimed setup; a difference fails the benchmark (SkipWithError) and the run (exit 1).
// Before timing, frame 0's pair set is also compared pair for pair with brute force (up to 10k) and
// with oracle::embree's independent Embree scene (its candidates through the same exact filter).
#include "bench_common.hpp"
#include "broad_peers.hpp"
#include "broad_scene.hpp"

#include "fw/base/error.hpp"
#include "fw/collision/broad_phase.hpp"
#include "oracle/embree/embree_scene.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace {

using bench::BroadScene;
using bench::Motion;
using fw::collision::BroadPhase;
using fw::collision::LeafPair;

/// One scene under one motion, with each frame's pair count from ours (the reference the timed
/// frames are checked against).
struct SceneData {
  Motion motion{};
  std::size_t count = 0;
  BroadScene scene;
  std::vector<std::size_t> expected;  // by frame index
  std::string label;
};

/// Does nothing: the untimed step before a frame of most implementations.
struct NoPrepare {
  template <class T>
  void operator()(T&) const {}
};

/// Runs one implementation's frames: `start` (untimed, the scene at the first frame of its
/// sequence) makes its state, `prepare` (untimed) readies a frame after the scene moved, `frame`
/// does one frame's timed work and returns the pair count.
template <class Start, class Frame, class Prepare = NoPrepare>
void runFrames(benchmark::State& state, SceneData& d, const char* impl, Start&& start, Frame&& frame,
               Prepare&& prepare = {}) {
  d.scene.current = 0;
  d.scene.place(d.scene.sequence[0]);
  auto ctx = start();
  // Two untimed warm-up frames (Bullet's pair cache and tree settle; caches fill), checked too.
  const auto verify = [&](std::size_t f, std::size_t got) {
    if (got == d.expected[f]) return true;
    std::ostringstream m;
    m << d.label << " " << impl << ": frame " << f << " has " << got
      << " colliding pairs, ours (build + selfPairs) had " << d.expected[f];
    bench::fail(m.str());
    state.SkipWithError("pair count differs from the reference (see stderr)");
    return false;
  };
  for (int w = 0; w < 2; ++w) {
    const std::size_t f = d.scene.advance();
    prepare(ctx);
    if (!verify(f, frame(ctx))) return;
  }
  double pairs = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const std::size_t f = d.scene.advance();
    prepare(ctx);
    state.ResumeTiming();
    const std::size_t got = frame(ctx);
    state.PauseTiming();
    pairs += static_cast<double>(got);
    const bool ok = verify(f, got);
    state.ResumeTiming();
    if (!ok) break;
  }
  state.counters["objects"] = static_cast<double>(d.count);
  state.counters["pairs"] = benchmark::Counter(pairs, benchmark::Counter::kAvgIterations);
}

/// Frame 0: ours against brute force and against oracle::embree's scene (both through the exact filter).
void checkFrameZero(SceneData& d, std::size_t bruteMax) {
  d.scene.place(0);
  const std::vector<LeafPair> ours = BroadPhase::build(d.scene.objects).selfPairs();
  if (d.count <= bruteMax) {
    bench::Placement placement;
    if (bench::bruteForcePairs(d.scene.objects, placement) != ours)
      bench::fail(d.label + ": frame 0 pairs differ from brute force");
  }
  const oracle::embree::EmbreeScene reference(d.scene.objects);
  bench::Placement placement;
  placement.update(d.scene.objects);
  std::vector<LeafPair> truth;
  for (const LeafPair& p : reference.candidatePairs())
    if (placement.collide(d.scene.objects, p.a, p.b)) truth.push_back(p);
  if (truth != ours)
    bench::fail(d.label + ": frame 0 pairs differ from oracle::embree's candidates through the exact filter");
}

/// Do two ray answers agree (both miss, or the same t up to rounding)?
bool sameHit(const std::optional<fw::collision::RayHit>& a, const std::optional<fw::collision::RayHit>& b) {
  if (!a || !b) return !a && !b;
  return a->id == b->id || std::abs(a->t - b->t) <= 1e-5 * std::max({1.0, a->t, b->t});
}

std::vector<std::size_t> parseSizes(const std::string& text) {
  std::vector<std::size_t> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    char* end = nullptr;
    const unsigned long long n = std::strtoull(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || n < 2)
      throw fw::Error("--sizes=" + text + ": expected numbers >= 2 separated by commas");
    out.push_back(n);
  }
  return out;
}

/// What `bench_broad --help` says first.
constexpr const char* kAbout =
    R"(bench_broad: ms per broad-phase frame (1k, 10k, 100k boxes; motions `replace` = all re-placed each frame,
`small` = each moves a little), ours against brute force, Bullet's btDbvtBroadphase and Embree rtcCollide,
all ending in the same exact filter; pair counts checked every frame (exit 1 on a difference).
Rays per second: ours (closestHit) against Embree rtcIntersect1 on the same scene.
Benchmark names: broad/<motion>/<objects>/<implementation>, rays/<objects>/<implementation>.)";

}  // namespace

int main(int argc, char** argv) {
  const bench::Flags flags(
      argc, argv, kAbout,
      {{"sizes", "object counts, comma-separated (default 1000,10000,100000)"},
       {"brute_max", "largest count brute force runs at (default 10000)"},
       {"frames", "precomputed frames per motion (default 8; small motion walks them forward and back)"},
       {"rays", "rays per scene (default 65536)"},
       {"seed", "seed of the scenes (default 1)"},
       {"quick", "tiny scenes (300, 2000 objects), few frames and rays, short runs: the smoke test", true}});
  const int status = bench::guarded("bench_broad", [&] {
    const bool quick = flags.has("quick");
    const std::vector<std::size_t> sizes = parseSizes(flags.value("sizes", quick ? "300,2000" : "1000,10000,100000"));
    const std::size_t bruteMax = flags.number("brute_max", 10000);
    const std::size_t frames = std::max<std::uint64_t>(2, flags.number("frames", quick ? 3 : 8));
    const std::size_t rayCount = flags.number("rays", quick ? 512 : 65536);
    const std::uint64_t seed = flags.number("seed", 1);

    std::vector<std::unique_ptr<SceneData>> scenes;
    for (const Motion motion : {Motion::Replace, Motion::Small}) {
      for (const std::size_t n : sizes) {
        auto d = std::make_unique<SceneData>();
        d->motion = motion;
        d->count = n;
        d->label = "broad/" + std::string(bench::motionName(motion)) + "/" + std::to_string(n);
        bench::progress(d->label + ": making " + std::to_string(frames) +
                        " frames, reference pair counts, frame-0 checks");
        d->scene = bench::makeBroadScene(n, motion, frames, seed);
        d->expected.resize(frames);
        for (std::size_t f = 0; f < frames; ++f) {
          d->scene.place(f);
          d->expected[f] = BroadPhase::build(d->scene.objects).selfPairs().size();
        }
        checkFrameZero(*d, bruteMax);
        scenes.push_back(std::move(d));
      }
    }

    for (const auto& dp : scenes) {
      SceneData& d = *dp;
      // A fixed number of frames per repetition (about 0.1 .. 1 s each here), so that a repetition is
      // one call: Google Benchmark's iteration search would re-run the slow setups (Bullet's proxies).
      const auto add = [&](const std::string& impl, auto fn) {
        const bool brute = impl.rfind("brute", 0) == 0;
        const std::size_t frameCount = quick ? 2 : std::max<std::size_t>(3, (brute ? 10000 : 100000) / d.count);
        benchmark::RegisterBenchmark((d.label + "/" + impl).c_str(), fn)
            ->Unit(benchmark::kMillisecond)
            ->Iterations(static_cast<benchmark::IterationCount>(frameCount))
            ->MeasureProcessCPUTime();
      };
      const bool small = d.motion == Motion::Small;
      struct None {};
      // Ours rebuilds in place (rebuild(objects): the previous frame's arrays reused); `par` rows
      // run the build's subtree tasks on TBB (all cores: this machine has 2), the others on one thread.
      const fw::collision::BuildOptions serial{}, parallel{.threads = 0};
      const auto start = [&d] { return BroadPhase::build(d.scene.objects); };
      const auto rebuildWith = [&d](const fw::collision::BuildOptions& o) {
        return [&d, o](BroadPhase& tree) {
          tree.rebuild(d.scene.objects, o);
          benchmark::DoNotOptimize(tree.nodes().data());
          return d.expected[d.scene.sequence[d.scene.current]];  // a build alone finds no pairs
        };
      };
      const auto rebuildFrameWith = [&d](const fw::collision::BuildOptions& o) {
        return [&d, o](BroadPhase& tree) {
          tree.rebuild(d.scene.objects, o);
          return tree.selfPairs().size();
        };
      };
      const bool par = fw::collision::parallelBuildAvailable();
      if (!small) {
        add("ours_build",
            [=, &d](benchmark::State& st) { runFrames(st, d, "ours_build", start, rebuildWith(serial)); });
        if (par)
          add("ours_par_build",
              [=, &d](benchmark::State& st) { runFrames(st, d, "ours_par_build", start, rebuildWith(parallel)); });
      } else {
        add("ours_refit", [&d, start](benchmark::State& st) {
          runFrames(st, d, "ours_refit", start, [&d](BroadPhase& tree) {
            tree.refit(d.scene.objects);
            benchmark::DoNotOptimize(tree.nodes().data());
            return d.expected[d.scene.sequence[d.scene.current]];  // refit alone finds no pairs
          });
        });
      }
      // selfPairs alone, on the tree as a frame leaves it (rebuilt for replace, refit for small).
      add("ours_selfpairs", [&d, small, start](benchmark::State& st) {
        runFrames(
            st, d, "ours_selfpairs", start, [](BroadPhase& tree) { return tree.selfPairs().size(); },
            [&d, small](BroadPhase& tree) {
              if (small)
                tree.refit(d.scene.objects);
              else
                tree.rebuild(d.scene.objects);
            });
      });
      add(small ? "ours_rebuild_frame" : "ours_frame",
          [=, &d](benchmark::State& st) { runFrames(st, d, "ours_rebuild_frame", start, rebuildFrameWith(serial)); });
      if (par) {
        add(small ? "ours_par_rebuild_frame" : "ours_par_frame", [=, &d](benchmark::State& st) {
          runFrames(st, d, "ours_par_rebuild_frame", start, rebuildFrameWith(parallel));
        });
      }
      // A new tree every frame (build(objects): every array allocated again), as before rebuild().
      add("ours_fresh_frame", [&d](benchmark::State& st) {
        runFrames(
            st, d, "ours_fresh_frame", [] { return None{}; },
            [&d](None&) { return BroadPhase::build(d.scene.objects).selfPairs().size(); });
      });
      if (small) {
        add("ours_frame", [&d, start](benchmark::State& st) {
          runFrames(st, d, "ours_frame", start, [&d](BroadPhase& tree) {
            tree.refit(d.scene.objects);
            return tree.selfPairs().size();
          });
        });
        // refit + selfPairs(cache): the pairs of the leaves' bounds grown by PairCache's default
        // margin (a tenth of each leaf's largest side) kept between frames; per frame, how often
        // the whole tree was walked again (fills) and how many leaves were regrown one by one.
        add("ours_cached_frame", [&d, start](benchmark::State& st) {
          struct Cached {
            BroadPhase tree;
            fw::collision::PairCache cache;
          };
          std::size_t frames = 0;
          Cached* last = nullptr;
          runFrames(
              st, d, "ours_cached_frame",
              [&] {
                return std::make_unique<Cached>(Cached{start(), fw::collision::PairCache()});
              },
              [&](std::unique_ptr<Cached>& c) {
                last = c.get();
                ++frames;
                c->tree.refit(d.scene.objects);
                return c->tree.selfPairs(c->cache).size();
              });
          if (last != nullptr && frames > 0) {
            st.counters["fills"] = static_cast<double>(last->cache.fills()) / static_cast<double>(frames);
            st.counters["regrown"] = static_cast<double>(last->cache.regrown()) / static_cast<double>(frames);
          }
        });
      }
      if (d.count <= bruteMax) {
        add("brute_frame", [&d](benchmark::State& st) {
          runFrames(
              st, d, "brute_frame", [] { return bench::Placement{}; },
              [&d](bench::Placement& p) { return bench::bruteForcePairs(d.scene.objects, p).size(); });
        });
      }
      add("bullet_frame", [&d](benchmark::State& st) {
        runFrames(
            st, d, "bullet_frame", [&d] { return std::make_unique<bench::BulletDbvt>(d.scene.objects); },
            [](std::unique_ptr<bench::BulletDbvt>& b) { return b->frame().size(); });
      });
      add("embree_rebuild_frame", [&d](benchmark::State& st) {
        runFrames(
            st, d, "embree_rebuild_frame",
            [&d] { return std::make_unique<bench::EmbreeBroad>(d.scene.objects, false); },
            [](std::unique_ptr<bench::EmbreeBroad>& e) { return e->frame().size(); });
      });
      if (small) {
        add("embree_refit_frame", [&d](benchmark::State& st) {
          runFrames(
              st, d, "embree_refit_frame", [&d] { return std::make_unique<bench::EmbreeBroad>(d.scene.objects, true); },
              [](std::unique_ptr<bench::EmbreeBroad>& e) { return e->frame().size(); });
        });
      }
    }

    // Rays: a scene of its own (replace-motion frame 0), both BVHs built once, untimed.
    struct RayData {
      BroadScene scene;
      std::vector<fw::collision::Ray> rays;
      BroadPhase ours;
      std::unique_ptr<bench::EmbreeBroad> embree;
      std::size_t disagree = 0, hits = 0;
    };
    std::vector<std::unique_ptr<RayData>> rayScenes;
    for (const std::size_t n : sizes) {
      auto r = std::make_unique<RayData>();
      bench::progress("rays/" + std::to_string(n) + ": building both BVHs, comparing " + std::to_string(rayCount) +
                      " ray answers");
      r->scene = bench::makeBroadScene(n, Motion::Replace, 1, seed + 1000);
      r->rays = bench::makeRays(r->scene, rayCount, seed);
      r->ours = BroadPhase::build(r->scene.objects);
      r->embree = std::make_unique<bench::EmbreeBroad>(r->scene.objects, false);
      (void)r->embree->frame();
      for (const fw::collision::Ray& ray : r->rays) {
        const auto a = r->ours.closestHit(ray);
        r->hits += a ? 1 : 0;
        if (!sameHit(a, r->embree->closestHit(ray))) ++r->disagree;
      }
      bench::progress("  " + std::to_string(r->hits) + " hits, " + std::to_string(r->disagree) + " answers differ");
      RayData& rd = *r;
      const auto add = [&](const std::string& impl, auto fn) {
        benchmark::RegisterBenchmark(("rays/" + std::to_string(n) + "/" + impl).c_str(), fn)
            ->Unit(benchmark::kNanosecond)
            ->MinTime(quick ? 0.001 : 0.5)
            ->MeasureProcessCPUTime();
      };
      const auto loop = [&rd](benchmark::State& st, auto&& cast) {
        std::size_t i = 0, hits = 0;
        for (auto _ : st) {
          hits += cast(rd.rays[i]) ? 1 : 0;
          if (++i == rd.rays.size()) i = 0;
        }
        benchmark::DoNotOptimize(hits);
        st.SetItemsProcessed(static_cast<std::int64_t>(st.iterations()));
        st.counters["objects"] = static_cast<double>(rd.scene.objects.size());
        st.counters["hit_fraction"] = static_cast<double>(rd.hits) / static_cast<double>(rd.rays.size());
        st.counters["disagree"] = static_cast<double>(rd.disagree);
      };
      add("ours", [&rd, loop](benchmark::State& st) {
        loop(st, [&rd](const fw::collision::Ray& ray) { return rd.ours.closestHit(ray).has_value(); });
      });
      add("embree", [&rd, loop](benchmark::State& st) {
        loop(st, [&rd](const fw::collision::Ray& ray) { return rd.embree->closestHit(ray).has_value(); });
      });
      rayScenes.push_back(std::move(r));
    }

    bench::runBenchmarks();
  });
  if (status != 0) return status;
  if (bench::failureCount() != 0) {
    std::cerr << "bench_broad: " << bench::failureCount() << " check(s) FAILED (see above)\n";
    return 1;
  }
  return 0;
}
