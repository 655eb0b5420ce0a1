#include "fw/core/frame_timer.hpp"

#include <algorithm>
#include <chrono>

namespace fw::core {

namespace {
using Clock = std::chrono::steady_clock;

/// A warm-up frame over kKeepWarmup x slowFrameMs is kept as the first timed frame (lavapipe's
/// slowest points take minutes per frame).
constexpr double kKeepWarmup = 10.0;

double frameSum(const std::vector<PassTime>& passes) {
  double sum = 0.0;
  for (const PassTime& t : passes) sum += t.milliseconds;
  return sum;
}
}  // namespace

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

FrameTiming timeFrames(const FramePolicy& policy, const std::function<std::vector<PassTime>()>& frame) {
  std::vector<std::vector<PassTime>> frames;
  std::vector<double> walls;
  const auto timed = [&] {
    const Clock::time_point t0 = Clock::now();
    frames.push_back(frame());
    walls.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    return frameSum(frames.back());
  };
  double slowest = 0.0;
  for (std::uint32_t i = 0; i < policy.warmup; ++i) {
    slowest = std::max(slowest, timed());
    if (slowest <= kKeepWarmup * policy.slowFrameMs) frames.clear(), walls.clear();
  }
  const std::uint32_t wanted = slowest > policy.slowFrameMs ? policy.slowFrames : policy.minFrames;
  const Clock::time_point start = Clock::now();
  while (frames.size() < wanted) {
    (void)timed();
    const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
    if (frames.size() >= policy.slowFrames && seconds > policy.maxSeconds) break;
  }
  FrameTiming timing;
  timing.frames = static_cast<std::uint32_t>(frames.size());
  std::vector<double> totals;
  for (const auto& passes : frames) totals.push_back(frameSum(passes));
  timing.totalMs = median(totals);
  timing.wallMs = median(walls);
  for (std::size_t p = 0; p < frames.front().size(); ++p) {
    std::vector<double> values;
    for (const auto& passes : frames) values.push_back(passes.at(p).milliseconds);
    timing.passes.emplace_back(frames.front()[p].pass, median(values));
  }
  return timing;
}

}  // namespace fw::core
