// The lighting floor of bench-lights (bench/README.md, "The floor"): the least time a frame's
// lighting can take on a device, from its memory bandwidth and its peak FP32 rate: the G-buffer's
// colour attachments read once and the output image written once, or the lit light-pixel pairs'
// arithmetic (lighting.glsl's formula, kFlopsPerPair operations each), whichever takes longer.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace bench::lights {

/// FP32 operations of one lit (pixel, light) pair of pointLightContribution (lighting.glsl),
/// counted in bench/README.md ("The floor"); the square roots, reciprocals, log2 and exp2 (7 more,
/// on the special-function units) are not counted, so the floor stays a lower bound.
inline constexpr double kFlopsPerPair = 62.0;

/// A device's peak figures and where they come from.
struct DevicePeak {
  double bandwidthGBs = 0.0;  ///< memory bandwidth, 10^9 bytes/s
  double fp32Gflops = 0.0;    ///< peak FP32 rate (an FMA counts 2), 10^9 operations/s
  std::string source;         ///< "table: <entry>" or "--bandwidth-gbs / --peak-gflops"
};

/// The peak figures of device `deviceName` from the table in floor.cpp (a part of the name, e.g.
/// "H100 80GB HBM3"), overridden by `bandwidthGBs` / `peakGflops` where they are > 0; nothing if
/// neither the table nor the flags give both.
[[nodiscard]] std::optional<DevicePeak> devicePeak(const std::string& deviceName, double bandwidthGBs,
                                                   double peakGflops);

/// The floor of one point.
struct Floor {
  double bytes = 0.0;         ///< G-buffer read once + output written once
  double memoryMs = 0.0;      ///< bytes at the bandwidth
  double pairs = 0.0;         ///< lit light-pixel pairs (covered pixels x measured lights per pixel)
  double arithmeticMs = 0.0;  ///< pairs x kFlopsPerPair at the peak rate
  /// The larger of the two: neither can be beaten, and they may overlap.
  [[nodiscard]] double ms() const { return memoryMs > arithmeticMs ? memoryMs : arithmeticMs; }
};

/// The floor of a `pixels`-pixel frame reading `gbufferBytesPerPixel` and writing `outputBytesPerPixel`
/// per pixel, with `pairs` lit light-pixel pairs, on `peak`.
[[nodiscard]] Floor lightingFloor(const DevicePeak& peak, double pixels, double gbufferBytesPerPixel,
                                  double outputBytesPerPixel, double pairs);

}  // namespace bench::lights
