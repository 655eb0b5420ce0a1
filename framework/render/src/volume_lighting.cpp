#include "fw/render/volume_lighting.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <utility>

#include "fw/core/barrier.hpp"
#include "fw/render/deferred_frame.hpp"

namespace fw::render {

namespace {

// RGBA32F if the device blends into it (sums in float, like the full-screen loop), else RGBA16F.
VkFormat accumulationFormat(const core::Context& context) {
  VkFormatProperties properties{};
  vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), VK_FORMAT_R32G32B32A32_SFLOAT, &properties);
  constexpr VkFormatFeatureFlags needed =
      VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
  return (properties.optimalTilingFeatures & needed) == needed ? VK_FORMAT_R32G32B32A32_SFLOAT
                                                               : VK_FORMAT_R16G16B16A16_SFLOAT;
}

// One colour attachment, cleared to 0 (the sum starts empty), sampled afterwards by the resolve; with
// `depthTested`, the G-buffer's depth as a borrowed, loaded, read-only depth attachment.
gpu::RenderPassDesc accumulationDesc(const core::Context& context, bool depthTested) {
  gpu::AttachmentDesc sum;
  sum.format = accumulationFormat(context);
  sum.extraUsage = VK_IMAGE_USAGE_SAMPLED_BIT;
  sum.finalLayout = VolumeLighting::litLayout();
  gpu::RenderPassDesc d;
  d.attachments.push_back(sum);
  if (!depthTested) {
    d.subpasses.push_back({{0}, std::nullopt, {}});
    return d;
  }
  gpu::AttachmentDesc depth;
  depth.source = gpu::AttachmentSource::Borrowed;
  depth.format = context.depthFormat();  // the G-buffer's
  depth.depth = true;
  depth.load = VK_ATTACHMENT_LOAD_OP_LOAD;
  depth.initialLayout = depth.finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  d.attachments.push_back(depth);
  d.subpasses.push_back({{0}, 1u, {}});
  return d;
}

// The proxies: back faces only (front faces culled), added ONE + ONE; with `depthTested`, kept only
// where their depth is >= the stored surface's (GREATER_OR_EQUAL, no writes, depth clamped instead
// of clipped at near and far), else no depth test. The push constant tells the vertex shader which.
gpu::PipelineDesc volumeDesc(const std::vector<VkDescriptorSetLayout>& sets, bool depthTested) {
  gpu::PipelineDesc d;
  d.vertexShader = "deferred/light_volume.vert";
  d.fragmentShader = "deferred/light_volume.frag";
  d.vertex = gpu::VertexDescriptor{gpu::VertexComponent::Position};
  d.setLayouts = sets;
  d.cullMode = VK_CULL_MODE_FRONT_BIT;
  d.depthTest = depthTested;
  d.depthWrite = false;
  d.depthCompare = VK_COMPARE_OP_GREATER_OR_EQUAL;
  d.depthClamp = depthTested;
  d.pushConstantSize = sizeof(std::uint32_t);
  d.pushConstantStages = VK_SHADER_STAGE_VERTEX_BIT;
  d.additiveBlend = true;
  return d;
}

// The cull's buffers: written by the computes, read by the proxies' vertex shader.
constexpr VkShaderStageFlags kCullStages = VK_SHADER_STAGE_COMPUTE_BIT | VK_SHADER_STAGE_VERTEX_BIT;

template <typename T>
std::vector<std::byte> bytesOf(const std::vector<T>& values) {
  const auto bytes = std::as_bytes(std::span(values));
  return {bytes.begin(), bytes.end()};
}

}  // namespace

