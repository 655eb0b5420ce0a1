// The report's samples section: every sample program that is built (examples/<name>/, built as
// <build>/examples/<name>/<name>) runs a few frames offscreen (`--offscreen --frames 3 --out
// DIR/samples/<name>.png`, the flags every fw::core::BaseProject sample shares) and its last frame
// is shown. A sample passes when it exits 0 and its PNG decodes. examples/plugins/ holds collider
// plug-ins, not samples. No sample built yet: the section says so and checks nothing.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "fw/scene/image_file.hpp"
#include "report_model.hpp"

namespace testbed::report {
namespace {

namespace fs = std::filesystem;

/// Each sample folder's built program (name, path), sorted by name; folders without one are left out.
std::vector<std::pair<std::string, fs::path>> builtSamples(const Settings& settings) {
  std::vector<std::pair<std::string, fs::path>> out;
  const fs::path source = settings.sourceDir / "examples";
  if (!fs::is_directory(source)) return out;
  for (const auto& entry : fs::directory_iterator(source)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_directory() || name == "plugins") continue;
    const fs::path program = settings.buildDir / "examples" / name / name;
    if (fs::is_regular_file(program)) out.emplace_back(name, program);
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// One sample: a few frames offscreen, its last frame as the card's picture.
Card runSample(const std::string& name, const fs::path& program, const Settings& settings) {
  const fs::path dir = settings.out / "samples";
  fs::create_directories(dir);
  const fs::path png = dir / (name + ".png"), log = dir / (name + ".log");
  fs::remove(png);
  Card card;
  card.id = "samples/" + name;
  card.title = name + ": 3 frames offscreen";
  card.command = shellQuote(program.string()) + " --offscreen --frames 3 --out " + shellQuote(png.string());
  const ProgramRun run = runProgram("timeout 300 " + card.command + " >" + shellQuote(log.string()) + " 2>&1");
  fw::scene::DecodedImage image = fw::scene::decodeImage(png);
  const bool decoded = image.failure.empty() && image.width > 0;
  card.status = run.status == 0 && decoded ? Status::Pass : Status::Fail;
  card.summary = "exit status " + std::to_string(run.status) +
                 (decoded ? ", last frame " + std::to_string(image.width) + "x" + std::to_string(image.height)
                          : ", no readable frame at " + png.string() + " (" + image.failure + ")") +
                 "; its log: " + log.string();
  if (decoded) card.picture = fw::scene::Image8{image.width, image.height, std::move(image.rgba)};
  card.metrics = {{"exit_status", run.status}};
  return card;
}

Section runSamples(const Settings& settings, Progress& progress) {
  Section section;
  const auto samples = builtSamples(settings);
  section.note = samples.empty() ? "no samples built yet (examples/<name>/ programs built as "
                                   "<build>/examples/<name>/<name>): nothing to run"
                                 : std::to_string(samples.size()) + " samples, each --offscreen --frames 3";
  for (const auto& [name, program] : samples) {
    section.cards.push_back(runSample(name, program, settings));
    progress.step("sample " + name);
  }
  return section;
}

}  // namespace

SectionRunner samplesSection() {
  return {"samples", "Samples: a few frames of each, offscreen",
          [](const Settings& s) { return builtSamples(s).size(); }, &runSamples};
}

}  // namespace testbed::report
