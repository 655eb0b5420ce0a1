// The lighting benchmark's rows (one per mode x sweep x size x light count) and the files that
// hold them: lights.csv (written after every point, read back by --append) and lights.json.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fw/core/frame_timer.hpp"
#include "lights_bench.hpp"

namespace bench::lights {

/// One measured point.
struct Row {
  std::string device, mode, sweep;
  Size size;
  std::uint32_t lights = 0;
  double radius = 0.0, lightsPerPixel = 0.0;
  std::size_t covered = 0;
  fw::core::FrameTiming timing;
  std::optional<double> kernelMaxError;  ///< kernel rows checked against the reference
  std::optional<double> floorMs;  ///< the point's lighting floor (floor.hpp), where the device's figures are known
  std::optional<double> tileCandidates;     ///< lights a tile cull hands a covered pixel (cull_stats.hpp)
  std::optional<double> clusterCandidates;  ///< ... and a cluster cull

  /// The median of pass `name`, if the frame has one.
  [[nodiscard]] std::optional<double> pass(const std::string& name) const;
  /// Total minus the G-buffer pass: the cost of lighting (the whole frame where there is no G-buffer pass).
  [[nodiscard]] double shadingMs() const { return timing.totalMs - pass("gbuffer").value_or(0.0); }
  /// Shading ns per light reaching a covered pixel.
  [[nodiscard]] double nsPerLightPixel() const;
  /// Shading ns per pixel x light (= ms per light per megapixel).
  [[nodiscard]] double nsPerPixelLight() const;
  /// Shading time over the floor, if known.
  [[nodiscard]] std::optional<double> vsFloor() const;
};

/// `v` as printf's %.<digits>g.
[[nodiscard]] std::string number(double v, int digits = 6);

/// The kernel row at the same point as `row`, if one ran.
[[nodiscard]] const Row* kernelRow(const std::vector<Row>& rows, const Row& row);

/// The same point (mode, sweep, size, light count).
[[nodiscard]] bool samePoint(const Row& a, const Row& b);

/// lights.csv: the documented header, one line per row.
void writeCsv(const std::filesystem::path& file, const std::vector<Row>& rows);
/// The rows of an earlier lights.csv (for --append); throws fw::Error naming the file and line on a
/// row it cannot read.
[[nodiscard]] std::vector<Row> readCsv(const std::filesystem::path& file);
/// lights.json: `settings` and every row.
void writeJson(const std::filesystem::path& file, const std::vector<Row>& rows, const nlohmann::json& settings);

}  // namespace bench::lights
