// The counters of a contacts run (`collide --contacts --oracle cgal`): what --stats prints,
// --stats-json writes and `testbed merge-stats` adds up. Counts are sums and the errors are maxima,
// so the stats of a run's shards (`--shard I/N`) merge into exactly the single run's
// (docs/commands.md, "collide --contacts").
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <map>
#include <string>

namespace oracle::cgal {
struct ContactJudgement;
struct ManifoldJudgement;
}  // namespace oracle::cgal

namespace testbed {

/// The largest errors of one group of judged contacts (a pair type or a family), in band units.
struct ContactErrors {
  std::uint64_t cases = 0;  ///< judged contacts in the group
  std::uint64_t wrong = 0;  ///< of those, wrong outside the band
  double separation = 0.0;  ///< the largest |depth or distance error| / delta
  double normal = 0.0;      ///< the largest normal excess / delta
  double manifold = 0.0;    ///< the largest manifold excess / delta (--manifold; 0 without)

  /// Counts one judged contact.
  void add(const oracle::cgal::ContactJudgement& j);
  /// Adds another group's counts and keeps the larger errors.
  void merge(const ContactErrors& other);
};

/// The counters of a whole contacts run of one implementation.
struct ContactStats {
  std::string impl;                               ///< the implementation's name
  std::uint64_t cases = 0;                        ///< cases in the run
  std::uint64_t wrong = 0;                        ///< wrong outside the band, failures included
  std::uint64_t inBand = 0;                       ///< judged cases the oracle puts in the band
  std::uint64_t failed = 0;                       ///< crash, hang or garbage
  std::uint64_t unsupported = 0;                  ///< pairs the implementation does not handle
  std::uint64_t manifolds = 0;                    ///< manifolds judged (--manifold)
  std::uint64_t manifoldWrong = 0;                ///< of those, wrong (the case's contact right)
  std::uint64_t unjudgedPoints = 0;               ///< manifold points the surface rule could not judge
  std::map<std::string, ContactErrors> byPair;    ///< per pair type ("obb-obb")
  std::map<std::string, ContactErrors> byFamily;  ///< per family ("(none)" when a case has none)

  /// Counts a judged manifold of a case of `pair` and `family` (a wrong one adds to `wrong` unless
  /// the case's contact was already wrong).
  void addManifold(const std::string& pair, const std::string& family, const oracle::cgal::ManifoldJudgement& j,
                   bool contactWrong);
};

/// True when `j` is the object a contacts run's --stats-json writes (its "kind" is "contacts").
[[nodiscard]] bool isContactStats(const nlohmann::json& j);
/// The stats as JSON (the --stats-json file of `collide --contacts`).
[[nodiscard]] nlohmann::ordered_json contactStatsToJson(const ContactStats& stats);
/// Reads that JSON back; UsageError "SOURCE: /path: expected ..." on anything else.
[[nodiscard]] ContactStats contactStatsFromJson(const nlohmann::json& j, const std::string& source);
/// Adds `from` to `into` (the same implementation; else UsageError naming `source`).
void mergeContactStats(ContactStats& into, const ContactStats& from, const std::string& source);
/// The --stats tables (largest errors by pair type and by family) on stdout.
void printContactStats(const ContactStats& stats);
/// Writes contactStatsToJson to `path` (UsageError naming --stats-json when it cannot).
void writeContactStatsJson(const ContactStats& stats, const std::string& path);

}  // namespace testbed
