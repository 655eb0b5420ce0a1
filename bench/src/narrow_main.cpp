// bench_narrow: ns per pair test of ours (robust, collidesWith, batch, legacy), FCL and Bullet, on
// the streamed, shuffled pair sets of pair_sets.hpp; verdict agreement with each peer from a
// separate untimed pass, every disagreement judged by the exact oracle (oracle::cgal::judge).
//
// Ours, row by row:
//  - robust:       fw::collision::collides on colliders placed once outside the timed loop
//                  (PlacedCollider: validated and in exact double world form), as FCL's OBBd and
//                  Bullet's boxes are converted once outside it;
//  - collidesWith: the checked entry point (validation and placement in every call);
//  - batch:        fw::collision::collideBatch over the placed pairs in chunks of kBatchChunk;
//  - batch_compact: the same over index pairs into a BoxBatch (64 bytes per collider) built once
//                  outside the timed loop, the streaming form of batch.hpp;
//  - legacy:       the course's tests through collidesWith.
// robust, collidesWith and both batch rows must give the same verdict on every pair of every set: a
// difference fails the run (exit 1).
//
// Each benchmark iteration is one pair test (so Google Benchmark's time per iteration is ns per
// test), or one chunk for batch (its counter pairs_per_iteration says how many pairs; report.py divides);
// the index walks the whole set front to back and wraps, so every run streams a buffer much larger
// than the caches and never revisits a pair soon enough for the branch predictor to learn it.
#include "bench_common.hpp"
#include "contact_peers.hpp"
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
using fw::collision::Algorithm;

/// Pairs per collideBatch call in the batch row.
constexpr std::size_t kBatchChunk = 1024;

/// The timed loop of a one-pair test, the same for every implementation: one test per iteration, streaming.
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

/// The timed loop of the batch row: one chunk per iteration, streaming the same way.
void streamBatches(benchmark::State& state, const bench::OursBatchPeer& peer) {
  const std::size_t chunks = peer.chunks();
  std::size_t c = 0;
  std::size_t pairs = 0;
  for (auto _ : state) {
    peer.run(c);
    benchmark::ClobberMemory();
    pairs += peer.chunkPairs(c);
    if (++c == chunks) c = 0;
  }
  benchmark::DoNotOptimize(peer.scratch());
  state.SetItemsProcessed(static_cast<std::int64_t>(pairs));
  state.counters["pairs_per_iteration"] =
      static_cast<double>(pairs) / static_cast<double>(std::max<std::int64_t>(1, state.iterations()));
}

/// One implementation on one set: its verdict on pair i (untimed pass) and its timed loop.
struct Row {
  std::string name;
  std::function<bool(std::size_t)> verdict;
  std::function<void(benchmark::State&)> time;
  std::shared_ptr<const void> owner;  // the peer's converted set
};

template <class Peer>
Row streamRow(std::string name, std::shared_ptr<const Peer> peer) {
  const Peer* p = peer.get();
  return {std::move(name), [p](std::size_t i) { return p->test(i); },
          [p](benchmark::State& st) { streamTests(st, *p); }, std::move(peer)};
}

/// A row's verdict agreement with robust on one set, with the oracle's word on each disagreement.
struct Agreement {
  std::size_t pairs = 0, robustCollide = 0, disagree = 0;
  std::size_t oracleWithRobust = 0, oracleWithPeer = 0, inBand = 0;
  std::size_t robustWrongOutsideBand = 0, peerWrongOutsideBand = 0;
};

/// Rows that are the same test as robust (other entry points): any difference fails the run.
bool mustBeIdentical(const std::string& row) {
  return row == "collidesWith" || row == "batch" || row == "batch_compact" || row == "contact" ||
         row == "penetration" || row == "manifold" || row == "penetration_manifold";
}

/// Everything one set needs: the colliders, each implementation's row (robust first).
struct SetData {
  PairType type{};
  PairSet set{};
  std::vector<ColliderPair> pairs;
  std::vector<Row> rows;
  std::map<std::string, Agreement> agreement;  // by row name, robust's own excluded
};

