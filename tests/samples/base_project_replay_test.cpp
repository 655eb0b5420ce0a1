// What BaseProject adds for the samples (docs/samples.md): time from the frame index offscreen and
// with a script, the script's input in place of the window's, the benchmark's frames and marks.
#include <gtest/gtest.h>

#include <fstream>
#include <vector>

#include "fw/core/base_project.hpp"
#include "offscreen_run.hpp"

namespace {

/// Records per frame what a sample would read; draws nothing.
class Recorder final : public fw::core::BaseProject {
 public:
  std::vector<double> deltas, times;
  std::vector<bool> wDown, spacePressed;

 protected:
  void setWindowParameters() override { windowWidth = 32, windowHeight = 24; }
  void onFrame() override {
    deltas.push_back(deltaTime());
    times.push_back(time());
    wDown.push_back(input().keyDown(GLFW_KEY_W));
    spacePressed.push_back(input().keyPressed(GLFW_KEY_SPACE));
  }
  void populateCommandBuffer(VkCommandBuffer cmd, std::uint32_t /*imageIndex*/) override {
    if (passTimer() != nullptr) passTimer()->mark(cmd, "nothing");
  }
};

constexpr double kStep = fw::core::BaseProject::kFixedFrameSeconds;

TEST(BaseProjectReplay, OffscreenTimeIsTheFrameIndex) {
  Recorder app;
  app.run(sample_tests::offscreenRun(4, 32, 24));
  EXPECT_TRUE(app.fixedTimeStep());
  EXPECT_EQ(app.deltas, (std::vector<double>{0.0, kStep, kStep, kStep}));
  EXPECT_EQ(app.times, (std::vector<double>{0.0, kStep, 2 * kStep, 3 * kStep}));
  EXPECT_EQ(app.extent().width, 32u) << "the sample's size when --width is not given";
}

TEST(BaseProjectReplay, TheScriptIsTheInput) {
  const std::filesystem::path script = std::filesystem::current_path() / "base_project_replay.jsonl";
  std::ofstream(script) << "{\"frame\": 1, \"key\": \"W\", \"action\": \"press\"}\n"
                           "{\"frame\": 3, \"key\": \"W\", \"action\": \"release\"}\n"
                           "{\"frame\": 2, \"key\": \"SPACE\", \"action\": \"tap\"}\n";
  fw::core::RunOptions options = sample_tests::offscreenRun(5, 40, 20);
  options.input = script;
  Recorder app;
  app.run(options);
  EXPECT_EQ(app.wDown, (std::vector<bool>{false, true, true, false, false}));
  EXPECT_EQ(app.spacePressed, (std::vector<bool>{false, false, true, false, false}));
  EXPECT_EQ(app.extent().width, 40u) << "--width overrides the sample's size";
  EXPECT_EQ(app.extent().height, 20u);
}

TEST(BaseProjectReplay, TheBenchmarkTimesEveryFrameButTheFirst) {
  fw::core::RunOptions options = sample_tests::offscreenRun(6, 32, 24);
  options.benchmark = true;
  Recorder app;
  app.run(options);
  const fw::core::BenchmarkReport report = app.benchmarkReport();
  EXPECT_EQ(report.frames, 5u);
  EXPECT_EQ(report.device, app.context().deviceName());
  EXPECT_EQ(report.width, 32u);
  ASSERT_EQ(report.passes.size(), 1u);
  EXPECT_EQ(report.passes[0].first, "nothing");
  EXPECT_GE(report.passes[0].second.median, 0.0);
  EXPECT_GT(report.cpuFrameMs.median, 0.0);
  EXPECT_LE(report.cpuFrameMs.median, report.cpuFrameMs.p95);
  EXPECT_LE(report.cpuFrameMs.p95, report.cpuFrameMs.p99);
  EXPECT_EQ(app.context().validationMessageCount(), 0u);
}

TEST(BaseProjectReplay, WithoutBenchmarkThereIsNoTimer) {
  Recorder app;
  app.run(sample_tests::offscreenRun(2, 32, 24));
  EXPECT_EQ(app.passTimer(), nullptr);
  EXPECT_EQ(app.benchmarkReport().frames, 0u);
}

}  // namespace
