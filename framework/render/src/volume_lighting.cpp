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
      volumePipeline_(context, pass_, volumeDesc({frameLayout.handle(), gbufferLayout.handle()}, depthTested_)),
      proxy_(lightProxy()),
      proxyVertices_(core::Buffer::withData(context, bytesOf(proxy_.vertices), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                                            core::MemoryKind::DeviceLocal)),
      proxyIndices_(core::Buffer::withData(context, bytesOf(proxy_.indices), VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                           core::MemoryKind::DeviceLocal)) {}

bool VolumeLighting::prepare(const core::RenderTarget& target, const core::Image& depth) {
  return depthTested_ ? pass_.prepare(target, {&depth}) : pass_.prepare(target);
}

void VolumeLighting::record(VkCommandBuffer cmd, const gpu::DescriptorSet& frameSet,
                            const gpu::DescriptorSet& gbufferSet, std::uint32_t lightCount, bool composite) const {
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
