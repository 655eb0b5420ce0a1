// Every built render mode against the CPU shading reference on the scenes that were hard for the
// deferred G-buffer and on scenes written to be unseen by the renderers (lavapipe on CI, validation
// layer on: any message fails), plus properties checked against values computed here:
//   - every built deferred mode on the textured scenes many_lights and checks/hard_cases, composite,
//     at 333x217 and 160x120 (the tolerance of docs/rendering.md; 99.20% and 99.29% within 2 steps before colour
//     textures were decoded exactly, fw::gpu::Texture);
//   - scenes/checks/{inside_volumes, small_lights, transforms, grazing} in every built mode and view
//     at the odd size 97x61 (the unseen cases: the camera inside light volumes, lights on and
//     inside surfaces, geometry and volumes cut by the near and far planes, 480 small lights,
//     non-uniform scale, shear, mirrors, grazing views, minified textures, saturated highlights), and
//     checks/rounding_boundary (a random scene whose torus band has a red albedo of 9.498 / 255:
//     lavapipe stores 10, the exact value rounds to 9; 94% within 2 steps in the deferred albedo view
//     before the reference offered the other byte, cpu_shading step 10);
//   - the position view maps the scene's bounds to [0, 1] per axis (colours from the camera ray);
//   - fw::scene::sceneBounds against boxes worked out by hand;
//   - deferred-subpass: its G-buffer (subpass 0) against the reference's, its depth left for the
//     overlay, and a resized target re-pointing the input attachments.
// A failing image comparison leaves result/reference/diff PNGs (tests/common/image_check.hpp).
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/offscreen_target.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/offscreen.hpp"
#include "fw/render/renderer.hpp"
#include "fw/render/subpass_renderer.hpp"
#include "fw/scene/scene.hpp"
#include "gbuffer_texels.hpp"
#include "image_check.hpp"
#include "oracle/cpu_shading/reference.hpp"
#include "test_scenes.hpp"
#include "vulkan_fixture.hpp"

