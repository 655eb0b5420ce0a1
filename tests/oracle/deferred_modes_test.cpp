// deferred-tiled, deferred-volumes and deferred-clustered against the full-screen `deferred` loop over every light, on
// the GPU (lavapipe on CI, validation layer on: any message fails): the same scene, camera and image
// size must give the same bytes within 1 step at every pixel (largest channel difference <= 1; the
// modes only sum the same lighting.glsl terms in another order and another pass), so culling loses
// no light that reaches a pixel. Random lights (1 to 4096, fixed seeds) in and around the geometry
// at the odd size 173x97 (neither side a multiple of 16), the camera inside a light volume, and
// light volumes cut by the near and by the far plane. Plus the light proxy's geometry on the CPU.
#include <gtest/gtest.h>

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "fw/cases/cases.hpp"
#include "fw/core/offscreen_target.hpp"
#include "fw/render/compute_output.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/offscreen.hpp"
#include "fw/render/renderer.hpp"
#include "fw/render/volume_lighting.hpp"
#include "image_check.hpp"
#include "oracle/cpu_shading/compare.hpp"
#include "test_scenes.hpp"
#include "vulkan_fixture.hpp"

namespace {

namespace cs = oracle::cpu_shading;
using namespace fw;

constexpr std::uint32_t kWidth = 173, kHeight = 97;
const char* const kModes[] = {"deferred-tiled", "deferred-volumes", "deferred-clustered"};

// A validated Context per test (test_vulkan::ValidatedContextTest: any validation message fails it).
class DeferredModes : public test_vulkan::ValidatedContextTest {
 protected:
  [[nodiscard]] fw::scene::Image8 render(const scene::Scene& s, const std::string& mode) const {
    render::RenderedImage img =
        render::renderOffscreen(*context, s, kWidth, kHeight, render::DebugView::Composite, mode);
    return fw::scene::Image8{img.width, img.height, std::move(img.rgba)};
  }

  // One frame of `mode` into a kWidth x kHeight offscreen target of `format` (renderOffscreen's
  // steps, with `options`).
  [[nodiscard]] fw::scene::Image8 renderInto(const scene::Scene& s, const std::string& mode, VkFormat format,
                                             const render::RendererOptions& options) const {
    core::OffscreenTarget target(*context, VkExtent2D{kWidth, kHeight}, 1, format);
    const render::GpuScene gpuScene(*context, s);
    const std::unique_ptr<render::Renderer> renderer = render::makeRenderer(mode, *context, gpuScene, target, options);
    renderer->update(0, s.camera);
    context->submitImmediate([&](VkCommandBuffer cmd) { renderer->record(cmd, 0, 0); });
    return fw::scene::Image8{kWidth, kHeight, target.readback(0)};
  }

  // `image` must equal `full` (deferred's) within 1 step at every pixel.
  static void expectWithinOneStep(const fw::scene::Image8& image, const fw::scene::Image8& full,
                                  const std::string& label) {
    const std::vector<std::uint8_t> everyPixel(std::size_t{kWidth} * kHeight, 1);
    const cs::Comparison c = cs::compareImages(image, full, everyPixel, glm::u8vec3(0), {1, 1.0, 1.0});
    EXPECT_LE(c.largestDifference, 1) << label << " vs deferred: " << c.summary() << "; "
                                      << test_images::keepImages(image, full, c, label);
  }

