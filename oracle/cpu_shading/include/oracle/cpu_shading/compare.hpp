// oracle::cpu_shading image comparison: a rendered image (the GPU's) against the CPU reference's,
// with the metrics and the tolerance of docs/rendering.md ("Image comparison"), and the pictures a person
// looks at when it fails (result, reference, difference heat-map).
//
// Definitions (all counts are pixels):
//   difference(p)  the largest of |result - reference| over the R, G, B channels, in 8-bit steps
//                  (alpha is not compared: both images are opaque); given an alternative reference,
//                  each channel's the smaller of its differences to the two.
//   reference covered(p)  the reference's own coverage mask: some triangle wrote the pixel.
//   result covered(p)     the result pixel differs from the clear colour round(255 * clearColor);
//                  a result pixel equal to the clear colour counts as covered too where the
//                  reference's covered pixel itself has exactly the clear colour (the GPU image
//                  cannot show coverage there, and such a pixel is no mismatch).
//   covered        covered in either image (the union): the pixels the tolerance is about.
//   coverage mismatch     covered in exactly one image.
//   within         covered pixels whose difference is at most Tolerance::steps (2).
//   PSNR           10 log10(255^2 / MSE) over the R, G, B channels of every pixel of the image
//                  (infinity when the images are equal).
// Tolerance (docs/rendering.md, "Image comparison"): at most max(0.5% of covered, 1 pixel) beyond 2 steps, and
// coverage mismatches at most max(0.2% of covered, 1 pixel); a share of 0 (a test's tighter bound) allows
// none. An image where nothing is covered in either passes only when the two are equal to the byte.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "fw/scene/image_file.hpp"

namespace oracle::cpu_shading {

/// The tolerance of docs/rendering.md; a test may state a tighter one.
struct Tolerance {
  int steps = 2;  ///< a covered pixel is "within" when its difference is at most this
  /// Required share of covered pixels within `steps`: at most max((1 - it) covered, 1) pixels beyond
  /// (none when it is 1).
  double minWithinShare = 0.995;
  /// Allowed coverage mismatches: at most max(it covered, 1) pixels (none when it is 0).
  double maxMismatchShare = 0.002;

  /// "at most max(0.5% of covered pixels, 1 pixel) beyond 2 steps, coverage mismatches at most
  /// max(0.2% of covered pixels, 1 pixel)" for the defaults (what check-render prints).
  [[nodiscard]] std::string describe() const;
};

/// The metrics of one comparison (see the definitions above) and the per-pixel data for the heat-map.
struct Comparison {
  std::uint32_t width = 0;               ///< image width
  std::uint32_t height = 0;              ///< image height
  std::uint64_t pixels = 0;              ///< width * height
  std::uint64_t covered = 0;             ///< covered in either image
  std::uint64_t coverageMismatches = 0;  ///< covered in exactly one image
  std::uint64_t within = 0;              ///< covered pixels with difference <= tolerance.steps
  int largestDifference = 0;             ///< over every pixel, in 8-bit steps
  double psnr = 0.0;                     ///< dB over all pixels' RGB; +infinity when equal
  Tolerance tolerance;                   ///< what passes() checks
  std::vector<std::uint8_t> difference;  ///< per pixel, in steps (0..255)
  std::vector<std::uint8_t> mismatch;    ///< per pixel, 1 where coverage differs

  /// within / covered (1 when nothing is covered).
  [[nodiscard]] double withinShare() const;
  /// coverageMismatches / covered (0 when nothing is covered).
  [[nodiscard]] double mismatchShare() const;
  /// Covered pixels that may lie beyond tolerance.steps: max((1 - minWithinShare) covered, 1), 0 when
  /// minWithinShare is 1.
  [[nodiscard]] double allowedBeyond() const;
  /// Coverage mismatches allowed: max(maxMismatchShare covered, 1), 0 when maxMismatchShare is 0.
  [[nodiscard]] double allowedMismatches() const;
  /// The tolerance holds (nothing covered: the images are equal, largestDifference == 0).
  [[nodiscard]] bool passes() const;
  /// One line: "pixels compared N (covered C), coverage mismatches M (x%, A allowed), within 2 steps y%
  /// (B beyond, A allowed), largest difference D, PSNR P dB", then PASS or FAIL.
  [[nodiscard]] std::string summary() const;
};

/// Compares `result` (the GPU image) with `reference`, whose coverage mask is `referenceCoverage`
/// (one byte per pixel, non-zero = covered); `clear` is the scene's clear colour in 8-bit steps.
/// With `alternative` (a second image that is as right as the reference), a channel's difference is
/// the smaller of those to the two images; coverage still follows `reference`. Throws fw::Error
/// when the sizes differ.
[[nodiscard]] Comparison compareImages(const fw::scene::Image8& result, const fw::scene::Image8& reference,
                                       std::span<const std::uint8_t> referenceCoverage, glm::u8vec3 clear,
                                       const Tolerance& tolerance = {}, const fw::scene::Image8* alternative = nullptr);

/// The difference heat-map: black where equal, dark blue for 1..steps, then yellow -> red as the
/// difference grows to 32 steps and beyond, magenta where coverage differs.
[[nodiscard]] fw::scene::Image8 heatMap(const Comparison& comparison);

/// The three PNG paths writeComparisonImages produces.
struct ComparisonFiles {
  std::filesystem::path result, reference, diff;  ///< <dir>/<stem>-result.png, -reference.png, -diff.png
};

/// Writes result, reference and the heat-map as PNGs into `dir` (created if missing), named
/// <stem>-result.png, <stem>-reference.png, <stem>-diff.png. Throws fw::Error if it cannot.
ComparisonFiles writeComparisonImages(const std::filesystem::path& dir, const std::string& stem,
                                      const fw::scene::Image8& result, const fw::scene::Image8& reference,
                                      const Comparison& comparison);

/// round(255 * clamp(c, 0, 1)) per channel: the stored bytes of a clear colour.
[[nodiscard]] glm::u8vec3 clearColor8(glm::vec3 clearColor);

}  // namespace oracle::cpu_shading
