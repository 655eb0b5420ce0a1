// bench_broad: the broad phase per frame (ms) for 1k, 10k and 100k boxes under two motions, ours
// (fw::collision::BroadPhase) against brute force (up to 10k), Bullet's btDbvtBroadphase and Embree
// (rtcCollide), every one ending with the same exact filter; and rays per second, ours (closestHit)
// against Embree (rtcIntersect1) on the same scene; and the collision step of fw::world (10,000
// statics, 100 movers) against Bullet's btCollisionWorld with the same exact filter. See
// broad_scene.hpp, broad_peers.hpp and step_peers.hpp.
//
// Every timed frame's pair count is compared with the count our build + selfPairs gave for that
// frame in the untimed setup; a difference fails the benchmark (SkipWithError) and the run (exit 1).
// Before timing, frame 0's pair set is also compared pair for pair with brute force (up to 10k) and
// with oracle::embree's independent Embree scene (its candidates through the same exact filter).
// The step rows: an untimed pass compares ours and Bullet's pairs frame by frame; every timed frame's
// pair count is checked against that pass's.
#include "bench_common.hpp"
#include "broad_peers.hpp"
#include "broad_rays.hpp"
#include "broad_scene.hpp"
#include "broad_step.hpp"

#include "fw/base/error.hpp"
#include "fw/collision/broad_phase.hpp"
#include "oracle/embree/embree_scene.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <sstream>
#include <string>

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
  std::unique_ptr<BroadPhase> start;  // the many-cores small rows' tree, built once (SAH, every thread)
  int warmups = 2;                    // untimed frames before the timed ones (1 in the many-cores rows)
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
  for (int w = 0; w < d.warmups; ++w) {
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

/// Frame 0: ours (built with `options`) against brute force and against oracle::embree's scene (both
/// through the exact filter).
void checkFrameZero(SceneData& d, std::size_t bruteMax, const fw::collision::BuildOptions& options) {
  d.scene.place(0);
  const std::vector<LeafPair> ours = BroadPhase::build(d.scene.objects, options).selfPairs();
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

/// A comma-separated list of numbers >= `least` (fw::Error naming `flag` otherwise).
std::vector<std::size_t> parseSizes(const std::string& text, unsigned long long least = 2,
                                    const std::string& flag = "--sizes") {
  std::vector<std::size_t> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    char* end = nullptr;
    const unsigned long long n = std::strtoull(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || n < least || n > (1ull << 31))
      throw fw::Error(flag + "=" + text + ": expected numbers >= " + std::to_string(least) + " separated by commas");
    out.push_back(n);
  }
  if (out.empty()) throw fw::Error(flag + "=" + text + ": expected at least one number");
  return out;
}

/// What `bench_broad --help` says first.
constexpr const char* kAbout =
    R"(bench_broad: ms per broad-phase frame (1k, 10k, 100k boxes; motions `replace` = all re-placed each frame,
`small` = each moves a little), ours against brute force, Bullet's btDbvtBroadphase and Embree rtcCollide,
all ending in the same exact filter; pair counts checked every frame (exit 1 on a difference).
Rays per second: ours (closestHit) against Embree rtcIntersect1 on the same scene.
The collision step: fw::world::World::step() against btCollisionWorld::performDiscreteCollisionDetection,
the same exact filter, the same pairs every frame.
Benchmark names: broad/<motion>/<objects>/<implementation>, rays/<objects>/<implementation>,
step/<statics>/<implementation>; with --threads only cores/<motion>/<objects>/<implementation>/<threads>.)";

/// The program's settings, from its flags.
struct Options {
  bool quick = false;
  std::vector<std::size_t> sizes;
  std::size_t bruteMax = 0, frames = 0, rayCount = 0;
  std::uint64_t seed = 0;
  std::size_t stepStatics = 0, stepMovers = 0, stepFrames = 0;
  std::uint64_t stepSeed = 0;
  std::vector<int> threads;             // the many-cores rows' thread counts (empty: the usual rows)
  std::vector<std::size_t> smallSizes;  // the many-cores rows' small-motion sizes
  std::size_t smallFrames = 0;          // the many-cores rows' small-motion frames (a row times their cycle)
  bool coresSah = false;                // the many-cores rows: ours' SAH frame too
};

