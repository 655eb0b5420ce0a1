// `testbed samples`: lists the samples of examples/ (fw::sample::catalog): each one's name, what it
// teaches and the command that runs it (docs/samples.md has their flags and keys).
#include <cstdio>
#include <string>

#include "command.hpp"
#include "fw/sample/catalog.hpp"

namespace {

/// The command line of `testbed samples` (no options).
struct SamplesArgs {};

int runSamples(const SamplesArgs& /*args*/) {
  for (const fw::sample::SampleEntry& s : fw::sample::catalog()) {
    std::printf(
        "%s\n  teaches: %s\n  run:     %s            (a window)\n           %s --offscreen --frames 60 "
        "--out last.png\n",
        s.name.c_str(), s.teaches.c_str(), s.command.c_str(), s.command.c_str());
  }
  std::printf(
      "%zu samples; each takes --help, --offscreen, --frames, --out, --input, --mode, --benchmark "
      "(docs/samples.md)\n",
      fw::sample::catalog().size());
  return testbed::kExitOk;
}

/// `testbed samples`: its line in `testbed --help` and its own --help.
const testbed::CommandText kHelp{"samples", "lists the sample programs of examples/ and how to run them",
                                 "(no options)",
                                 R"(Lists every sample of examples/: its name, what it teaches and the command that
runs it from the repository root after a release build. Every sample opens a window by default and
takes the same flags (docs/samples.md).)"};

}  // namespace

void testbed::addSamplesCommand(CLI::App& program, int& exitStatus) {
  (void)addCommand(program, kHelp, exitStatus, &runSamples);
}
