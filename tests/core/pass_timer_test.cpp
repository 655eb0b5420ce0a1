// PassTimer on the test device: one entry per mark, in order, and GPU durations that fit inside the
// host's wall-clock time around the submission (catches a wrong tick unit or a wrong query index).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "fw/core/buffer.hpp"
#include "fw/core/context.hpp"
#include "fw/core/pass_timer.hpp"
#include "vulkan_fixture.hpp"

namespace {

using namespace fw::core;

TEST(PassTimer, MarksComeBackInOrderAndWithinTheHostsWallTime) {
  Context context(test_vulkan::validatedOptions());
  PassTimer timer(context, 4);
  // Real work between the marks: two fills of a 64 MiB device buffer.
  constexpr VkDeviceSize kBytes = VkDeviceSize{64} << 20;
  Buffer buffer(context, kBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::DeviceLocal);
  const auto start = std::chrono::steady_clock::now();
  context.submitImmediate([&](VkCommandBuffer cmd) {
    timer.begin(cmd);
    vkCmdFillBuffer(cmd, buffer.handle(), 0, kBytes, 1u);
    timer.mark(cmd, "first");
    vkCmdFillBuffer(cmd, buffer.handle(), 0, kBytes, 2u);
    timer.mark(cmd, "second");
  });
  const double wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const std::vector<PassTime> passes = timer.read();
  ASSERT_EQ(passes.size(), 2u);
  EXPECT_EQ(passes[0].pass, "first");
  EXPECT_EQ(passes[1].pass, "second");
  double sum = 0.0;
  for (const PassTime& p : passes) {
    EXPECT_TRUE(std::isfinite(p.milliseconds)) << p.pass;
    EXPECT_GE(p.milliseconds, 0.0) << p.pass;
    sum += p.milliseconds;
  }
  EXPECT_LE(sum, wallMs) << "GPU time of the marked passes exceeds the wall time of their submission";
  EXPECT_EQ(context.validationMessageCount(), 0u);
}

TEST(PassTimer, MoreMarksThanRoomIsAnError) {
  Context context(test_vulkan::validatedOptions());
  PassTimer timer(context, 1);
  EXPECT_THROW(context.submitImmediate([&](VkCommandBuffer cmd) {
    timer.begin(cmd);
    timer.mark(cmd, "one");
    timer.mark(cmd, "two");
  }),
               fw::Error);
  EXPECT_EQ(context.validationMessageCount(), 0u);
}

}  // namespace