namespace {

namespace cs = oracle::cpu_shading;
using namespace fw;

std::filesystem::path scenePath(const std::string& name) {
  return std::filesystem::path(TESTBED_SOURCE_DIR) / "scenes" / (name + ".json");
}

// A test name from parameters: letters and digits kept, everything else '_'.
std::string testName(std::string n) {
  for (char& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return n;
}

class ModesFixture : public test_vulkan::ValidatedContextTest {
 protected:
  // The GPU image of `view` in `mode` against `reference`'s (a deferred mode shades the G-buffer's
  // stored values, so its reference frame must be rendered with fromGBuffer).
  [[nodiscard]] ::testing::AssertionResult sameAsReference(const scene::Scene& s, const cs::ReferenceImage& reference,
                                                           const std::string& mode, const std::string& view) const {
    render::RenderedImage gpu =
        render::renderOffscreen(*context, s, reference.width, reference.height, render::parseDebugView(view), mode);
    return test_images::matchesFrame(fw::scene::Image8{gpu.width, gpu.height, std::move(gpu.rgba)}, reference,
                                     cs::parseView(view), cs::clearColor8(s.render.clearColor), {}, mode + "_" + view);
  }
};

std::vector<std::string> deferredModes() {
  std::vector<std::string> modes;
  for (const std::string& m : render::builtRenderModes()) {
    if (m != "forward") modes.push_back(m);
  }
  return modes;
}

cs::ReferenceImage referenceFrame(const scene::Scene& s, const std::string& mode, std::uint32_t w, std::uint32_t h) {
  return cs::renderReference(s, {.width = w, .height = h, .fromGBuffer = mode != "forward"});
}

// ---- the textured scenes, every deferred mode, composite ----

struct Size {
  std::uint32_t width, height;
};
void PrintTo(const Size& s, std::ostream* os) { *os << s.width << "x" << s.height; }

class TexturedSceneInDeferredMode : public ModesFixture,
                                    public ::testing::WithParamInterface<std::tuple<std::string, std::string, Size>> {};

TEST_P(TexturedSceneInDeferredMode, CompositeWithinTolerance) {
  const auto& [mode, name, size] = GetParam();
  const scene::Scene s = scene::loadScene(scenePath(name));
  EXPECT_TRUE(sameAsReference(s, referenceFrame(s, mode, size.width, size.height), mode, "composite"));
}

INSTANTIATE_TEST_SUITE_P(Textured, TexturedSceneInDeferredMode,
                         ::testing::Combine(::testing::ValuesIn(deferredModes()),
                                            ::testing::Values("many_lights", "checks/hard_cases"),
                                            ::testing::Values(Size{333, 217}, Size{160, 120})),
                         [](const auto& info) {
                           const Size size = std::get<2>(info.param);
                           return testName(std::get<0>(info.param) + "_" + std::get<1>(info.param) + "_" +
                                           std::to_string(size.width) + "x" + std::to_string(size.height));
                         });

// ---- the unseen scenes, every built mode x every view at 97x61 ----

class UnseenSceneInMode : public ModesFixture,
                          public ::testing::WithParamInterface<std::tuple<std::string, std::string>> {};

TEST_P(UnseenSceneInMode, EveryViewWithinTolerance) {
  const auto& [name, mode] = GetParam();
  const scene::Scene s = scene::loadScene(scenePath("checks/" + name));
  const cs::ReferenceImage reference = referenceFrame(s, mode, 97, 61);  // one frame serves every view
  for (const std::string& view : render::debugViewNames()) EXPECT_TRUE(sameAsReference(s, reference, mode, view));
}

INSTANTIATE_TEST_SUITE_P(Unseen, UnseenSceneInMode,
                         ::testing::Combine(::testing::Values("inside_volumes", "small_lights", "transforms", "grazing",
                                                              "rounding_boundary"),
                                            ::testing::ValuesIn(render::builtRenderModes())),
                         [](const auto& info) {
                           return testName(std::get<0>(info.param) + "_" + std::get<1>(info.param));
                         });

// ---- the position view ----

// A square [-1, 1]^2 in the plane z = 0 seen head-on: the scene's bounds are that square, flat in z,
// so pixel colours must be ((x + 1) / 2, (y + 1) / 2, 0.5) at the world point (x, y) each pixel
// centre's ray meets (worked out here from the pinhole camera: fovY 90 at distance 2).
TEST_F(ModesFixture, PositionViewMapsTheSceneBoundsToZeroToOnePerAxisAndAFlatAxisToHalf) {
  scene::Scene s = test_scenes::scene({{"square", test_scenes::quad({-1, -1, 0}, {2, 0, 0}, {0, 2, 0})}},
                                      {test_scenes::instance("square")});
  s.camera = test_scenes::camera({0, 0, 2}, {0, 0, 0}, 90.0f, 0.1f, 10.0f);
  constexpr std::uint32_t w = 64, h = 48;
  const double aspect = double(w) / h, distance = 2.0;  // tan(45 deg) = 1
  const cs::ReferenceImage ref = cs::renderReference(s, {.width = w, .height = h, .lighting = false});
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> images = {
      {"reference", cs::viewImage(ref, cs::View::Position).rgba}};
  for (const std::string& mode : render::builtRenderModes()) {
    images.emplace_back(mode, render::renderOffscreen(*context, s, w, h, render::DebugView::Position, mode).rgba);
  }
  for (const auto& [who, rgba] : images) {
    SCOPED_TRACE(who);
    std::size_t checked = 0, wrong = 0;
    for (std::uint32_t py = 0; py < h; ++py) {
      for (std::uint32_t px = 0; px < w; ++px) {
        const double x = (2.0 * (px + 0.5) / w - 1.0) * aspect * distance, y = -(2.0 * (py + 0.5) / h - 1.0) * distance;
        if (std::abs(x) > 0.95 || std::abs(y) > 0.95) continue;  // well inside the square
        const double expected[3] = {255.0 * (x + 1.0) / 2.0, 255.0 * (y + 1.0) / 2.0, 127.5};
        ++checked;
        for (int k = 0; k < 3; ++k) wrong += std::abs(rgba[4 * (py * w + px) + k] - expected[k]) > 1.0;
      }
    }
    ASSERT_GT(checked, 300u) << "set-up: the square should cover many pixels";
    EXPECT_EQ(wrong, 0u) << "channels more than one step from the bounds mapping, of " << 3 * checked;
  }
}

// The world AABB of every vertex: a unit cube scaled (2, 1, 1) then turned 90 degrees about +Y
// spans x in [-0.5, 0.5], z in [-1, 1] before its translation; a second instance extends it.
TEST(SceneBounds, AreTheWorldBoxOfEveryInstancesVertices) {
  const glm::mat4 turned = glm::rotate(glm::translate(glm::mat4(1.0f), {1, 2, 3}), glm::radians(90.0f), {0, 1, 0}) *
                           glm::scale(glm::mat4(1.0f), {2, 1, 1});
  const glm::mat4 small = glm::translate(glm::mat4(1.0f), {-4, 2, 3.5f}) * glm::scale(glm::mat4(1.0f), glm::vec3(0.1f));
  const scene::Scene s =
      test_scenes::scene({{"cube", test_scenes::unitCube()}},
                         {test_scenes::instance("cube", turned), test_scenes::instance("cube", small)});
  const scene::Bounds b = scene::sceneBounds(s);
  const glm::vec3 lo(-4.05f, 1.5f, 2.0f), hi(1.5f, 2.5f, 4.0f);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(b.min[k], lo[k], 1e-6) << "axis " << k;
    EXPECT_NEAR(b.max[k], hi[k], 1e-6) << "axis " << k;
  }
  const scene::Bounds none = scene::sceneBounds(test_scenes::scene({{"cube", test_scenes::unitCube()}}, {}));
  EXPECT_EQ(none.min, glm::vec3(0.0f));
  EXPECT_EQ(none.max, glm::vec3(0.0f));
}

// ---- deferred-subpass ----

struct SubpassReadback {
  std::vector<glm::vec4> position, normal, albedo;  // RGBA32F, RGBA32F, RGBA16F texels
  std::vector<float> depth;                         // D32
};

// One frame of `s` by the SubpassRenderer; its G-buffer attachments and depth read back in the
// layouts the pass leaves them in (a wrong layout is a validation message).
SubpassReadback renderSubpass(const core::Context& context, const scene::Scene& s, std::uint32_t w, std::uint32_t h) {
  core::OffscreenTarget target(context, VkExtent2D{w, h}, 1);
  const render::GpuScene gpuScene(context, s);
  render::SubpassRenderer renderer(context, gpuScene, target, 1);
  renderer.update(0, s.camera);
  context.submitImmediate([&](VkCommandBuffer cmd) { renderer.record(cmd, 0, 0); });
  const gpu::RenderPass& pass = renderer.renderPass();
  using R = render::SubpassRenderer;
  SubpassReadback r;
  using test_gbuffer::floatTexels, test_gbuffer::halfTexels;
  r.position = floatTexels(pass.attachment(R::kPosition).download(VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL));
  r.normal = floatTexels(pass.attachment(R::kNormal).download(VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL));
  r.albedo = halfTexels(pass.attachment(R::kAlbedo).download(VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL));
  const std::vector<std::byte> depth = renderer.depth().download(VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
  r.depth.resize(depth.size() / 4);
  std::memcpy(r.depth.data(), depth.data(), depth.size());
  return r;
}

class SubpassGBuffer : public ModesFixture, public ::testing::WithParamInterface<std::string> {};

// Subpass 0's attachments against the reference's G-buffer as stored, by the rule of
// tests/common/gbuffer_texels.hpp (albedo within a half step, position and normal within float
// interpolation error); depth within float error. Allowed exceptions: 0.2% of the covered pixels (docs/rendering.md's
// coverage share), where a pixel centre within float error of an edge or a depth tie lets another surface win.
TEST_P(SubpassGBuffer, AttachmentsAndDepthEqualTheReferencesStoredValues) {
  const scene::Scene s = scene::loadScene(scenePath(GetParam()));
  constexpr std::uint32_t w = 160, h = 120;
  const SubpassReadback gpu = renderSubpass(*context, s, w, h);
  const cs::ReferenceImage ref =
      cs::renderReference(s, {.width = w, .height = h, .fromGBuffer = true, .lighting = false});
  const cs::GBuffer& g = ref.gbuffer;
  const double scale = test_gbuffer::sceneScale(ref);
  std::size_t covered = 0, albedoOff = 0, otherOff = 0;
  for (std::size_t p = 0; p < g.position.size(); ++p) {
    if (ref.coverage[p] == 0 && gpu.position[p].w == 0.0f) continue;
    ++covered;
    albedoOff += !test_gbuffer::albedoMatches(gpu.albedo[p], g, p);
    otherOff += std::abs(double(gpu.depth[p]) - g.depth[p]) > 1e-6 ||
                !test_gbuffer::positionMatches(gpu.position[p], g, p, scale) ||
                !test_gbuffer::normalMatches(gpu.normal[p], g, p);
  }
  ASSERT_GT(covered, std::size_t{w} * h / 10) << "set-up: the scene should cover the image";
  const std::string counts = "of " + std::to_string(covered) + " covered pixels: albedo differs at " +
                             std::to_string(albedoOff) + ", position/normal/depth beyond rounding at " +
                             std::to_string(otherOff);
  EXPECT_LE(albedoOff, covered / 500) << counts;
  EXPECT_LE(otherOff, covered / 500) << counts;
  std::printf("%s\n", counts.c_str());
}

INSTANTIATE_TEST_SUITE_P(Scenes, SubpassGBuffer,
                         ::testing::Values("many_lights", "checks/hard_cases", "checks/transforms"),
                         [](const auto& info) { return testName(info.param); });

// A resized target (a new generation): the pass rebuilds its framebuffers and G-buffer, the input
// attachments follow, and the frame at the new size matches the reference (a stale descriptor
// would read the destroyed images: a validation message, or the old frame).
TEST_F(ModesFixture, SubpassRendererFollowsAResizedTarget) {
  const scene::Scene s = scene::loadScene(scenePath("shapes"));
  core::OffscreenTarget target(*context, VkExtent2D{64, 48}, 1);
  const render::GpuScene gpuScene(*context, s);
  render::SubpassRenderer renderer(*context, gpuScene, target, 1);
  auto frame = [&] {
    renderer.update(0, s.camera);
    context->submitImmediate([&](VkCommandBuffer cmd) { renderer.record(cmd, 0, 0); });
    return target.readback(0);
  };
  (void)frame();
  target.resize(VkExtent2D{97, 61});
  const std::vector<std::uint8_t> after = frame();
  EXPECT_EQ(renderer.renderPass().extent().width, 97u);
  EXPECT_EQ(renderer.renderPass().attachment(render::SubpassRenderer::kPosition).extent().height, 61u);
  const cs::ReferenceImage ref = referenceFrame(s, "deferred-subpass", 97, 61);
  EXPECT_TRUE(test_images::matchesFrame(test_images::image(97, 61, after), ref, cs::View::Composite,
                                        cs::clearColor8(s.render.clearColor)));
}

}  // namespace