  // Pixels whose largest channel differs by more than 4 steps between `a` and `b`.
  [[nodiscard]] static std::size_t changedPixels(const fw::scene::Image8& a, const fw::scene::Image8& b) {
    std::size_t changed = 0;
    for (std::size_t p = 0; p < a.rgba.size(); p += 4) {
      int d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(int(a.rgba[p + k]) - int(b.rgba[p + k])));
      changed += d > 4;
    }
    return changed;
  }
  // Adds `lights` to `s`; the tiled and volume images must then equal the `deferred` one within 1
  // step at every pixel. First checks that the lights change more than `minShare` of the pixels of
  // the `deferred` image (else the comparison could not fail).
  void expectLightsMatchDeferred(scene::Scene s, const std::vector<scene::PointLight>& lights, double minShare,
                                 const std::string& label) const {
    const fw::scene::Image8 unlit = render(s, "deferred");
    s.lights.points.insert(s.lights.points.end(), lights.begin(), lights.end());
    const fw::scene::Image8 full = render(s, "deferred");
    ASSERT_GT(double(changedPixels(full, unlit)), minShare * kWidth * kHeight)
        << "set-up: the lights of " << label << " should change many pixels";
    for (const char* mode : kModes) expectWithinOneStep(render(s, mode), full, label + "_" + mode);
  }
};

// The coloured-lights test scene (a floor and a cube, camera above the front edge) with ambient 0.05
// and `count` random lights: centres in the box around the geometry (some inside the cube, some under
// the floor), radii 0.15 to 0.9 (small against the 6 x 6 floor: most tiles see few of them; 0.8 to 2.2
// for up to 16 lights, so that they reach the floor), random colours, intensity scaled so that the
// sum stays mostly below saturation (so differences show).
constexpr double kLightBoxLow[3] = {-2.5, -0.3, -2.5}, kLightBoxHigh[3] = {2.5, 1.5, 1.5};  // the visible part

scene::Scene randomLights(int count, std::uint64_t seed) {
  scene::Scene s = test_scenes::colouredLightsScene();
  s.lights.ambient = glm::vec3(0.05f);
  s.lights.points.clear();
  cases::RandomSource draw(seed);
  const float intensity = 1.0f / std::max(0.25f, 0.005f * static_cast<float>(count));
  const double radiusLow = count <= 16 ? 0.8 : 0.15, radiusHigh = count <= 16 ? 2.2 : 0.9;
  for (int i = 0; i < count; ++i) {
    glm::vec3 p, color;  // drawn in this order (function arguments would be evaluated in any order)
    for (int k = 0; k < 3; ++k) p[k] = static_cast<float>(draw.uniform(kLightBoxLow[k], kLightBoxHigh[k]));
    for (int k = 0; k < 3; ++k) color[k] = static_cast<float>(draw.uniform(0.2, 1.0));
    const float radius = static_cast<float>(draw.uniform(radiusLow, radiusHigh));
    s.lights.points.push_back(test_scenes::light(p, color, intensity, radius));
  }
  return s;
}

TEST_F(DeferredModes, CulledModesEqualTheFullScreenLoopOnRandomLights) {
  for (const int count : {1, 16, 256, 4096}) {
    scene::Scene s = randomLights(count, 1000 + static_cast<std::uint64_t>(count));
    const std::vector<scene::PointLight> lights = std::move(s.lights.points);
    s.lights.points.clear();
    expectLightsMatchDeferred(s, lights, 0.005, std::to_string(count) + "_lights");
  }
}

// Small bright lights hovering over the floor (y = 0) and over the cube's top (y = 1) at heights of
// 0.9 R to 0.999 R: each reaches only a small disk of its surface, at the very edge of its sphere.
// A tile whose stored points are that flat surface has a flat world box, so a cull that measured the
// distance to it too tightly, or rounded it the wrong way, would drop exactly these lights.
TEST_F(DeferredModes, LightsBarelyReachingAFlatSurfaceAreKept) {
  scene::Scene s = randomLights(1, 17);
  cases::RandomSource draw(23);
  std::vector<scene::PointLight> lights;
  for (int i = 0; i < 600; ++i) {
    const bool onCube = i % 4 == 0;
    const float radius = static_cast<float>(draw.uniform(0.2, 0.5));
    const float height = radius * static_cast<float>(draw.uniform(0.9, 0.999));
    glm::vec3 p;  // drawn in this order (function arguments would be evaluated in any order)
    p.x = static_cast<float>(onCube ? draw.uniform(-0.2, 0.8) : draw.uniform(-2.5, 2.5));
    p.z = static_cast<float>(onCube ? draw.uniform(-0.7, 0.3) : draw.uniform(-2.5, 1.5));
    p.y = (onCube ? 1.0f : 0.0f) + height;
    lights.push_back(test_scenes::light(p, {1.0f, 0.9f, 0.7f}, 60.0f, radius));
  }
  expectLightsMatchDeferred(s, lights, 0.02, "barely_reaching");
}

