#include "oracle/cpu_shading/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "fw/base/error.hpp"
#include "fw/scene/png.hpp"

namespace oracle::cpu_shading {

using fw::scene::Image8;

double Comparison::withinShare() const { return covered == 0 ? 1.0 : double(within) / double(covered); }

double Comparison::mismatchShare() const { return covered == 0 ? 0.0 : double(coverageMismatches) / double(covered); }

namespace {
// The pixels a share of `covered` allows: at least one, unless the share is 0 (a test that allows none).
double allowedPixels(double share, std::uint64_t covered) {
  if (!(share > 0.0)) return 0.0;
  return std::max(share * double(covered), 1.0);
}
}  // namespace

double Comparison::allowedBeyond() const { return allowedPixels(1.0 - tolerance.minWithinShare, covered); }

double Comparison::allowedMismatches() const { return allowedPixels(tolerance.maxMismatchShare, covered); }

bool Comparison::passes() const {
  // Nothing covered in either image: both must be pure background, to the byte.
  if (covered == 0) return largestDifference == 0;
  return double(covered - within) <= allowedBeyond() && double(coverageMismatches) <= allowedMismatches();
}

std::string Tolerance::describe() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "at most max(%.1f%% of covered pixels, 1 pixel) beyond %d steps, coverage mismatches at most "
                "max(%.1f%% of covered pixels, 1 pixel)",
                100.0 * (1.0 - minWithinShare), steps, 100.0 * maxMismatchShare);
  return buf;
}

std::string Comparison::summary() const {
  char psnrText[32];
  if (std::isinf(psnr)) {
    std::snprintf(psnrText, sizeof psnrText, "inf");
  } else {
    std::snprintf(psnrText, sizeof psnrText, "%.2f", psnr);
  }
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "pixels compared %llu (covered %llu), coverage mismatches %llu (%.3f%%, %g allowed), within %d steps "
                "%.3f%% (%llu beyond, %g allowed), largest difference %d, PSNR %s dB: %s",
                static_cast<unsigned long long>(pixels), static_cast<unsigned long long>(covered),
                static_cast<unsigned long long>(coverageMismatches), 100.0 * mismatchShare(),
                std::floor(allowedMismatches()), tolerance.steps, 100.0 * withinShare(),
                static_cast<unsigned long long>(covered - within), std::floor(allowedBeyond()), largestDifference,
                psnrText, passes() ? "PASS" : "FAIL");
  return buf;
}

glm::u8vec3 clearColor8(glm::vec3 c) {
  auto to8 = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(double(v), 0.0, 1.0) * 255.0)); };
  return {to8(c.r), to8(c.g), to8(c.b)};
}

Comparison compareImages(const Image8& result, const Image8& reference, std::span<const std::uint8_t> referenceCoverage,
                         glm::u8vec3 clear, const Tolerance& tolerance, const Image8* alternative) {
  const std::size_t n = std::size_t{reference.width} * reference.height;
  if (result.width != reference.width || result.height != reference.height || result.rgba.size() != n * 4 ||
      reference.rgba.size() != n * 4 || referenceCoverage.size() != n) {
    throw fw::Error("compareImages: the result is " + std::to_string(result.width) + "x" +
                    std::to_string(result.height) + ", the reference " + std::to_string(reference.width) + "x" +
                    std::to_string(reference.height) + " with " + std::to_string(referenceCoverage.size()) +
                    " coverage entries: sizes must match");
  }
  if (alternative && (alternative->width != reference.width || alternative->height != reference.height ||
                      alternative->rgba.size() != n * 4)) {
    throw fw::Error("compareImages: the alternative reference is " + std::to_string(alternative->width) + "x" +
                    std::to_string(alternative->height) + ", the reference " + std::to_string(reference.width) + "x" +
                    std::to_string(reference.height) + ": sizes must match");
  }
  Comparison c;
  c.width = reference.width;
  c.height = reference.height;
  c.pixels = n;
  c.tolerance = tolerance;
  c.difference.assign(n, 0);
  c.mismatch.assign(n, 0);
  double squared = 0.0;
  for (std::size_t p = 0; p < n; ++p) {
    const std::uint8_t* r = &result.rgba[4 * p];
    const std::uint8_t* e = &reference.rgba[4 * p];
    int diff = 0;
    const std::uint8_t* a = alternative ? &alternative->rgba[4 * p] : e;
    for (int k = 0; k < 3; ++k) {
      const int d = std::min(std::abs(int(r[k]) - int(e[k])), std::abs(int(r[k]) - int(a[k])));
      diff = std::max(diff, d);
      squared += double(d) * d;
    }
    c.difference[p] = static_cast<std::uint8_t>(diff);
    c.largestDifference = std::max(c.largestDifference, diff);
    const bool refCovered = referenceCoverage[p] != 0;
    const bool isClear = r[0] == clear.r && r[1] == clear.g && r[2] == clear.b;
    const bool refIsClear = e[0] == clear.r && e[1] == clear.g && e[2] == clear.b;
    const bool resultCovered = !isClear || (refCovered && refIsClear);
    if (!refCovered && !resultCovered) continue;
    ++c.covered;
    if (refCovered != resultCovered) {
      ++c.coverageMismatches;
      c.mismatch[p] = 1;
    }
    if (diff <= tolerance.steps) ++c.within;
  }
  const double mse = squared / (3.0 * double(std::max<std::size_t>(n, 1)));
  c.psnr = mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
  return c;
}

Image8 heatMap(const Comparison& c) {
  Image8 img{c.width, c.height, std::vector<std::uint8_t>(c.difference.size() * 4)};
  for (std::size_t p = 0; p < c.difference.size(); ++p) {
    std::uint8_t* out = &img.rgba[4 * p];
    out[3] = 255;
    const int d = c.difference[p];
    if (c.mismatch[p]) {
      out[0] = 255, out[1] = 0, out[2] = 255;  // coverage differs: magenta
    } else if (d == 0) {
      out[0] = out[1] = out[2] = 0;
    } else if (d <= c.tolerance.steps) {
      out[0] = 0, out[1] = 0, out[2] = 110;  // within tolerance: dark blue
    } else {
      // yellow (just over) -> red (32 steps and more)
      const double t = std::clamp(double(d - c.tolerance.steps) / double(32 - c.tolerance.steps), 0.0, 1.0);
      out[0] = 255, out[1] = static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - t))), out[2] = 0;
    }
  }
  return img;
}

ComparisonFiles writeComparisonImages(const std::filesystem::path& dir, const std::string& stem, const Image8& result,
                                      const Image8& reference, const Comparison& comparison) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw fw::Error("cannot create the folder '" + dir.string() + "': " + ec.message());
  ComparisonFiles files{dir / (stem + "-result.png"), dir / (stem + "-reference.png"), dir / (stem + "-diff.png")};
  const Image8 heat = heatMap(comparison);
  fw::scene::writePng(files.result, int(result.width), int(result.height), result.rgba);
  fw::scene::writePng(files.reference, int(reference.width), int(reference.height), reference.rgba);
  fw::scene::writePng(files.diff, int(heat.width), int(heat.height), heat.rgba);
  return files;
}

}  // namespace oracle::cpu_shading
