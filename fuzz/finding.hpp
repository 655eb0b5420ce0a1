// What a fuzz target reports, and how (docs/commands.md, "Fuzzing"). Under libFuzzer a finding
// prints and aborts (the crash is libFuzzer's finding; FUZZ_FINDINGS=FILE.jsonl also appends its
// case line there first); under the replay driver (fuzz/replay_main.cpp) report() throws the
// Finding, and the driver prints it with the input that found it and stops or, with --keep-going,
// counts it and goes on.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace fuzz {

/// One finding of a fuzz target.
struct Finding {
  std::string what;      ///< what went wrong, one line ("robust 1, oracle 0 outside the band")
  std::string caseLine;  ///< the case line that reproduces it in `testbed collide --cases` ("" if none)
  std::string details;   ///< more lines to print with it (a shapes file), may be ""
};

/// What the replay driver needs to know of the target it is linked with.
struct TargetInfo {
  const char* name;     ///< the libFuzzer binary's name ("fuzz_sat")
  const char* summary;  ///< one line for --help
  /// The case line an input decodes to (nullopt: an invalid pair, or the target has no case lines).
  std::optional<std::string> (*caseOf)(std::span<const std::uint8_t> input) = nullptr;
};

/// Defined by each target.
[[nodiscard]] const TargetInfo& targetInfo();

/// Reports a finding: prints it on stderr and aborts, or throws it when throwFindings(true).
[[noreturn]] void report(const Finding& finding);

/// The replay driver's switch: report() throws the Finding instead of aborting.
void throwFindings(bool on);

}  // namespace fuzz
