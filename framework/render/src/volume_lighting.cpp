#include "fw/render/volume_lighting.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <utility>

#include "fw/render/deferred_frame.hpp"

namespace fw::render {

namespace {

// RGBA32F if the device blends into it (sums in float, like the full-screen loop), else RGBA16F.
VkFormat accumulationFormat(const core::Context& context) {
  VkFormatProperties properties{};
  vkGetPhysicalDeviceFormatProperties(context.physicalDevice(), VK_FORMAT_R32G32B32A32_SFLOAT, &properties);
  constexpr VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT | VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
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
// of clipped at near and far), else no depth test. The push constants tell the vertex shader which,
// and whether its instances index the cull's light list.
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
  d.pushConstantSize = 2 * sizeof(std::uint32_t);  // depthTested, culled (light_volume.vert)
  d.pushConstantStages = VK_SHADER_STAGE_VERTEX_BIT;
  d.additiveBlend = true;
  return d;
}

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
  proxy.vertices = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  for (glm::vec3& p : proxy.vertices) p = glm::normalize(p);
  const std::array<std::array<std::uint32_t, 3>, 20> faces = {{
      {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
      {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}}};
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
                               const gpu::DescriptorSetLayout& gbufferLayout)
    : depthTested_(context.enabledFeatures().depthClamp == VK_TRUE),
      pass_(context, accumulationDesc(context, depthTested_)),
      ambientPipeline_(context, pass_,
                       fullscreenPipelineDesc("deferred/volume_ambient.frag", {frameLayout.handle(), gbufferLayout.handle()})),
      cullLayout_(context, {{0, gpu::DescriptorKind::StorageBuffer, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_COMPUTE_BIT, 0}}),
      volumePipeline_(context, pass_,
                      volumeDesc({frameLayout.handle(), gbufferLayout.handle(), cullLayout_.handle()}, depthTested_)),
      cullPipeline_(context, "deferred/volume_cull.comp", {frameLayout.handle(), gbufferLayout.handle(), cullLayout_.handle()}),
      cullSet_(context, cullLayout_, 1),
      cullList_(context, (kCullHeaderWords + 2 * VkDeviceSize{kCullCapacity}) * sizeof(std::uint32_t),
                VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT, core::MemoryKind::DeviceLocal),
      proxy_(lightProxy()),
      proxyVertices_(core::Buffer::withData(context, bytesOf(proxy_.vertices), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                            core::MemoryKind::DeviceLocal)),
      proxyIndices_(core::Buffer::withData(context, bytesOf(proxy_.indices), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                           core::MemoryKind::DeviceLocal)) {
  cullSet_.setBuffer(0, cullList_.handle());
}

bool VolumeLighting::prepare(const core::RenderTarget& target, const core::Image& depth) {
  return depthTested_ ? pass_.prepare(target, {&depth}) : pass_.prepare(target);
}

void VolumeLighting::recordCull(VkCommandBuffer cmd, const gpu::DescriptorSet& frameSet,
                                const gpu::DescriptorSet& gbufferSet, std::uint32_t lightCount) const {
  // Before the clear: the previous frame's indirect draw and vertex shaders have finished reading the
  // list and its cull has finished writing it.
  VkMemoryBarrier reuse{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  reuse.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  reuse.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  vkCmdPipelineBarrier(cmd,
                       VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_VERTEX_SHADER_BIT |
                           VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 1, &reuse, 0, nullptr, 0, nullptr);
  // The draw's header (indexCount, instanceCount = 0, firstIndex, vertexOffset, firstInstance) and
  // the lights' "listed" flags, zeroed.
  const std::array<std::uint32_t, 5> header = {static_cast<std::uint32_t>(proxy_.indices.size()), 0, 0, 0, 0};
  vkCmdUpdateBuffer(cmd, cullList_.handle(), 0, sizeof(header), header.data());
  vkCmdFillBuffer(cmd, cullList_.handle(), (kCullHeaderWords + VkDeviceSize{kCullCapacity}) * sizeof(std::uint32_t),
                  VkDeviceSize{lightCount} * sizeof(std::uint32_t), 0);
  // The clear, and the G-buffer pass's colour writes (and its final layout transition, which its
  // exit dependency orders before the fragment stage), before the cull reads them.
  VkMemoryBarrier cleared{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  cleared.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  cleared.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  vkCmdPipelineBarrier(cmd,
                       VK_PIPELINE_STAGE_TRANSFER_BIT | VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                           VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT,
                       VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &cleared, 0, nullptr, 0, nullptr);

  cullPipeline_.bind(cmd);
  const VkDescriptorSet sets[3] = {frameSet.handle(0), gbufferSet.handle(0), cullSet_.handle(0)};
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, cullPipeline_.layout(), 0, 3, sets, 0, nullptr);
  const VkExtent2D extent = pass_.attachment(0).extent();
  vkCmdDispatch(cmd, (extent.width + kCullTileSize - 1) / kCullTileSize, (extent.height + kCullTileSize - 1) / kCullTileSize,
                1);

  // The list and its count before the indirect draw and the vertex shaders read them.
  VkMemoryBarrier listed{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  listed.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  listed.dstAccessMask = VK_ACCESS_INDIRECT_COMMAND_READ_BIT | VK_ACCESS_SHADER_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                       VK_PIPELINE_STAGE_DRAW_INDIRECT_BIT | VK_PIPELINE_STAGE_VERTEX_SHADER_BIT, 0, 1, &listed, 0,
                       nullptr, 0, nullptr);
}

void VolumeLighting::record(VkCommandBuffer cmd, const gpu::DescriptorSet& frameSet,
                            const gpu::DescriptorSet& gbufferSet, std::uint32_t lightCount, bool composite) const {
  const bool cull = composite && lightCount > 0 && lightCount <= kCullCapacity;
  if (cull) recordCull(cmd, frameSet, gbufferSet, lightCount);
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
      cullSet_.bind(cmd, volumePipeline_.layout(), 2, 0);
      const VkBuffer buffer = proxyVertices_.handle();
      const VkDeviceSize offset = 0;
      vkCmdBindVertexBuffers(cmd, 0, 1, &buffer, &offset);
      vkCmdBindIndexBuffer(cmd, proxyIndices_.handle(), 0, VK_INDEX_TYPE_UINT32);
      const std::array<std::uint32_t, 2> push = {depthTested_ ? 1u : 0u, cull ? 1u : 0u};
      volumePipeline_.push(cmd, push.data(), sizeof(push));
      if (cull) {
        vkCmdDrawIndexedIndirect(cmd, cullList_.handle(), 0, 1, sizeof(VkDrawIndexedIndirectCommand));
      } else {
        vkCmdDrawIndexed(cmd, static_cast<std::uint32_t>(proxy_.indices.size()), lightCount, 0, 0, 0);
      }
    }
  }
  gpu::RenderPass::end(cmd);
}

}  // namespace fw::render
