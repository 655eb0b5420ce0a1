// bench_narrow: ns per pair test of our robust and legacy collidesWith, FCL and Bullet, on the
// streamed, shuffled pair sets of pair_sets.hpp; verdict agreement with each peer from a separate
// untimed pass, every disagreement judged by the exact oracle (oracle::cgal::judge).
//
// Each benchmark iteration is one pair test (so Google Benchmark's time per iteration is ns per
// test); the index walks the whole set front to back and wraps, so every run streams a buffer much
// larger than the caches and never revisits a pair soon enough for the branch predictor to learn it.
#include "bench_common.hpp"
#include "narrow_peers.hpp"
#include "pair_sets.hpp"

#include "fw/base/error.hpp"
#include "oracle/cgal/oracle.hpp"

#include <benchmark/benchmark.h>

#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace {

using bench::ColliderPair;
using bench::PairSet;
using bench::PairType;
using fw::collision::Impl;

/// The timed loop, the same for every implementation: one test per iteration, streaming.
template <class Peer>
void streamTests(benchmark::State& state, const Peer& peer) {
  const std::size_t n = peer.size();
  std::size_t i = 0;
  std::size_t hits = 0;
  for (auto _ : state) {
    hits += peer.test(i) ? 1u : 0u;
    if (++i == n) i = 0;
  }
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

/// A peer's verdict agreement with robust on one set, with the oracle's word on each disagreement.
struct Agreement {
  std::size_t pairs = 0, robustCollide = 0, disagree = 0;
  std::size_t oracleWithRobust = 0, oracleWithPeer = 0, inBand = 0;
  std::size_t robustWrongOutsideBand = 0, peerWrongOutsideBand = 0;
};

/// Everything one set needs: the colliders and each peer's own copy.
struct SetData {
  PairType type{};
  PairSet set{};
  std::vector<ColliderPair> pairs;
  std::unique_ptr<bench::OursPeer> robust, legacy;
  std::unique_ptr<bench::OursPlacedPeer> placed;
  std::unique_ptr<bench::FclObbPeer> fclObb;
  std::unique_ptr<bench::FclSphereBoxPeer> fclSphere;
  std::unique_ptr<bench::BulletBoxPeer> bulletBox;
  std::unique_ptr<bench::BulletSphereBoxPeer> bulletSphere;
  std::map<std::string, Agreement> agreement;  // by peer name
};

std::string csvHeader() {
  return "pair_type,set,peer,pairs,robust_collide,disagree,oracle_agrees_with_robust,oracle_agrees_with_peer,"
         "in_band,robust_wrong_outside_band,peer_wrong_outside_band";
}

/// The untimed pass: every verdict of every peer against robust; the oracle on each disagreement,
/// each one written to `details` (JSON lines with the case, replayable by `testbed collide`).
void checkAgreement(SetData& s, std::ostream* details) {
  std::vector<std::pair<std::string, std::function<bool(std::size_t)>>> peers;
  peers.emplace_back("legacy", [&](std::size_t i) { return s.legacy->test(i); });
  peers.emplace_back("robust_placed", [&](std::size_t i) { return s.placed->test(i); });
  if (s.fclObb) peers.emplace_back("fcl", [&](std::size_t i) { return s.fclObb->test(i); });
  if (s.fclSphere) peers.emplace_back("fcl", [&](std::size_t i) { return s.fclSphere->test(i); });
  if (s.bulletBox) peers.emplace_back("bullet", [&](std::size_t i) { return s.bulletBox->test(i); });
  if (s.bulletSphere) peers.emplace_back("bullet", [&](std::size_t i) { return s.bulletSphere->test(i); });
  for (auto& [name, test] : peers) {
    Agreement a;
    a.pairs = s.pairs.size();
    for (std::size_t i = 0; i < s.pairs.size(); ++i) {
      const bool ours = s.robust->test(i);
      const bool theirs = test(i);
      a.robustCollide += ours ? 1 : 0;
      if (ours == theirs) continue;
      ++a.disagree;
      const oracle::cgal::Verdict v = oracle::cgal::judge(s.pairs[i].a, s.pairs[i].b);
      (v.collides == ours ? a.oracleWithRobust : a.oracleWithPeer) += 1;
      a.inBand += v.inBand ? 1 : 0;
      if (!v.inBand) (v.collides == ours ? a.peerWrongOutsideBand : a.robustWrongOutsideBand) += 1;
      if (details != nullptr) {
        *details << "{\"pair_type\":\"" << bench::pairTypeName(s.type) << "\",\"set\":\"" << bench::pairSetName(s.set)
                 << "\",\"index\":" << i << ",\"peer\":\"" << name << "\",\"robust\":" << (ours ? "true" : "false")
                 << ",\"peer_verdict\":" << (theirs ? "true" : "false") << ",\"oracle\":" << (v.collides ? "true" : "false")
                 << ",\"oracle_in_band\":" << (v.inBand ? "true" : "false") << ",\"case\":"
                 << fw::cases::formatCase({s.pairs[i].a, s.pairs[i].b, std::string(bench::pairSetName(s.set))}) << "}\n";
      }
    }
    s.agreement[name] = a;
  }
}

void writeAgreementRow(std::ostream& out, const SetData& s, const std::string& peer, const Agreement& a) {
  out << bench::pairTypeName(s.type) << ',' << bench::pairSetName(s.set) << ',' << peer << ',' << a.pairs << ','
      << a.robustCollide << ',' << a.disagree << ',' << a.oracleWithRobust << ',' << a.oracleWithPeer << ','
      << a.inBand << ',' << a.robustWrongOutsideBand << ',' << a.peerWrongOutsideBand << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  const bench::Flags flags(argc, argv,
                           "bench_narrow: ns per pair test, ours (robust, legacy) against FCL and Bullet, on streamed\n"
                           "shuffled pair sets (obb-obb, sphere-obb x random, separated, overlapping, near_parallel,\n"
                           "sheared = ours only), plus verdict agreement judged by the exact oracle (untimed).\n"
                           "robust_placed = robust without collidesWith's validation (collidesWithPlaced).\n"
                           "Benchmark names: narrow/<pair type>/<set>/<implementation>.",
                           {{"pairs", "pairs per set (default 524288 = 2^19, ~126 MB of colliders per set)"},
                            {"quick", "tiny sets (4096 pairs) and short runs: the smoke test", true},
                            {"seed", "seed of the pair sets (default 1)"},
                            {"agreement_out", "write the agreement table (CSV) here"},
                            {"disagreements_out", "write every disagreement (JSON lines, with the case) here"}});
  const int status = bench::guarded("bench_narrow", [&] {
    const bool quick = flags.has("quick");
    const std::size_t count = flags.number("pairs", quick ? 4096 : (1u << 19));
    const std::uint64_t seed = flags.number("seed", 1);
    std::unique_ptr<std::ofstream> details;
    if (const std::string path = flags.value("disagreements_out", ""); !path.empty()) {
      details = std::make_unique<std::ofstream>(path);
      if (!*details) throw fw::Error("--disagreements_out=" + path + ": cannot open for writing");
    }

    std::vector<std::unique_ptr<SetData>> sets;
    for (int t = 0; t < bench::kPairTypeCount; ++t) {
      for (int k = 0; k < bench::kPairSetCount; ++k) {
        auto s = std::make_unique<SetData>();
        s->type = static_cast<PairType>(t);
        s->set = static_cast<PairSet>(k);
        const std::string label = std::string(bench::pairTypeName(s->type)) + "/" + std::string(bench::pairSetName(s->set));
        bench::progress("generating " + label + " (" + std::to_string(count) + " pairs), converting, checking verdicts");
        s->pairs = bench::makePairSet(s->type, s->set, count, seed);
        s->robust = std::make_unique<bench::OursPeer>(s->pairs, Impl::Robust);
        s->legacy = std::make_unique<bench::OursPeer>(s->pairs, Impl::Legacy);
        s->placed = std::make_unique<bench::OursPlacedPeer>(s->pairs);
        if (bench::peersCanTake(s->set)) {
          if (s->type == PairType::ObbObb) {
            s->fclObb = std::make_unique<bench::FclObbPeer>(s->pairs);
            s->bulletBox = std::make_unique<bench::BulletBoxPeer>(s->pairs);
          } else {
            s->fclSphere = std::make_unique<bench::FclSphereBoxPeer>(s->pairs);
            s->bulletSphere = std::make_unique<bench::BulletSphereBoxPeer>(s->pairs);
          }
        }
        checkAgreement(*s, details.get());
        for (const auto& [peer, a] : s->agreement)
          bench::progress("  " + label + " " + peer + ": " + std::to_string(a.disagree) + " of " + std::to_string(a.pairs) +
                          " differ from robust (oracle sides with robust on " + std::to_string(a.oracleWithRobust) +
                          ", in band " + std::to_string(a.inBand) + ")");
        sets.push_back(std::move(s));
      }
    }
    if (const std::string path = flags.value("agreement_out", ""); !path.empty()) {
      std::ofstream out(path);
      out << csvHeader() << '\n';
      for (const auto& s : sets)
        for (const auto& [peer, a] : s->agreement) writeAgreementRow(out, *s, peer, a);
      if (!out) bench::fail("--agreement_out=" + path + ": could not write");
    }

    // Register every implementation of every set; --benchmark_enable_random_interleaving=true
    // (scripts/bench.sh) interleaves the repetitions so machine noise hits all alike.
    for (const auto& sp : sets) {
      SetData& s = *sp;
      const std::string prefix = "narrow/" + std::string(bench::pairTypeName(s.type)) + "/" + std::string(bench::pairSetName(s.set)) + "/";
      const double collideFraction = static_cast<double>(s.agreement["legacy"].robustCollide) / static_cast<double>(s.pairs.size());
      const auto add = [&](const std::string& name, auto fn) {
        benchmark::internal::Benchmark* b = benchmark::RegisterBenchmark((prefix + name).c_str(), fn);
        b->Unit(benchmark::kNanosecond)->MeasureProcessCPUTime();
        b->MinTime(quick ? 0.002 : 0.3);  // 0.3 s: ~1.5M tests, the whole buffer about three times
      };
      const auto counters = [&s, collideFraction](benchmark::State& state, const char* peer) {
        state.counters["collide_fraction"] = collideFraction;
        if (peer != nullptr) {
          const Agreement& a = s.agreement[peer];
          state.counters["disagree"] = static_cast<double>(a.disagree);
          state.counters["peer_wrong_outside_band"] = static_cast<double>(a.peerWrongOutsideBand);
          state.counters["robust_wrong_outside_band"] = static_cast<double>(a.robustWrongOutsideBand);
        }
      };
      add("robust", [&s, counters](benchmark::State& st) { streamTests(st, *s.robust); counters(st, nullptr); });
      add("robust_placed", [&s, counters](benchmark::State& st) { streamTests(st, *s.placed); counters(st, "robust_placed"); });
      add("legacy", [&s, counters](benchmark::State& st) { streamTests(st, *s.legacy); counters(st, "legacy"); });
      if (s.fclObb) add("fcl", [&s, counters](benchmark::State& st) { streamTests(st, *s.fclObb); counters(st, "fcl"); });
      if (s.fclSphere) add("fcl", [&s, counters](benchmark::State& st) { streamTests(st, *s.fclSphere); counters(st, "fcl"); });
      if (s.bulletBox) add("bullet", [&s, counters](benchmark::State& st) { streamTests(st, *s.bulletBox); counters(st, "bullet"); });
      if (s.bulletSphere) add("bullet", [&s, counters](benchmark::State& st) { streamTests(st, *s.bulletSphere); counters(st, "bullet"); });
    }
    bench::runBenchmarks();
  });
  if (status != 0) return status;
  return bench::failureCount() == 0 ? 0 : 1;
}
