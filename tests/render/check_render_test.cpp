// Planted bugs that `testbed check-render` and its comparison must catch, and the tolerance for tiny
// images (docs/rendering.md, "Image comparison"):
//   - the default tolerance that check-render prints is the one docs/rendering.md states (read from
//     the page), and Tolerance{}'s;
//   - a known-wrong image (2% of covered pixels 4 steps off) fails check-render at the defaults
//     (exit 1), while the same image with 0.4% off passes (so the test can tell them apart);
//   - at most max(0.5% of covered, 1 pixel) beyond 2 steps and max(0.2%, 1 pixel) coverage
//     mismatches: on 41 covered pixels one of each passes and two fail; a share of 0 allows none;
//   - an image where nothing is covered passes only when it equals the reference to the byte: a
//     reference background one step off fails;
//   - the random scene 2040 (8x6, 41 covered pixels; one pixel of its albedo view is 7 steps off in
//     every mode: a minified texture) passes check-render in every built mode.
// The commands run as the real binary (TESTBED_BINARY), validation layer on.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "fw/cases/random_render_scene.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/png.hpp"
#include "fw/scene/scene.hpp"
#include "oracle/cpu_shading/compare.hpp"
#include "oracle/cpu_shading/reference.hpp"

namespace {

namespace cs = oracle::cpu_shading;
namespace fs = std::filesystem;

const fs::path kSource = TESTBED_SOURCE_DIR;

struct CommandRun {
  int status = -1;
  std::string output;
};

// `path` in double quotes, for a shell command line.
std::string quoted(const fs::path& path) {
  std::string text(1, '"');
  text += path.string();
  text += '"';
  return text;
}

// Runs `testbed ARGS` (stdout and stderr) and returns its exit status and output.
CommandRun testbed(const std::string& args) {
  const std::string command = quoted(TESTBED_BINARY) + " " + args + " 2>&1";
  CommandRun run;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe.get()) != nullptr) run.output += buffer.data();
  const int raw = pclose(pipe.release());
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return run;
}

// A scratch folder for this test, emptied.
fs::path scratch() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() / "check_render_tests" / info->name();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The tolerance docs/rendering.md states: "at most max(A% of covered pixels, 1 pixel) beyond S
// steps, ... coverage mismatches at most max(B% of covered pixels, 1 pixel)".
struct DocumentedTolerance {
  double beyondPercent = -1, mismatchPercent = -1;
  int steps = -1;
};

DocumentedTolerance documentedTolerance() {
  std::ifstream in(kSource / "docs" / "rendering.md");
  std::stringstream page;
  page << in.rdbuf();
  const std::string text = page.str();
  DocumentedTolerance t;
  std::smatch m;
  const std::regex beyond(R"(at most max\(([0-9.]+)% of covered pixels, 1 pixel\) beyond ([0-9]+) steps)");
  const std::regex mismatches(R"(coverage mismatches at most max\(([0-9.]+)% of covered pixels, 1 pixel\))");
  if (std::regex_search(text, m, beyond)) t.beyondPercent = std::stod(m[1]), t.steps = std::stoi(m[2]);
  if (std::regex_search(text, m, mismatches)) t.mismatchPercent = std::stod(m[1]);
  return t;
}