/// The rows of a set: ours, then the peers that can take it.
void addRows(SetData& s) {
  const auto placed = std::make_shared<const bench::OursRobustPeer>(s.pairs);
  s.rows.push_back(streamRow("robust", placed));
  s.rows.push_back(streamRow("collidesWith", std::make_shared<const bench::OursPeer>(s.pairs, Algorithm::Robust)));
  for (const bool compact : {false, true}) {
    const auto batch = std::make_shared<const bench::OursBatchPeer>(*placed, kBatchChunk, compact);
    s.rows.push_back({compact ? "batch_compact" : "batch",
                      [b = batch.get()](std::size_t i) { return b->fullVerdict(i); },
                      [b = batch.get()](benchmark::State& st) { streamBatches(st, *b); }, batch});
    if (compact && batch->stats().filtered > 0) {
      const fw::collision::BatchStats& st = batch->stats();
      bench::progress("  batch stages: " + std::to_string(st.filtered) + " box pairs through the float filter, " +
                      std::to_string(st.exactOnly) + " straight to the exact stage, " + std::to_string(st.bypassed) +
                      " straight to the scalar test; decided by float " +
                      std::to_string(st.filtered + st.exactOnly - st.refined - st.undecided) + ", exact stage " +
                      std::to_string(st.refined) + ", scalar " + std::to_string(st.undecided + st.bypassed));
    }
    if (compact && batch->stats().sphereFiltered + batch->stats().sphereExactOnly > 0) {
      const fw::collision::BatchStats& st = batch->stats();
      bench::progress(
          "  batch stages: " + std::to_string(st.sphereFiltered) + " sphere pairs through the float filter, " +
          std::to_string(st.sphereExactOnly) + " straight to the exact stage; decided by float " +
          std::to_string(st.sphereFiltered + st.sphereExactOnly - st.sphereRefined - st.sphereUndecided) +
          ", exact stage " + std::to_string(st.sphereRefined) + ", scalar " + std::to_string(st.sphereUndecided));
    }
  }
  if (s.type != PairType::HullHull)  // legacy has the course's shapes only
    s.rows.push_back(streamRow("legacy", std::make_shared<const bench::OursPeer>(s.pairs, Algorithm::Legacy)));
  s.rows.push_back(streamRow("contact", std::make_shared<const bench::OursContactPeer>(placed)));  // contact_peers.hpp
  s.rows.push_back(streamRow("penetration", std::make_shared<const bench::OursPenetrationPeer>(placed)));
  if (!bench::peersCanTake(s.set)) return;
  switch (s.type) {
    case PairType::ObbObb:
    case PairType::AabbObb:
      s.rows.push_back(streamRow("fcl", std::make_shared<const bench::FclObbPeer>(s.pairs)));
      s.rows.push_back(streamRow("bullet", std::make_shared<const bench::BulletBoxPeer>(s.pairs)));
      s.rows.push_back(streamRow("bullet_contact", std::make_shared<const bench::BulletBoxContactPeer>(s.pairs)));
      s.rows.push_back(streamRow("manifold", std::make_shared<const bench::OursManifoldPeer>(placed)));
      s.rows.push_back(
          streamRow("penetration_manifold", std::make_shared<const bench::OursPenetrationManifoldPeer>(placed)));
      break;
    case PairType::SphereObb:
      s.rows.push_back(streamRow("fcl", std::make_shared<const bench::FclSphereBoxPeer>(s.pairs)));
      s.rows.push_back(streamRow("bullet", std::make_shared<const bench::BulletSphereBoxPeer>(s.pairs)));
      break;
    case PairType::CapsuleObb:
      s.rows.push_back(streamRow("fcl", std::make_shared<const bench::FclCapsuleBoxPeer>(s.pairs)));
      s.rows.push_back(streamRow("bullet", std::make_shared<const bench::BulletCapsuleBoxPeer>(s.pairs)));
      s.rows.push_back(streamRow("fcl_contact", std::make_shared<const bench::FclCapsuleBoxContactPeer>(s.pairs)));
      break;
    case PairType::HullHull:
      s.rows.push_back(streamRow("fcl", std::make_shared<const bench::FclHullPeer>(s.pairs)));
      s.rows.push_back(streamRow("fcl_contact", std::make_shared<const bench::FclHullContactPeer>(s.pairs)));
      break;
  }
}

std::string csvHeader() {
  return "pair_type,set,peer,pairs,robust_collide,disagree,oracle_agrees_with_robust,oracle_agrees_with_peer,"
         "in_band,robust_wrong_outside_band,peer_wrong_outside_band";
}