Options readOptions(const bench::Flags& flags) {
  Options o;
  o.quick = flags.has("quick");
  o.sizes = parseSizes(flags.value("sizes", o.quick ? "300,2000" : "1000,10000,100000"));
  o.bruteMax = flags.number("brute_max", 10000);
  o.frames = std::max<std::uint64_t>(2, flags.number("frames", o.quick ? 3 : 8));
  o.rayCount = flags.number("rays", o.quick ? 512 : 65536);
  o.seed = flags.number("seed", 1);
  o.stepStatics = flags.number("step_statics", o.quick ? 2000 : 10000);
  o.stepMovers = flags.number("step_movers", o.quick ? 20 : 100);
  o.stepFrames = std::max<std::uint64_t>(1, flags.number("step_frames", o.quick ? 20 : 2000));
  o.stepSeed = flags.number("step_seed", 21);
  if (flags.has("threads")) {
    for (const std::size_t t : parseSizes(flags.value("threads", ""), 1, "--threads"))
      o.threads.push_back(static_cast<int>(t));
    o.sizes = parseSizes(flags.value("sizes", "1000000"));
    o.smallSizes = parseSizes(flags.value("small_sizes", "100000,1000000"), 2, "--small_sizes");
    o.frames = std::max<std::uint64_t>(2, flags.number("frames", 3));
    o.smallFrames = std::max<std::uint64_t>(2, flags.number("small_frames", o.quick ? 3 : 8));
    o.coresSah = flags.has("cores_sah");
  }
  return o;
}

/// One broad-phase scene under `motion` with its reference counts and frame-0 checks, labelled
/// `prefix`/<motion>/<n>.
std::unique_ptr<SceneData> makeScene(Motion motion, std::size_t n, const Options& o, const std::string& prefix) {
  auto d = std::make_unique<SceneData>();
  d->motion = motion;
  d->count = n;
  d->label = prefix + "/" + std::string(bench::motionName(motion)) + "/" + std::to_string(n);
  // The many-cores small rows: their own frame count (each row times the whole cycle of them).
  const std::size_t frames = prefix == "cores" && motion == Motion::Small ? o.smallFrames : o.frames;
  bench::progress(d->label + ": making " + std::to_string(frames) + " frames, reference pair counts, frame-0 checks");
  d->scene = bench::makeBroadScene(n, motion, frames, o.seed);
  if (prefix == "cores") d->warmups = 1;
  d->expected.resize(frames);
  // The many-cores rows' references: the Morton build on every thread (the SAH tree's pairs are the
  // same, and frame 0 is checked against brute force and oracle::embree).
  const fw::collision::BuildOptions reference =
      o.threads.empty() ? fw::collision::BuildOptions{}
                        : fw::collision::BuildOptions{.threads = 0, .method = fw::collision::BuildMethod::Morton};
  for (std::size_t f = 0; f < frames; ++f) {
    d->scene.place(f);
    d->expected[f] = BroadPhase::build(d->scene.objects, reference).selfPairs().size();
  }
  checkFrameZero(*d, o.bruteMax, reference);
  return d;
}

/// The broad-phase scenes: every size under both motions.
std::vector<std::unique_ptr<SceneData>> makeScenes(const Options& o) {
  std::vector<std::unique_ptr<SceneData>> scenes;
  for (const Motion motion : {Motion::Replace, Motion::Small}) {
    for (const std::size_t n : o.sizes) scenes.push_back(makeScene(motion, n, o, "broad"));
  }
  return scenes;
}

/// Registers one broad-phase row: a fixed number of frames per repetition (about 0.1 .. 1 s each
/// here), so that a repetition is one call: Google Benchmark's iteration search would re-run the
/// slow setups (Bullet's proxies).
template <class Fn>
void addBroadRow(const SceneData& d, bool quick, const std::string& impl, Fn fn) {
  const bool brute = impl.rfind("brute", 0) == 0, cores = d.label.rfind("cores", 0) == 0;
  // The many-cores rows (10^5, 10^6 objects): re-placed, 2 frames a repetition, so that the run stays
  // short; small motion, one whole cycle of the frames (forward and back), so that every incremental
  // method (Bullet's re-insertions of the leaves that left their fattened bounds, ours' pair cache
  // regrowing) pays what the motion costs it once per cycle, not only the frames right after its start.
  const std::size_t least = cores ? 2 : 3;
  std::size_t frameCount = quick ? 2 : std::max<std::size_t>(least, (brute ? 10000 : 100000) / d.count);
  if (cores && d.motion == Motion::Small && !quick) frameCount = d.scene.sequence.size();
  benchmark::RegisterBenchmark((d.label + "/" + impl).c_str(), fn)
      ->Unit(benchmark::kMillisecond)
      ->Iterations(static_cast<benchmark::IterationCount>(frameCount))
      ->MeasureProcessCPUTime();
}