TEST(CheckRenderTolerance, DefaultIsTheDocumentedOneAndCheckRenderPrintsIt) {
  const DocumentedTolerance doc = documentedTolerance();
  ASSERT_GE(doc.steps, 0) << "docs/rendering.md must state the tolerance as 'at most max(A% of covered pixels, "
                             "1 pixel) beyond S steps' and '... coverage mismatches at most max(B% ...)'";
  ASSERT_GE(doc.mismatchPercent, 0.0);
  const cs::Tolerance defaults;
  EXPECT_EQ(defaults.steps, doc.steps);
  EXPECT_NEAR(100.0 * (1.0 - defaults.minWithinShare), doc.beyondPercent, 1e-9);
  EXPECT_NEAR(100.0 * defaults.maxMismatchShare, doc.mismatchPercent, 1e-9);
  const CommandRun run = testbed("check-render " + quoted(kSource / "scenes" / "shapes.json") +
                                 " --width 32 --height 24 --keep " + quoted(scratch()));
  ASSERT_EQ(run.status, 0) << run.output;
  char expected[256];
  std::snprintf(expected, sizeof expected,
                "tolerance: at most max(%g%% of covered pixels, 1 pixel) beyond %d steps, coverage mismatches at "
                "most max(%g%% of covered pixels, 1 pixel)\n",
                doc.beyondPercent, doc.steps, doc.mismatchPercent);
  EXPECT_NE(run.output.find(expected), std::string::npos) << "expected the line\n" << expected << run.output;
}

// The forward composite of shapes.json from the CPU reference with `share` of its covered pixels
// (every k-th) made 4 steps brighter in green, written as a PNG; returns the path.
fs::path plantedImage(const fs::path& dir, double share, std::uint32_t w, std::uint32_t h) {
  const fw::scene::Scene s = fw::scene::loadScene(kSource / "scenes" / "shapes.json");
  const cs::ReferenceImage frame = cs::renderReference(s, {.width = w, .height = h});
  fw::scene::Image8 image = cs::viewImage(frame, cs::View::Composite);
  std::vector<std::size_t> covered;
  for (std::size_t p = 0; p < frame.coverage.size(); ++p) {
    if (frame.coverage[p]) covered.push_back(p);
  }
  const std::size_t wrong = static_cast<std::size_t>(share * double(covered.size()));
  for (std::size_t i = 0; i < wrong; ++i) {
    std::uint8_t& g = image.rgba[4 * covered[i * covered.size() / wrong] + 1];
    g = static_cast<std::uint8_t>(g > 251 ? g - 4 : g + 4);
  }
  const fs::path file = dir / ("planted-" + std::to_string(wrong) + ".png");
  fw::scene::writePng(file, int(w), int(h), image.rgba);
  return file;
}

TEST(CheckRenderTolerance, KnownWrongImageFailsAtTheDefaults) {
  const fs::path dir = scratch();
  const std::string scene = quoted(kSource / "scenes" / "shapes.json") + " --width 96 --height 64";
  const CommandRun wrong = testbed("check-render " + scene + " --result " + quoted(plantedImage(dir, 0.02, 96, 64)) +
                                   " --keep " + quoted(dir));
  EXPECT_EQ(wrong.status, 1) << "2% of covered pixels 4 steps off must fail:\n" << wrong.output;
  EXPECT_NE(wrong.output.find("largest difference 4"), std::string::npos) << wrong.output;
  const CommandRun nearlyRight = testbed("check-render " + scene + " --result " +
                                         quoted(plantedImage(dir, 0.004, 96, 64)) + " --keep " + quoted(dir));
  EXPECT_EQ(nearlyRight.status, 0) << "0.4% off is within the tolerance:\n" << nearlyRight.output;
  const CommandRun badSize = testbed("check-render " + scene + " --result " + quoted(plantedImage(dir, 0.0, 32, 24)));
  EXPECT_EQ(badSize.status, 2) << badSize.output;
  EXPECT_NE(badSize.output.find("--result"), std::string::npos) << badSize.output;
}

// An 8x6 pair with 41 covered pixels (the reference's mask), both images one colour.
struct TinyPair {
  static constexpr glm::u8vec3 kClear{10, 20, 30};
  fw::scene::Image8 result{8, 6, std::vector<std::uint8_t>(8 * 6 * 4, 255)}, reference = result;
  std::vector<std::uint8_t> coverage = std::vector<std::uint8_t>(48, 0);
  TinyPair() {
    for (int p = 0; p < 41; ++p) coverage[p] = 1;
    for (int p = 41; p < 48; ++p) set(result, p, kClear), set(reference, p, kClear);
  }
  static void set(fw::scene::Image8& img, int p, glm::u8vec3 c) {
    img.rgba[4 * p] = c.r, img.rgba[4 * p + 1] = c.g, img.rgba[4 * p + 2] = c.b;
  }
  [[nodiscard]] cs::Comparison compare(const cs::Tolerance& t = {}) const {
    return cs::compareImages(result, reference, coverage, kClear, t);
  }
};