/// The untimed pass: every verdict of every row against robust's; the oracle on each disagreement,
/// each one written to `details` (JSON lines with the case, replayable by `testbed collide`). A
/// difference of a row that must be identical (mustBeIdentical) is a failed check.
void checkAgreement(SetData& s, std::ostream* details) {
  const std::string label = std::string(bench::pairTypeName(s.type)) + "/" + std::string(bench::pairSetName(s.set));
  std::vector<char> robust(s.pairs.size());
  for (std::size_t i = 0; i < s.pairs.size(); ++i) robust[i] = s.rows.front().verdict(i) ? 1 : 0;
  for (std::size_t r = 1; r < s.rows.size(); ++r) {
    const Row& row = s.rows[r];
    Agreement a;
    a.pairs = s.pairs.size();
    for (std::size_t i = 0; i < s.pairs.size(); ++i) {
      const bool ours = robust[i] != 0;
      const bool theirs = row.verdict(i);
      a.robustCollide += ours ? 1 : 0;
      if (ours == theirs) continue;
      ++a.disagree;
      const oracle::cgal::Verdict v = oracle::cgal::judge(s.pairs[i].a, s.pairs[i].b);
      (v.collides == ours ? a.oracleWithRobust : a.oracleWithPeer) += 1;
      a.inBand += v.inBand ? 1 : 0;
      if (!v.inBand) (v.collides == ours ? a.peerWrongOutsideBand : a.robustWrongOutsideBand) += 1;
      if (details != nullptr) {
        *details << "{\"pair_type\":\"" << bench::pairTypeName(s.type) << "\",\"set\":\"" << bench::pairSetName(s.set)
                 << "\",\"index\":" << i << ",\"peer\":\"" << row.name << "\",\"robust\":" << (ours ? "true" : "false")
                 << ",\"peer_verdict\":" << (theirs ? "true" : "false")
                 << ",\"oracle\":" << (v.collides ? "true" : "false")
                 << ",\"oracle_in_band\":" << (v.inBand ? "true" : "false") << ",\"case\":"
                 << fw::cases::formatCase({s.pairs[i].a, s.pairs[i].b, std::string(bench::pairSetName(s.set))})
                 << "}\n";
      }
    }
    if (mustBeIdentical(row.name) && a.disagree != 0)
      bench::fail(label + ": " + row.name + " differs from robust on " + std::to_string(a.disagree) + " of " +
                  std::to_string(a.pairs) + " pairs (the same test through another entry point must agree everywhere)");
    s.agreement[row.name] = a;
  }
}

void writeAgreementRow(std::ostream& out, const SetData& s, const std::string& peer, const Agreement& a) {
  out << bench::pairTypeName(s.type) << ',' << bench::pairSetName(s.set) << ',' << peer << ',' << a.pairs << ','
      << a.robustCollide << ',' << a.disagree << ',' << a.oracleWithRobust << ',' << a.oracleWithPeer << ',' << a.inBand
      << ',' << a.robustWrongOutsideBand << ',' << a.peerWrongOutsideBand << '\n';
}

/// What `bench_narrow --help` says first.
constexpr const char* kAbout =
    R"(bench_narrow: ns per pair test, ours (robust = collides on placed colliders, collidesWith =
the checked entry, batch = collideBatch, legacy) against FCL and Bullet, on streamed shuffled
pair sets (obb-obb, sphere-obb, aabb-obb, capsule-obb x random, separated, overlapping,
near_parallel, sheared = ours only), plus verdict agreement judged by the exact oracle
(untimed); robust, collidesWith and batch must agree on every pair (else exit 1).
Contact rows (contact_peers.hpp): contact = fw::collision::contact, penetration = the contact of
overlapping pairs, the verdict alone for separated ones (fw::collision::penetration), manifold =
contactManifold (box pairs), penetration_manifold = the manifold of overlapping pairs, the
verdict alone for separated ones (penetrationManifold: what Bullet's detector answers), bullet_contact = btBoxBoxDetector's manifold kept (box pairs),
fcl_contact = FCL/libccd capsule-box contact.
Benchmark names: narrow/<pair type>/<set>/<implementation>.)";

}  // namespace

