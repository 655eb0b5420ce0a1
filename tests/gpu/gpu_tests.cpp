// fw::gpu wrappers against independent expectations: bytes in equal bytes out through the GPU,
// the documented vertex layout recomputed with offsetof, and pipeline creation (MRT, lines) that the
// validation layer accepts. Every test ends by asserting that validation reported nothing.
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "flat_pipeline.hpp"
#include "fw/core/buffer.hpp"
#include "fw/core/context.hpp"
#include "fw/core/offscreen_target.hpp"
#include "fw/gpu/descriptor.hpp"
#include "fw/gpu/pipeline.hpp"
#include "fw/gpu/render_pass.hpp"
#include "fw/gpu/texture.hpp"
#include "fw/gpu/vertex_descriptor.hpp"
#include "vulkan_fixture.hpp"

namespace {

using namespace fw;

class Gpu : public test_vulkan::ValidatedContextTest {};

std::vector<std::byte> randomBytes(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<std::byte> out(n);
  for (auto& b : out) b = static_cast<std::byte>(rng() & 0xffu);
  return out;
}

TEST_F(Gpu, BufferDeviceLocalUploadDownloadRoundTrip) {
  const std::vector<std::byte> data = randomBytes(4099, 1);  // odd size on purpose
  const core::Buffer buffer =
      core::Buffer::withData(*context, data, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, core::MemoryKind::DeviceLocal);
  EXPECT_EQ(buffer.size(), data.size());
  EXPECT_EQ(buffer.download(), data);
}

TEST_F(Gpu, BufferHostVisiblePartialWriteLandsAtOffset) {
  core::Buffer buffer(*context, 256, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, core::MemoryKind::HostVisible);
  const std::vector<std::byte> zeros(256);
  buffer.write(zeros);
  const std::vector<std::byte> part = randomBytes(40, 2);
  buffer.write(part, 100);
  std::vector<std::byte> expected = zeros;
  std::memcpy(expected.data() + 100, part.data(), part.size());
  EXPECT_EQ(buffer.download(), expected);
  EXPECT_THROW(buffer.write(part, 250), fw::Error);
}

TEST_F(Gpu, TextureFromMemoryReadsBackSamePixels) {
  const std::uint32_t w = 7, h = 5;  // not a power of two, odd row length
  const std::vector<std::byte> bytes = randomBytes(std::size_t{w} * h * 4, 3);
  std::vector<std::uint8_t> pixels(bytes.size());
  for (std::size_t i = 0; i < bytes.size(); ++i) pixels[i] = static_cast<std::uint8_t>(bytes[i]);
  for (gpu::TextureKind kind : {gpu::TextureKind::Color, gpu::TextureKind::Data}) {
    const gpu::Texture texture = gpu::Texture::fromPixels(*context, w, h, pixels, kind);
    EXPECT_EQ(texture.image().format(),
              kind == gpu::TextureKind::Color ? VK_FORMAT_R16G16B16A16_UNORM : VK_FORMAT_R8G8B8A8_UNORM);
    EXPECT_EQ(texture.download(), pixels);
  }
}

// The documented layout, recomputed by the compiler: structs with exactly the present components in
// the documented order, no padding (all float members).
struct Pnu {
  glm::vec3 p;
  glm::vec3 n;
  glm::vec2 uv;
};
struct Pn {
  glm::vec3 p;
  glm::vec3 n;
};
struct Pu {
  glm::vec3 p;
  glm::vec2 uv;
};
struct Nu {
  glm::vec3 n;
  glm::vec2 uv;
};

TEST(VertexDescriptor, OffsetsAndStrideMatchDocumentedLayout) {
  using C = gpu::VertexComponent;
  const gpu::VertexDescriptor pnu{C::Uv, C::Position, C::Normal};  // order given must not matter
  EXPECT_EQ(pnu.stride(), sizeof(Pnu));
  EXPECT_EQ(pnu.offset(C::Position), offsetof(Pnu, p));
  EXPECT_EQ(pnu.offset(C::Normal), offsetof(Pnu, n));
  EXPECT_EQ(pnu.offset(C::Uv), offsetof(Pnu, uv));
  const gpu::VertexDescriptor pn{C::Position, C::Normal};
  EXPECT_EQ(pn.stride(), sizeof(Pn));
  EXPECT_EQ(pn.offset(C::Normal), offsetof(Pn, n));
  EXPECT_FALSE(pn.has(C::Uv));
  EXPECT_THROW((void)pn.offset(C::Uv), fw::Error);
  const gpu::VertexDescriptor pu{C::Position, C::Uv};
  EXPECT_EQ(pu.stride(), sizeof(Pu));
  EXPECT_EQ(pu.offset(C::Uv), offsetof(Pu, uv));
  const gpu::VertexDescriptor nu{C::Normal, C::Uv};
  EXPECT_EQ(nu.stride(), sizeof(Nu));
  EXPECT_EQ(nu.offset(C::Normal), offsetof(Nu, n));
  EXPECT_EQ(nu.offset(C::Uv), offsetof(Nu, uv));
  EXPECT_TRUE(gpu::VertexDescriptor().empty());

  // Attributes: fixed locations, formats and the same offsets.
  const auto attributes = pu.attributes();
  ASSERT_EQ(attributes.size(), 2u);
  EXPECT_EQ(attributes[0].location, 0u);
  EXPECT_EQ(attributes[0].format, VK_FORMAT_R32G32B32_SFLOAT);
  EXPECT_EQ(attributes[1].location, 2u);
  EXPECT_EQ(attributes[1].format, VK_FORMAT_R32G32_SFLOAT);
  EXPECT_EQ(attributes[1].offset, offsetof(Pu, uv));
  EXPECT_EQ(pu.binding().stride, sizeof(Pu));
}

TEST(VertexDescriptor, InterleaveEqualsStructArray) {
  MeshData mesh;
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-10.0f, 10.0f);
  for (int i = 0; i < 17; ++i) {
    mesh.positions.push_back({u(rng), u(rng), u(rng)});
    mesh.normals.push_back({u(rng), u(rng), u(rng)});
    mesh.uvs.push_back({u(rng), u(rng)});
  }
  std::vector<Pnu> expected;
  for (int i = 0; i < 17; ++i) expected.push_back({mesh.positions[i], mesh.normals[i], mesh.uvs[i]});
  const std::vector<std::byte> bytes = gpu::VertexDescriptor::positionNormalUv().interleave(mesh);
  ASSERT_EQ(bytes.size(), expected.size() * sizeof(Pnu));
  EXPECT_EQ(std::memcmp(bytes.data(), expected.data(), bytes.size()), 0);

