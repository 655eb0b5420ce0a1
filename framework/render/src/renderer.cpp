#include "fw/render/renderer.hpp"

#include <algorithm>

#include "fw/render/deferred_renderer.hpp"
#include "fw/render/forward_renderer.hpp"
#include "fw/render/subpass_renderer.hpp"
#include "fw/scene/scene.hpp"

namespace fw::render {

namespace {
std::string joined(const std::vector<std::string>& names, const char* separator) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : separator) + n;
  return out;
}
}  // namespace

const std::vector<std::string>& renderModeNames() { return scene::renderModeNames(); }

const std::vector<std::string>& builtRenderModes() {
  static const std::vector<std::string> names = {"forward",          "deferred",       "deferred-subpass",
                                                 "deferred-volumes", "deferred-tiled", "deferred-clustered"};
  return names;
}

std::unique_ptr<Renderer> makeRenderer(std::string_view mode, const core::Context& context, const GpuScene& scene,
                                       core::RenderTarget& target, const RendererOptions& options) {
  const auto& all = renderModeNames();
  if (std::find(all.begin(), all.end(), mode) == all.end())
    throw Error("unknown render mode '" + std::string(mode) + "': expected " + joined(all, "|"));
  if (mode == "forward")
    return std::make_unique<ForwardRenderer>(context, scene, target, options.framesInFlight, options.view);
  if (mode == "deferred" || mode == "deferred-tiled" || mode == "deferred-volumes" || mode == "deferred-clustered") {
    return std::make_unique<DeferredRenderer>(context, scene, target, std::string(mode), options.framesInFlight,
                                              options.view, options.clusterListCapacity);
  }
  if (mode == "deferred-subpass") {
    return std::make_unique<SubpassRenderer>(context, scene, target, options.framesInFlight, options.view);
  }
  throw Error("render mode '" + std::string(mode) +
              "' is not built yet; available: " + joined(builtRenderModes(), ", "));
}

}  // namespace fw::render
