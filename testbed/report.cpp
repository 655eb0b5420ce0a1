// `testbed report [--out DIR] [--quick] [--baseline OLD.json] [--impl plugin:PATH.so]...`: the main
// job. Runs every reference check of the project in process, section by section (report_model.hpp:
// render, collide, bvh, lights, bench, samples), with a progress bar and the time left on stderr,
// and writes DIR/index.html (one self-contained page, rewritten atomically after every section so
// that it can be watched) and DIR/results.json. docs/report.md describes the page and the file.
// Exit 0 when every check passes, 1 when one fails, 2 on bad input (or a section that could not run).
#include <sys/utsname.h>
#include <unistd.h>
#include <vulkan/vulkan.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "command.hpp"
#include "differential.hpp"
#include "fw/base/error.hpp"
#include "fw/core/context.hpp"
#include "fw/plugin/plugin_implementation.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/scene.hpp"
#include "options.hpp"
#include "report_html.hpp"
#include "report_model.hpp"

namespace {

namespace fs = std::filesystem;
namespace rp = testbed::report;

/// The command line of `testbed report`.
struct ReportArgs {
  rp::Settings settings;
  std::string out = "out/report";
  std::optional<std::string> baseline;
  std::vector<std::string> sections;
  double budgetMb = 20.0;
};

/// The first line of `program`'s output, without the newline ("" when it fails).
std::string firstLine(const std::string& command) {
  const rp::ProgramRun run = rp::runProgram(command + " 2>/dev/null");
  if (run.status != 0) return {};
  return run.output.substr(0, run.output.find('\n'));
}

/// The device and driver the render checks run on ("none: why" when there is no Vulkan device).
void deviceInfo(rp::Environment& env, const std::string& device) {
  try {
    fw::core::ContextOptions options;
    options.deviceName = device;
    const fw::core::Context context(options);
    env.device = context.deviceName();
    VkPhysicalDeviceDriverProperties driver{};
    driver.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES;
    VkPhysicalDeviceProperties2 properties{};
    properties.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
    properties.pNext = &driver;
    vkGetPhysicalDeviceProperties2(context.physicalDevice(), &properties);
    env.driver = std::string(driver.driverName) + " " + driver.driverInfo;
  } catch (const std::exception& e) {
    env.device = std::string("none: ") + e.what();
  }
}

/// The machine, the build and the tree the report describes.
rp::Environment environment(const rp::Settings& settings) {
  rp::Environment env;
  deviceInfo(env, settings.device);
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) == 0) {
      env.cpu = line.substr(line.find(':') + 2);
      break;
    }
  }
  env.cores = std::thread::hardware_concurrency();
  std::ifstream("/proc/loadavg") >> env.loadAverage;
  const std::string git = "git -C " + rp::shellQuote(settings.sourceDir.string());
  env.commit = firstLine(git + " rev-parse --short HEAD");
  if (env.commit.empty()) env.commit = "unknown (not a git checkout)";
  env.dirty = !rp::runProgram(git + " status --porcelain --untracked-files=no 2>/dev/null").output.empty();
  env.buildType = TESTBED_BUILD_TYPE;
  if (env.buildType.empty()) env.buildType = "(none)";
  utsname name{};
  if (uname(&name) == 0) env.host = std::string(name.nodename) + " (" + name.sysname + " " + name.release + ")";
  const std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S UTC", std::gmtime(&now));
  env.started = text;
  return env;
}

/// Checks what can be checked before anything runs: the plug-ins load, the baseline reads.
void checkInputs(const ReportArgs& args) {
  for (const std::string& spec : args.settings.impls) {
    try {
      (void)fw::plugin::makeImplementation(spec);
    } catch (const fw::Error& e) {
      throw testbed::UsageError("--impl " + spec + ": " + e.what());
    }
  }
  if (args.baseline) {
    std::ifstream in(*args.baseline);
    if (!in || nlohmann::json::parse(in, nullptr, false).is_discarded())
      throw testbed::UsageError("--baseline: " + *args.baseline + " is not a readable JSON file");
  }
  for (const std::string& scene : args.settings.scenes)
    if (!fs::is_regular_file(scene)) throw testbed::UsageError("--scene: no such file " + scene);
}

/// Writes the page and results.json as they are now.
void writeFiles(const rp::Report& report, const ReportArgs& args, rp::UriCache& cache) {
  const fs::path out = args.settings.out;
  rp::writeAtomically(out / "results.json", rp::toJson(report).dump(1) + "\n");
  rp::writeAtomically(out / "index.html",
                      rp::renderPage(report, static_cast<std::size_t>(args.budgetMb * 1024 * 1024), cache));
}

