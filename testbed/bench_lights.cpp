// `testbed bench-lights`: the command line of the lighting benchmark (bench/lights/lights_bench.hpp,
// bench/README.md): lists through CLI11, then bench::lights::run.
#include <exception>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "lights_bench.hpp"
#include "options.hpp"

namespace {

namespace lights = bench::lights;

/// The command line of `testbed bench-lights`, before --quick and --width/--height apply.
struct BenchLightsArgs {
  std::string modes;  // empty: every built mode + kernel
  std::string counts = "1,4,16,64,256,1024,4096";
  std::string sizes = "1280x720,1920x1080";
  std::optional<std::uint32_t> width, height;
  std::string sweeps = "fixed-radius,fixed-coverage";
  testbed::DeviceArgs device;  // --device, --validation
  bool quick = false;
  lights::Options options;  // the rest
};

/// The items of a comma-separated list (CLI11's split); an empty item (",," or a comma at either
/// end) is kept as "" so that the validators refuse it.
std::vector<std::string> listItems(const std::string& text) {
  std::vector<std::string> items = CLI::detail::split(text, ',');
  if (!text.empty() && text.back() == ',') items.emplace_back();
  return items;
}

/// A validator of a comma-separated list whose every item passes `item`.
CLI::Validator listOf(CLI::Validator item) {
  return CLI::Validator(
      [item](std::string& text) {
        for (std::string element : listItems(text)) {
          if (element.empty()) return "'" + text + "': an empty item (expected a comma-separated list)";
          if (std::string error = item(element); !error.empty()) return error;
        }
        return std::string();
      },
      "");
}

/// `text` as a whole number in [lo, hi] (base 10, all of it, as std::stoul reads it, no sign), or
/// nothing.
std::optional<std::uint32_t> wholeNumber(const std::string& text, std::uint32_t lo, std::uint32_t hi) {
  std::size_t used = 0;
  unsigned long value = 0;
  try {
    value = std::stoul(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || text.empty() || text[0] == '-' || value < lo || value > hi) return std::nullopt;
  return static_cast<std::uint32_t>(value);
}

/// "WxH" as a size (its parts whole numbers 1..16384), or nothing.
std::optional<lights::Size> parseSize(const std::string& item) {
  const std::size_t x = item.find('x');
  if (x == std::string::npos) return std::nullopt;
  const std::optional<std::uint32_t> width = wholeNumber(item.substr(0, x), 1, 16384);
  const std::optional<std::uint32_t> height = wholeNumber(item.substr(x + 1), 1, 16384);
  if (!width || !height) return std::nullopt;
  return lights::Size{*width, *height};
}

/// The validator of one --sizes item.
CLI::Validator sizeValidator() {
  return CLI::Validator(
      [](std::string& item) {
        return parseSize(item) ? std::string() : "'" + item + "' is not WIDTHxHEIGHT (e.g. 1280x720; 1..16384 each)";
      },
      "");
}

/// The validator of one --counts item: a whole number 1..kMaxLights.
CLI::Validator countValidator() {
  return CLI::Validator(
      [](std::string& item) {
        if (wholeNumber(item, 1, lights::kMaxLights)) return std::string();
        return "'" + item + "' is not a whole number in 1.." + std::to_string(lights::kMaxLights);
      },
      "");
}

/// The items of a validated --counts list.
std::vector<std::uint32_t> countsOf(const std::string& text) {
  std::vector<std::uint32_t> out;
  for (const std::string& item : listItems(text)) out.push_back(*wholeNumber(item, 1, lights::kMaxLights));
  return out;
}

/// `args` with --quick and --width/--height applied, as the benchmark's options.
lights::Options resolve(BenchLightsArgs args) {
  lights::Options o = std::move(args.options);
  if (args.quick) {
    args.counts = "1,16";
    args.sizes = "64x48";
    args.sweeps = "fixed-radius,fixed-coverage,surface-coverage,depth-complexity";
    o.frames.minFrames = o.frames.slowFrames = 3;
  }
  o.counts = countsOf(args.counts);
  o.countsText = args.counts;
  for (const std::string& item : listItems(args.sizes)) o.sizes.push_back(*parseSize(item));
  if (args.width || args.height) {
    if (!args.width || !args.height) throw testbed::UsageError("--width and --height go together (or use --sizes)");
    o.sizes = {{*args.width, *args.height}};
  }
  o.sweeps = listItems(args.sweeps);
  o.sweepsText = args.sweeps;
  o.modes = args.modes.empty() ? lights::benchModes() : listItems(args.modes);
  if (o.frames.slowFrames == 0 || o.frames.minFrames < o.frames.slowFrames) {
    throw testbed::UsageError("--slow-frames must be at least 1 and at most --min-frames");
  }
  o.device = args.device.device;
  o.validation = args.device.validation;
  return o;
}

/// `testbed bench-lights`: its line in `testbed --help` and its own --help.
const testbed::CommandText kHelp{
    "bench-lights", "lighting cost against light count per render mode (CSV, JSON, PNG plots)",
    "[--modes M,...] [--counts 1,4,...] [--sizes WxH,...] [--sweeps ...] [--out DIR] [options]",
    R"(Times every built render mode (and a bare compute kernel running lighting.glsl's formula over
the same frame's G-buffer) on a seeded scene with N random point lights, with Vulkan timestamp
queries: the median of --min-frames frames, or of --slow-frames when a frame takes over
--slow-frame-ms. Sweeps: fixed-radius (--radius), fixed-coverage (the radius shrinks with N
so that about --coverage lights reach a pixel), surface-coverage (the same, with the lights'
heights shrinking with the radius) and depth-complexity (fixed-coverage's rule in a deep scene
of pillars, the lights spread through the volume between them). Every row reports the measured
average lights per covered pixel, and the floor: the least time the lighting can take on the
device (G-buffer read once + image written once at its memory bandwidth, or the lit
light-pixels' arithmetic at its peak FP32 rate, from a table by device name or the flags), with
each mode's ratio to it (printed on stdout). Writes lights.csv, lights.json and one gnuplot PNG
per sweep x size into --out; progress on stderr. Exit 0, 1 if the kernel's sums differ from the
CPU reference, 2 on bad input.)"};

}  // namespace

void testbed::addBenchLightsCommand(CLI::App& program, int& exitStatus) {
  auto args = std::make_shared<BenchLightsArgs>();
  CLI::App* cmd = addCommand(program, kHelp);
  const std::vector<std::string> modes = lights::benchModes();
  std::string modeList;
  for (const std::string& m : modes) modeList += (modeList.empty() ? "" : ",") + m;
  cmd->add_option("--modes,--variants", args->modes, "comma-separated modes (default: all of " + modeList + ")")
      ->type_name("M,...")
      ->check(listOf(CLI::IsMember(modes).description("")));
  cmd->add_option("--counts", args->counts, "comma-separated light counts, 1.." + std::to_string(lights::kMaxLights))
      ->type_name("N,...")
      ->check(listOf(countValidator()))
      ->capture_default_str();
  cmd->add_option("--sizes", args->sizes, "comma-separated image sizes")
      ->type_name("WxH,...")
      ->check(listOf(sizeValidator()))
      ->capture_default_str();
  cmd->add_option("--width", args->width, "one image size instead of --sizes (with --height)")
      ->type_name("W")
      ->check(CLI::Range(1, 16384));
  cmd->add_option("--height", args->height, "one image size instead of --sizes (with --width)")
      ->type_name("H")
      ->check(CLI::Range(1, 16384));
  cmd->add_option("--sweeps", args->sweeps, "fixed-radius, fixed-coverage, surface-coverage and/or depth-complexity")
      ->type_name("S,...")
      ->check(listOf(CLI::IsMember(lights::sweepNames()).description("")))
      ->capture_default_str();
  lights::Options& o = args->options;
  o.out = "out/bench-lights";
  o.assets = std::string(TESTBED_SOURCE_DIR) + "/scenes/assets";
  cmd->add_option("--out", o.out, "results folder")->type_name("DIR")->capture_default_str();
  // A number checked against its range, its default shown in --help.
  const auto ranged = [&](const std::string& name, auto& value, const std::string& help, auto lo, auto hi) {
    return cmd->add_option(name, value, help)->check(CLI::Range(lo, hi))->capture_default_str();
  };
  ranged("--radius", o.radius, "the light radius of the fixed-radius sweep (m)", 0.01, 1000.0)->type_name("R");
  ranged("--coverage", o.coverage, "lights per covered pixel aimed at by the coverage sweeps", 0.01, 100000.0)
      ->type_name("K");
  ranged("--bandwidth-gbs", o.bandwidthGBs, "the floor's memory bandwidth in GB/s (0: the table by device name)", 0.0,
         1e6)
      ->type_name("GB/s");
  ranged("--peak-gflops", o.peakGflops, "the floor's peak FP32 rate in GFLOPS (0: the table by device name)", 0.0, 1e7)
      ->type_name("GFLOPS");
  ranged("--warmup", o.frames.warmup, "untimed frames before each point", 0, 100);
  ranged("--min-frames", o.frames.minFrames, "frames per point", 1, 100000);
  ranged("--slow-frames", o.frames.slowFrames, "frames per point when a warm-up frame is slow", 1, 100000);
  ranged("--slow-frame-ms", o.frames.slowFrameMs, "a warm-up frame over this is slow", 0.0, 1e7);
  ranged("--max-seconds", o.frames.maxSeconds, "stop a point after this once it has --slow-frames frames", 0.0, 1e6);
  ranged("--check-budget", o.checkBudget,
         "check the kernel's sums against the CPU reference up to this many light-pixels per point", 0.0, 1e12);
  cmd->add_option("--assets", o.assets,
                  "the folder of the scene's meshes and texture (plane.obj, cube.obj, ..., palette.png)")
      ->type_name("DIR")
      ->capture_default_str();
  addSeedOption(*cmd, o.seed, "seeds the scene's shapes and the lights");
  cmd->add_flag(
      "--append", o.append,
      "keep the rows of DIR/lights.csv that this run does not measure (e.g. modes built later) and plot them all");
  cmd->add_flag("--quick", args->quick,
                "the smoke test: 64x48, counts 1,16, every sweep, 3 frames (numbers mean nothing)");
  addDeviceOptions(*cmd, args->device, "fails the command");
  cmd->callback([args, &exitStatus] { exitStatus = lights::run(resolve(*args)); });
}
