// `testbed collide --contacts`: one implementation's contact (depth, normal, witness points or
// distance) per case - robust's, or a plug-in's testbed_contact (ABI 2) - judged by the exact
// contact oracle with --oracle cgal, its wrong cases shrunk with --shrink / --regress
// (docs/commands.md, "collide --contacts").
#pragma once

#include "fw/cases/cases.hpp"

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace testbed {

/// The options of a contacts run.
struct ContactOptions {
  bool oracle = false;                            ///< --oracle cgal: judge every contact
  bool json = false;                              ///< --json: one JSON object per result line
  bool stats = false;                             ///< --stats: the largest errors by pair type and family
  bool onlyWrong = false;                         ///< --only-wrong: result lines of wrong cases only
  std::size_t firstIndex = 0;                     ///< the first case's index in the whole run (--shard)
  std::string impl = "robust";                    ///< --impl: robust or [NAME=]plugin:PATH.so
  std::chrono::milliseconds pluginTimeout{2000};  ///< --plugin-timeout-ms
  std::optional<std::string> shrink;              ///< --shrink OUT.jsonl: the wrong cases shrunk
  std::optional<std::string> regress;             ///< --regress FILE.jsonl: appended there (new ones)
  std::optional<std::string> statsJson;           ///< --stats-json F.json: the stats for merge-stats
  bool manifold = false;                          ///< --manifold: robust's manifolds, judged with the oracle
};

/// Prints one result line per case (and the stats), then "N cases, M wrong, K in band"; the exit
/// status (1 when a contact is wrong outside the band or the implementation failed on a case; 2
/// when it has no contacts). Unsupported cases are counted apart, never wrong.
[[nodiscard]] int runContacts(const std::vector<fw::cases::Case>& cases, const ContactOptions& options);

}  // namespace testbed