// A light of radius 8 around the camera (the camera is inside its volume: a volume drawn by its front
// faces, or a tile test that mishandled it, would lose it), beside one ordinary light.
TEST_F(DeferredModes, CameraInsideALightVolumeMatchesTheFullScreenLoop) {
  scene::Scene s = randomLights(1, 7);
  const scene::PointLight around =
      test_scenes::light(s.camera.position + glm::vec3(0.2f, -0.3f, -0.4f), {0.9f, 0.8f, 0.6f}, 6.0f, 8.0f);
  expectLightsMatchDeferred(s, {around}, 0.25, "camera_inside");
}

// The camera close over the floor (near plane 0.5), a light beside it whose sphere straddles the near
// plane (centre at view depth 0.3, 1.7 to the right: the camera is outside it) and reaches the floor
// in front: part of its volume is clipped away, the lit floor is not.
TEST_F(DeferredModes, LightVolumeCutByTheNearPlaneMatchesTheFullScreenLoop) {
  scene::Scene s = randomLights(1, 11);
  s.camera = test_scenes::camera({0.0f, 0.6f, 1.5f}, {0.0f, 0.0f, -1.0f}, 60.0f, 0.5f, 20.0f);
  const scene::CameraBasis basis = s.camera.basis();
  const glm::vec3 forward(basis.forward), right(basis.right);
  const scene::PointLight cut =
      test_scenes::light(s.camera.position + 0.3f * forward + 1.7f * right, {1.0f, 0.6f, 0.3f}, 3.0f, 1.6f);
  expectLightsMatchDeferred(s, {cut}, 0.1, "near_cut");
}

// Lights whose centres lie behind the camera plane, around the camera (outside every sphere), and
// that still reach the floor in view: a cull that dropped a light behind the camera, or trusted the
// projected rectangle of a bounding box partly behind it (x / w with w < 0 lands on the wrong side;
// volume_tiles.glsl tests every tile then), would lose them.
TEST_F(DeferredModes, LightsBehindTheCameraPlaneThatReachTheViewAreKept) {
  scene::Scene s = randomLights(1, 19);
  s.camera = test_scenes::camera({0.0f, 0.6f, 1.5f}, {0.0f, 0.0f, -1.0f}, 60.0f, 0.5f, 20.0f);
  const scene::CameraBasis basis = s.camera.basis();
  const glm::vec3 forward(basis.forward), right(basis.right), up(basis.up);
  std::vector<scene::PointLight> lights;
  for (int k = 0; k < 8; ++k) {
    const float angle = 0.785398f * static_cast<float>(k);
    const glm::vec3 side = std::cos(angle) * right + std::sin(angle) * up;
    const glm::vec3 colour(0.4f + 0.075f * static_cast<float>(k), 0.9f - 0.075f * static_cast<float>(k), 0.6f);
    lights.push_back(test_scenes::light(s.camera.position - 0.4f * forward + 0.9f * side, colour, 1.5f, 1.6f));
  }
  expectLightsMatchDeferred(s, lights, 0.1, "behind_camera");
}

