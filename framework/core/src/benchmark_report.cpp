#include "fw/core/benchmark_report.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "fw/base/error.hpp"
#include "fw/core/frame_timer.hpp"

namespace fw::core {

namespace {

/// The nearest-rank percentile p (0..100) of sorted `values`.
double nearestRank(const std::vector<double>& sorted, double p) {
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

nlohmann::json spreadJson(const Spread& s) { return {{"median", s.median}, {"p95", s.p95}, {"p99", s.p99}}; }

std::string spreadText(const Spread& s) {
  char line[96];
  std::snprintf(line, sizeof line, "median %.3f ms, p95 %.3f ms, p99 %.3f ms", s.median, s.p95, s.p99);
  return line;
}

}  // namespace

Spread spreadOf(const std::vector<double>& values) {
  if (values.empty()) throw Error("spreadOf: no values");
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  return {median(sorted), nearestRank(sorted, 95.0), nearestRank(sorted, 99.0)};
}

BenchmarkReport makeBenchmarkReport(std::string device, std::uint32_t width, std::uint32_t height,
                                    const std::vector<double>& cpuMs,
                                    const std::vector<std::vector<PassTime>>& passes) {
  BenchmarkReport report;
  report.device = std::move(device);
  report.width = width;
  report.height = height;
  report.frames = cpuMs.size();
  if (cpuMs.empty()) return report;
  report.cpuFrameMs = spreadOf(cpuMs);
  std::vector<std::string> names;
  std::vector<std::vector<double>> times;
  std::vector<double> totals;
  for (const std::vector<PassTime>& frame : passes) {
    double total = 0.0;
    for (const PassTime& t : frame) {
      const auto it = std::find(names.begin(), names.end(), t.pass);
      const auto index = static_cast<std::size_t>(it - names.begin());
      if (it == names.end()) names.push_back(t.pass), times.emplace_back();
      times[index].push_back(t.milliseconds);
      total += t.milliseconds;
    }
    totals.push_back(total);
  }
  if (!totals.empty()) report.gpuFrameMs = spreadOf(totals);
  for (std::size_t i = 0; i < names.size(); ++i) report.passes.emplace_back(names[i], spreadOf(times[i]));
  return report;
}

std::string BenchmarkReport::text() const {
  std::string out = "benchmark: " + device + ", " + std::to_string(width) + "x" + std::to_string(height) + ", " +
                    std::to_string(frames) + " frames timed";
  for (const auto& [key, value] : settings) out += ", " + key + " " + value;
  char fpsText[64];
  std::snprintf(fpsText, sizeof fpsText, "\nfps (median): %.1f\n", fps());
  out += fpsText;
  out += "cpu frame: " + spreadText(cpuFrameMs) + "\n";
  out += "gpu frame: " + spreadText(gpuFrameMs) + "\n";
  for (const auto& [pass, spread] : passes) out += "  pass " + pass + ": " + spreadText(spread) + "\n";
  return out;
}

std::string BenchmarkReport::json() const {
  nlohmann::json settingsJson = nlohmann::json::object();
  for (const auto& [key, value] : settings) settingsJson[key] = value;
  nlohmann::json passList = nlohmann::json::array();
  for (const auto& [pass, spread] : passes) {
    nlohmann::json p = spreadJson(spread);
    p["pass"] = pass;
    passList.push_back(p);
  }
  const nlohmann::json j = {{"device", device},
                            {"width", width},
                            {"height", height},
                            {"frames", frames},
                            {"settings", settingsJson},
                            {"fps", fps()},
                            {"cpu_frame_ms", spreadJson(cpuFrameMs)},
                            {"gpu_frame_ms", spreadJson(gpuFrameMs)},
                            {"passes", passList}};
  return j.dump(2) + "\n";
}

}  // namespace fw::core
