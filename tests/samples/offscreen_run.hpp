// The run options every in-process sample test starts from: offscreen, validation on, a small
// frame, the last frame kept for the test (lastFrame()).
#pragma once

#include <cstdint>

#include "fw/core/base_project.hpp"

namespace sample_tests {

/// `frames` offscreen frames of `width` x `height` with validation on, keeping the last one.
[[nodiscard]] inline fw::core::RunOptions offscreenRun(std::uint32_t frames, std::uint32_t width,
                                                       std::uint32_t height) {
  fw::core::RunOptions o;
  o.offscreen = true;
  o.validation = true;
  o.frames = frames;
  o.width = width;
  o.height = height;
  o.out = "unused.png";  // keeps the last frame (lastFrame()); only runSample would write the file
  return o;
}

}  // namespace sample_tests
