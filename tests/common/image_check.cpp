#include "image_check.hpp"

#include <cstdlib>
#include <vector>

namespace test_images {

namespace cs = oracle::cpu_shading;

std::filesystem::path failedImageDir() {
  if (const char* dir = std::getenv("TESTBED_TEST_IMAGE_DIR"); dir != nullptr && *dir != '\0') return dir;
  return std::filesystem::current_path() / "failed-images";
}

fw::scene::Image8 image(std::uint32_t width, std::uint32_t height, std::span<const std::uint8_t> rgba) {
  return fw::scene::Image8{width, height, std::vector<std::uint8_t>(rgba.begin(), rgba.end())};
}

namespace {
// "<suite>.<test>[-label]" with characters that do not belong in a file name replaced.
std::string stemFor(const std::string& label) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string stem = info != nullptr ? std::string(info->test_suite_name()) + "." + info->name() : "image";
  if (!label.empty()) stem += "-" + label;
  for (char& c : stem) {
    const bool ok =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '_';
    if (!ok) c = '_';
  }
  return stem;
}
}  // namespace

std::string keepImages(const fw::scene::Image8& result, const fw::scene::Image8& reference,
                       const cs::Comparison& comparison, const std::string& label) {
  try {
    const cs::ComparisonFiles files =
        cs::writeComparisonImages(failedImageDir(), stemFor(label), result, reference, comparison);
    return "images: " + files.result.string() + ", " + files.reference.string() + ", " + files.diff.string();
  } catch (const std::exception& e) {
    return std::string("(could not write the images: ") + e.what() + ")";
  }
}

::testing::AssertionResult imagesMatch(const fw::scene::Image8& result, const fw::scene::Image8& reference,
                                       std::span<const std::uint8_t> coverage, glm::u8vec3 clear,
                                       const cs::Tolerance& tolerance, const std::string& label,
                                       const fw::scene::Image8* alternative) {
  const cs::Comparison c = cs::compareImages(result, reference, coverage, clear, tolerance, alternative);
  if (c.passes()) return ::testing::AssertionSuccess() << c.summary();
  return ::testing::AssertionFailure() << (label.empty() ? "" : label + ": ") << c.summary() << "\n"
                                       << keepImages(result, reference, c, label);
}

::testing::AssertionResult matchesFrame(const fw::scene::Image8& result, const cs::ReferenceImage& frame, cs::View view,
                                        glm::u8vec3 clear, const cs::Tolerance& tolerance, const std::string& label) {
  return imagesMatch(result, cs::viewImage(frame, view), frame.coverage, clear, tolerance, label);
}

::testing::AssertionResult imagesEqual(const fw::scene::Image8& result, const fw::scene::Image8& expected,
                                       const std::string& label) {
  // Every pixel counts as covered: a mask of ones, and a tolerance of zero steps for all of them.
  const std::vector<std::uint8_t> all(std::size_t{expected.width} * expected.height, 1);
  const cs::Tolerance exact{0, 1.0, 0.0};
  const cs::Comparison c = cs::compareImages(result, expected, all, glm::u8vec3(0), exact);
  if (c.largestDifference == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << (label.empty() ? "" : label + ": ") << "images differ: " << c.summary()
                                       << "\n"
                                       << keepImages(result, expected, c, label);
}

}  // namespace test_images
