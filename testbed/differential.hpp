// The differential run (`testbed collide --impl ... [--oracle cgal] [--stats] [--shrink] [--regress]`:
// every implementation on every case, against the exact oracle) and the list of implementations
// that `testbed pairs` uses too: the parts of collide that know about several implementations,
// plug-ins, failures and shrinking (collide.cpp parses its command line and reads its files; the
// counters are stats.hpp's).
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
// shrunk). Each shrunk case is written once, with "impl", "impl_spec", "answer" and "source_index"
// keys added; --check-regressions replays such a file against the implementations its "impl" names.
#pragma once

#include "fw/cases/cases.hpp"
#include "fw/collision/collider.hpp"
#include "fw/differential/implementation.hpp"
#include "fw/differential/shrink.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json_fwd.hpp>

#include <chrono>
#include <memory>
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

/// The implementations under test, in --impl order (UsageError when one cannot be used or a name
/// is given twice); a plug-in is started in its worker at once.
using Impls = std::vector<std::unique_ptr<fw::differential::Implementation>>;
[[nodiscard]] Impls makeImpls(const std::vector<std::string>& specs, std::chrono::milliseconds timeout);

/// The --impl check: "robust", "legacy" or "plugin:PATH", each with an optional "NAME=" alias.
[[nodiscard]] CLI::Validator implValidator();

/// The case as a line of the case format, with `extra`'s members (ignored by readers: "impl",
/// "answer", ...) before the last '}'.
[[nodiscard]] std::string caseLine(const fw::cases::Case& c, const nlohmann::ordered_json& extra);
/// The stderr line of one shrink: the case's index, who answered what, its size before and after.
void reportShrink(std::size_t index, const std::string& impl, const std::string& answer,
                  const fw::cases::Case& original, const fw::differential::ShrinkResult& r);
/// Writes shrunk case lines to `path` (--shrink).
void writeShrunk(const std::vector<std::string>& lines, const std::string& path);
/// Appends to the regression file `path` (--regress) the lines whose case it does not hold yet
/// (compared as cases, without the extra keys).
void appendRegressions(const std::vector<std::string>& lines, const std::string& path);

}  // namespace testbed