  mesh.uvs.pop_back();
  EXPECT_THROW((void)gpu::VertexDescriptor::positionNormalUv().interleave(mesh), fw::Error);
}

TEST_F(Gpu, GBufferPipelineWithThreeColourTargetsCreatesCleanly) {
  core::OffscreenTarget target(*context, VkExtent2D{64, 48}, 1);
  gpu::RenderPass pass(*context, gpu::presetDesc(*context, gpu::RenderPassPreset::GBuffer, VK_FORMAT_UNDEFINED));
  ASSERT_EQ(pass.colorAttachmentCount(), 3u);
  pass.prepare(target);
  EXPECT_EQ(pass.attachment(0).format(), VK_FORMAT_R32G32B32A32_SFLOAT);  // docs/rendering.md, "G-buffer"
  EXPECT_EQ(pass.attachment(1).format(), VK_FORMAT_R32G32B32A32_SFLOAT);
  EXPECT_EQ(pass.attachment(2).format(), VK_FORMAT_R16G16B16A16_SFLOAT);
  EXPECT_EQ(pass.attachment(3).format(), context->depthFormat());

  gpu::DescriptorSetLayout frame(*context, {{0, gpu::DescriptorKind::UniformBuffer,
                                             VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 176},
                                            {1, gpu::DescriptorKind::StorageBuffer, VK_SHADER_STAGE_FRAGMENT_BIT, 48}});
  gpu::DescriptorSetLayout material(*context,
                                    {{0, gpu::DescriptorKind::CombinedImageSampler, VK_SHADER_STAGE_FRAGMENT_BIT, 0}});
  gpu::PipelineDesc desc;
  desc.vertexShader = "forward/forward.vert";
  desc.fragmentShader = "tests/mrt.frag";
  desc.vertex = gpu::VertexDescriptor::positionNormalUv();
  desc.setLayouts = {frame.handle(), material.handle()};
  desc.pushConstantSize = 88;
  const gpu::Pipeline pipeline(*context, pass, desc);
  EXPECT_EQ(pipeline.colorAttachmentCount(), 3u);
  EXPECT_NE(pipeline.handle(), VK_NULL_HANDLE);

  // An empty pass with it is valid too (attachments end in SHADER_READ_ONLY for a lighting pass).
  context->submitImmediate([&](VkCommandBuffer cmd) {
    pass.begin(cmd, 0);
    pipeline.bind(cmd);
    gpu::RenderPass::end(cmd);
  });
}