LightProxy lightProxy() {
  // The icosahedron: 12 vertices (0, +-1, +-t) cyclically, t the golden ratio; 20 faces.
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  LightProxy proxy;
  proxy.vertices = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (glm::vec3& p : proxy.vertices) p = glm::normalize(p);
  const std::array<std::array<std::uint32_t, 3>, 20> faces = {
      {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
       {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
       {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}}};
  // The faces as they are, not subdivided: 20 triangles per light, indexed (12 vertices to shade, not
  // 60). Its inscribed sphere is 0.79 of its circumscribed one, so the proxy covers ~21% more volume
  // than the light sphere (one subdivision: 80 triangles, ~5%); on a CPU rasteriser, per-triangle
  // set-up of thousands of small proxies costs more than that overdraw (lavapipe: see
  // bench/README.md, fixed coverage).
  // Counter-clockwise from outside (the normal cross(b - a, c - a) points away from the centre),
  // and the inscribed radius: the smallest centre-to-face-plane distance.
  double inscribed = std::numeric_limits<double>::max();
  for (auto [a, b, c] : faces) {
    const glm::dvec3 pa(proxy.vertices[a]), pb(proxy.vertices[b]), pc(proxy.vertices[c]);
    glm::dvec3 n = glm::cross(pb - pa, pc - pa);
    if (glm::dot(n, pa) < 0.0) {
      std::swap(b, c);
      n = -n;
    }
    inscribed = std::min(inscribed, glm::dot(glm::normalize(n), pa));
    proxy.indices.insert(proxy.indices.end(), {a, b, c});
  }
  // Scale so the inscribed radius is 1, plus 1% so that float rounding of the scaled vertices (and
  // of the shader's centre + radius * vertex) cannot bring a face inside the light sphere.
  const float scale = static_cast<float>(1.01 / inscribed);
  for (glm::vec3& p : proxy.vertices) p *= scale;
  return proxy;
}

VolumeLighting::VolumeLighting(const core::Context& context, const gpu::DescriptorSetLayout& frameLayout,
                               const gpu::DescriptorSetLayout& gbufferLayout, std::uint32_t framesInFlight)
    : context_(context),
      depthTested_(context.enabledFeatures().depthClamp == VK_TRUE),
      pass_(context, accumulationDesc(context, depthTested_)),
      ambientPipeline_(
          context, pass_,
          fullscreenPipelineDesc("deferred/volume_ambient.frag", {frameLayout.handle(), gbufferLayout.handle()})),
      cullLayout_(context, {{0, gpu::DescriptorKind::StorageBuffer, kCullStages, 0},
                            {1, gpu::DescriptorKind::StorageBuffer, kCullStages, 0}}),
      tilesPipeline_(context, "deferred/volume_tiles.comp",
                     {frameLayout.handle(), gbufferLayout.handle(), cullLayout_.handle()}),
      cullPipeline_(context, "deferred/volume_cull.comp",
                    {frameLayout.handle(), gbufferLayout.handle(), cullLayout_.handle()}),
      volumePipeline_(context, pass_,
                      volumeDesc({frameLayout.handle(), gbufferLayout.handle(), cullLayout_.handle()}, depthTested_)),
      proxy_(lightProxy()),
      proxyVertices_(core::Buffer::withData(context, bytesOf(proxy_.vertices), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                            core::MemoryKind::DeviceLocal)),
      proxyIndices_(core::Buffer::withData(context, bytesOf(proxy_.indices), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                           core::MemoryKind::DeviceLocal)) {
  if (framesInFlight == 0) throw Error("VolumeLighting: framesInFlight must be at least 1");
  slots_.reserve(framesInFlight);
  for (std::uint32_t i = 0; i < framesInFlight; ++i)
    slots_.push_back({gpu::DescriptorSet(context, cullLayout_, 1), std::nullopt});
}

bool VolumeLighting::prepare(const core::RenderTarget& target, const core::Image& depth) {
  const bool rebuilt = depthTested_ ? pass_.prepare(target, {&depth}) : pass_.prepare(target);
  if (rebuilt || !tiles_) {
    // The old buffer goes first: the previous frames using it have finished (a resize waits).
    const VkExtent2D extent = pass_.attachment(0).extent();
    const VkDeviceSize tiles =
        VkDeviceSize{(extent.width + kTileSize - 1) / kTileSize} * ((extent.height + kTileSize - 1) / kTileSize);
    tiles_.reset();
    tiles_.emplace(context_, tiles * 2 * sizeof(glm::vec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                   core::MemoryKind::DeviceLocal);
    for (Slot& slot : slots_) slot.set.setBuffer(0, tiles_->handle());
  }
  return rebuilt;
}

void VolumeLighting::recordCull(VkCommandBuffer cmd, Slot& slot, const gpu::DescriptorSet& frameSet,
                                const gpu::DescriptorSet& gbufferSet, std::uint32_t lightCount) {
  const VkDeviceSize answers = VkDeviceSize{lightCount} * sizeof(std::uint32_t);
  if (!slot.lightReaches || slot.lightReaches->size() < answers) {
    // More lights than this slot's buffer holds: a new buffer (the slot's previous frame has finished).
    slot.lightReaches.emplace(context_, answers, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, core::MemoryKind::DeviceLocal);
    slot.set.setBuffer(1, slot.lightReaches->handle());
  }

  // Before: the G-buffer pass's colour writes (and its final layout transition, which its exit
  // dependency orders before the fragment stage) visible to the compute's reads, and the previous
  // frame's proxies done reading the boxes this pass overwrites.
  core::memoryBarrier(cmd,
                      VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
                          VK_PIPELINE_STAGE_VERTEX_SHADER_BIT,
                      VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                      VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT);
  const VkDescriptorSet sets[3] = {frameSet.handle(0), gbufferSet.handle(0), slot.set.handle(0)};

  // The tile boxes: one thread per tile, 8 x 8 threads per workgroup.
  tilesPipeline_.bind(cmd);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, tilesPipeline_.layout(), 0, 3, sets, 0, nullptr);
  const VkExtent2D extent = pass_.attachment(0).extent();
  constexpr std::uint32_t kGroupPixels = 8 * kTileSize;
  vkCmdDispatch(cmd, (extent.width + kGroupPixels - 1) / kGroupPixels,
                (extent.height + kGroupPixels - 1) / kGroupPixels, 1);

  // The boxes before the light pass reads them.
  core::memoryBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);

  // The lights: one thread per light, 64 per workgroup.
  cullPipeline_.bind(cmd);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, cullPipeline_.layout(), 0, 3, sets, 0, nullptr);
  vkCmdDispatch(cmd, (lightCount + 63) / 64, 1, 1);

  // The answers before the proxies' vertex shaders read them.
  core::memoryBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_ACCESS_SHADER_WRITE_BIT,
                      VK_PIPELINE_STAGE_VERTEX_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT);
}

