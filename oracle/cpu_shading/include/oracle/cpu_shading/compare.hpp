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
// Tolerance (docs/rendering.md): within >= 99.5% of covered, coverage mismatches <= 0.2% of covered; an image
// where nothing is covered in either passes when both are pure background.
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
  int steps = 2;                    ///< a covered pixel is "within" when its difference is at most this
  double minWithinShare = 0.995;    ///< required share of covered pixels within `steps`
  double maxMismatchShare = 0.002;  ///< allowed coverage mismatches, as a share of covered pixels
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
  /// The tolerance holds.
  [[nodiscard]] bool passes() const;
  /// One line: "pixels compared N (covered C), coverage mismatches M (x%), within 2 steps y%, largest
  /// difference D, PSNR P dB", then PASS/FAIL against the tolerance.
  [[nodiscard]] std::string summary() const;
};

/// Compares `result` (the GPU image) with `reference`, whose coverage mask is `referenceCoverage`
/// (one byte per pixel, non-zero = covered); `clear` is the scene's clear colour in 8-bit steps.
/// With `alternative` (viewImage(image, view, true): the reference where the GPU stored the other
/// neighbour of an ambiguous G-buffer byte), a channel's difference is the smaller of those to the
/// two images; coverage still follows `reference`. Throws fw::Error when the sizes differ.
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
