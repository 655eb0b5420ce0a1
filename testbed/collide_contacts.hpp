// `testbed collide --contacts`: robust's contact (depth, normal, witness points or distance) per
// case, judged by the exact contact oracle with --oracle cgal (docs/commands.md, "collide --contacts").
#pragma once

#include "fw/cases/cases.hpp"

#include <cstddef>
#include <vector>

namespace testbed {

/// The options of a contacts run.
struct ContactOptions {
  bool oracle = false;         ///< --oracle cgal: judge every contact
  bool json = false;           ///< --json: one JSON object per result line
  bool stats = false;          ///< --stats: the largest errors by pair type and family
  bool onlyWrong = false;      ///< --only-wrong: result lines of wrong cases only
  std::size_t firstIndex = 0;  ///< the first case's index in the whole run (--shard)
};

/// Prints one result line per case (and the stats), then "N cases, M wrong, K in band"; the exit
/// status (1 when a contact is wrong outside the band).
[[nodiscard]] int runContacts(const std::vector<fw::cases::Case>& cases, const ContactOptions& options);

}  // namespace testbed
