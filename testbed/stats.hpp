// The counters of a judging run: what `collide --stats` prints, `--stats-json` writes and
// `testbed merge-stats` adds up (docs/commands.md, "collide output"). Every number is a count,
// so the stats of the shards of a run (`collide --shard I/N`) merge into exactly the single run's.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace testbed {

/// What one implementation did with a group of cases (a pair type, a family, or all of them).
struct Counts {
  std::uint64_t cases = 0;          ///< cases in the group
  std::uint64_t answered = 0;       ///< answered collides or separate
  std::uint64_t unsupported = 0;    ///< the plug-in does not handle the pair type (never wrong)
  std::uint64_t failed = 0;         ///< crash, hang or garbage (counted as wrong)
  std::uint64_t falsePositive = 0;  ///< collides where the oracle says separate, outside the band
  std::uint64_t falseNegative = 0;  ///< separate where the oracle says collides, outside the band
  std::uint64_t inBand = 0;         ///< answered cases in the band (any answer accepted)
  std::uint64_t inBandExact = 0;    ///< of those, the oracle's exact verdict (how tight the collider is)

  /// Wrong answers: false positives, false negatives and failures.
  [[nodiscard]] std::uint64_t wrong() const { return falsePositive + falseNegative + failed; }
  /// Adds `other` member by member.
  void add(const Counts& other);
};

/// One implementation's counters.
struct ImplStats {
  std::string name;                           ///< as in the result lines
  Counts total;                               ///< over every case
  std::map<std::string, Counts> byPair;       ///< per pair type ("obb-obb")
  std::map<std::string, Counts> byFamily;     ///< per family ("(none)" when a case has none)
  std::uint64_t onlyWrong = 0;                ///< cases where it alone is wrong
  std::vector<std::uint64_t> onlyWrongCases;  ///< the first kListed of those case indices, ascending
};

/// The counters of a whole run.
struct Stats {
  static constexpr std::size_t kListed = 20;  ///< case indices listed per "exactly one wrong" line
  std::uint64_t cases = 0;                    ///< cases judged
  std::uint64_t wrongCases = 0;               ///< cases some implementation got wrong
  std::uint64_t inBand = 0;                   ///< cases the oracle puts in the band
  std::uint64_t failedCases = 0;              ///< cases some implementation failed on
  std::vector<ImplStats> impls;               ///< in --impl order
};

/// The stats as JSON (the --stats-json file).
[[nodiscard]] nlohmann::ordered_json statsToJson(const Stats& stats);
/// Reads --stats-json's JSON back; throws UsageError "SOURCE: /path: expected ..." on anything else.
[[nodiscard]] Stats statsFromJson(const nlohmann::json& j, const std::string& source);
/// Adds `from` to `into` (the same implementations, in the same order; else UsageError naming `source`).
void mergeStats(Stats& into, const Stats& from, const std::string& source);
/// The --stats tables on stdout.
void printStats(const Stats& stats);
/// Writes statsToJson to `path` (UsageError naming the option when it cannot).
void writeStatsJson(const Stats& stats, const std::string& path);

/// j[key] as a count; UsageError "PATH/KEY: expected a count (an integer >= 0)" otherwise (the
/// readers of verdict and contact stats files).
[[nodiscard]] std::uint64_t countAt(const nlohmann::json& j, const char* key, const std::string& path);
/// Writes `j` (indented by 1) and a newline to `path`: a --stats-json file (UsageError naming the
/// option when it cannot).
void writeStatsFile(const nlohmann::ordered_json& j, const std::string& path);

}  // namespace testbed
