// examples/deferred_shading driven frame by frame in this program (its main.cpp compiled without
// main()): offscreen with the validation layer, every built mode against the CPU shading reference
// at the last frame's light positions (rebuilt here from moving_lights.hpp, a pure function of the
// frame index), the difference-from-forward view (all black for forward against itself), and the
// replay of an input script (two runs, the same last frame).
#define FW_SAMPLE_NO_MAIN
#include "deferred_shading/main.cpp"  // the sample's class, without its main()

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "image_check.hpp"
#include "offscreen_run.hpp"
#include "oracle/cpu_shading/compare.hpp"
#include "oracle/cpu_shading/reference.hpp"

namespace {

namespace ref = oracle::cpu_shading;
using deferred_shading::DeferredShading;

constexpr std::uint32_t kWidth = 160, kHeight = 90;

fw::core::RunOptions offscreen(std::uint32_t frames, std::string mode = {}, std::filesystem::path input = {}) {
  fw::core::RunOptions o = sample_tests::offscreenRun(frames, kWidth, kHeight);
  o.mode = std::move(mode);
  o.input = std::move(input);
  return o;
}

std::filesystem::path writeScript(const std::string& name, const std::string& text) {
  const std::filesystem::path file = std::filesystem::current_path() / name;
  std::ofstream(file) << text;
  return file;
}

fw::scene::Image8 lastImage(const DeferredShading& app) {
  return test_images::image(app.extent().width, app.extent().height, app.lastFrame());
}

// Every view, the difference view and every mode in turn, and the light count up and down.
TEST(DeferredShadingSample, SixtyFramesThroughEveryViewAndModeWithoutValidationMessages) {
  std::string script;
  const char* keys[] = {"2", "3", "4", "5", "6", "7", "1", "M", "7", "M", "EQUAL", "M", "MINUS", "M", "1"};
  for (std::size_t i = 0; i < std::size(keys); ++i)
    script += "{\"frame\": " + std::to_string(3 + 4 * i) + ", \"key\": \"" + keys[i] + "\", \"action\": \"tap\"}\n";
  DeferredShading app;
  app.run(offscreen(60, "forward", writeScript("every_view.jsonl", script)));
  EXPECT_EQ(app.frameCount(), 60u);
  EXPECT_EQ(app.mode(), "deferred-tiled") << "M four times from forward";
  EXPECT_EQ(app.lightCount(), deferred_shading::kDefaultLights);
  EXPECT_EQ(app.context().validationMessageCount(), 0u) << "validation messages were printed above";
}

// The last offscreen frame against the CPU reference lit by that frame's lights, in every built mode.
TEST(DeferredShadingSample, LastFrameMatchesTheReferenceInEveryMode) {
  constexpr std::uint32_t kFrames = 7;
  for (const std::string& mode : fw::render::builtRenderModes()) {
    DeferredShading app;
    app.run(offscreen(kFrames, mode));
    ASSERT_EQ(app.context().validationMessageCount(), 0u) << mode;
    fw::scene::Scene scene = fw::scene::loadScene(std::filesystem::path(SAMPLE_DIR) / "scene.json");
    scene.lights.points =
        deferred_shading::movingLights(deferred_shading::kDefaultLights, kFrames - 1, fw::scene::sceneBounds(scene));
    ref::Options options;
    options.width = kWidth;
    options.height = kHeight;
    options.fromGBuffer = mode != "forward";
    const ref::ReferenceImage frame = ref::renderReference(scene, options);
    EXPECT_TRUE(test_images::matchesFrame(lastImage(app), frame, ref::View::Composite,
                                          ref::clearColor8(scene.render.clearColor), {}, mode));
  }
}

// Property: the heat map of forward against forward is black wherever it is not the legend.
TEST(DeferredShadingSample, DifferenceOfForwardFromItselfIsAllBlack) {
  DeferredShading app;
  app.run(offscreen(3, "forward",
                    writeScript("difference.jsonl", "{\"frame\": 0, \"key\": \"7\", \"action\": \"tap\"}\n")));
  ASSERT_EQ(app.show(), deferred_shading::Show::DifferenceFromForward);
  const std::uint32_t rows = kHeight - deferred_shading::DifferenceHeatMap::legendRows(kHeight);
  std::size_t nonBlack = 0, legendColoured = 0;
  for (std::uint32_t y = 0; y < kHeight; ++y) {
    for (std::uint32_t x = 0; x < kWidth; ++x) {
      const std::uint8_t* p = &app.lastFrame()[4 * (std::size_t{y} * kWidth + x)];
      const bool black = p[0] == 0 && p[1] == 0 && p[2] == 0;
      if (y < rows)
        nonBlack += black ? 0 : 1;
      else
        legendColoured += black ? 0 : 1;
    }
  }
  EXPECT_EQ(nonBlack, 0u);
  EXPECT_GT(legendColoured, std::size_t{kWidth}) << "the legend is drawn";
  EXPECT_EQ(app.context().validationMessageCount(), 0u);
}

// Two runs of one script draw the same last frame, and the script did change what was drawn.
TEST(DeferredShadingSample, ReplayingAScriptTwiceGivesTheSameLastFrame) {
  const std::filesystem::path script = writeScript("replay.jsonl",
                                                   "{\"frame\": 2, \"key\": \"M\", \"action\": \"tap\"}\n"
                                                   "{\"frame\": 4, \"key\": \"EQUAL\", \"action\": \"tap\"}\n"
                                                   "{\"frame\": 5, \"mouse\": [40, 30]}\n"
                                                   "{\"frame\": 6, \"key\": \"2\", \"action\": \"tap\"}\n"
                                                   "{\"frame\": 9, \"key\": \"1\", \"action\": \"tap\"}\n");
  DeferredShading first, second, unscripted;
  first.run(offscreen(14, "deferred", script));
  second.run(offscreen(14, "deferred", script));
  unscripted.run(offscreen(14, "deferred"));
  EXPECT_EQ(first.mode(), "deferred-subpass");
  EXPECT_EQ(first.lightCount(), 2 * deferred_shading::kDefaultLights);
  EXPECT_TRUE(test_images::imagesEqual(lastImage(second), lastImage(first), "replay"));
  EXPECT_NE(first.lastFrame(), unscripted.lastFrame()) << "the script had no effect";
}

}  // namespace