TEST_F(Gpu, LineTopologyPipelineCreates) {
  core::OffscreenTarget target(*context, VkExtent2D{32, 32}, 2);
  gpu::RenderPass pass(*context, gpu::RenderPassPreset::OffscreenColorDepth, target);
  pass.prepare(target);
  gpu::PipelineDesc desc;
  desc.vertexShader = "tests/lines.vert";
  desc.fragmentShader = "tests/lines.frag";
  desc.vertex = gpu::VertexDescriptor{gpu::VertexComponent::Position};
  desc.pushConstantSize = 80;
  desc.topology = gpu::Topology::Lines;
  desc.cullMode = VK_CULL_MODE_NONE;
  const gpu::Pipeline pipeline(*context, pass, desc);
  EXPECT_EQ(pipeline.colorAttachmentCount(), 1u);
  EXPECT_NE(pipeline.handle(), VK_NULL_HANDLE);
}

TEST_F(Gpu, MissingShaderErrorNamesTheFile) {
  core::OffscreenTarget target(*context, VkExtent2D{8, 8}, 1);
  gpu::RenderPass pass(*context, gpu::RenderPassPreset::OffscreenColorDepth, target);
  gpu::PipelineDesc desc;
  desc.vertexShader = "does_not_exist.vert";
  desc.fragmentShader = "tests/lines.frag";
  try {
    const gpu::Pipeline pipeline(*context, pass, desc);
    FAIL() << "expected fw::Error";
  } catch (const fw::Error& e) {
    EXPECT_NE(std::string(e.what()).find("does_not_exist.vert"), std::string::npos) << e.what();
  }
}

TEST_F(Gpu, WindowPresetOnOffscreenTargetIsRejected) {
  core::OffscreenTarget target(*context, VkExtent2D{8, 8}, 1);
  EXPECT_THROW(gpu::RenderPass(*context, gpu::RenderPassPreset::WindowColorDepth, target), fw::Error);
}

TEST_F(Gpu, FramebuffersRebuiltWhenTargetGenerationChanges) {
  core::OffscreenTarget target(*context, VkExtent2D{16, 16}, 2);
  gpu::RenderPass pass(*context, gpu::RenderPassPreset::OffscreenColorDepth, target);
  EXPECT_TRUE(pass.prepare(target));
  EXPECT_FALSE(pass.prepare(target));  // nothing changed
  target.resize(VkExtent2D{24, 20});
  EXPECT_TRUE(pass.prepare(target));
  EXPECT_EQ(pass.extent().width, 24u);
  EXPECT_EQ(pass.extent().height, 20u);
}

// ---- a second pass over a finished frame (RenderPassPreset::Overlay) ----

using test_flat::FlatPush;

// Two triangles covering the NDC rectangle [x0, x1] x [y0, y1] at depth z.
void appendQuad(std::vector<glm::vec3>& out, float x0, float x1, float y0, float y1, float z) {
  const glm::vec3 a{x0, y0, z}, b{x1, y0, z}, c{x1, y1, z}, d{x0, y1, z};
  for (const glm::vec3& v : {a, b, c, a, c, d}) out.push_back(v);
}

