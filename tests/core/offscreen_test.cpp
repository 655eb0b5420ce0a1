// OffscreenTarget + FrameLoop + BaseProject offscreen: a raw clear pass, read back, every pixel
// must equal the clear colour converted to 8-bit UNORM (round(c * 255)), with validation on.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "clear_pass.hpp"
#include "fw/core/base_project.hpp"
#include "fw/core/context.hpp"
#include "fw/core/frame_loop.hpp"
#include "fw/core/offscreen_target.hpp"
#include "vulkan_fixture.hpp"

namespace {

using namespace fw::core;

// The oracle: Vulkan's float -> 8-bit UNORM conversion, round(c * 255). Test colours must stay
// clear of .5 ties (0.9 * 255 = 229.5 in float arithmetic), where single-precision devices may
// round either way; the check below rejects such a colour instead of testing a coin flip.
std::array<std::uint8_t, 4> toUnorm8(std::array<float, 4> c) {
  std::array<std::uint8_t, 4> out{};
  for (int i = 0; i < 4; ++i) {
    const double scaled = static_cast<double>(c[i]) * 255.0;
    EXPECT_GT(std::abs(scaled - std::floor(scaled) - 0.5), 0.05) << "test colour " << c[i] << " is too close to a tie";
    out[i] = static_cast<std::uint8_t>(std::lround(scaled));
  }
  return out;
}

// Counts pixels that differ from `expected`; prints the first difference.
std::size_t countMismatches(const std::vector<std::uint8_t>& pixels, std::array<std::uint8_t, 4> expected) {
  std::size_t wrong = 0;
  for (std::size_t p = 0; p + 3 < pixels.size(); p += 4) {
    bool same = true;
    for (int c = 0; c < 4; ++c) same = same && pixels[p + c] == expected[c];
    if (!same && wrong++ == 0)
      ADD_FAILURE() << "pixel " << p / 4 << " is (" << int(pixels[p]) << "," << int(pixels[p + 1]) << ","
                    << int(pixels[p + 2]) << "," << int(pixels[p + 3]) << "), expected (" << int(expected[0]) << ","
                    << int(expected[1]) << "," << int(expected[2]) << "," << int(expected[3]) << ")";
  }
  return wrong;
}

TEST(Offscreen, ClearColourReadsBackExactly) {
  Context context(test_vulkan::validatedOptions());
  OffscreenTarget target(context, {64, 48}, 1);
  test::ClearPass pass(context, target);
  FrameLoop loop(context, target);
  const std::array<float, 4> color{0.25f, 0.61f, 0.93f, 0.75f};
  std::optional<Frame> frame = loop.beginFrame();
  ASSERT_TRUE(frame.has_value());
  pass.record(frame->cmd, frame->imageIndex, color);
  loop.endFrame(*frame);
  const std::vector<std::uint8_t> pixels = target.readback(frame->imageIndex);
  ASSERT_EQ(pixels.size(), 64u * 48u * 4u);
  EXPECT_EQ(countMismatches(pixels, toUnorm8(color)), 0u);
  EXPECT_EQ(context.validationMessageCount(), 0u);
}

TEST(Offscreen, EachImageKeepsItsOwnFrame) {
  Context context(test_vulkan::validatedOptions());
  OffscreenTarget target(context, {32, 32}, 3);
  test::ClearPass pass(context, target);
  FrameLoop loop(context, target, 2);
  const std::array<std::array<float, 4>, 3> colors{
      {{0.8f, 0.0f, 0.0f, 1.0f}, {0.0f, 0.61f, 0.0f, 1.0f}, {0.0f, 0.0f, 0.33f, 0.2f}}};
  std::array<std::uint32_t, 3> imageOf{};
  for (std::size_t f = 0; f < colors.size(); ++f) {
    std::optional<Frame> frame = loop.beginFrame();
    ASSERT_TRUE(frame.has_value());
    EXPECT_EQ(frame->frameIndex, f % 2);
    imageOf[f] = frame->imageIndex;
    pass.record(frame->cmd, frame->imageIndex, colors[f]);
    loop.endFrame(*frame);
  }
  loop.waitIdle();
  EXPECT_EQ(loop.submittedFrames(), 3u);
  for (std::size_t f = 0; f < colors.size(); ++f) {
    EXPECT_EQ(countMismatches(target.readback(imageOf[f]), toUnorm8(colors[f])), 0u) << "frame " << f;
    for (std::size_t g = 0; g < f; ++g) EXPECT_NE(imageOf[f], imageOf[g]) << "acquire must cycle the images";
  }
  EXPECT_EQ(context.validationMessageCount(), 0u);
}

TEST(Offscreen, BgraImagesReadBackAsRgba) {
  Context context(test_vulkan::validatedOptions());
  OffscreenTarget target(context, {16, 8}, 1, VK_FORMAT_B8G8R8A8_UNORM);
  test::ClearPass pass(context, target);
  FrameLoop loop(context, target, 1);
  const std::array<float, 4> color{0.93f, 0.25f, 0.07f, 1.0f};
  std::optional<Frame> frame = loop.beginFrame();
  ASSERT_TRUE(frame.has_value());
  pass.record(frame->cmd, frame->imageIndex, color);
  loop.endFrame(*frame);
  EXPECT_EQ(countMismatches(target.readback(0), toUnorm8(color)), 0u);
  EXPECT_EQ(context.validationMessageCount(), 0u);
}

TEST(Offscreen, ImagesStartClearedToZero) {
  Context context(test_vulkan::validatedOptions());
  OffscreenTarget target(context, {8, 8}, 2);
  EXPECT_EQ(countMismatches(target.readback(1), {0, 0, 0, 0}), 0u);
  EXPECT_EQ(context.validationMessageCount(), 0u);
}

TEST(Offscreen, ResizeRecreatesImagesAndBumpsGeneration) {
  Context context(test_vulkan::validatedOptions());
  OffscreenTarget target(context, {8, 8}, 2);
  const std::uint64_t before = target.generation();
  target.resize({20, 10});
  EXPECT_GT(target.generation(), before);
  EXPECT_EQ(target.extent().width, 20u);
  EXPECT_EQ(target.extent().height, 10u);
  EXPECT_EQ(target.readback(0).size(), 20u * 10u * 4u);
  EXPECT_EQ(context.validationMessageCount(), 0u);
}

TEST(Offscreen, NullSemaphoresAndRealSemaphoresAreBothValid) {
  Context context(test_vulkan::validatedOptions());
  OffscreenTarget target(context, {4, 4}, 2);
  VkSemaphoreCreateInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  VkSemaphore sem = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateSemaphore(context.device(), &info, nullptr, &sem), VK_SUCCESS);
  for (int i = 0; i < 3; ++i) {
    const auto image = target.acquire(sem);
    ASSERT_TRUE(image.has_value());
    EXPECT_TRUE(target.present(*image, sem));  // consumes the signal: the next acquire may signal again
  }
  EXPECT_TRUE(target.present(*target.acquire(VK_NULL_HANDLE), VK_NULL_HANDLE));
  context.waitIdle();
  vkDestroySemaphore(context.device(), sem, nullptr);
  EXPECT_EQ(context.validationMessageCount(), 0u);
}

