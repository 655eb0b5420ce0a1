// fw::core::PassTimer: the GPU time of each pass of a recorded frame, from Vulkan timestamp
// queries (what `testbed bench-lights` and the benchmarks quote; never used in pass/fail tests).
//
//   timer.begin(cmd);                      // before the frame: resets the queries, first timestamp
//   renderer.record(cmd, ...);             // a renderer calls timer.mark(cmd, "gbuffer") after each pass
//   ... submit, wait for the frame's fence ...
//   for (const PassTime& t : timer.read()) // one entry per mark, in order: time since the previous mark
//
// Timestamps are written at VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, so a pass's time runs from the
// end of the previous pass's work to the end of its own (Vulkan spec, "Timestamp Queries").
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/handle.hpp"

namespace fw::core {

/// One pass of a timed frame.
struct PassTime {
  std::string pass;           ///< the name given to PassTimer::mark
  double milliseconds = 0.0;  ///< GPU time since the previous mark (or begin)
};

class PassTimer {
 public:
  /// Room for `maxMarks` marks per frame. Throws fw::Error if the graphics queue has no timestamps
  /// (timestampValidBits == 0).
  explicit PassTimer(const Context& context, std::uint32_t maxMarks = 16);

  /// Records, outside any render pass: reset of the queries and the frame's first timestamp.
  void begin(VkCommandBuffer cmd);
  /// Records the timestamp that ends `pass` (inside or outside a render pass). Throws fw::Error
  /// beyond maxMarks marks since begin().
  void mark(VkCommandBuffer cmd, std::string_view pass);
  /// The passes marked since the last begin(), in order, once the frame has finished on the GPU
  /// (waits for the query results).
  [[nodiscard]] std::vector<PassTime> read() const;

 private:
  const Context& context_;
  DeviceHandle<VkQueryPool> pool_;
  std::uint32_t capacity_;          // queries in the pool: maxMarks + 1
  std::uint64_t validMask_;         // timestampValidBits as a mask
  double nanosecondsPerTick_;       // VkPhysicalDeviceLimits::timestampPeriod
  std::vector<std::string> names_;  // the marks since begin()
};

}  // namespace fw::core
