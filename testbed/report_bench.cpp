// The report's speed sections. Timings are shown, never judged; the checks are those the benchmarks
// make themselves.
//  lights: the lighting sweep of `testbed bench-lights` (bench/lights), in process, fixed radius,
//          every built mode and the bare kernel; plotted as shading ms against light count, log-log.
//          Its check: the kernel's sums agree with the CPU reference.
//  bench:  the built bench_narrow and bench_broad, --quick, three repetitions interleaved at random;
//          the ratios ours / FCL, Bullet, Embree of the median CPU times, coloured only where they
//          differ from 1 by more than the run's own spread (max - min over the repetitions, relative
//          to the median, ours and the peer's added). Its checks: each program's own exit status (a
//          pair count or verdict that disagrees fails it).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "lights_bench.hpp"
#include "report_model.hpp"
#include "rows.hpp"

namespace testbed::report {
namespace {

namespace fs = std::filesystem;
namespace lights = bench::lights;

/// Progress units (about 0.1 s each, one render check) of one benchmark program.
constexpr std::size_t kBenchUnits = 35;

/// The light counts of the sweep.
std::vector<std::uint32_t> lightCounts(const Settings& s) {
  if (s.quick) return {1, 4, 16, 64, 256};
  return {1, 4, 16, 64, 256, 1024, 4096};
}

/// Progress units of the sweep (a unit: about 0.1 s, one render check), as measured on lavapipe.
std::size_t lightUnits(const Settings& s) { return lightCounts(s).size() * (s.quick ? 12 : 290); }

Section runLights(const Settings& settings, Progress& progress) {
  Section section;
  lights::Options o;
  o.modes = lights::benchModes();
  o.counts = lightCounts(settings);
  const lights::Size size = settings.quick ? lights::Size{64, 48} : lights::Size{320, 240};
  o.sizes = {size};
  o.sweeps = {"fixed-radius"};
  o.sweepsText = "fixed-radius";
  for (const std::uint32_t c : o.counts) o.countsText += (o.countsText.empty() ? "" : ",") + std::to_string(c);
  o.out = (settings.out / "lights").string();
  o.device = settings.device;
  o.assets = (settings.sourceDir / "scenes" / "assets").string();
  o.frames.minFrames = settings.quick ? 3 : 20;
  o.frames.slowFrames = 3;
  const int status = lights::run(o);
  progress.step("lights", lightUnits(settings));
  const std::vector<lights::Row> rows = lights::readCsv(fs::path(o.out) / "lights.csv");
  section.note = "fixed-radius sweep (radius " + number(o.radius) + " m), " + lights::sizeName(size) + ", " +
                 std::to_string(o.frames.minFrames) + " frames per point, counts " + o.countsText +
                 (settings.quick ? " (--quick: tiny; the numbers show the shape, not the cost)" : "") +
                 "; the full sweep: testbed bench-lights (bench/README.md)";
  Plot plot{"Shading time against light count, " + lights::sizeName(size) + " on " +
                (rows.empty() ? std::string("?") : rows.front().device),
            "point lights",
            "shading ms per frame (median)",
            true,
            true,
            {}};
  std::map<std::string, Series> byMode;
  for (const lights::Row& r : rows) {
    Series& s = byMode[r.mode];
    s.name = r.mode;
    s.points.emplace_back(r.lights, std::max(r.shadingMs(), 1e-4));
  }
  for (const std::string& mode : o.modes)
    if (byMode.count(mode)) plot.series.push_back(byMode[mode]);
  section.plots.push_back(std::move(plot));
  Card card;
  card.id = "lights/kernel-matches-reference";
  card.title = "the lighting kernel's sums against the CPU reference";
  card.status = status == 0 ? Status::Pass : Status::Fail;
  card.summary = status == 0 ? "every checked point agrees" : "the kernel's sums differ from the CPU reference";
  card.command = settings.testbed.string() + " bench-lights --sizes " + lights::sizeName(size) + " --counts " +
                 o.countsText + " --sweeps fixed-radius --out " + shellQuote(o.out);
  section.cards.push_back(std::move(card));
  return section;
}

/// One benchmark's repetitions (CPU time, its unit).
struct Timing {
  std::vector<double> times;
  std::string unit;
  [[nodiscard]] double median() const {
    std::vector<double> t = times;
    std::sort(t.begin(), t.end());
    return t.empty() ? 0.0 : (t[(t.size() - 1) / 2] + t[t.size() / 2]) / 2;
  }
  /// (max - min) / median over the repetitions.
  [[nodiscard]] double spread() const {
    if (times.size() < 2) return INFINITY;
    const auto [lo, hi] = std::minmax_element(times.begin(), times.end());
    return (*hi - *lo) / std::max(median(), 1e-30);
  }
};

/// The repetitions of every benchmark of a Google Benchmark JSON file, by base name (no
/// "/min_time:..", "/repeats:.." suffixes), or nothing when it cannot be read.
std::map<std::string, Timing> readTimings(const fs::path& file) {
  std::map<std::string, Timing> out;
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // Google Benchmark writes NaN and inf for counters without a value, which JSON has no word for.
  static const std::regex kNotNumber(R"(:\s*-?(NaN|nan|inf|Infinity)\b)");
  const nlohmann::json doc = nlohmann::json::parse(std::regex_replace(text, kNotNumber, ": null"), nullptr, false);
  if (doc.is_discarded() || !doc.contains("benchmarks")) return out;
  static const std::regex kSuffix("/(min_time|iterations|repeats|process_time|real_time)[^/]*");
  for (const auto& b : doc["benchmarks"]) {
    if (b.value("run_type", "iteration") != "iteration" || b.contains("error_occurred")) continue;
    const std::string base = std::regex_replace(b.value("run_name", b.value("name", "")), kSuffix, "");
    Timing& t = out[base];
    t.times.push_back(b.value("cpu_time", 0.0));
    t.unit = b.value("time_unit", "");
  }
  return out;
}

/// The ratios ours / peer of `timings`: one row per benchmark group and pair of names.
Table ratioTable(const std::string& title, const std::map<std::string, Timing>& timings) {
  static const std::vector<std::pair<std::string, std::string>> kPairs = {{"robust", "fcl"},
                                                                          {"robust", "bullet"},
                                                                          {"ours_frame", "bullet_frame"},
                                                                          {"ours_frame", "embree_rebuild_frame"},
                                                                          {"ours_frame", "embree_refit_frame"},
                                                                          {"ours", "embree"}};
  Table table{title,
              {"benchmark", "ours", "peer", "ours (median)", "peer (median)", "ratio ours/peer", "spread"},
              {},
              "ratio < 1: ours faster. Green or red only where the ratio differs from 1 by more than the spread of "
              "the repetitions (ours + peer, (max - min) / median); grey: within the noise"};
  std::map<std::string, std::map<std::string, const Timing*>> groups;
  for (const auto& [name, t] : timings) {
    const auto slash = name.rfind('/');
    if (slash != std::string::npos) groups[name.substr(0, slash)][name.substr(slash + 1)] = &t;
  }
  for (const auto& [group, impls] : groups) {
    for (const auto& [ours, peer] : kPairs) {
      if (!impls.count(ours) || !impls.count(peer)) continue;
      const Timing &a = *impls.at(ours), &b = *impls.at(peer);
      const double ratio = a.median() / std::max(b.median(), 1e-30), noise = a.spread() + b.spread();
      const bool beyond = std::isfinite(noise) && std::abs(std::log(ratio)) > std::log1p(noise);
      const std::string tone = beyond ? (ratio < 1 ? "good" : "bad") : "dim";
      table.rows.push_back({{group, "", ""},
                            {ours, "", ""},
                            {peer, "", ""},
                            {number(a.median()) + " " + a.unit, "", std::to_string(a.times.size()) + " repetitions"},
                            {number(b.median()) + " " + b.unit, "", std::to_string(b.times.size()) + " repetitions"},
                            {number(ratio, 3), tone, ""},
                            {std::isfinite(noise) ? "±" + number(100 * noise, 2) + "%" : "one repetition", "", ""}});
    }
  }
  return table;
}

/// Runs one built benchmark program and adds its check and its ratio table.
void runBenchProgram(const std::string& name, const Settings& settings, Section& section) {
  const fs::path program = settings.buildDir / "bench" / name;
  const fs::path dir = settings.out / "bench";
  fs::create_directories(dir);
  const fs::path json = dir / (name + ".json"), log = dir / (name + ".log");
  Card card;
  card.id = "bench/" + name;
  card.title = name + " --quick (its own agreement checks)";
  const std::string args =
      " --quick --benchmark_repetitions=3 --benchmark_enable_random_interleaving=true "
      "--benchmark_out_format=json --benchmark_out=" +
      shellQuote(json.string());
  card.command = shellQuote(program.string()) + args;
  if (!fs::exists(program)) {
    card.status = Status::Skipped;
    card.summary = "not built (cmake --build --preset release --target " + name + ")";
    section.cards.push_back(std::move(card));
    return;
  }
  fs::remove(json);
  const ProgramRun run = runProgram(card.command + " >" + shellQuote(log.string()) + " 2>&1");
  const std::map<std::string, Timing> timings = readTimings(json);
  card.status = run.status == 0 && !timings.empty() ? Status::Pass : Status::Fail;
  card.summary = "exit status " + std::to_string(run.status) + ", " + std::to_string(timings.size()) +
                 " benchmarks; its log: " + log.string();
  card.metrics = {{"exit_status", run.status}, {"benchmarks", timings.size()}};
  section.cards.push_back(std::move(card));
  section.tables.push_back(ratioTable(name + ": ours against the peers", timings));
}

Section runBench(const Settings& settings, Progress& progress) {
  Section section;
  section.note =
      "bench_narrow and bench_broad --quick, 3 repetitions interleaved at random: tiny sets and short "
      "runs, so the spread is wide; scripts/bench.sh runs the real sizes (bench/README.md)";
  for (const std::string name : {"bench_narrow", "bench_broad"}) {
    runBenchProgram(name, settings, section);
    progress.step(name, kBenchUnits);
  }
  return section;
}

}  // namespace

SectionRunner lightsSection() {
  return {"lights", "Speed: lighting cost against light count", &lightUnits, &runLights};
}

SectionRunner benchSection() {
  return {"bench", "Speed: narrow and broad phase against FCL, Bullet and Embree",
          [](const Settings&) { return 2 * kBenchUnits; }, &runBench};
}

}  // namespace testbed::report
