// examples/scene_integration driven in this program (its main.cpp compiled without main()): the
// test edits the scene file between frames, breaking it and then repairing it. The sample must keep
// drawing, report scene-check's message while the file is broken, and end on the repaired scene,
// as fw::render::renderOffscreen draws that scene.
#define FW_SAMPLE_NO_MAIN
#include "scene_integration/main.cpp"  // the sample's class, without its main()

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "fw/render/offscreen.hpp"
#include "image_check.hpp"
#include "offscreen_run.hpp"

namespace {

constexpr std::uint32_t kWidth = 128, kHeight = 72;
constexpr std::uint64_t kBreakAt = 4, kRepairAt = 9, kFrames = 13;

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

/// The sample's scene with its asset paths made absolute, so that a copy anywhere loads.
std::string sampleScene() {
  const std::string assets = std::string(TESTBED_SOURCE_DIR) + "/scenes/assets/";
  std::string text = readText(std::filesystem::path(SAMPLE_DIR) / "scene.json");
  for (std::size_t at = text.find("../../scenes/assets/"); at != std::string::npos;
       at = text.find("../../scenes/assets/", at))
    text.replace(at, 20, assets);
  return text;
}

const std::string kSphere = "\"translate\": [0, 0, 0]";

/// The sample with the test's edits: the file broken before frame kBreakAt, repaired before kRepairAt
/// (never when `repair` is false).
class EditedSceneIntegration final : public scene_integration::SceneIntegration {
 public:
  std::vector<std::string> messagesWhileBroken;  ///< messages() just before the repair
  std::uint64_t framesWhileBroken = 0;           ///< frames drawn while the file was broken
  bool repair = true;                            ///< repair the file at kRepairAt
  std::uint64_t breakAt = kBreakAt;              ///< the frame before which the file breaks

 protected:
  void onFrame() override {
    if (frameCount() == breakAt)
      std::ofstream(sceneFile()) << replaced(sampleScene(), kSphere, "\"translate\": [0, \"up\", 0]");
    if (frameCount() == kRepairAt && repair) {
      messagesWhileBroken = messages();
      std::ofstream(sceneFile()) << replaced(sampleScene(), kSphere, "\"translate\": [0.8, 0.6, 0]");
    }
    SceneIntegration::onFrame();
    if (frameCount() >= kBreakAt && frameCount() < kRepairAt) ++framesWhileBroken;
  }
};

TEST(SceneIntegrationSample, ABrokenEditKeepsTheSampleRunningAndTheRepairIsDrawn) {
  const std::filesystem::path file = std::filesystem::current_path() / "scene_integration_edit.json";
  std::ofstream(file) << sampleScene();
  fw::core::RunOptions options = sample_tests::offscreenRun(kFrames, kWidth, kHeight);
  options.scene = file;
  EditedSceneIntegration app;
  app.run(options);

  EXPECT_EQ(app.frameCount(), kFrames) << "the sample kept drawing";
  EXPECT_EQ(app.framesWhileBroken, kRepairAt - kBreakAt);
  ASSERT_EQ(app.messagesWhileBroken.size(), 1u);
  EXPECT_EQ(
      app.messagesWhileBroken[0],
      file.string() + ": /instances/0/elements/2/translate/1: expected a finite number with |x| <= 1e6, got a string");
  EXPECT_TRUE(app.messages().empty()) << "the repaired file loads";
  EXPECT_EQ(app.reloads(), 1u) << "the broken edit replaced nothing";
  EXPECT_EQ(app.context().validationMessageCount(), 0u);

  const fw::scene::Scene repaired =
      fw::scene::loadSceneFromText(replaced(sampleScene(), kSphere, "\"translate\": [0.8, 0.6, 0]"), file);
  const fw::scene::Scene original = fw::scene::loadSceneFromText(sampleScene(), file);
  const auto draw = [&](const fw::scene::Scene& s) {
    const fw::render::RenderedImage image =
        fw::render::renderOffscreen(app.context(), s, kWidth, kHeight, fw::render::DebugView::Composite);
    return test_images::image(image.width, image.height, image.rgba);
  };
  const fw::scene::Image8 last = test_images::image(kWidth, kHeight, app.lastFrame());
  EXPECT_TRUE(test_images::imagesEqual(last, draw(repaired), "repaired"));
  EXPECT_NE(last.rgba, draw(original).rgba) << "the repair moved the sphere";
}

/// Pixels of `image` in the panel's message colour (fw::ui's orange red, 255 115 77 in 8 bits).
int messagePixels(const std::vector<std::uint8_t>& rgba) {
  int n = 0;
  for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) {
    n += rgba[i] >= 250 && rgba[i + 1] >= 105 && rgba[i + 1] <= 125 && rgba[i + 2] >= 67 && rgba[i + 2] <= 87;
  }
  return n;
}

// A broken edit left broken: the panel opens by itself with scene-check's message as its first
// line (text in the message colour, which nothing else in the frame has), over the last good scene.
TEST(SceneIntegrationSample, ABrokenEditOpensThePanelWithItsMessage) {
  constexpr std::uint32_t kW = 640, kH = 360;  // room for the panel's text
  const std::filesystem::path file = std::filesystem::current_path() / "scene_integration_broken.json";
  const auto run = [&](bool breakIt) {
    std::ofstream(file) << sampleScene();
    fw::core::RunOptions options = sample_tests::offscreenRun(kFrames, kW, kH);
    options.scene = file;
    EditedSceneIntegration app;
    app.repair = false;
    if (!breakIt) app.breakAt = kFrames + 1;
    app.run(options);
    EXPECT_EQ(app.messages().empty(), !breakIt);
    EXPECT_EQ(app.context().validationMessageCount(), 0u);
    return messagePixels(app.lastFrame());
  };
  EXPECT_EQ(run(false), 0) << "the message colour without a message";
  EXPECT_GT(run(true), 100) << "no message text in the panel";
}

}  // namespace
