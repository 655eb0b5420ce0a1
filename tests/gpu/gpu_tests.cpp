// fw::gpu wrappers against independent expectations: bytes in equal bytes out through the GPU,
// the documented vertex layout recomputed with offsetof, and pipeline creation (MRT, lines) that the
// validation layer accepts. Every test ends by asserting that validation reported nothing.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "fw/core/context.hpp"
#include "fw/core/offscreen_target.hpp"
#include "fw/core/buffer.hpp"
#include "fw/gpu/descriptor.hpp"
#include "fw/gpu/pipeline.hpp"
#include "fw/gpu/render_pass.hpp"
#include "fw/gpu/texture.hpp"
#include "fw/gpu/vertex_descriptor.hpp"

namespace {

using namespace fw;

class Gpu : public ::testing::Test {
 protected:
  void SetUp() override {
    core::ContextOptions options;
    options.applicationName = "gpu_tests";
    options.validation = true;
    context = std::make_unique<core::Context>(options);
    ASSERT_TRUE(context->validationEnabled()) << "these tests need the Khronos validation layer";
  }
  void TearDown() override {
    if (!context) return;  // SetUp failed (no device): already reported
    context->waitIdle();
    EXPECT_EQ(context->validationMessageCount(), 0u) << "validation messages were printed above";
  }
  std::unique_ptr<core::Context> context;
};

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
              kind == gpu::TextureKind::Color ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM);
    EXPECT_EQ(texture.download(), pixels);
  }
}

TEST_F(Gpu, TextureMissingFileErrorNamesTheFile) {
  try {
    (void)gpu::Texture::fromFile(*context, "no/such/texture.png", gpu::TextureKind::Color);
    FAIL() << "expected fw::Error";
  } catch (const fw::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/texture.png"), std::string::npos) << e.what();
  }
}

// The documented layout, recomputed by the compiler: structs with exactly the present components in
// the documented order, no padding (all float members).
struct Pnu { glm::vec3 p; glm::vec3 n; glm::vec2 uv; };
struct Pn { glm::vec3 p; glm::vec3 n; };
struct Pu { glm::vec3 p; glm::vec2 uv; };
struct Nu { glm::vec3 n; glm::vec2 uv; };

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
  EXPECT_EQ(pass.attachment(0).format(), VK_FORMAT_R16G16B16A16_SFLOAT);
  EXPECT_EQ(pass.attachment(1).format(), VK_FORMAT_R16G16B16A16_SFLOAT);
  EXPECT_EQ(pass.attachment(2).format(), VK_FORMAT_R8G8B8A8_UNORM);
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

}  // namespace