// The first pass draws a red quad over the left half at depth 0.5 on a cleared frame; the overlay
// pass LOADs that frame and its depth and draws a green band over the middle at depth 0.7 and a
// white square over the top-left quarter at depth 0.3, depth-tested (LESS) against pass 1's depth.
// Expected colours come from the geometry, pixel centres at +0.5 (no edge falls on a centre):
// columns 0-15 rows 0-15 white (0.3 < 0.5), rows 16-31 red (not drawn); 16-31 red (0.7 fails
// against 0.5); 32-47 green (0.7 < the cleared 1.0); 48-63 the clear colour (not drawn).
TEST_F(Gpu, OverlayPassLoadsTheFrameAndTestsAgainstItsDepth) {
  constexpr std::uint32_t kW = 64, kH = 32;
  core::OffscreenTarget target(*context, VkExtent2D{kW, kH}, 1);
  const glm::vec4 clear{0.2f, 0.4f, 0.6f, 1.0f};  // 51, 102, 153
  gpu::RenderPass first(*context, gpu::RenderPassPreset::OffscreenColorDepth, target, clear);
  gpu::RenderPass overlay(*context, gpu::RenderPassPreset::Overlay, target);
  ASSERT_TRUE(first.depthAttachment().has_value());
  first.prepare(target);
  overlay.prepare(target, {&first.attachment(*first.depthAttachment())});

  std::vector<glm::vec3> vertices;
  appendQuad(vertices, -1.0f, 0.0f, -1.0f, 1.0f, 0.5f);   // pass 1: left half
  appendQuad(vertices, -0.5f, 0.5f, -1.0f, 1.0f, 0.7f);   // overlay: middle band
  appendQuad(vertices, -1.0f, -0.5f, -1.0f, 0.0f, 0.3f);  // overlay: top-left quarter
  const core::Buffer buffer = core::Buffer::withData(*context, std::as_bytes(std::span(vertices)),
                                                     VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, core::MemoryKind::HostVisible);
  auto pipelineFor = [&](const gpu::RenderPass& pass, bool depthWrite) {
    gpu::PipelineDesc desc = test_flat::flatPipelineDesc();
    desc.depthWrite = depthWrite;
    return gpu::Pipeline(*context, pass, desc);
  };
  const gpu::Pipeline firstPipeline = pipelineFor(first, true);
  const gpu::Pipeline overlayPipeline = pipelineFor(overlay, false);
  auto draw = [&](VkCommandBuffer cmd, const gpu::Pipeline& p, std::uint32_t quad, glm::vec4 color) {
    const FlatPush push{glm::mat4(1.0f), color};
    p.push(cmd, &push, sizeof push);
    vkCmdDraw(cmd, 6, 1, 6 * quad, 0);
  };
  const VkBuffer vb = buffer.handle();
  const VkDeviceSize offset = 0;

  context->submitImmediate([&](VkCommandBuffer cmd) {
    first.begin(cmd, 0);
    firstPipeline.bind(cmd);
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
    draw(cmd, firstPipeline, 0, {1.0f, 0.0f, 0.0f, 1.0f});
    gpu::RenderPass::end(cmd);
  });
  const std::vector<std::uint8_t> afterFirst = target.readback(0);
  context->submitImmediate([&](VkCommandBuffer cmd) {
    overlay.begin(cmd, 0);
    overlayPipeline.bind(cmd);
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
    draw(cmd, overlayPipeline, 1, {0.0f, 1.0f, 0.0f, 1.0f});
    draw(cmd, overlayPipeline, 2, {1.0f, 1.0f, 1.0f, 1.0f});
    gpu::RenderPass::end(cmd);
  });
  const std::vector<std::uint8_t> afterOverlay = target.readback(0);

  using Rgba = std::array<int, 4>;
  auto expected = [](std::uint32_t x, std::uint32_t y) -> Rgba {
    if (x < 16) return y < 16 ? Rgba{255, 255, 255, 255} : Rgba{255, 0, 0, 255};
    if (x < 32) return {255, 0, 0, 255};
    if (x < 48) return {0, 255, 0, 255};
    return {51, 102, 153, 255};
  };
  int wrong = 0, changedOutsideOverlay = 0;
  for (std::uint32_t y = 0; y < kH; ++y) {
    for (std::uint32_t x = 0; x < kW; ++x) {
      const std::size_t i = (std::size_t{y} * kW + x) * 4;
      const Rgba e = expected(x, y);
      for (int c = 0; c < 4; ++c) {
        if (afterOverlay[i + c] != e[c]) ++wrong;
      }
      // Pixels the overlay's geometry does not cover keep pass 1's bytes exactly.
      const bool covered = (x >= 16 && x < 48) || (x < 16 && y < 16);
      if (!covered && std::memcmp(&afterOverlay[i], &afterFirst[i], 4) != 0) ++changedOutsideOverlay;
    }
  }
  EXPECT_EQ(wrong, 0) << "channels differing from the geometric expectation";
  EXPECT_EQ(changedOutsideOverlay, 0) << "pixels outside the overlay's geometry changed (LOAD lost the frame)";
  // Sanity of pass 1 itself against the same geometry: red left, clear right.
  EXPECT_EQ(afterFirst[(std::size_t{20} * kW + 40) * 4 + 2], 153);
  EXPECT_EQ(afterFirst[(std::size_t{20} * kW + 20) * 4 + 0], 255);
}

TEST_F(Gpu, LoadWithUndefinedInitialLayoutIsRejected) {
  gpu::RenderPassDesc desc;
  desc.attachments.push_back({gpu::AttachmentSource::Owned,
                              VK_FORMAT_R8G8B8A8_UNORM,
                              false,
                              VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                              0,
                              true,
                              {},
                              VK_ATTACHMENT_LOAD_OP_LOAD,
                              VK_IMAGE_LAYOUT_UNDEFINED});
  desc.subpasses.push_back({{0}, std::nullopt, {}});
  EXPECT_THROW(gpu::RenderPass(*context, desc), fw::Error);
}

}  // namespace