// A far plane at 4.6 cuts the far part of the floor and a light sphere whose centre lies beyond it:
// the surfaces in front of the far plane inside the sphere must still be lit (a proxy whose back
// faces the far plane clipped would lose them).
TEST_F(DeferredModes, LightVolumeCutByTheFarPlaneMatchesTheFullScreenLoop) {
  scene::Scene s = randomLights(1, 13);
  s.camera = test_scenes::camera({0.0f, 1.0f, 3.0f}, {0.0f, 0.0f, -2.0f}, 60.0f, 0.1f, 4.6f);
  const scene::PointLight cut = test_scenes::light({0.0f, 0.4f, -2.0f}, {0.4f, 0.7f, 1.0f}, 8.0f, 2.5f);
  expectLightsMatchDeferred(s, {cut}, 0.025, "far_cut");
}

// The proxy covers the unit sphere: a closed triangle list whose every face, counter-clockwise seen
// from outside, has its plane at distance >= 1 from the centre (for a convex polyhedron, the
// inscribed radius), recomputed here in double precision.
TEST(LightProxy, EveryFacePlaneIsOutsideTheUnitSphereAndFacesOutward) {
  const render::LightProxy proxy = render::lightProxy();
  std::vector<glm::vec3> t;  // the triangles' corners, three per triangle
  for (const std::uint32_t i : proxy.indices) {
    ASSERT_LT(i, proxy.vertices.size());
    t.push_back(proxy.vertices[i]);
  }
  ASSERT_EQ(t.size() % 3, 0u);
  ASSERT_GE(t.size(), 3u * 20u);
  double inscribed = std::numeric_limits<double>::max(), circumscribed = 0.0;
  for (std::size_t i = 0; i < t.size(); i += 3) {
    const glm::dvec3 a(t[i]), b(t[i + 1]), c(t[i + 2]);
    const glm::dvec3 n = glm::normalize(glm::cross(b - a, c - a));
    EXPECT_GT(glm::dot(n, a), 0.0) << "face " << i / 3 << " is clockwise seen from outside";
    inscribed = std::min(inscribed, glm::dot(n, a));
    circumscribed = std::max({circumscribed, glm::length(a), glm::length(b), glm::length(c)});
  }
  EXPECT_GE(inscribed, 1.0);
  // The icosahedron's circumscribed radius is 1.01 / 0.7947 = 1.271 (its inscribed one scaled to
  // 1.01); a cube would be 1.75: bound the overdraw, not the exact shape.
  EXPECT_LT(circumscribed, 1.3) << "a much larger proxy would shade needless fragments";
}

}  // namespace

// deferred-clustered with a light-list buffer far too small: a bin whose list does not fit has its
// tiles test every light, and every cluster that does not fit is shaded from every light (tested
// against its volume) instead, so the image is still deferred's. Capacity 1 fits no bin list (its
// tiles test every light, and no cluster list fits after them); 2000 fits some lists and not others.
TEST_F(DeferredModes, ClusteredListsThatDoNotFitFallBackToEveryLight) {
  const scene::Scene s = randomLights(256, 4242);
  const fw::scene::Image8 full = render(s, "deferred");
  ASSERT_GT(double(changedPixels(full, render(randomLights(0, 1), "deferred"))), 0.15 * kWidth * kHeight)
      << "set-up: the lights should change many pixels";
  for (const std::uint32_t capacity : {1u, 2000u}) {
    render::RendererOptions options{1, render::DebugView::Composite, capacity};
    expectWithinOneStep(renderInto(s, "deferred-clustered", VK_FORMAT_R8G8B8A8_UNORM, options), full,
                        "capacity_" + std::to_string(capacity));
  }
}

