// deferred_shading::DifferenceHeatMap against a brute-force difference of the two frames it reads:
// two forward frames of the same scene, one with a planted change (an instance's colour), the heat
// map checked pixel by pixel against the readbacks (black where equal, check-render's colours by
// the number of steps elsewhere).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "difference_heat_map.hpp"
#include "fw/core/offscreen_target.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/scene.hpp"
#include "vulkan_fixture.hpp"

namespace {

constexpr std::uint32_t kWidth = 96, kHeight = 64;

class DifferenceHeatMapTest : public test_vulkan::ValidatedContextTest {
 protected:
  /// Forward's frame of `scene` into `target`.
  void drawForward(const fw::scene::Scene& scene, fw::core::OffscreenTarget& target) {
    const fw::render::GpuScene gpuScene(*context, scene);
    const auto renderer = fw::render::makeRenderer("forward", *context, gpuScene, target, {1});
    renderer->update(0, scene.camera);
    context->submitImmediate([&](VkCommandBuffer cmd) { renderer->record(cmd, 0, 0); });
  }
};

/// check-render's heat-map colour of a difference of `d` steps (docs/rendering.md).
glm::ivec3 expectedColour(int d) {
  if (d == 0) return {0, 0, 0};
  if (d <= 2) return {0, 0, 110};
  return {255, (2 * 255 * std::max(32 - d, 0) + 30) / 60, 0};  // 255 (32 - d) / 30, rounded half up
}

TEST_F(DifferenceHeatMapTest, IsBlackWhereTheFramesAgreeAndColouredByStepsWhereAPlantedChangeShows) {
  const fw::scene::Scene scene =
      fw::scene::loadScene(std::filesystem::path(TESTBED_SOURCE_DIR) / "examples/deferred_shading/scene.json");
  fw::scene::Scene planted = scene;
  planted.lights.points.push_back({{0.0f, 2.0f, 3.0f}, {1.0f, 1.0f, 1.0f}, 5.0f, 6.0f});
  fw::scene::Scene lit = scene;
  lit.lights.points.push_back({{0.0f, 2.0f, 3.0f}, {1.0f, 1.0f, 1.0f}, 5.0f, 6.0f});
  planted.techniques.at(0).instances.at(5).color = glm::vec3(0.2f, 0.9f, 0.3f);  // sphere-b turns green

  fw::core::OffscreenTarget a(*context, {kWidth, kHeight}, 1), b(*context, {kWidth, kHeight}, 1);
  fw::core::OffscreenTarget heat(*context, {kWidth, kHeight}, 1);
  drawForward(lit, a);
  drawForward(planted, b);
  deferred_shading::DifferenceHeatMap pass(*context, heat);
  context->submitImmediate([&](VkCommandBuffer cmd) { pass.record(cmd, 0, a.colorImage(0), b.colorImage(0)); });

  const std::vector<std::uint8_t> pa = a.readback(0), pb = b.readback(0), ph = heat.readback(0);
  const std::uint32_t rows = kHeight - deferred_shading::DifferenceHeatMap::legendRows(kHeight);
  std::size_t differing = 0, wrong = 0;
  for (std::size_t p = 0; p < std::size_t{rows} * kWidth; ++p) {
    int d = 0;
    for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(pa[4 * p + c]) - int(pb[4 * p + c])));
    differing += d > 0 ? 1 : 0;
    const glm::ivec3 want = expectedColour(d);
    if (ph[4 * p] != want.r || ph[4 * p + 1] != want.g || ph[4 * p + 2] != want.b) {
      ADD_FAILURE() << "pixel " << p % kWidth << "," << p / kWidth << ": " << d << " steps, heat map " << int(ph[4 * p])
                    << " " << int(ph[4 * p + 1]) << " " << int(ph[4 * p + 2]) << ", expected " << want.r << " "
                    << want.g << " " << want.b;
      ++wrong;
    }
  }
  EXPECT_GT(differing, 50u) << "the planted change shows in the frames";
  EXPECT_LT(differing, std::size_t{rows} * kWidth / 2) << "and only where the sphere is";
  EXPECT_EQ(wrong, 0u) << "heat-map pixels that disagree with the frames' difference";
}

}  // namespace
