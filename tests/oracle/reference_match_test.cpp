// The Vulkan renderer (fw::render::renderOffscreen, lavapipe on CI, validation layer on) against the
// CPU shading reference, pixel by pixel, with the tolerance of docs/rendering.md unless a test states a tighter
// one: every shipped scene in every view at a small and an odd size, several in-range lights of
// different colours, a camera of aspect 2.67, a stretched texture; plus two properties of the GPU
// image itself: the top-left rule on edges through pixel centres, and light additivity in linear
// values. A failing comparison leaves result/reference/diff PNGs (tests/common/image_check.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/offscreen.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/png.hpp"
#include "fw/scene/scene.hpp"
#include "image_check.hpp"
#include "oracle/cpu_shading/reference.hpp"
#include "test_scenes.hpp"
#include "vulkan_fixture.hpp"

namespace {

namespace cs = oracle::cpu_shading;
using namespace fw;

class ReferenceMatch : public test_vulkan::ValidatedContextTest {
 protected:
  [[nodiscard]] fw::scene::Image8 gpu(const scene::Scene& s, std::uint32_t w, std::uint32_t h, const std::string& view,
                                      const std::string& mode = "forward") const {
    render::RenderedImage img = render::renderOffscreen(*context, s, w, h, render::parseDebugView(view), mode);
    return fw::scene::Image8{img.width, img.height, std::move(img.rgba)};
  }
  // The GPU image of `view` against the reference's.
  [[nodiscard]] ::testing::AssertionResult matches(const scene::Scene& s, std::uint32_t w, std::uint32_t h,
                                                   const std::string& view, const cs::Tolerance& tolerance = {},
                                                   const std::string& mode = "forward") const {
    const cs::View v = cs::parseView(view);
    const cs::ReferenceImage frame = cs::renderReference(
        s, {.width = w, .height = h, .fromGBuffer = mode != "forward", .lighting = v == cs::View::Composite});
    return test_images::matchesFrame(gpu(s, w, h, view, mode), frame, v, cs::clearColor8(s.render.clearColor),
                                     tolerance, view + "_" + mode);
  }
};

// ---- every shipped scene x every view of the renderer x two sizes ----

struct Size {
  std::uint32_t width, height;
};
void PrintTo(const Size& s, std::ostream* os) { *os << s.width << "x" << s.height; }

std::vector<std::string> shippedScenes() {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(TESTBED_SOURCE_DIR) / "scenes")) {
    if (e.path().extension() == ".json") names.push_back(e.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

class ShippedSceneMatchesReference : public ReferenceMatch,
                                     public ::testing::WithParamInterface<std::tuple<std::string, std::string, Size>> {
};

TEST_P(ShippedSceneMatchesReference, WithinTolerance) {
  const auto& [name, view, size] = GetParam();
  const scene::Scene s = scene::loadScene(std::filesystem::path(TESTBED_SOURCE_DIR) / "scenes" / (name + ".json"));
  EXPECT_TRUE(matches(s, size.width, size.height, view));
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedSceneMatchesReference,
                         ::testing::Combine(::testing::ValuesIn(shippedScenes()),
                                            ::testing::ValuesIn(render::debugViewNames()),
                                            ::testing::Values(Size{160, 120}, Size{333, 217})),
                         [](const auto& info) {
                           const Size size = std::get<2>(info.param);
                           return std::get<0>(info.param) + "_" + std::get<1>(info.param) + "_" +
                                  std::to_string(size.width) + "x" + std::to_string(size.height);
                         });

// ---- scenes/checks: the hard cases (geometry cut by the near and far planes, a sheared and a
// squashed instance, a grazing floor, a light inside an object and one on a surface, saturated
// highlights, a minified texture) and 256 small lights; every view at the odd size 333x217.
// scenes/checks/mirrored.json: mirrored instances (negative determinant) keep their outside faces.

class CheckSceneMatchesReference : public ReferenceMatch,
                                   public ::testing::WithParamInterface<std::tuple<std::string, std::string>> {};

TEST_P(CheckSceneMatchesReference, WithinToleranceAt333x217) {
  const auto& [name, view] = GetParam();
  const scene::Scene s =
      scene::loadScene(std::filesystem::path(TESTBED_SOURCE_DIR) / "scenes" / "checks" / (name + ".json"));
  EXPECT_TRUE(matches(s, 333, 217, view));
}

INSTANTIATE_TEST_SUITE_P(Checks, CheckSceneMatchesReference,
                         ::testing::Combine(::testing::Values("hard_cases", "lights_256", "mirrored"),
                                            ::testing::ValuesIn(render::debugViewNames())),
                         [](const auto& info) { return std::get<0>(info.param) + "_" + std::get<1>(info.param); });

// ---- the deferred modes x two shipped scenes x every view at 160x120 ----
// The textured scenes (many_lights, checks/hard_cases) in every deferred mode are in
// reference_modes_test.cpp: they passed only once colour textures were decoded exactly
// (fw::gpu::Texture; lavapipe's R8G8B8A8_SRGB decode is a polynomial approximation).

class DeferredSceneMatchesReference
    : public ReferenceMatch,
      public ::testing::WithParamInterface<std::tuple<std::string, std::string, std::string>> {};

TEST_P(DeferredSceneMatchesReference, WithinTolerance) {
  const auto& [mode, name, view] = GetParam();
  const scene::Scene s = scene::loadScene(std::filesystem::path(TESTBED_SOURCE_DIR) / "scenes" / (name + ".json"));
  EXPECT_TRUE(matches(s, 160, 120, view, {}, mode));
}

std::vector<std::string> deferredModes() {
  std::vector<std::string> modes;
  for (const std::string& m : render::builtRenderModes()) {
    if (m != "forward") modes.push_back(m);
  }
  return modes;
}

INSTANTIATE_TEST_SUITE_P(Deferred, DeferredSceneMatchesReference,
                         ::testing::Combine(::testing::ValuesIn(deferredModes()),
                                            ::testing::Values("shapes", "colliders"),
                                            ::testing::ValuesIn(render::debugViewNames())),
                         [](const auto& info) {
                           std::string n =
                               std::get<0>(info.param) + "_" + std::get<1>(info.param) + "_" + std::get<2>(info.param);
                           for (char& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return n;
                         });

// The deferred mode at an odd size (not a multiple of 16 in either direction), every view.
TEST_F(ReferenceMatch, DeferredAt333x217MatchesReferenceInEveryView) {
  const scene::Scene s = scene::loadScene(std::filesystem::path(TESTBED_SOURCE_DIR) / "scenes" / "shapes.json");
  for (const std::string& view : render::debugViewNames()) EXPECT_TRUE(matches(s, 333, 217, view, {}, "deferred"));
}

// ---- lights ----

// Four in-range lights of different colours: the comparison fails a shader that drops any of them.
// The set-up proves it: in the reference, removing any one light moves >= 5% of the covered pixels
// by more than 2 steps.
TEST_F(ReferenceMatch, SeveralColouredLightsInRangeMatchReference) {
  const scene::Scene s = test_scenes::colouredLightsScene();
  constexpr std::uint32_t w = 160, h = 120;
  const cs::ReferenceImage all = cs::renderReference(s, {.width = w, .height = h});
  const fw::scene::Image8 allImage = cs::viewImage(all, cs::View::Composite);
  for (std::size_t drop = 0; drop < s.lights.points.size(); ++drop) {
    scene::Scene fewer = s;
    fewer.lights.points.erase(fewer.lights.points.begin() + static_cast<std::ptrdiff_t>(drop));
    const cs::ReferenceImage f = cs::renderReference(fewer, {.width = w, .height = h});
    const cs::Comparison c = cs::compareImages(cs::viewImage(f, cs::View::Composite), allImage, all.coverage,
                                               cs::clearColor8(s.render.clearColor));
    ASSERT_LT(c.withinShare(), 0.95) << "set-up: light " << drop << " should matter on many pixels: " << c.summary();
  }
  EXPECT_TRUE(matches(s, w, h, "composite"));
}

// On the GPU image itself: with ambient 0, the linear value of lights A + B equals the value of A
// plus the value of B. Values are decoded from the 8-bit sRGB bytes; the bound per pixel is the
// linear width of 1.5 steps around each of the three bytes (half a step of rounding, one of float
// error), and clipped pixels (255) are left out.
TEST_F(ReferenceMatch, GpuImageOfTwoLightsIsTheSumOfEachLightsImageInEveryMode) {
  for (const std::string& mode : render::builtRenderModes()) {
    SCOPED_TRACE(mode);
    scene::Scene both = test_scenes::colouredLightsScene();
    both.lights.points.resize(2);
    both.lights.points[0].intensity = 1.2f;
    both.lights.points[1].intensity = 1.5f;
    scene::Scene onlyA = both, onlyB = both;
    onlyA.lights.points = {both.lights.points[0]};
    onlyB.lights.points = {both.lights.points[1]};
    constexpr std::uint32_t w = 160, h = 120;
    const fw::scene::Image8 ab = gpu(both, w, h, "composite", mode), a = gpu(onlyA, w, h, "composite", mode),
                            b = gpu(onlyB, w, h, "composite", mode);
    const cs::ReferenceImage ref = cs::renderReference(both, {.width = w, .height = h, .lighting = false});
    auto decode = [](double byte) { return cs::srgbDecode(std::clamp(byte, 0.0, 255.0) / 255.0); };
    auto width = [&](int byte) { return 0.5 * (decode(byte + 1.5) - decode(byte - 1.5)); };
    std::size_t checked = 0, bad = 0, litByBoth = 0;
    for (std::size_t p = 0; p < ref.coverage.size(); ++p) {
      if (!ref.coverage[p]) continue;
      for (int k = 0; k < 3; ++k) {
        const int vab = ab.rgba[4 * p + k], va = a.rgba[4 * p + k], vb = b.rgba[4 * p + k];
        if (vab == 255) continue;
        ++checked;
        const double err = std::abs(decode(vab) - (decode(va) + decode(vb)));
        if (err > width(vab) + width(va) + width(vb)) ++bad;
        litByBoth += va > 20 && vb > 20;
      }
    }
    ASSERT_GT(litByBoth, checked / 20) << "set-up: both lights should reach many pixels";
    EXPECT_EQ(bad, 0u) << "of " << checked << " channels, " << bad << " break additivity";
  }
}

// ---- the camera and the rasteriser ----

// A camera of aspect 320 / 120 = 2.67 (the library's projection must divide x by the aspect).
TEST_F(ReferenceMatch, WideCameraMatchesReferenceInCompositeAndNormal) {
  scene::Scene s = test_scenes::colouredLightsScene();
  s.camera = test_scenes::camera({2.5f, 2.0f, 3.5f}, {0.0f, 0.3f, 0.0f}, 40.0f);
  EXPECT_TRUE(matches(s, 320, 120, "composite"));
  EXPECT_TRUE(matches(s, 320, 120, "normal", {1, 0.999, 0.001}));
}

// A quad whose edges pass through pixel centres (x = 10.5 and 20.5, y = 5.5 and 15.5, with aspect
// 2): by the top-left rule the GPU covers exactly columns 10..19 of rows 5..14.
TEST_F(ReferenceMatch, GpuFollowsTheTopLeftRuleOnEdgesThroughPixelCentres) {
  scene::Scene s = test_scenes::scene({}, {});
  s.camera = test_scenes::camera({0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -1.0f}, 90.0f, 0.1f, 10.0f);
  constexpr int w = 40, h = 20;
  // At distance 1 with fovY 90: world x = (2 x_f / w - 1) * aspect, world y = 1 - 2 y_f / h.
  auto wx = [](double xf) { return (2.0 * xf / w - 1.0) * 2.0; };
  auto wy = [](double yf) { return 1.0 - 2.0 * yf / h; };
  scene::Model m;
  m.id = "quad";
  m.mesh = test_scenes::quad(glm::vec3(wx(10.5), wy(15.5), -1.0), glm::vec3(wx(20.5) - wx(10.5), 0.0, 0.0),
                             glm::vec3(0.0, wy(5.5) - wy(15.5), 0.0));
  s.models.push_back(m);
  s.techniques[0].instances.push_back(test_scenes::instance("quad"));
  const fw::scene::Image8 img = gpu(s, w, h, "albedo");
  const glm::u8vec3 clear = cs::clearColor8(s.render.clearColor);
  std::vector<std::uint8_t> expected(std::size_t{w} * h, 0);
  fw::scene::Image8 expectedImage{w, h, std::vector<std::uint8_t>(std::size_t{w} * h * 4, 255)};
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool in = x >= 10 && x <= 19 && y >= 5 && y <= 14;
      const std::size_t p = std::size_t(y) * w + x;
      if (!in) {
        expectedImage.rgba[4 * p] = clear.r, expectedImage.rgba[4 * p + 1] = clear.g,
                               expectedImage.rgba[4 * p + 2] = clear.b;
      }
    }
  }
  EXPECT_TRUE(test_images::imagesEqual(img, expectedImage, "coverage"));
}

// A 2x2 texture stretched over the view (linear filter, repeat, sRGB decode): every albedo pixel
// within 1 step for the sRGB texture, 2 for the data texture (the GPU rounds the filter weights to
// 8 bits, subTexelPrecisionBits, the reference does not; the output encode's slope magnifies that
// in dark blends of linear texels). Measured on lavapipe: largest differences 1 and 2.
TEST_F(ReferenceMatch, StretchedTextureMatchesReferenceWithinFilterPrecision) {
  const std::uint8_t rgba[16] = {200, 40, 10, 255, 30, 180, 90, 255, 120, 60, 250, 255, 10, 220, 140, 255};
  const std::filesystem::path png = std::filesystem::temp_directory_path() / "reference_match_2x2.png";
  scene::writePng(png, 2, 2, rgba);
  scene::Scene s = test_scenes::scene({}, {});
  s.camera = test_scenes::camera({0.0f, 0.0f, 2.0f}, {0.0f, 0.0f, 0.0f}, 50.0f, 0.1f, 10.0f);
  scene::Model m;
  m.id = "quad";
  m.mesh.positions = {{-1, 1, 0}, {1, 1, 0}, {1, -1, 0}, {-1, -1, 0}};
  m.mesh.normals.assign(4, glm::vec3(0, 0, 1));
  m.mesh.uvs = {{-0.5f, -0.5f}, {1.5f, -0.5f}, {1.5f, 1.5f}, {-0.5f, 1.5f}};  // repeats the texture
  m.mesh.indices = {0, 2, 1, 0, 3, 2};
  s.models.push_back(m);
  for (const bool srgb : {true, false}) {
    s.textures = {{"tex", png, srgb}};
    s.techniques[0].instances = {test_scenes::instance("quad")};
    s.techniques[0].instances[0].textures = {"tex"};
    EXPECT_TRUE(matches(s, 96, 72, "albedo", {srgb ? 1 : 2, 1.0, 0.0})) << (srgb ? "sRGB texture" : "data texture");
  }
  std::filesystem::remove(png);
}

}  // namespace