// The course lifecycle, headless: a sample that clears to its clearColor.
class ClearSample : public test::ClearPassSample {
 public:
  ClearSample() : ClearPassSample(40, 30, "clear sample", {0.07f, 0.61f, 0.25f, 1.0f}) {}

  int localInitCalls = 0, localCleanupCalls = 0, uniformCalls = 0, frameHooks = 0;
  std::vector<std::uint64_t> framesSeenByHook;  // frameCount() when onFrame ran: before each frame

 protected:
  void localInit() override { ++localInitCalls; }
  void localCleanup() override { ++localCleanupCalls; }
  void onFrame() override {
    ++frameHooks;
    framesSeenByHook.push_back(frameCount());
  }
  void updateUniformBuffer(std::uint32_t frameIndex) override {
    ++uniformCalls;
    EXPECT_LT(frameIndex, framesInFlight());
  }
};

RunOptions offscreenRun(std::uint32_t frames) {
  RunOptions options;
  options.offscreen = true;
  options.frames = frames;
  options.validation = true;
  return options;
}

TEST(BaseProjectOffscreen, RunsTheCourseLifecycleAndClears) {
  ClearSample app;
  app.run(offscreenRun(3));
  EXPECT_EQ(app.frameCount(), 3u);
  EXPECT_EQ(app.uniformCalls, 3);
  EXPECT_EQ(app.frameHooks, 3);
  EXPECT_EQ(app.framesSeenByHook, (std::vector<std::uint64_t>{0, 1, 2})) << "the hook runs before each frame";
  EXPECT_TRUE(app.lastFrame().empty()) << "no --out: nothing kept";
  EXPECT_EQ(app.localInitCalls, 1);
  EXPECT_EQ(app.pipelineInits, 1);
  EXPECT_EQ(app.pipelineCleanups, 1);
  EXPECT_EQ(app.localCleanupCalls, 1);
  ASSERT_NE(app.offscreenTarget(), nullptr);
  EXPECT_EQ(app.window(), nullptr);
  EXPECT_EQ(app.extent().width, 40u);
  EXPECT_FLOAT_EQ(app.aspectRatio(), 40.0f / 30.0f);
  // Frame 3 used image (3-1) % 2 = 0 of the two offscreen images; both were cleared the same way.
  for (std::uint32_t i = 0; i < app.offscreenTarget()->imageCount(); ++i)
    EXPECT_EQ(countMismatches(app.offscreenTarget()->readback(i), toUnorm8({0.07f, 0.61f, 0.25f, 1.0f})), 0u);
  EXPECT_EQ(app.context().validationMessageCount(), 0u);
}