// On an *_SRGB target (no storage use) deferred-tiled and deferred-clustered shade into their lit
// image and the resolve pass encodes it, the path of a window: the image is deferred's on the same
// target. The UNORM offscreen target is the one their compute pass writes itself.
TEST_F(DeferredModes, ComputeModesThroughTheResolveOnAnSrgbTargetMatchTheFullScreenLoop) {
  {
    const core::OffscreenTarget srgb(*context, VkExtent2D{8, 8}, 1, VK_FORMAT_R8G8B8A8_SRGB);
    const core::OffscreenTarget unorm(*context, VkExtent2D{8, 8}, 1, VK_FORMAT_R8G8B8A8_UNORM);
    ASSERT_FALSE(render::ComputeOutput::canWriteTarget(srgb)) << "set-up: the SRGB target takes the resolve path";
    ASSERT_TRUE(render::ComputeOutput::canWriteTarget(unorm)) << "the UNORM offscreen target is a storage image";
  }
  const scene::Scene s = randomLights(256, 777);
  const render::RendererOptions options{1, render::DebugView::Composite, 0};
  const fw::scene::Image8 full = renderInto(s, "deferred", VK_FORMAT_R8G8B8A8_SRGB, options);
  for (const char* mode : {"deferred-tiled", "deferred-clustered"}) {
    expectWithinOneStep(renderInto(s, mode, VK_FORMAT_R8G8B8A8_SRGB, options), full,
                        std::string(mode) + "_srgb_target");
  }
}

// 2^20 lights in the buffer: 64 random ones that light the scene, and the rest hovering 1 m or more
// above every surface (y in [2, 4], radius at most 0.6; the highest surface is the cube's top at
// y = 1), where lighting.glsl's window is exactly 0 at every stored point. The full-screen loop over
// all of them therefore gives the same image as over the 64 (adding 0.0 is exact): deferred renders
// those, deferred-clustered all 2^20, whose culling must lose none of the 64.
TEST_F(DeferredModes, ClusteredWithAMillionLightsInTheBufferLosesNone) {
  const scene::Scene lit = randomLights(64, 64);
  scene::Scene many = lit;
  cases::RandomSource draw(2020);
  many.lights.points.reserve(std::size_t{1} << 20);
  while (many.lights.points.size() < (std::size_t{1} << 20)) {
    glm::vec3 p;  // drawn in this order (function arguments would be evaluated in any order)
    p.x = static_cast<float>(draw.uniform(-2.5, 2.5));
    p.y = static_cast<float>(draw.uniform(2.0, 4.0));
    p.z = static_cast<float>(draw.uniform(-2.5, 1.5));
    const float radius = static_cast<float>(draw.uniform(0.1, 0.6));
    many.lights.points.push_back(test_scenes::light(p, glm::vec3(1.0f), 1.0f, radius));
  }
  expectWithinOneStep(render(many, "deferred-clustered"), render(lit, "deferred"), "million_lights");
}

// The lights live in device memory, copied there only when they change (DeferredFrame): after
// setLights() with as many lights as before, the next frame of the same renderer must show the new
// lights (the image of a fresh renderer given them, within 1 step), not the old ones.
TEST_F(DeferredModes, ChangedLightsReachTheNextFrameInEveryDeferredMode) {
  const scene::Scene first = randomLights(64, 31), second = randomLights(64, 32);
  for (const char* mode :
       {"deferred", "deferred-subpass", "deferred-tiled", "deferred-volumes", "deferred-clustered"}) {
    core::OffscreenTarget target(*context, VkExtent2D{kWidth, kHeight}, 1, VK_FORMAT_R8G8B8A8_UNORM);
    const render::GpuScene gpuScene(*context, first);
    const std::unique_ptr<render::Renderer> renderer =
        render::makeRenderer(mode, *context, gpuScene, target, {1, render::DebugView::Composite, 0});
    const auto frame = [&] {
      renderer->update(0, first.camera);
      context->submitImmediate([&](VkCommandBuffer cmd) { renderer->record(cmd, 0, 0); });
      return fw::scene::Image8{kWidth, kHeight, target.readback(0)};
    };
    const fw::scene::Image8 before = frame();
    renderer->setLights(second.lights);
    const fw::scene::Image8 after = frame();
    const fw::scene::Image8 fresh = render(second, mode);
    ASSERT_GT(double(changedPixels(before, fresh)), 0.05 * kWidth * kHeight)
        << "set-up: the two light sets should give different images in " << mode;
    expectWithinOneStep(after, fresh, std::string("changed_lights_") + mode);
  }
}
