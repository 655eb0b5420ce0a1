// fw::sample::runSample: the main() of every sample in examples/, so that a sample's main.cpp holds
// only its lesson. It parses the flags of docs/samples.md (core::parseRunOptions, --mode limited to
// the built render modes), runs the BaseProject, writes --out as a PNG, prints the --benchmark
// report (and writes it with --json), and turns the outcome into the exit code:
//   0 done; 1 the validation layer reported messages; 2 bad input (the message names the flag or file)
//   or no display for a window (run it under xvfb-run -a, or pass --offscreen).
//
//   class MySample : public fw::core::BaseProject { ... };
//   FW_SAMPLE_MAIN(MySample, "my_sample", "keys: ...")
//
// Tests compile a sample's main.cpp into their own program with FW_SAMPLE_NO_MAIN defined, which
// drops its main() and keeps the class for them to drive frame by frame.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "fw/core/base_project.hpp"

namespace fw::sample {

/// What a sample tells runSample about itself.
struct SampleInfo {
  std::string name;  ///< its catalogue name (fw::sample::catalog), e.g. "deferred_shading"
  std::string keys;  ///< its keys, one per line, for --help
};

/// Makes a fresh sample object.
using SampleFactory = std::function<std::unique_ptr<core::BaseProject>()>;

/// Parses the flags, runs the sample made by `make`, writes what the flags ask for; returns the exit code.
[[nodiscard]] int runSample(int argc, char** argv, const SampleInfo& info, const SampleFactory& make);

/// The PNG of --out: `project`'s last frame (after run) at its extent, to `file`.
void writeLastFrame(const core::BaseProject& project, const std::string& file);

}  // namespace fw::sample

#ifdef FW_SAMPLE_NO_MAIN
#define FW_SAMPLE_MAIN(Sample, name, keys)
#else
/// Defines main() for sample class `Sample` (catalogue name `name`, key help `keys`).
#define FW_SAMPLE_MAIN(Sample, name, keys)                                                             \
  int main(int argc, char** argv) {                                                                    \
    return fw::sample::runSample(argc, argv, {name, keys}, [] { return std::make_unique<Sample>(); }); \
  }
#endif