TEST(BaseProjectOffscreen, OutKeepsTheLastFrame) {
  ClearSample app;
  RunOptions options = offscreenRun(2);
  options.out = "last.png";
  app.run(options);
  ASSERT_EQ(app.lastFrame().size(), std::size_t{40} * 30 * 4);
  EXPECT_EQ(countMismatches(app.lastFrame(), toUnorm8({0.07f, 0.61f, 0.25f, 1.0f})), 0u);
  EXPECT_EQ(app.context().validationMessageCount(), 0u);
}

TEST(RunOptions, ParsesTheSampleFlags) {
  const char* argv[] = {"sample", "--offscreen", "--frames", "12", "--device", "llvm", "--validation"};
  const auto options = parseRunOptions(7, argv);
  ASSERT_TRUE(options.has_value());
  EXPECT_TRUE(options->offscreen);
  EXPECT_EQ(options->frames, 12u);
  EXPECT_EQ(options->deviceName, "llvm");
  EXPECT_TRUE(options->validation);
  const char* help[] = {"sample", "--help"};
  EXPECT_FALSE(parseRunOptions(2, help).has_value());
  const char* bad[] = {"sample", "--frames", "x"};
  EXPECT_THROW((void)parseRunOptions(3, bad), fw::Error);
  const char* unknown[] = {"sample", "--fast"};
  EXPECT_THROW((void)parseRunOptions(2, unknown), fw::Error);
  const char* missing[] = {"sample", "--device"};
  EXPECT_THROW((void)parseRunOptions(2, missing), fw::Error);
  const char* out[] = {"sample", "--offscreen", "--out", "frame.png"};
  const auto withOut = parseRunOptions(4, out);
  ASSERT_TRUE(withOut.has_value());
  EXPECT_EQ(withOut->out, std::filesystem::path("frame.png"));
  EXPECT_EQ(withOut->frames, 0u);
  // Errors name the flag they are about.
  try {
    (void)parseRunOptions(3, bad);
    ADD_FAILURE() << "--frames x must throw";
  } catch (const fw::Error& e) {
    EXPECT_NE(std::string(e.what()).find("--frames"), std::string::npos) << e.what();
  }
  try {
    (void)parseRunOptions(2, unknown);
    ADD_FAILURE() << "--fast must throw";
  } catch (const fw::Error& e) {
    EXPECT_NE(std::string(e.what()).find("--fast"), std::string::npos) << e.what();
  }
}

}  // namespace