int main(int argc, char** argv) {
  const bench::Flags flags(argc, argv, kAbout,
                           {{"pairs", "pairs per set (default 262144 = 2^18, ~64 MB of colliders per set)"},
                            {"quick", "tiny sets (4096 pairs) and short runs: the smoke test", true},
                            {"seed", "seed of the pair sets (default 1)"},
                            {"types",
                             "pair types to run, comma-separated (default all: obb-obb,sphere-obb,"
                             "aabb-obb,capsule-obb,hull-hull)"},
                            {"agreement_out", "write the agreement table (CSV) here"},
                            {"disagreements_out", "write every disagreement (JSON lines, with the case) here"}});
  const int status = bench::guarded("bench_narrow", [&] {
    const bool quick = flags.has("quick");
    const std::size_t count = flags.number("pairs", quick ? 4096 : (1u << 18));
    const std::uint64_t seed = flags.number("seed", 1);
    std::unique_ptr<std::ofstream> details;
    if (const std::string path = flags.value("disagreements_out", ""); !path.empty()) {
      details = std::make_unique<std::ofstream>(path);
      if (!*details) throw fw::Error("--disagreements_out=" + path + ": cannot open for writing");
    }

    const std::string types = "," + flags.value("types", "") + ",";
    for (std::size_t at = 1; at < types.size(); at = types.find(',', at) + 1) {  // every name must be a pair type
      const std::string name = types.substr(at, types.find(',', at) - at);
      bool known = name.empty() && types == ",,";
      for (int t = 0; t < bench::kPairTypeCount; ++t) known |= name == bench::pairTypeName(static_cast<PairType>(t));
      if (!known)
        throw fw::Error("--types: unknown pair type '" + name +
                        "' (expected obb-obb, sphere-obb, aabb-obb, capsule-obb or hull-hull)");
    }
    std::vector<std::unique_ptr<SetData>> sets;
    for (int t = 0; t < bench::kPairTypeCount; ++t) {
      const std::string name(bench::pairTypeName(static_cast<PairType>(t)));
      if (types != ",," && types.find("," + name + ",") == std::string::npos) continue;
      for (int k = 0; k < bench::kPairSetCount; ++k) {
        auto s = std::make_unique<SetData>();
        s->type = static_cast<PairType>(t);
        s->set = static_cast<PairSet>(k);
        const std::string label =
            std::string(bench::pairTypeName(s->type)) + "/" + std::string(bench::pairSetName(s->set));
        // Hull pairs hold ~20 vertices a collider: an eighth as many keep the set's size alike.
        const std::size_t n = s->type == PairType::HullHull ? std::max<std::size_t>(1, count / 8) : count;
        bench::progress("generating " + label + " (" + std::to_string(n) + " pairs), converting, checking verdicts");
        s->pairs = bench::makePairSet(s->type, s->set, n, seed);
        addRows(*s);
        checkAgreement(*s, details.get());
        for (const auto& [peer, a] : s->agreement)
          bench::progress("  " + label + " " + peer + ": " + std::to_string(a.disagree) + " of " +
                          std::to_string(a.pairs) + " differ from robust (oracle sides with robust on " +
                          std::to_string(a.oracleWithRobust) + ", in band " + std::to_string(a.inBand) + ")");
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
      const std::string prefix =
          "narrow/" + std::string(bench::pairTypeName(s.type)) + "/" + std::string(bench::pairSetName(s.set)) + "/";
      const double collideFraction =
          static_cast<double>(s.agreement["contact"].robustCollide) / static_cast<double>(s.pairs.size());
      for (const Row& row : s.rows) {
        const Agreement* a = row.name == "robust" ? nullptr : &s.agreement[row.name];
        benchmark::internal::Benchmark* b =
            benchmark::RegisterBenchmark((prefix + row.name).c_str(), [&row, a, collideFraction](benchmark::State& st) {
              row.time(st);
              st.counters["collide_fraction"] = collideFraction;
              if (a != nullptr) {
                st.counters["disagree"] = static_cast<double>(a->disagree);
                st.counters["peer_wrong_outside_band"] = static_cast<double>(a->peerWrongOutsideBand);
                st.counters["robust_wrong_outside_band"] = static_cast<double>(a->robustWrongOutsideBand);
              }
            });
        b->Unit(benchmark::kNanosecond)->MeasureProcessCPUTime();
        b->MinTime(quick ? 0.002 : 0.3);  // 0.3 s: ~1.5M tests, the whole buffer several times
      }
    }
    bench::runBenchmarks();
  });
  if (status != 0) return status;
  return bench::failureCount() == 0 ? 0 : 1;
}
