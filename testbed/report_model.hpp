// `testbed report`: the model every section fills and the page and results.json are written from
// (docs/report.md). A report is a list of sections; a section is a list of checks (cards), tables and
// plots. Each section is one function in its own file (report_<section>.cpp) that returns a Section;
// report.cpp runs them in order and rewrites the page after each.
#pragma once

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fw/scene/image_file.hpp"

namespace testbed::report {

/// The outcome of one check.
enum class Status : std::uint8_t {
  Pass,     ///< the check ran and held
  Fail,     ///< the check ran and did not hold (exit 1)
  Skipped,  ///< the check could not run here (a program not built); never a failure
  Known,    ///< a documented, expected failure (legacy's wrong cases): shown, never a failure of the run
};

/// "pass", "fail", "skipped" or "known".
[[nodiscard]] const char* statusName(Status status);
/// The status named `name`; throws fw::Error otherwise.
[[nodiscard]] Status parseStatus(const std::string& name);

/// The images of one image comparison, as the comparison saw them.
struct ImageSet {
  fw::scene::Image8 result;     ///< the Vulkan image
  fw::scene::Image8 reference;  ///< the CPU reference's
  std::optional<fw::scene::Image8>
      alternative;         ///< the reference interpolated from the snapped positions, where it differs and was needed
  fw::scene::Image8 heat;  ///< the difference heat-map (oracle::cpu_shading::heatMap)
  fw::scene::Image8 coverage;  ///< the reference's coverage mask: white where covered
  int steps = 2;               ///< the tolerance's steps: the band's half-width per channel
  glm::u8vec3 clear{0};        ///< the clear colour's bytes (uncovered in the result)
  std::uint32_t scale = 1;     ///< stored box-filtered down by this factor (passing checks: the size budget)
};

/// One check: a card on the page, an entry of results.json.
struct Card {
  std::string id;     ///< stable key across runs (the baseline compares by it): "render/shapes/forward/composite"
  std::string title;  ///< what it checks, short
  Status status = Status::Pass;  ///< its outcome
  double badness = 0.0;          ///< sort key within a section: larger is worse (failures come first anyway)
  std::string summary;           ///< one line with the metrics
  std::string command;           ///< the command line that reproduces it alone
  std::vector<std::pair<std::string, std::string>> facts;  ///< a small key/value table
  std::optional<ImageSet> images;                          ///< an image comparison (render cards)
  std::optional<fw::scene::Image8> picture;                ///< a single image (a sample's screenshot)
  std::string pictureCaption = "last frame";               ///< what the picture shows
  std::string svg;  ///< inline SVG drawn by our code (a collision case's shapes); trusted markup
  nlohmann::json metrics = nlohmann::json::object();  ///< the numbers, for results.json
};

/// One table cell: its text and how to colour it.
struct Cell {
  std::string text;   ///< shown as is (escaped)
  std::string tone;   ///< "" (plain), "good", "bad" or "dim"
  std::string title;  ///< a tooltip, if any
};

/// A table of a section.
struct Table {
  std::string title;                    ///< its caption
  std::vector<std::string> header;      ///< column titles
  std::vector<std::vector<Cell>> rows;  ///< the cells, row by row
  std::string note;                     ///< a line under it (what the colours mean)
};

/// One line of a plot.
struct Series {
  std::string name;                               ///< its legend entry
  std::vector<std::pair<double, double>> points;  ///< (x, y), x ascending
};

/// A line plot, drawn as inline SVG by report_plot.cpp.
struct Plot {
  std::string title;              ///< above the plot
  std::string xLabel;             ///< with its unit
  std::string yLabel;             ///< with its unit
  bool logX = true, logY = true;  ///< logarithmic axes
  std::vector<Series> series;     ///< the lines
};

/// What one section found.
struct Section {
  std::string id;             ///< "render", "collide", "bvh", "lights", "bench", "samples"
  std::string title;          ///< its heading
  std::string note;           ///< what was run (sizes, subsets, counts)
  std::string error;          ///< why it could not run at all (bad input: exit 2), else empty
  double seconds = 0.0;       ///< how long it took
  std::vector<Card> cards;    ///< its checks
  std::vector<Table> tables;  ///< its tables, shown before the cards
  std::vector<Plot> plots;    ///< its plots, shown after the tables

