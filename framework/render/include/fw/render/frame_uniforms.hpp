// fw::render::frameUniforms: the per-frame values that forward's FrameUniforms and every deferred
// mode's DeferredUniforms share (camera matrices and position, ambient, planes, light count, the
// sRGB switch, the scene bounds), filled once for both.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "fw/core/format.hpp"
#include "fw/core/render_target.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/scene/scene.hpp"

namespace fw::render {

/// `Uniforms` (FrameUniforms or DeferredUniforms) with the shared fields set for one frame:
/// `camera` at the aspect of `target`'s extent, `lights`' ambient and count, `scene`'s bounds.
template <class Uniforms>
[[nodiscard]] Uniforms frameUniforms(const GpuScene& scene, const core::RenderTarget& target,
                                     const scene::Camera& camera, const scene::Lights& lights) {
  const VkExtent2D extent = target.extent();
  const float aspect = extent.height == 0 ? 1.0f : static_cast<float>(extent.width) / static_cast<float>(extent.height);
  Uniforms u;
  u.viewMatrix = camera.view();
  u.proj = camera.projection(aspect);
  u.cameraPosition = glm::vec4(camera.position, 1.0f);
  u.ambient = glm::vec4(lights.ambient, 0.0f);
  u.nearPlane = camera.nearPlane;
  u.farPlane = camera.farPlane;
  u.lightCount = static_cast<std::uint32_t>(lights.points.size());
  u.encodeSrgb = core::isSrgbFormat(target.colorFormat()) ? 0u : 1u;
  u.boundsMin = glm::vec4(scene.bounds().min, 0.0f);
  u.boundsMax = glm::vec4(scene.bounds().max, 0.0f);
  return u;
}

}  // namespace fw::render
