#include "fw/sample/sample_main.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <optional>

#include "fw/base/error.hpp"
#include "fw/render/renderer.hpp"
#include "fw/sample/catalog.hpp"
#include "fw/scene/png.hpp"

namespace fw::sample {

namespace {

constexpr int kExitOk = 0;
constexpr int kExitValidation = 1;
constexpr int kExitBadInput = 2;

bool haveDisplay() {
  const char* x11 = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  return (x11 != nullptr && *x11 != '\0') || (wayland != nullptr && *wayland != '\0');
}

/// Prints the benchmark report and writes its JSON where --json says.
void reportBenchmark(const core::BaseProject& project, const core::RunOptions& options) {
  const core::BenchmarkReport report = project.benchmarkReport();
  std::printf("%s", report.text().c_str());
  if (options.benchmarkJson.empty()) return;
  std::ofstream out(options.benchmarkJson, std::ios::binary);
  out << report.json();
  if (!out) throw Error(options.benchmarkJson.string() + ": cannot write the benchmark report");
}

int runParsed(const SampleInfo& info, const core::RunOptions& options, const SampleFactory& make) {
  if (!options.offscreen && !haveDisplay()) {
    std::fprintf(stderr,
                 "%s: no display (neither DISPLAY nor WAYLAND_DISPLAY is set): the sample opens a window; pass "
                 "--offscreen, or run it under a virtual X server: xvfb-run -a %s ...\n",
                 info.name.c_str(), info.name.c_str());
    return kExitBadInput;
  }
  const std::unique_ptr<core::BaseProject> project = make();
  project->run(options);
  if (!options.out.empty()) writeLastFrame(*project, options.out.string());
  if (options.benchmark) reportBenchmark(*project, options);
  const std::uint32_t messages = project->context().validationMessageCount();
  std::printf("%s: %llu frames on %s, %u validation message(s)\n", info.name.c_str(),
              static_cast<unsigned long long>(project->frameCount()), project->context().deviceName().c_str(),
              messages);
  return messages > 0 ? kExitValidation : kExitOk;
}

}  // namespace

void writeLastFrame(const core::BaseProject& project, const std::string& file) {
  const VkExtent2D extent = project.extent();
  if (project.lastFrame().empty()) throw Error(file + ": no frame to write (--out needs --offscreen)");
  fw::scene::writePng(file, static_cast<int>(extent.width), static_cast<int>(extent.height), project.lastFrame());
}

int runSample(int argc, char** argv, const SampleInfo& info, const SampleFactory& make) {
  std::optional<core::RunOptions> options;
  try {
    const SampleEntry& entry = catalogEntry(info.name);
    options = core::parseRunOptions(argc, argv,
                                    {entry.name + ": " + entry.teaches, info.keys, fw::render::builtRenderModes()});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", info.name.c_str(), e.what());
    return kExitBadInput;
  }
  if (!options) return kExitOk;  // --help
  try {
    return runParsed(info, *options, make);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", info.name.c_str(), e.what());
    return kExitBadInput;
  }
}

}  // namespace fw::sample