TEST(CheckRenderTolerance, TinyImageAllowsOnePixelBeyondAndOneMismatch) {
  TinyPair pair;
  TinyPair::set(pair.result, 3, {255, 248, 255});  // 7 steps off
  EXPECT_TRUE(pair.compare().passes()) << pair.compare().summary();
  EXPECT_FALSE(pair.compare({2, 1.0, 0.002}).passes()) << "a share of 0 allows none";
  TinyPair::set(pair.result, 4, {252, 255, 255});  // a second one
  EXPECT_FALSE(pair.compare().passes()) << pair.compare().summary();

  TinyPair mismatch;
  TinyPair::set(mismatch.result, 0, TinyPair::kClear);  // background where the reference covers
  EXPECT_EQ(mismatch.compare().coverageMismatches, 1u);
  EXPECT_TRUE(mismatch.compare({2, 0.995, 1e-9}).passes()) << "any share above 0 allows one pixel";
  EXPECT_TRUE(mismatch.compare().passes()) << mismatch.compare().summary();
  EXPECT_FALSE(mismatch.compare({2, 0.995, 0.0}).passes()) << "a share of 0 allows none";
  TinyPair::set(mismatch.result, 1, TinyPair::kClear);
  EXPECT_FALSE(mismatch.compare().passes()) << mismatch.compare().summary();
}

TEST(CheckRenderTolerance, NothingCoveredFailsOnABackgroundOneStepOff) {
  TinyPair pair;
  pair.coverage.assign(48, 0);
  for (int p = 0; p < 48; ++p)
    TinyPair::set(pair.result, p, TinyPair::kClear), TinyPair::set(pair.reference, p, TinyPair::kClear);
  EXPECT_TRUE(pair.compare().passes());
  EXPECT_EQ(pair.compare().covered, 0u);
  TinyPair::set(pair.reference, 17, {11, 20, 30});  // the reference's background one step off
  const cs::Comparison c = pair.compare();
  EXPECT_EQ(c.covered, 0u) << "the result shows the clear colour, the reference covers nothing";
  EXPECT_EQ(c.largestDifference, 1);
  EXPECT_FALSE(c.passes()) << c.summary();
}

TEST(CheckRenderTolerance, TinyRandomSceneWithOneMinifiedTexelPassesInEveryMode) {
  const fs::path dir = scratch();
  const fs::path file = dir / "random-2040.json";
  std::ofstream(file) << fw::cases::randomRenderScene(2040, (kSource / "scenes" / "assets").generic_string(), 0, 0);
  const fw::scene::Scene s = fw::scene::loadScene(file);
  ASSERT_EQ(s.render.width, 8u);
  ASSERT_EQ(s.render.height, 6u);
  int atTheLimit = 0;  // modes with exactly the one pixel beyond 2 steps that the rule allows
  for (const std::string& mode : fw::render::builtRenderModes()) {
    const CommandRun run =
        testbed("check-render " + quoted(file) + " --view albedo --mode " + mode + " --keep " + quoted(dir));
    EXPECT_EQ(run.status, 0) << mode << ":\n" << run.output;
    EXPECT_NE(run.output.find("(covered 41)"), std::string::npos) << run.output;
    atTheLimit += run.output.find("(1 beyond, 1 allowed)") != std::string::npos;
  }
  EXPECT_GT(atTheLimit, 0) << "set-up: the scene should have its one pixel beyond 2 steps (99.5% of 41 allowed none)";
}

}  // namespace
