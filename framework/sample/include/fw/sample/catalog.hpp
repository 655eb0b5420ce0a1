// fw::sample::catalog: the samples of examples/, what each teaches and the command that runs it
// (`testbed samples`, each sample's --help, docs/samples.md).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace fw::sample {

/// One sample of examples/.
struct SampleEntry {
  std::string name;     ///< its folder under examples/ and its program's name
  std::string teaches;  ///< what it teaches, one sentence
  std::string command;  ///< how to run it from the repository root after a release build
};

/// Every sample built so far, in the order a student reads them.
[[nodiscard]] const std::vector<SampleEntry>& catalog();
/// The entry named `name`; throws fw::Error listing the names if there is none.
[[nodiscard]] const SampleEntry& catalogEntry(std::string_view name);

}  // namespace fw::sample