  /// Cards with `status`.
  [[nodiscard]] std::size_t count(Status status) const;
};

/// The machine and the build the report ran on.
struct Environment {
  std::string device;        ///< the Vulkan device (VkPhysicalDeviceProperties::deviceName), or "none: why"
  std::string driver;        ///< VkPhysicalDeviceDriverProperties: name and info
  std::string cpu;           ///< /proc/cpuinfo's model name
  std::string commit;        ///< git rev-parse --short HEAD of the source tree
  std::string buildType;     ///< CMAKE_BUILD_TYPE of this program
  std::string started;       ///< UTC start time
  std::string host;          ///< node name and kernel
  bool dirty = false;        ///< the tree had uncommitted changes to tracked files
  unsigned cores = 0;        ///< hardware threads
  double loadAverage = 0.0;  ///< the 1-minute load average at the start
};

/// What changed against an earlier results.json, check by check.
struct BaselineDiff {
  std::string file;                                             ///< the baseline's path
  std::vector<std::string> regressions, fixes, added, removed;  ///< check ids
};

/// The whole report.
struct Report {
  Environment environment;               ///< where it ran
  std::vector<Section> sections;         ///< those done so far
  std::vector<std::string> pending;      ///< titles of the sections still to run
  bool finished = false;                 ///< every section ran
  bool quick = false;                    ///< --quick
  double seconds = 0.0;                  ///< elapsed so far
  std::optional<BaselineDiff> baseline;  ///< with --baseline
  std::string command;                   ///< the command line that made it
};

/// Counts over every section.
struct Totals {
  std::size_t pass = 0, fail = 0, skipped = 0, known = 0;  ///< checks by status
  std::size_t errors = 0;                                  ///< sections that could not run
};
[[nodiscard]] Totals totals(const Report& report);

/// The settings every section reads.
struct Settings {
  std::filesystem::path out;                   ///< the report folder
  std::filesystem::path sourceDir;             ///< the source tree (scenes/, examples/)
  std::filesystem::path buildDir;              ///< the build folder (bench/, examples/)
  std::filesystem::path testbed;               ///< this program, for the commands that reproduce a check
  bool quick = false;                          ///< --quick
  std::vector<std::string> scenes;             ///< --scene: only these scenes (empty: every shipped one)
  std::vector<std::string> modes, views;       ///< --modes / --views: only these (empty: every built one)
  std::optional<std::uint32_t> width, height;  ///< --width / --height of the render checks
  std::optional<std::size_t> cases;            ///< --cases: generated collision cases
  std::optional<std::size_t> objects, rays;    ///< --objects / --rays of the BVH check
  std::vector<std::string> impls;              ///< --impl: more implementations beside robust and legacy
  std::string device;                          ///< --device
  std::uint64_t seed = 1;                      ///< --seed of the generated cases and scenes
};

/// Reports progress: a bar with the time left on stderr.
class Progress {
 public:
  /// `total` work units planned for the whole run.
  explicit Progress(std::size_t total);
  /// Adds `units` to the plan (a section that learns its size late).
  void grow(std::size_t units) { total_ += units; }
  /// `units` done (1 unit: about one render check's time), described by `what`.
  void step(const std::string& what, std::size_t units = 1);
  /// The share done, 0..1.
  [[nodiscard]] double share() const;
  /// Seconds since the start.
  [[nodiscard]] double elapsed() const;
  /// Ends the bar's line.
  void finish() const;

 private:
  std::size_t total_, done_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now(), last_{};
  bool tty_ = false;
};

/// A section: what it is called, how many progress units it plans, and how it runs.
struct SectionRunner {
  std::string id;                                          ///< Section::id
  std::string title;                                       ///< Section::title
  std::function<std::size_t(const Settings&)> plan;        ///< progress units
  std::function<Section(const Settings&, Progress&)> run;  ///< the checks
};

/// The sections in page order (report_render.cpp, report_collide.cpp, ...).
[[nodiscard]] SectionRunner renderSection();
[[nodiscard]] SectionRunner collideSection();
[[nodiscard]] SectionRunner bvhSection();
[[nodiscard]] SectionRunner lightsSection();
[[nodiscard]] SectionRunner benchSection();
[[nodiscard]] SectionRunner samplesSection();
[[nodiscard]] SectionRunner debuggerSection();

// ---- the files (report_json.cpp, report_html.cpp) ----
/// results.json of `report`.
[[nodiscard]] nlohmann::json toJson(const Report& report);
/// The differences of `current` against the results.json at `file` (throws fw::Error naming it).
[[nodiscard]] BaselineDiff compareBaseline(const nlohmann::json& current, const std::filesystem::path& file);
/// Writes `text` to `file` atomically (a temporary beside it, then rename).
void writeAtomically(const std::filesystem::path& file, const std::string& text);

// ---- small helpers (report_util.cpp) ----
/// `text` with &, <, >, " and ' escaped for HTML text and attributes.
[[nodiscard]] std::string escapeHtml(const std::string& text);
/// RFC 4648 base64 of `bytes`.
[[nodiscard]] std::string base64(const std::vector<std::uint8_t>& bytes);
/// "data:image/png;base64,..." of `image`, box-filtered down by `factor` (1: as is).
[[nodiscard]] std::string pngDataUri(const fw::scene::Image8& image, std::uint32_t factor = 1);
/// `image` box-filtered down by `factor` (each output pixel the mean of factor x factor pixels).
[[nodiscard]] fw::scene::Image8 downscale(const fw::scene::Image8& image, std::uint32_t factor);
/// The output and exit status of a program run through the shell (stderr to `log`, if given).
struct ProgramRun {
  int status = -1;     ///< its exit status (-1: could not start or was killed)
  std::string output;  ///< its stdout
};
/// Runs `command` (a shell command line, quoted by the caller with shellQuote).
[[nodiscard]] ProgramRun runProgram(const std::string& command);
/// `text` quoted for the shell.
[[nodiscard]] std::string shellQuote(const std::string& text);
/// The .json files directly in `dir`, sorted (std::filesystem's error when it cannot be read).
[[nodiscard]] std::vector<std::filesystem::path> jsonFilesIn(const std::filesystem::path& dir);
/// "%.*g" of `value`.
[[nodiscard]] std::string number(double value, int digits = 3);

}  // namespace testbed::report