/// A fresh tree over the scene's current objects (the state of ours' rows).
BroadPhase startTree(const SceneData& d) { return BroadPhase::build(d.scene.objects); }

/// The tree rebuilt in place with `options` (rebuild(objects): the previous frame's arrays reused),
/// then its self pairs: the replace motion's frame, the small motion's rebuild row.
std::function<std::size_t(BroadPhase&)> rebuildFrame(SceneData& d, const fw::collision::BuildOptions& options) {
  return [&d, options](BroadPhase& tree) {
    tree.rebuild(d.scene.objects, options);
    return tree.selfPairs().size();
  };
}

/// Ours' build rows under the replace motion (serial; parallel: the build's subtree tasks on TBB,
/// all cores, where the library has it).
void addOursBuild(SceneData& d, bool quick) {
  const auto start = [&d] { return startTree(d); };
  const auto rebuildWith = [&d](const fw::collision::BuildOptions& o) {
    return [&d, o](BroadPhase& tree) {
      tree.rebuild(d.scene.objects, o);
      benchmark::DoNotOptimize(tree.nodes().data());
      return d.expected[d.scene.sequence[d.scene.current]];  // a build alone finds no pairs
    };
  };
  addBroadRow(d, quick, "ours_build",
              [=, &d](benchmark::State& st) { runFrames(st, d, "ours_build", start, rebuildWith({})); });
  // The frame's stages: placement alone (refit(objects): copy, validate, place and bound every leaf,
  // then the node bounds), the candidate walk alone (candidatePairs on the rebuilt tree), and the
  // peers' placement (bench::Placement::update: what Embree's and Bullet's frames do first).
  addBroadRow(d, quick, "ours_place", [=, &d](benchmark::State& st) {
    runFrames(st, d, "ours_place", start, [&d](BroadPhase& tree) {
      tree.refit(d.scene.objects);
      benchmark::DoNotOptimize(tree.nodes().data());
      return d.expected[d.scene.sequence[d.scene.current]];  // placement alone finds no pairs
    });
  });
  addBroadRow(d, quick, "ours_candidates", [&d](benchmark::State& st) {
    runFrames(
        st, d, "ours_candidates", [&d] { return startTree(d); },
        [&d](BroadPhase& tree) {
          benchmark::DoNotOptimize(tree.candidatePairs().data());
          return d.expected[d.scene.sequence[d.scene.current]];  // candidates, not pairs
        },
        [&d](BroadPhase& tree) { tree.rebuild(d.scene.objects); });
  });
  addBroadRow(d, quick, "peer_place", [&d](benchmark::State& st) {
    runFrames(
        st, d, "peer_place", [] { return bench::Placement{}; },
        [&d](bench::Placement& p) {
          p.update(d.scene.objects);
          return d.expected[d.scene.sequence[d.scene.current]];
        });
  });
  if (fw::collision::parallelBuildAvailable()) {
    addBroadRow(d, quick, "ours_par_build", [=, &d](benchmark::State& st) {
      runFrames(st, d, "ours_par_build", start, rebuildWith({.threads = 0}));
    });
  }
}

/// A tree and its pair cache: the state of the rows of refit + selfPairs(cache).
struct Cached {
  BroadPhase tree;
  fw::collision::PairCache cache;
};

