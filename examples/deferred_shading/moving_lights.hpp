// deferred_shading::movingLights: the sample's lights as a pure function of the frame index, so a
// test (tests/samples) rebuilds any frame's lights and checks that frame against the CPU reference.
#pragma once

#include <cstdint>
#include <vector>

#include "fw/scene/scene.hpp"

namespace deferred_shading {

inline constexpr std::uint32_t kMinLights = 1;       ///< the fewest lights the sample shows
inline constexpr std::uint32_t kMaxLights = 65536;   ///< the most lights the sample shows
inline constexpr std::uint32_t kDefaultLights = 64;  ///< lights at start
inline constexpr double kFramesPerSecond = 60.0;     ///< frame index -> seconds of light motion

/// The `count` point lights of frame `frame`: spread over the XZ extent of `area` (a golden-angle
/// spiral: even cover for any count), each circling the area's centre at its own speed and height.
/// Their radius shrinks with the count (one and a half light spacings, about 7 lights per lit pixel), so the lit
/// picture stays similar from 64 to 65,536 lights while each light reaches fewer pixels.
[[nodiscard]] std::vector<fw::scene::PointLight> movingLights(std::uint32_t count, std::uint64_t frame,
                                                              const fw::scene::Bounds& area);

}  // namespace deferred_shading
