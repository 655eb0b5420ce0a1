#include "floor.hpp"

#include <array>

namespace bench::lights {

namespace {

/// One row of the device table: a part of the Vulkan device name and its vendor's figures.
struct TableEntry {
  const char* namePart;
  double bandwidthGBs, fp32Gflops;
};

// The vendors' data-sheet figures (memory bandwidth; FP32 non-tensor peak at the boost clock). The
// first entry whose name part the device name contains applies, so the more specific come first.
constexpr std::array<TableEntry, 5> kTable{{
    {"H100 PCIe", 2000.0, 51200.0},  // NVIDIA H100 PCIe: HBM2e 2.0 TB/s, 51.2 TFLOPS
    {"H100 NVL", 3900.0, 60000.0},   // NVIDIA H100 NVL: HBM3 3.9 TB/s, 60 TFLOPS
    {"H100", 3350.0, 66900.0},       // NVIDIA H100 SXM5 ("H100 80GB HBM3"): HBM3 3.35 TB/s, 66.9 TFLOPS
    {"H200 NVL", 4800.0, 60000.0},   // NVIDIA H200 NVL: HBM3e 4.8 TB/s, 60 TFLOPS
    {"H200", 4800.0, 66900.0},       // NVIDIA H200 SXM: HBM3e 4.8 TB/s, 66.9 TFLOPS
}};

}  // namespace

std::optional<DevicePeak> devicePeak(const std::string& deviceName, double bandwidthGBs, double peakGflops) {
  DevicePeak peak;
  for (const TableEntry& e : kTable) {
    if (deviceName.find(e.namePart) == std::string::npos) continue;
    peak = {e.bandwidthGBs, e.fp32Gflops, std::string("table: ") + e.namePart};
    break;
  }
  if (bandwidthGBs > 0.0 || peakGflops > 0.0) {
    if (bandwidthGBs > 0.0) peak.bandwidthGBs = bandwidthGBs;
    if (peakGflops > 0.0) peak.fp32Gflops = peakGflops;
    peak.source = peak.source.empty() ? "--bandwidth-gbs / --peak-gflops" : peak.source + ", overridden by the flags";
  }
  if (peak.bandwidthGBs <= 0.0 || peak.fp32Gflops <= 0.0) return std::nullopt;
  return peak;
}

Floor lightingFloor(const DevicePeak& peak, double pixels, double gbufferBytesPerPixel, double outputBytesPerPixel,
                    double pairs) {
  Floor f;
  f.bytes = pixels * (gbufferBytesPerPixel + outputBytesPerPixel);
  f.memoryMs = f.bytes / (peak.bandwidthGBs * 1e9) * 1e3;
  f.pairs = pairs;
  f.arithmeticMs = pairs * kFlopsPerPair / (peak.fp32Gflops * 1e9) * 1e3;
  return f;
}

}  // namespace bench::lights
