// fw::core::timeFrames: the medians of a repeated, timed frame (PassTimer marks per frame), by a
// policy that bounds a slow point's cost: after `warmup` untimed frames, the median of `minFrames`
// frames, or of `slowFrames` frames when a warm-up frame took over `slowFrameMs`; a point stops
// after `maxSeconds` once it has `slowFrames` frames. What `testbed bench-lights` quotes.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "fw/core/pass_timer.hpp"

namespace fw::core {

/// How many frames one point times.
struct FramePolicy {
  std::uint32_t warmup = 1;      ///< untimed frames first
  std::uint32_t minFrames = 50;  ///< frames timed
  std::uint32_t slowFrames = 3;  ///< frames timed when a warm-up frame is slow
  double slowFrameMs = 500.0;    ///< a warm-up frame over this is slow
  double maxSeconds = 60.0;      ///< stop after this once there are slowFrames frames
};

/// The medians of one point.
struct FrameTiming {
  std::vector<std::pair<std::string, double>> passes;  ///< per-pass medians (ms), in mark order
  double totalMs = 0.0;                                ///< median of the per-frame sums
  double wallMs = 0.0;                                 ///< median wall-clock time of submit-to-finish (a sanity check)
  std::uint32_t frames = 0;                            ///< frames the medians are over
};

/// The median of `values` (the mean of the middle two for an even count); `values` not empty.
[[nodiscard]] double median(std::vector<double> values);

/// Runs `frame` (one submitted, finished frame returning its PassTimer::read()) by `policy`.
/// A warm-up frame over 10 x slowFrameMs is kept as the first timed frame: at that length what a
/// first frame pays extra (caches, lazy allocations) is noise.
[[nodiscard]] FrameTiming timeFrames(const FramePolicy& policy, const std::function<std::vector<PassTime>()>& frame);

}  // namespace fw::core
