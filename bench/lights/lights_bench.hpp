// bench::lights: the lighting benchmark behind `testbed bench-lights` (bench/README.md): the
// lighting cost against the number of point lights, for every built render mode and a bare compute
// kernel. Timings only: nothing here is a pass/fail check except the kernel's sums against the CPU
// reference (run() returns 1 when they differ).
//
// The scene (bench_scene.hpp, seeded): a floor under a grid of the shapes of scenes/assets, seen
// from above at an angle so that every pixel is covered, and N point lights drawn uniformly in the
// box over the visible floor (y in [0.1, 3] m). Four sweeps:
//   fixed-radius      every light has `radius`: lights get denser as N grows;
//   fixed-coverage    the radius shrinks with N so that about `coverage` lights reach a covered
//                     pixel: r = cbrt(3 K V / (4 pi N)) for density N / V, then calibrated on the
//                     measured count (r *= cbrt(K / measured), a few rounds; capped at the box's
//                     diagonal). The proxies' total cross-section N pi r^2 grows as N^(1/3);
//   surface-coverage  the same target, but each light's height over the floor shrinks with the
//                     radius (y = 0.1 + u min(r, 2.9), u drawn once per light): N pi r^2 stays about
//                     constant (r *= sqrt(K / measured));
//   depth-complexity  fixed-coverage's radius rule in another scene (benchDeepScene): a long floor
//                     seen from eye height through a field of pillars, the lights spread through
//                     the whole volume between them, so that a tile's depth range spans near pillars
//                     and far floor and keeps the lights floating between them, a cluster's not.
// Every row reports the MEASURED average number of lights whose sphere holds a covered pixel's world
// position (d < R, where lighting.glsl's window is non-zero), over every covered pixel or an even
// subsample (at most 1e8 light tests).
//
// Timing: core::PassTimer around renderer->record(), one submitted frame at a time, by
// core::timeFrames' policy. A row's "shading" time is its total minus its "gbuffer" pass; ns per
// light-pixel divides it by covered pixels x measured lights per pixel, ns per pixel-light by
// W x H x N, vs_kernel by the kernel's shading time at the same point, vs_floor by the point's
// lighting floor (floor.hpp) where the device's peak figures are known (a table or the flags).
// Every point also counts, on the CPU, the candidate lights per covered pixel that a tile's and a
// cluster's box and depth range keep (cull_stats.hpp): lights.json's tile_ / cluster_candidates_per_pixel.
//
// Output in `out`: lights.csv (after every point) and lights.json (rows.hpp); then bench/report.py
// --lights writes lights.md (tables) and one gnuplot script and PNG per sweep x size (when gnuplot is
// on the PATH). `append` keeps an earlier run's rows of points this run does not measure.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fw/core/frame_timer.hpp"

namespace bench::lights {

inline constexpr const char* kKernel = "kernel";       ///< the mode name of the bare kernel's rows
inline constexpr std::uint32_t kMaxLights = 1u << 20;  ///< the largest light count

/// An image size.
struct Size {
  std::uint32_t width = 0, height = 0;
  bool operator==(const Size&) const = default;
};

/// "WxH".
[[nodiscard]] std::string sizeName(Size s);

/// The validated settings of one run.
struct Options {
  std::vector<std::string> modes;      ///< render modes and/or kKernel
  std::vector<std::uint32_t> counts;   ///< light counts
  std::vector<Size> sizes;             ///< image sizes
  std::vector<std::string> sweeps;     ///< fixed-radius, fixed-coverage, surface-coverage, depth-complexity
  std::string countsText, sweepsText;  ///< the lists as given (lights.json's settings)
  std::string out;                     ///< results folder
  std::string device;                  ///< a part of the Vulkan device name; empty = automatic
  bool validation = false;             ///< the Khronos validation layer
  std::string assets;                  ///< the folder of the scene's meshes and texture
  bool append = false;                 ///< keep an earlier run's rows of other points
  fw::core::FramePolicy frames;        ///< frames per point
  double radius = 2.0;                 ///< fixed-radius' light radius (m)
  double coverage = 8.0;               ///< the coverage sweeps' target lights per covered pixel
  double checkBudget = 2e8;            ///< light-pixels up to which the kernel is checked
  std::uint64_t seed = 1;              ///< seeds the shapes and the lights
  double bandwidthGBs = 0.0;           ///< the floor's memory bandwidth (GB/s); 0 = floor.cpp's table
  double peakGflops = 0.0;             ///< the floor's peak FP32 rate (GFLOPS); 0 = floor.cpp's table
};

/// Every sweep name, in the order of the list above.
[[nodiscard]] const std::vector<std::string>& sweepNames();

/// Every built render mode and kKernel: what `modes` may name.
[[nodiscard]] std::vector<std::string> benchModes();

/// Runs the benchmark; 0, or 1 when the kernel's sums differ from the CPU reference. Throws
/// fw::Error on a device or file problem, or when the validation layer reported messages.
int run(const Options& options);

}  // namespace bench::lights
