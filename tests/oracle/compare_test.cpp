// The image comparison of docs/rendering.md on small images made by hand, whose metrics are counted here.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "oracle/cpu_shading/compare.hpp"

namespace {

namespace cs = oracle::cpu_shading;

constexpr glm::u8vec3 kClear{51, 102, 153};

// A 40x25 image (1000 pixels) of one colour, every pixel covered by the reference.
struct Pair {
  fw::scene::Image8 result{40, 25, {}}, reference{40, 25, {}};
  std::vector<std::uint8_t> coverage = std::vector<std::uint8_t>(1000, 1);
  Pair() {
    reference.rgba.resize(4000);
    for (int i = 0; i < 1000; ++i) set(reference, i, {100, 150, 200}), reference.rgba[4 * i + 3] = 255;
    result.rgba = reference.rgba;
  }
  void set(fw::scene::Image8& img, int pixel, glm::u8vec3 c) {
    img.rgba[4 * pixel] = c.r, img.rgba[4 * pixel + 1] = c.g, img.rgba[4 * pixel + 2] = c.b;
  }
};

TEST(Compare, IdenticalImagesPassWithInfinitePsnr) {
  Pair p;
  const cs::Comparison c = cs::compareImages(p.result, p.reference, p.coverage, kClear);
  EXPECT_TRUE(c.passes());
  EXPECT_EQ(c.pixels, 1000u);
  EXPECT_EQ(c.covered, 1000u);
  EXPECT_EQ(c.within, 1000u);
  EXPECT_EQ(c.coverageMismatches, 0u);
  EXPECT_EQ(c.largestDifference, 0);
  EXPECT_TRUE(std::isinf(c.psnr));
}

// 5 of 1000 pixels 3 steps off: 99.5% within 2 steps passes; 6 of them: 99.4% fails.
TEST(Compare, WithinShareThresholdIsNinetyNinePointFivePercent) {
  Pair p;
  for (int i = 0; i < 5; ++i) p.set(p.result, i * 7, {103, 150, 200});
  p.set(p.result, 500, {102, 152, 198});  // 2 steps: within
  cs::Comparison c = cs::compareImages(p.result, p.reference, p.coverage, kClear);
  EXPECT_EQ(c.within, 995u);
  EXPECT_EQ(c.largestDifference, 3);
  EXPECT_TRUE(c.passes()) << c.summary();
  p.set(p.result, 900, {100, 147, 200});
  c = cs::compareImages(p.result, p.reference, p.coverage, kClear);
  EXPECT_EQ(c.within, 994u);
  EXPECT_FALSE(c.passes()) << c.summary();
}

// The GPU image shows background where the reference covers: a mismatch. 2 of 1000 pass (0.2%), 3 fail.
TEST(Compare, CoverageMismatchThresholdIsZeroPointTwoPercent) {
  Pair p;
  p.set(p.result, 10, kClear);
  p.set(p.result, 20, kClear);
  cs::Comparison c = cs::compareImages(p.result, p.reference, p.coverage, kClear, {2, 0.99, 0.002});
  EXPECT_EQ(c.coverageMismatches, 2u);
  EXPECT_EQ(c.covered, 1000u);
  EXPECT_TRUE(c.passes()) << c.summary();
  // And the other way round: the reference has background where the GPU drew.
  p.coverage[30] = 0;
  p.set(p.reference, 30, kClear);
  c = cs::compareImages(p.result, p.reference, p.coverage, kClear, {2, 0.99, 0.002});
  EXPECT_EQ(c.coverageMismatches, 3u);
  EXPECT_FALSE(c.passes()) << c.summary();
  const fw::scene::Image8 heat = cs::heatMap(c);
  EXPECT_EQ(heat.rgba[4 * 30], 255);  // magenta
  EXPECT_EQ(heat.rgba[4 * 30 + 1], 0);
  EXPECT_EQ(heat.rgba[4 * 30 + 2], 255);
  EXPECT_EQ(heat.rgba[4 * 31], 0);  // equal: black
}

// Background in both images is not covered and not counted; a covered reference pixel that happens
// to have the clear colour is no mismatch when the GPU shows that colour too.
TEST(Compare, BackgroundInBothIsNotCoveredAndClearColouredCoverageIsNoMismatch) {
  Pair p;
  for (int i = 0; i < 400; ++i) {
    p.coverage[i] = 0;
    p.set(p.reference, i, kClear);
    p.set(p.result, i, kClear);
  }
  p.set(p.reference, 600, kClear);  // covered, but its colour is the clear colour
  p.set(p.result, 600, kClear);
  const cs::Comparison c = cs::compareImages(p.result, p.reference, p.coverage, kClear);
  EXPECT_EQ(c.covered, 600u);
  EXPECT_EQ(c.coverageMismatches, 0u);
  EXPECT_TRUE(c.passes());
}

// PSNR = 10 log10(255^2 / MSE) over 3 channels of all pixels: one channel 10 steps off in 1000 pixels.
TEST(Compare, PsnrIsOverAllRgbChannels) {
  Pair p;
  p.set(p.result, 0, {110, 150, 200});
  const cs::Comparison c = cs::compareImages(p.result, p.reference, p.coverage, kClear);
  EXPECT_NEAR(c.psnr, 10.0 * std::log10(255.0 * 255.0 * 3000.0 / 100.0), 1e-9);
  EXPECT_EQ(c.largestDifference, 10);
}

// With an alternative reference, each channel may match either image; a channel matching neither
// still counts, and so does a pixel whose channels match different ones.
TEST(Compare, AnAlternativeReferenceIsAcceptedChannelByChannel) {
  Pair p;
  fw::scene::Image8 alternative = p.reference;
  p.set(alternative, 0, {109, 150, 200});
  p.set(alternative, 1, {100, 141, 200});
  p.set(p.result, 0, {109, 150, 200});  // the alternative exactly
  p.set(p.result, 1, {100, 141, 200});  // the alternative exactly
  p.set(p.result, 2, {109, 150, 200});  // no alternative at this pixel: 9 steps
  cs::Comparison c = cs::compareImages(p.result, p.reference, p.coverage, kClear, {}, &alternative);
  EXPECT_EQ(c.difference[0], 0);
  EXPECT_EQ(c.difference[1], 0);
  EXPECT_EQ(c.difference[2], 9);
  EXPECT_EQ(c.within, 999u);
  p.set(p.result, 0, {109, 141, 200});  // red as the alternative, green 9 off both
  c = cs::compareImages(p.result, p.reference, p.coverage, kClear, {}, &alternative);
  EXPECT_EQ(c.difference[0], 9);
  // Without it, the same images differ where the result took the alternative.
  c = cs::compareImages(p.result, p.reference, p.coverage, kClear);
  EXPECT_EQ(c.difference[1], 9);
  fw::scene::Image8 small{2, 2, std::vector<std::uint8_t>(16, 0)};
  EXPECT_THROW((void)cs::compareImages(p.result, p.reference, p.coverage, kClear, {}, &small), std::exception);
}

TEST(Compare, SizeMismatchThrows) {
  Pair p;
  p.result.width = 20;
  EXPECT_THROW((void)cs::compareImages(p.result, p.reference, p.coverage, kClear), std::exception);
}

}  // namespace
