// The differential run (`testbed collide --impl ... [--oracle cgal] [--stats] [--shrink] [--regress]`:
// every implementation on every case, against the exact oracle) and the plug-in narrow phase of
// `testbed pairs`: the parts of those commands that know about several implementations, plug-ins,
// failures and shrinking (collide.cpp and pairs.cpp only parse their command lines and read their
// files).
//
// Output of collide (docs/commands.md): one line per case, then the summary line "N cases, M wrong,
// K in band", last. With one --impl the lines are as they always were: "i collides|separate
// [oracle=... [in-band] [WRONG]]", or {"index": i, "collides": b, ...} with --json. With several,
// "i NAME=collides NAME=separate ... [oracle=...] [WRONG: NAME ...]", or with --json "collides" and
// "wrong" become objects keyed by implementation name. A case an implementation failed on (a
// plug-in's crash, hang or garbage answer) shows "NAME=FAILED(crash)" / null, is reported on stderr
// with the case itself, and counts as wrong. A case a plug-in does not support shows "unsupported"
// and never counts as wrong. With several implementations, M counts the cases at least one of them
// got wrong, and a line "NAME: W wrong, F failed, U unsupported" per implementation precedes the
// summary. Exit 0; 1 when M > 0 or any case failed; 2 on bad input (a plug-in that does not load or
// has another ABI version is bad input, reported before any case runs).
// --shrink / --regress (with --oracle) shrink every wrong case of every implementation with
// fw::differential::shrinkCase: a wrong verdict to a smaller case with the same wrong verdict
// outside the band, a crash or garbage answer to a smaller case with the same failure (hangs are not
// shrunk). Each shrunk case is written once, with "impl", "answer" and "source_index" keys added.
#pragma once

#include "fw/cases/cases.hpp"
#include "fw/collision/collider.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace testbed {

/// What `collide` asks of the differential run.
struct DifferentialOptions {
  std::vector<std::string> impls{"robust"};       ///< --impl values, in order
  bool oracle = false;                            ///< --oracle cgal
  bool json = false;                              ///< --json
  bool stats = false;                             ///< --stats
  std::optional<std::string> statsJson;           ///< --stats-json FILE
  bool onlyWrong = false;                         ///< --only-wrong: result lines of wrong cases only
  std::size_t firstIndex = 0;                     ///< the first case's index in the whole run (--shard)
  bool checkRegressions = false;                  ///< --check-regressions: exit by the lines' "impl" expectations
  std::optional<std::string> shrink;              ///< --shrink OUT.jsonl
  std::optional<std::string> regress;             ///< --regress FILE.jsonl
  std::chrono::milliseconds pluginTimeout{2000};  ///< --plugin-timeout-ms
};

/// Runs every case through every implementation (and the oracle); prints, shrinks; the exit status.
/// The caller has checked that --stats, --stats-json, --only-wrong, --shrink and --regress come with --oracle.
[[nodiscard]] int runDifferential(const std::vector<fw::cases::Case>& cases, const DifferentialOptions& options);

/// The colliding pairs among `shapes` with the narrow phase of a plug-in ("plugin:PATH"): candidate
/// pairs from the same BVH as the built-in path (fw::collision::BroadPhase, pruned by its node and
/// leaf bounds), each answered by the plug-in in its worker. Prints like `pairs`; exit 1 when the
/// plug-in failed on or did not support a candidate pair (each is reported on stderr).
[[nodiscard]] int pluginPairs(const std::vector<fw::collision::Collider>& shapes, const std::string& impl, bool json,
                              std::chrono::milliseconds timeout);

/// The --impl check: "robust", "legacy" or "plugin:PATH", each with an optional "NAME=" alias.
[[nodiscard]] CLI::Validator implValidator();

}  // namespace testbed