void VolumeLighting::record(VkCommandBuffer cmd, std::uint32_t frameIndex, const gpu::DescriptorSet& frameSet,
                            const gpu::DescriptorSet& gbufferSet, std::uint32_t lightCount, bool composite) {
  Slot& slot = slots_.at(frameIndex);
  if (composite && lightCount > 0) recordCull(cmd, slot, frameSet, gbufferSet, lightCount);
  pass_.begin(cmd, 0);
  if (composite) {
    ambientPipeline_.bind(cmd);
    frameSet.bind(cmd, ambientPipeline_.layout(), 0, 0);
    gbufferSet.bind(cmd, ambientPipeline_.layout(), 1, 0);
    vkCmdDraw(cmd, 3, 1, 0, 0);
    if (lightCount > 0) {
      volumePipeline_.bind(cmd);
      frameSet.bind(cmd, volumePipeline_.layout(), 0, 0);
      gbufferSet.bind(cmd, volumePipeline_.layout(), 1, 0);
      slot.set.bind(cmd, volumePipeline_.layout(), 2, 0);
      const VkBuffer buffer = proxyVertices_.handle();
      const VkDeviceSize offset = 0;
      vkCmdBindVertexBuffers(cmd, 0, 1, &buffer, &offset);
      vkCmdBindIndexBuffer(cmd, proxyIndices_.handle(), 0, VK_INDEX_TYPE_UINT32);
      const std::uint32_t depthTested = depthTested_ ? 1u : 0u;
      volumePipeline_.push(cmd, &depthTested, sizeof(depthTested));
      vkCmdDrawIndexed(cmd, static_cast<std::uint32_t>(proxy_.indices.size()), lightCount, 0, 0, 0);
    }
  }
  gpu::RenderPass::end(cmd);
}

}  // namespace fw::render