/// Ours' rows under the small motion: refit alone, refit + selfPairs, and with the pair cache.
void addOursSmall(SceneData& d, bool quick) {
  const auto start = [&d] { return startTree(d); };
  addBroadRow(d, quick, "ours_refit", [&d, start](benchmark::State& st) {
    runFrames(st, d, "ours_refit", start, [&d](BroadPhase& tree) {
      tree.refit(d.scene.objects);
      benchmark::DoNotOptimize(tree.nodes().data());
      return d.expected[d.scene.sequence[d.scene.current]];  // refit alone finds no pairs
    });
  });
  addBroadRow(d, quick, "ours_frame", [&d, start](benchmark::State& st) {
    runFrames(st, d, "ours_frame", start, [&d](BroadPhase& tree) {
      tree.refit(d.scene.objects);
      return tree.selfPairs().size();
    });
  });
  // refit + selfPairs(cache): the pairs of the leaves' bounds grown by PairCache's default margin
  // (a tenth of each leaf's largest side) kept between frames; per frame, how often the whole tree
  // was walked again (fills) and how many leaves were regrown one by one.
  addBroadRow(d, quick, "ours_cached_frame", [&d, start](benchmark::State& st) {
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

/// Every row of one scene: ours (both motions: selfPairs alone, a new tree every frame), brute
/// force, Bullet and Embree.
void addBroadRows(SceneData& d, const Options& o) {
  const bool small = d.motion == Motion::Small;
  struct None {};
  if (small)
    addOursSmall(d, o.quick);
  else
    addOursBuild(d, o.quick);
  // The tree rebuilt every frame: the replace motion's frame, the small motion's rebuild row.
  const auto start = [&d] { return startTree(d); };
  const std::string rebuilt = small ? "ours_rebuild_frame" : "ours_frame";
  addBroadRow(d, o.quick, rebuilt,
              [=, &d](benchmark::State& st) { runFrames(st, d, rebuilt.c_str(), start, rebuildFrame(d, {})); });
  if (!small) {  // the Morton-order build (BuildMethod::Morton), Embree's low-quality build's kind
    addBroadRow(d, o.quick, "ours_morton_frame", [=, &d](benchmark::State& st) {
      runFrames(st, d, "ours_morton_frame", start, rebuildFrame(d, {.method = fw::collision::BuildMethod::Morton}));
    });
  }
  if (fw::collision::parallelBuildAvailable()) {
    const std::string par = small ? "ours_par_rebuild_frame" : "ours_par_frame";
    addBroadRow(d, o.quick, par, [=, &d](benchmark::State& st) {
      runFrames(st, d, par.c_str(), start, rebuildFrame(d, {.threads = 0}));
    });
  }
  // selfPairs alone, on the tree as a frame leaves it (rebuilt for replace, refit for small).
  addBroadRow(d, o.quick, "ours_selfpairs", [&d, small](benchmark::State& st) {
    runFrames(
        st, d, "ours_selfpairs", [&d] { return startTree(d); },
        [](BroadPhase& tree) { return tree.selfPairs().size(); },
        [&d, small](BroadPhase& tree) {
          if (small)
            tree.refit(d.scene.objects);
          else
            tree.rebuild(d.scene.objects);
        });
  });
  // A new tree every frame (build(objects): every array allocated again), as before rebuild().
  addBroadRow(d, o.quick, "ours_fresh_frame", [&d](benchmark::State& st) {
    runFrames(
        st, d, "ours_fresh_frame", [] { return None{}; },
        [&d](None&) { return BroadPhase::build(d.scene.objects).selfPairs().size(); });
  });
  if (d.count <= o.bruteMax) {
    addBroadRow(d, o.quick, "brute_frame", [&d](benchmark::State& st) {
      runFrames(
          st, d, "brute_frame", [] { return bench::Placement{}; },
          [&d](bench::Placement& p) { return bench::bruteForcePairs(d.scene.objects, p).size(); });
    });
  }
  addBroadRow(d, o.quick, "bullet_frame", [&d](benchmark::State& st) {
    runFrames(
        st, d, "bullet_frame", [&d] { return std::make_unique<bench::BulletDbvt>(d.scene.objects); },
        [](std::unique_ptr<bench::BulletDbvt>& b) { return b->frame().size(); });
  });
  const auto embree = [&d, &o](const char* impl, bool refit) {
    addBroadRow(d, o.quick, impl, [&d, impl, refit](benchmark::State& st) {
      runFrames(
          st, d, impl, [&d, refit] { return std::make_unique<bench::EmbreeBroad>(d.scene.objects, refit); },
          [](std::unique_ptr<bench::EmbreeBroad>& e) { return e->frame().size(); });
    });
  };
  embree("embree_rebuild_frame", false);
  if (small) embree("embree_refit_frame", true);
}

/// A row of the many-cores rows: cores/<motion>/<objects>/<impl>/<threads>.
template <class Start, class Frame, class Prepare = NoPrepare>
void addCoresRow(SceneData& d, const Options& o, const std::string& impl, int threads, Start start, Frame frame,
                 Prepare prepare = {}) {
  const std::string name = impl + "/" + std::to_string(threads);
  addBroadRow(d, o.quick, name,
              [=, &d](benchmark::State& st) { runFrames(st, d, name.c_str(), start, frame, prepare); });
}

/// The re-placed many-cores rows at every thread count: ours' Morton rebuild + selfPairs against
/// Embree's parallel build + rtcCollide + filter (ours' SAH frame with --cores_sah); at 1 and the most
/// threads the stages: Morton build, placement (refit(objects)), candidate walk, selfPairs.
void addCoresReplace(SceneData& d, const Options& o, int most) {
  using fw::collision::BuildMethod;
  const auto morton = [](int t) { return fw::collision::BuildOptions{.threads = t, .method = BuildMethod::Morton}; };
  const auto start = [&d, morton] { return BroadPhase::build(d.scene.objects, morton(0)); };
  const auto expected = [&d] { return d.expected[d.scene.sequence[d.scene.current]]; };
  for (const int t : o.threads) {
    addCoresRow(d, o, "ours_morton_frame", t, start, rebuildFrame(d, morton(t)));
    if (o.coresSah) addCoresRow(d, o, "ours_par_frame", t, start, rebuildFrame(d, {.threads = t}));
    addCoresRow(
        d, o, "embree_frame", t, [&d, t] { return std::make_unique<bench::EmbreeBroad>(d.scene.objects, false, t); },
        [](std::unique_ptr<bench::EmbreeBroad>& e) { return e->frame().size(); });
  }
  for (const int t : {1, most}) {
    addCoresRow(d, o, "ours_morton_build", t, start, [&d, morton, t, expected](BroadPhase& tree) {
      tree.rebuild(d.scene.objects, morton(t));
      benchmark::DoNotOptimize(tree.nodes().data());
      return expected();  // a build alone finds no pairs
    });
    addCoresRow(d, o, "ours_place", t, start, [&d, t, expected](BroadPhase& tree) {
      tree.setThreads(t);
      tree.refit(d.scene.objects);
      benchmark::DoNotOptimize(tree.nodes().data());
      return expected();
    });
    const auto rebuilt = [&d, morton, t](BroadPhase& tree) { tree.rebuild(d.scene.objects, morton(t)); };
    addCoresRow(
        d, o, "ours_candidates", t, start,
        [expected](BroadPhase& tree) {
          benchmark::DoNotOptimize(tree.candidatePairs().data());
          return expected();  // candidates, not pairs
        },
        rebuilt);
    addCoresRow(
        d, o, "ours_selfpairs", t, start, [](BroadPhase& tree) { return tree.selfPairs().size(); }, rebuilt);
    if (most == 1) break;
  }
}

/// The small-motion many-cores rows: ours (refit + selfPairs, with the pair cache too; the SAH tree
/// built once) and Embree's refit and rebuild on 1 and the most threads, Bullet on one; the stages
/// of ours' frame (refit alone, selfPairs alone) and the peers' placement (what Bullet's and
/// Embree's frames do first) on 1 and the most threads.
void addCoresSmall(SceneData& d, const Options& o, int most) {
  d.start = std::make_unique<BroadPhase>(BroadPhase::build(d.scene.objects, {.threads = 0}));
  const auto start = [&d] { return BroadPhase(*d.start); };
  const auto expected = [&d] { return d.expected[d.scene.sequence[d.scene.current]]; };
  for (const int t : {1, most}) {
    addCoresRow(d, o, "ours_refit", t, start, [&d, t, expected](BroadPhase& tree) {
      tree.setThreads(t);
      tree.refit(d.scene.objects);
      benchmark::DoNotOptimize(tree.nodes().data());
      return expected();  // refit alone finds no pairs
    });
    addCoresRow(
        d, o, "ours_selfpairs", t, start, [](BroadPhase& tree) { return tree.selfPairs().size(); },
        [&d, t](BroadPhase& tree) {
          tree.setThreads(t);
          tree.refit(d.scene.objects);
        });
    addCoresRow(
        d, o, "peer_place", t, [] { return bench::Placement{}; },
        [&d, t, expected](bench::Placement& p) {
          p.update(d.scene.objects, t);
          return expected();  // placement alone finds no pairs
        });
    addCoresRow(d, o, "ours_frame", t, start, [&d, t](BroadPhase& tree) {
      tree.setThreads(t);
      tree.refit(d.scene.objects);
      return tree.selfPairs().size();
    });
    addCoresRow(
        d, o, "ours_cached_frame", t,
        [start] {
          return std::make_unique<Cached>(Cached{start(), fw::collision::PairCache()});
        },
        [&d, t](std::unique_ptr<Cached>& c) {
          c->tree.setThreads(t);
          c->tree.refit(d.scene.objects);
          return c->tree.selfPairs(c->cache).size();
        });
    for (const bool refit : {true, false}) {
      addCoresRow(
          d, o, refit ? "embree_refit_frame" : "embree_rebuild_frame", t,
          [&d, refit, t] { return std::make_unique<bench::EmbreeBroad>(d.scene.objects, refit, t); },
          [](std::unique_ptr<bench::EmbreeBroad>& e) { return e->frame().size(); });
    }
    if (most == 1) break;
  }
  addCoresRow(
      d, o, "bullet_frame", 1, [&d] { return std::make_unique<bench::BulletDbvt>(d.scene.objects); },
      [](std::unique_ptr<bench::BulletDbvt>& b) { return b->frame().size(); });
}

/// The many-cores rows (--threads), named cores/<motion>/<objects>/<implementation>/<threads>: the
/// re-placed sizes (addCoresReplace), then the small-motion sizes (addCoresSmall).
std::vector<std::unique_ptr<SceneData>> addCoresRows(const Options& o) {
  std::vector<std::unique_ptr<SceneData>> scenes;
  const int most = *std::max_element(o.threads.begin(), o.threads.end());
  for (const std::size_t n : o.sizes)
    addCoresReplace(*scenes.emplace_back(makeScene(Motion::Replace, n, o, "cores")), o, most);
  for (const std::size_t n : o.smallSizes)
    addCoresSmall(*scenes.emplace_back(makeScene(Motion::Small, n, o, "cores")), o, most);
  return scenes;
}

}  // namespace

int main(int argc, char** argv) {
  const bench::Flags flags(
      argc, argv, kAbout,
      {{"sizes", "object counts, comma-separated (default 1000,10000,100000)"},
       {"brute_max", "largest count brute force runs at (default 10000)"},
       {"frames", "precomputed frames per motion (default 8; small motion walks them forward and back)"},
       {"rays", "rays per scene (default 65536)"},
       {"seed", "seed of the scenes (default 1)"},
       {"step_statics", "statics of the step rows (default 10000)"},
       {"step_movers", "movers of the step rows (default 100)"},
       {"step_frames", "timed frames per repetition of a step row (default 2000)"},
       {"step_seed", "seed of the step's scene (default 21, bench_world's)"},
       {"threads",
        "the many-cores rows only (cores/...): thread counts, comma-separated (e.g. 1,2,4,8,16); --sizes are then "
        "the re-placed sizes (default 1000000), --frames defaults to 3"},
       {"small_sizes", "with --threads: the small-motion sizes (default 100000,1000000)"},
       {"small_frames",
        "with --threads: precomputed frames of the small motion (default 8); each small row times their whole cycle "
        "(2N - 2 frames, forward and back) per repetition"},
       {"cores_sah", "with --threads: ours' SAH frame at every thread count too (slow at 10^6 objects)", true},
       {"quick",
        "tiny scenes (300, 2000 objects; a step of 2000 + 20), few frames and rays, short runs: the smoke test",
        true}});
  const int status = bench::guarded("bench_broad", [&] {
    const Options o = readOptions(flags);
    if (!o.threads.empty()) {
      const std::vector<std::unique_ptr<SceneData>> scenes = addCoresRows(o);
      bench::runBenchmarks();
      return;
    }
    const std::vector<std::unique_ptr<SceneData>> scenes = makeScenes(o);
    for (const auto& d : scenes) addBroadRows(*d, o);
    std::vector<std::unique_ptr<bench::RayData>> rayScenes;
    for (const std::size_t n : o.sizes) rayScenes.push_back(bench::addRayRows(n, o.rayCount, o.seed, o.quick));
    const std::unique_ptr<bench::StepData> step =
        bench::addStepRows(o.stepStatics, o.stepMovers, o.stepFrames, o.stepSeed);
    bench::runBenchmarks();
  });
  if (status != 0) return status;
  if (bench::failureCount() != 0) {
    std::cerr << "bench_broad: " << bench::failureCount() << " check(s) FAILED (see above)\n";
    return 1;
  }
  return 0;
}