int runReport(const ReportArgs& args0) {
  ReportArgs args = args0;
  rp::Settings& settings = args.settings;
  settings.out = fs::absolute(args.out);
  settings.sourceDir = TESTBED_SOURCE_DIR;
  settings.testbed = fs::canonical("/proc/self/exe");
  settings.buildDir = settings.testbed.parent_path().parent_path();
  checkInputs(args);
  fs::create_directories(settings.out);

  std::vector<rp::SectionRunner> runners;
  for (auto make : {&rp::renderSection, &rp::collideSection, &rp::bvhSection, &rp::lightsSection, &rp::benchSection,
                    &rp::samplesSection, &rp::debuggerSection}) {
    rp::SectionRunner r = make();
    if (args.sections.empty() || std::find(args.sections.begin(), args.sections.end(), r.id) != args.sections.end())
      runners.push_back(std::move(r));
  }
  std::size_t units = 0;
  for (const auto& r : runners) units += r.plan(settings);
  rp::Progress progress(units);
  rp::Report report;
  report.quick = settings.quick;
  report.command = "testbed report" + std::string(settings.quick ? " --quick" : "") + " --out " + args.out;
  report.environment = environment(settings);
  for (const auto& r : runners) report.pending.push_back(r.title);
  rp::UriCache cache;
  writeFiles(report, args, cache);
  std::fprintf(stderr, "report: %s; watch %s\n", report.environment.device.c_str(),
               (settings.out / "index.html").c_str());
  for (const auto& r : runners) {
    const double start = progress.elapsed();
    rp::Section section;
    try {
      section = r.run(settings, progress);
    } catch (const std::exception& e) {
      section.error = e.what();
      std::fprintf(stderr, "\nreport: section %s could not run: %s\n", r.id.c_str(), e.what());
    }
    section.id = r.id;
    section.title = r.title;
    section.seconds = progress.elapsed() - start;
    report.sections.push_back(std::move(section));
    report.pending.erase(report.pending.begin());
    report.seconds = progress.elapsed();
    report.finished = report.pending.empty();
    if (report.finished && args.baseline) report.baseline = rp::compareBaseline(rp::toJson(report), *args.baseline);
    writeFiles(report, args, cache);
  }
  progress.finish();
  const rp::Totals t = rp::totals(report);
  std::printf("report: %s: %zu pass, %zu fail, %zu known, %zu skipped in %.0f s on %s\n",
              t.fail || t.errors ? "FAIL" : "PASS", t.pass, t.fail, t.known, t.skipped, report.seconds,
              report.environment.device.c_str());
  if (report.baseline) {
    const rp::BaselineDiff& b = *report.baseline;
    std::printf("against %s: %zu regressions, %zu fixes, %zu new, %zu removed\n", b.file.c_str(), b.regressions.size(),
                b.fixes.size(), b.added.size(), b.removed.size());
  }
  std::printf("page: %s\n", (settings.out / "index.html").c_str());
  if (t.errors) return testbed::kExitBadInput;
  return t.fail ? testbed::kExitCheckFailed : testbed::kExitOk;
}

/// `testbed report`: its line in `testbed --help` and its own --help.
const testbed::CommandText kHelp{
    "report", "the main job: every reference check and the benchmarks as one offline page",
    "[--out DIR] [--quick] [--baseline OLD.json] [--impl plugin:PATH.so]... [--sections S,...] [options]",
    R"(Runs every check of the project and writes DIR/index.html, one self-contained page (no network,
opens from file://, complete without JavaScript), and DIR/results.json beside it. Sections:
render (check-render of every shipped scene in every built mode and view), collide (robust,
legacy and every --impl against the exact oracle on generated cases, the worst failures shrunk
and drawn), bvh (the BVH against Embree: pairs and rays), lights (lighting cost against light
count per mode), bench (bench_narrow and bench_broad --quick: ratios against FCL, Bullet, Embree),
samples (each built examples/<name> program, 3 frames offscreen), debugger (the collider
wireframes over every mode, one line mask for all, the step's contacts against the exact
oracle, for every scene with colliders). The page is rewritten after
every section; progress and the time left go to stderr. --quick runs a reduced size (the page
says which). Exit 0 when every check passes, 1 when one fails, 2 on bad input. docs/report.md.)"};

}  // namespace

void testbed::addReportCommand(CLI::App& program, int& exitStatus) {
  const auto [cmd, args] = addCommand(program, kHelp, exitStatus, &runReport);
  rp::Settings& s = args->settings;
  cmd->add_option("--out", args->out, "the report folder")->type_name("DIR")->capture_default_str();
  cmd->add_flag("--quick", s.quick, "reduced sizes and counts (under 5 minutes on 2 cores on lavapipe)");
  cmd->add_option("--baseline", args->baseline, "list regressions, fixes, new and removed checks against it")
      ->type_name("OLD.json");
  cmd->add_option("--impl", s.impls, "another implementation beside robust and legacy (repeatable)")
      ->type_name("plugin:PATH.so")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->check(implValidator());
  cmd->add_option("--sections", args->sections, "only these sections")
      ->type_name("S,...")
      ->delimiter(',')
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->check(CLI::IsMember({"render", "collide", "bvh", "lights", "bench", "samples", "debugger"}));
  cmd->add_option("--scene", s.scenes, "render: only this scene (repeatable)")
      ->type_name("SCENE.json")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--modes", s.modes, "render: only these modes")
      ->type_name("M,...")
      ->delimiter(',')
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->check(CLI::IsMember(fw::render::builtRenderModes()));
  cmd->add_option("--views", s.views, "render: only these views")
      ->type_name("V,...")
      ->delimiter(',')
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->check(CLI::IsMember(fw::scene::viewNames()));
  cmd->add_option("--width", s.width, "render: image width (default 333, --quick 128)")->check(CLI::Range(1, 4096));
  cmd->add_option("--height", s.height, "render: image height (default 217, --quick 96)")->check(CLI::Range(1, 4096));
  cmd->add_option("--cases", s.cases, "collide: generated cases (default 20000, --quick 2000)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{10'000'000}));
  cmd->add_option("--objects", s.objects, "bvh: objects (default 20000, --quick 2000)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{10'000'000}));
  cmd->add_option("--rays", s.rays, "bvh: rays (default 100000, --quick 5000)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{100'000'000}));
  addSeedOption(*cmd, s.seed, "seeds the generated cases and the BVH scene");
  cmd->add_option("--device", s.device, "the Vulkan device whose name contains NAME")->type_name("NAME");
  cmd->add_option("--budget-mb", args->budgetMb, "the page's size budget; passing images are downscaled to fit")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
}
