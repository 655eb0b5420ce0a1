// Image assertions for GoogleTest that leave pictures behind when they fail.
//
//   EXPECT_TRUE(test_images::imagesMatch(gpu, reference, frame.coverage, clear));
//   EXPECT_TRUE(test_images::imagesEqual(width, height, gotRgba, expectedRgba, "mirror"));
//
// On failure both write <test suite>.<test name>[-label]-result.png, -reference.png and -diff.png
// (the heat-map of oracle/cpu_shading/compare.hpp) into failedImageDir() and name the files and the
// metrics in the failure message. Images are 8-bit RGBA, rows top first (fw::scene::Image8, which
// fw::render::RenderedImage is too).
#pragma once

#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

#include "oracle/cpu_shading/compare.hpp"
#include "oracle/cpu_shading/reference.hpp"

namespace test_images {

/// Where failed image tests write their PNGs: $TESTBED_TEST_IMAGE_DIR, else <working dir>/failed-images
/// (CTest runs each test binary in its build folder, build/<preset>/tests/<area>/).
[[nodiscard]] std::filesystem::path failedImageDir();

/// An fw::scene::Image8 holding a copy of `rgba` (width * height * 4 bytes).
[[nodiscard]] fw::scene::Image8 image(std::uint32_t width, std::uint32_t height, std::span<const std::uint8_t> rgba);

/// `result` is within `tolerance` of `reference` (whose coverage mask is `coverage`; `clear` the clear
/// colour in 8-bit steps), or of `alternative` channel by channel where given (compareImages). The
/// message carries Comparison::summary(); on failure the PNGs are written.
[[nodiscard]] ::testing::AssertionResult imagesMatch(const fw::scene::Image8& result,
                                                     const fw::scene::Image8& reference,
                                                     std::span<const std::uint8_t> coverage, glm::u8vec3 clear,
                                                     const oracle::cpu_shading::Tolerance& tolerance = {},
                                                     const std::string& label = {},
                                                     const fw::scene::Image8* alternative = nullptr);

/// `result` (a GPU image of `view`) against `frame`'s image of it, with imagesMatch: coverage from
/// the frame. Every GPU-against-reference check goes through here.
[[nodiscard]] ::testing::AssertionResult matchesFrame(const fw::scene::Image8& result,
                                                      const oracle::cpu_shading::ReferenceImage& frame,
                                                      oracle::cpu_shading::View view, glm::u8vec3 clear,
                                                      const oracle::cpu_shading::Tolerance& tolerance = {},
                                                      const std::string& label = {});

/// The two images are equal byte for byte (RGB); on failure the PNGs are written (coverage from
/// `expected`'s non-`clear` pixels is not used: every pixel counts).
[[nodiscard]] ::testing::AssertionResult imagesEqual(const fw::scene::Image8& result, const fw::scene::Image8& expected,
                                                     const std::string& label = {});

/// Writes result / reference / diff PNGs for the current test now (for checks that fail by a rule
/// of their own); returns a sentence naming the files, for the failure message.
std::string keepImages(const fw::scene::Image8& result, const fw::scene::Image8& reference,
                       const oracle::cpu_shading::Comparison& comparison, const std::string& label = {});

}  // namespace test_images
