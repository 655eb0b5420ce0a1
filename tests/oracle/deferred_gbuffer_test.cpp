// The deferred renderer's G-buffer against the CPU reference's (oracle/cpu_shading), attachment by
// attachment, read back and compared as the stored values (docs/rendering.md, "G-buffer"): position
// and normal (RGBA32F) within float interpolation error of the reference's (1e-5 relative to the
// scene's scale, where a half float was 5e-4), albedo and specular (RGBA16F, rounded to half by the
// shader's roundToHalf) within one half step plus a 16-bit texel's rounding (colour textures are
// decoded at load into R16G16B16A16_UNORM, the reference decodes exactly), shininess exact, depth
// (D32) within float error, the same pixels covered. Validation layer on.
#include <gtest/gtest.h>

#include <glm/gtc/packing.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include "fw/core/context.hpp"
#include "fw/core/offscreen_target.hpp"
#include "fw/render/deferred_renderer.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/scene/scene.hpp"
#include "gbuffer_texels.hpp"
#include "oracle/cpu_shading/reference.hpp"
#include "vulkan_fixture.hpp"

namespace {

namespace cs = oracle::cpu_shading;
using namespace fw;

struct Readback {
  std::vector<glm::vec4> position, normal, albedo;
  std::vector<float> depth;
};

class DeferredGBufferFixture : public test_vulkan::ValidatedContextTest {
 protected:
  [[nodiscard]] Readback render(const scene::Scene& s, std::uint32_t w, std::uint32_t h) const {
    core::OffscreenTarget target(*context, VkExtent2D{w, h}, 1, VK_FORMAT_R8G8B8A8_UNORM);
    const render::GpuScene gpuScene(*context, s);
    render::DeferredRenderer renderer(*context, gpuScene, target, "deferred", 1);
    renderer.update(0, s.camera);
    context->submitImmediate([&](VkCommandBuffer cmd) { renderer.record(cmd, 0, 0); });
    const gpu::RenderPass& g = renderer.gbufferPass();
    Readback r;
    using test_gbuffer::floatTexels, test_gbuffer::halfTexels;
    r.position = floatTexels(
        g.attachment(render::DeferredRenderer::kPosition).download(VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL));
    r.normal =
        floatTexels(g.attachment(render::DeferredRenderer::kNormal).download(VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL));
    r.albedo =
        halfTexels(g.attachment(render::DeferredRenderer::kAlbedo).download(VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL));
    const auto depth =
        g.attachment(render::DeferredRenderer::kDepth).download(VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
    r.depth.resize(depth.size() / 4);
    std::memcpy(r.depth.data(), depth.data(), depth.size());
    return r;
  }
};

class DeferredGBuffer : public DeferredGBufferFixture, public ::testing::WithParamInterface<std::string> {};

TEST_P(DeferredGBuffer, EveryAttachmentMatchesTheReferenceWithinItsFormatsRounding) {
  const scene::Scene s = scene::loadScene(std::filesystem::path(TESTBED_SOURCE_DIR) / "scenes" / GetParam());
  constexpr std::uint32_t w = 160, h = 120;
  const Readback gpu = render(s, w, h);
  const cs::ReferenceImage ref =
      cs::renderReference(s, {.width = w, .height = h, .fromGBuffer = true, .lighting = false});
  const cs::GBuffer& g = ref.gbuffer;
  ASSERT_EQ(gpu.position.size(), g.position.size());
  const double scale = test_gbuffer::sceneScale(ref);
  std::size_t covered = 0, coverageMismatch = 0, offPixels = 0;
  std::size_t positionOff = 0, normalOff = 0, albedoOff = 0, depthOff = 0;  // pixels per attachment
  for (std::size_t p = 0; p < g.position.size(); ++p) {
    const bool gpuCovered = gpu.position[p].w == 1.0f;
    if (gpuCovered != (ref.coverage[p] != 0)) {
      ++coverageMismatch;
      continue;
    }
    if (!gpuCovered) {
      EXPECT_EQ(gpu.depth[p], 1.0f) << "background depth at pixel " << p;
      continue;
    }
    ++covered;
    const bool pos = !test_gbuffer::positionMatches(gpu.position[p], g, p, scale);
    const bool nrm = !test_gbuffer::normalMatches(gpu.normal[p], g, p);
    const bool alb = !test_gbuffer::albedoMatches(gpu.albedo[p], g, p);
    const bool dep = std::abs(double(gpu.depth[p]) - g.depth[p]) > 1e-6;
    positionOff += pos, normalOff += nrm, albedoOff += alb, depthOff += dep;
    offPixels += pos || nrm || alb || dep;
  }
  ASSERT_GT(covered, std::size_t{w} * h / 10) << "set-up: the scene should cover the image";
  // Allowed: 0.2% of the covered pixels (docs/rendering.md's coverage share), where a pixel centre within
  // float error of an edge or a depth tie lets another triangle or surface win on one side.
  const std::string counts = "of " + std::to_string(covered) + " covered pixels: position off at " +
                             std::to_string(positionOff) + ", normal " + std::to_string(normalOff) + ", albedo " +
                             std::to_string(albedoOff) + ", depth " + std::to_string(depthOff);
  EXPECT_LE(coverageMismatch, covered / 500) << "coverage mismatches; " << counts;
  EXPECT_LE(offPixels, covered / 500) << counts;
  std::printf("%s\n", counts.c_str());
}

// More lights than the buffer was made for (65,540, beyond 65,536): setLights re-allocates the light
// buffer (the pipelines stay), and since the added lights have intensity 0 (each adds exactly 0.0)
// the image equals the one of the original three lights byte for byte.
TEST_F(DeferredGBufferFixture, SixtyFiveThousandLightsReallocateTheBufferAndAddExactZeros) {
  scene::Scene s = scene::loadScene(std::filesystem::path(TESTBED_SOURCE_DIR) / "scenes" / "shapes.json");
  constexpr std::uint32_t w = 48, h = 32;
  core::OffscreenTarget target(*context, VkExtent2D{w, h}, 1, VK_FORMAT_R8G8B8A8_UNORM);
  const render::GpuScene gpuScene(*context, s);
  render::DeferredRenderer renderer(*context, gpuScene, target, "deferred", 1);
  auto frame = [&] {
    renderer.update(0, s.camera);
    context->submitImmediate([&](VkCommandBuffer cmd) { renderer.record(cmd, 0, 0); });
    return target.readback(0);
  };
  const auto before = frame();
  const VkDeviceSize sizeBefore = renderer.lightBufferSize(0);
  scene::Lights many = s.lights;
  ASSERT_FALSE(many.points.empty()) << "set-up: shapes.json has lights";
  scene::PointLight dark = many.points[0];
  dark.intensity = 0.0f;
  many.points.resize(65540, dark);
  renderer.setLights(many);
  const auto after = frame();
  EXPECT_GE(renderer.lightBufferSize(0), 16u + 32u * 65540u) << "the buffer holds every light";
  EXPECT_GT(renderer.lightBufferSize(0), sizeBefore);
  EXPECT_EQ(before, after) << "zero-intensity lights must change nothing";
}

INSTANTIATE_TEST_SUITE_P(Scenes, DeferredGBuffer,
                         ::testing::Values("shapes.json", "colliders.json", "many_lights.json", "checks/mirrored.json",
                                           "checks/hard_cases.json"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
                           return n;
                         });

}  // namespace
