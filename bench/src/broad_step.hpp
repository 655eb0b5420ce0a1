// bench_broad's step rows (step/<statics>/<implementation>): the collision step of fw::world against
// Bullet's btCollisionWorld on the scene of step_peers.hpp, every timed frame's pair count checked
// against an untimed pass in which both agreed pair for pair.
#pragma once

#include "step_peers.hpp"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace bench {

/// The step's scene and each frame's pair count from the untimed pass in which ours and Bullet
/// agreed pair for pair.
struct StepData {
  StepScene scene;
  std::vector<std::size_t> expected;  // by frame
  std::string label;
};

/// The step's scene (`statics` statics, `movers` movers, from `seed`), the pair-for-pair pass over
/// the frames a repetition runs (`frames` timed + 2 warm-up), and its two rows (ours, Bullet).
[[nodiscard]] std::unique_ptr<StepData> addStepRows(std::size_t statics, std::size_t movers, std::size_t frames,
                                                    std::uint64_t seed);

}  // namespace bench
