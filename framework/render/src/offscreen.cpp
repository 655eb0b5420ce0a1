#include "fw/render/offscreen.hpp"

#include <string>

#include "fw/core/offscreen_target.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/renderer.hpp"

namespace fw::render {

RenderedImage renderOffscreen(const core::Context& context, const scene::Scene& scene, std::uint32_t width,
                              std::uint32_t height, DebugView view, std::string_view mode, const OverFrame& over) {
  if (width == 0 || height == 0 || width > 16384 || height > 16384) {
    throw Error("renderOffscreen: image size " + std::to_string(width) + "x" + std::to_string(height) +
                " is out of range (1..16384)");
  }
  core::OffscreenTarget target(context, VkExtent2D{width, height}, 1, VK_FORMAT_R8G8B8A8_UNORM);
  const GpuScene gpuScene(context, scene);
  const std::unique_ptr<Renderer> renderer =
      makeRenderer(mode.empty() ? std::string_view(scene.render.mode) : mode, context, gpuScene, target, {1, view});
  renderer->update(0, scene.camera);
  if (over.prepare) over.prepare(*renderer, target);
  context.submitImmediate([&](VkCommandBuffer cmd) {
    renderer->record(cmd, 0, 0);
    if (over.record) over.record(cmd, *renderer, target);
  });
  return RenderedImage{{width, height, target.readback(0)}, context.deviceName()};
}

RenderedImage renderOffscreen(const scene::Scene& scene, std::uint32_t width, std::uint32_t height, DebugView view,
                              const std::string& deviceName, bool validation, std::string_view mode,
                              const OverFrame& over) {
  core::ContextOptions options;
  options.applicationName = "testbed render";
  options.deviceName = deviceName;
  options.validation = validation;
  core::Context context(options);
  RenderedImage image = renderOffscreen(context, scene, width, height, view, mode, over);
  context.waitIdle();
  if (context.validationMessageCount() > 0) {
    throw Error("the validation layer reported " + std::to_string(context.validationMessageCount()) +
                " message(s) while rendering (printed above)");
  }
  return image;
}

}  // namespace fw::render
