// Every deferred mode's composite against forward's image of the same frame, not only against its own
// CPU reference: the G-buffer may cost no visible precision (docs/rendering.md, "G-buffer"), so the
// two GPU images must agree within the image tolerance (oracle/cpu_shading/compare.hpp; coverage
// from the CPU reference's rasteriser, an oracle that shares no code with the renderers). On the
// device (lavapipe on CI, validation layer on: any message fails), for
//   - every shipped scene (scenes/*.json, scenes/checks/*.json) at 161x121, or TESTBED_IMAGE_SIZE=WxH;
//   - TESTBED_RANDOM_SCENES random scenes (fw/cases/random_render_scene.hpp, each at its own size)
//     from seed TESTBED_RANDOM_SEED on (defaults 3 and 26001: a small CTest cost; the 40-scene check
//     of docs/render-modes.md sets both).
// Each comparison prints one line "deferred-vs-forward SCENE MODE WxH: <summary>", the measurement
// docs/render-modes.md ("G-buffer precision") sums.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "fw/cases/random_render_scene.hpp"
#include "fw/render/offscreen.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/scene.hpp"
#include "image_check.hpp"
#include "oracle/cpu_shading/compare.hpp"
#include "oracle/cpu_shading/reference.hpp"
#include "vulkan_fixture.hpp"

namespace {

namespace cs = oracle::cpu_shading;
namespace fs = std::filesystem;
using namespace fw;

const fs::path kScenes = fs::path(TESTBED_SOURCE_DIR) / "scenes";

// A whole number from the environment variable `name`, or `fallback` when it is unset.
std::uint64_t environmentNumber(const char* name, std::uint64_t fallback) {
  const char* text = std::getenv(name);
  if (text == nullptr || *text == '\0') return fallback;
  char* end = nullptr;
  const unsigned long long value = std::strtoull(text, &end, 10);
  if (*end != '\0') throw std::invalid_argument(std::string(name) + "='" + text + "': expected a whole number");
  return value;
}

struct Size {
  std::uint32_t width = 161, height = 121;
};

// TESTBED_IMAGE_SIZE=WxH, else 161x121 (odd: neither side a multiple of 16).
Size shippedSize() {
  Size size;
  const char* text = std::getenv("TESTBED_IMAGE_SIZE");
  if (text == nullptr || *text == '\0') return size;
  unsigned w = 0, h = 0;
  char tail = 0;
  if (std::sscanf(text, "%ux%u%c", &w, &h, &tail) != 2 || w == 0 || h == 0 || w > 16384 || h > 16384) {
    throw std::invalid_argument(std::string("TESTBED_IMAGE_SIZE='") + text + "': expected WxH, each 1..16384");
  }
  return {w, h};
}

// "many_lights", "checks/grazing", ...: every shipped scene, sorted.
std::vector<std::string> shippedScenes() {
  std::vector<std::string> names;
  for (const char* folder : {"", "checks/"}) {
    for (const fs::directory_entry& e : fs::directory_iterator(kScenes / folder)) {
      if (e.path().extension() == ".json") names.push_back(folder + e.path().stem().string());
    }
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::vector<std::uint64_t> randomSeeds() {
  const std::uint64_t first = environmentNumber("TESTBED_RANDOM_SEED", 26001);
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t k = 0; k < environmentNumber("TESTBED_RANDOM_SCENES", 3); ++k) seeds.push_back(first + k);
  return seeds;
}

std::string testName(std::string n) {
  for (char& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return n;
}

class DeferredEqualsForward : public test_vulkan::ValidatedContextTest {
 protected:
  [[nodiscard]] fw::scene::Image8 render(const scene::Scene& s, Size size, const std::string& mode) const {
    render::RenderedImage img =
        render::renderOffscreen(*context, s, size.width, size.height, render::DebugView::Composite, mode);
    return fw::scene::Image8{img.width, img.height, std::move(img.rgba)};
  }

  // Every built deferred mode's composite within the default tolerance of forward's.
  void expectEveryDeferredModeMatchesForward(const scene::Scene& s, Size size, const std::string& label) const {
    const cs::ReferenceImage raster =
        cs::renderReference(s, {.width = size.width, .height = size.height, .lighting = false});
    const glm::u8vec3 clear = cs::clearColor8(s.render.clearColor);
    const fw::scene::Image8 forward = render(s, size, "forward");
    for (const std::string& mode : render::builtRenderModes()) {
      if (mode == "forward") continue;
      const fw::scene::Image8 deferred = render(s, size, mode);
      const cs::Comparison c = cs::compareImages(deferred, forward, raster.coverage, clear);
      std::printf("deferred-vs-forward %s %s %ux%u: %s\n", label.c_str(), mode.c_str(), size.width, size.height,
                  c.summary().c_str());
      EXPECT_TRUE(c.passes()) << label << ", " << mode << " vs forward: " << c.summary() << "; "
                              << test_images::keepImages(deferred, forward, c, testName(label + "_" + mode));
    }
  }
};

class ShippedScene : public DeferredEqualsForward, public ::testing::WithParamInterface<std::string> {};

TEST_P(ShippedScene, EveryDeferredCompositeWithinToleranceOfForward) {
  const scene::Scene s = scene::loadScene(kScenes / (GetParam() + ".json"));
  expectEveryDeferredModeMatchesForward(s, shippedSize(), GetParam());
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedScene, ::testing::ValuesIn(shippedScenes()),
                         [](const auto& info) { return testName(info.param); });

class RandomScene : public DeferredEqualsForward, public ::testing::WithParamInterface<std::uint64_t> {};

TEST_P(RandomScene, EveryDeferredCompositeWithinToleranceOfForward) {
  const std::uint64_t seed = GetParam();
  const std::string text = fw::cases::randomRenderScene(seed, (kScenes / "assets").generic_string(), 0, 0);
  const scene::Scene s = scene::loadSceneFromText(text, kScenes / ("random-" + std::to_string(seed) + ".json"));
  expectEveryDeferredModeMatchesForward(s, {s.render.width, s.render.height}, "random-" + std::to_string(seed));
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomScene, ::testing::ValuesIn(randomSeeds()));
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(RandomScene);

}  // namespace
