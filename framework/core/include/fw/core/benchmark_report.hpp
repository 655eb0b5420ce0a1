// fw::core::BenchmarkReport: what `--benchmark` of a sample reports (docs/samples.md "Benchmark"):
// the CPU frame time and the GPU time of each pass (PassTimer marks) as median, p95 and p99 over
// the timed frames, with the device and the frame size. BaseProject collects the frames; the sample
// adds its settings (mode, light count).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "fw/core/pass_timer.hpp"

namespace fw::core {

/// Median and upper percentiles of a set of times, in milliseconds.
struct Spread {
  double median = 0.0;  ///< the median (core::median)
  double p95 = 0.0;     ///< 95th percentile (nearest rank)
  double p99 = 0.0;     ///< 99th percentile (nearest rank)
};

/// The spread of `values` (not empty).
[[nodiscard]] Spread spreadOf(const std::vector<double>& values);

struct BenchmarkReport {
  std::string device;                                         ///< VkPhysicalDeviceProperties::deviceName
  std::uint32_t width = 0;                                    ///< frame width in pixels
  std::uint32_t height = 0;                                   ///< frame height in pixels
  std::uint64_t frames = 0;                                   ///< frames timed (the first, a warm-up, is not)
  std::vector<std::pair<std::string, std::string>> settings;  ///< the sample's own (e.g. mode, lights)
  Spread cpuFrameMs;                                          ///< wall clock of a whole frame (CPU + wait for the GPU)
  Spread gpuFrameMs;                                          ///< GPU time of a frame: the sum of its passes
  std::vector<std::pair<std::string, Spread>> passes;         ///< per pass, in first-mark order

  /// Frames per second at the median CPU frame time.
  [[nodiscard]] double fps() const { return cpuFrameMs.median > 0.0 ? 1000.0 / cpuFrameMs.median : 0.0; }
  /// The report as lines of text (device, size, settings, fps, then one line per pass).
  [[nodiscard]] std::string text() const;
  /// The report as one JSON object (keys: device, width, height, frames, settings, fps,
  /// cpu_frame_ms, gpu_frame_ms, passes: [{pass, median, p95, p99}]).
  [[nodiscard]] std::string json() const;
};

/// The report over frames whose CPU times are `cpuMs` and whose marks are `passes` (one entry per
/// frame); a pass missing from some frames is summarised over the frames that have it.
[[nodiscard]] BenchmarkReport makeBenchmarkReport(std::string device, std::uint32_t width, std::uint32_t height,
                                                  const std::vector<double>& cpuMs,
                                                  const std::vector<std::vector<PassTime>>& passes);

}  // namespace fw::core
