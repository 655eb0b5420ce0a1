// deferred_shading: many moving point lights, lit once per pixel instead of once per fragment.
//
// Forward shading lights every fragment a triangle produces, also those a nearer triangle hides
// later; with hundreds of lights that waste dominates. Deferred shading splits the frame in two:
//   1. the G-buffer pass draws the scene once and stores, per pixel, what lighting needs: world
//      position, normal + shininess, albedo + specular (docs/rendering.md "G-buffer layout");
//   2. a lighting pass reads those values and sums the lights for each visible pixel only.
// The render modes differ in step 2 (docs/render-modes.md): `deferred` loops over every light in a
// full-screen pass, `deferred-subpass` does the same inside the G-buffer's render pass (input
// attachments), `deferred-volumes` draws one proxy per light so only covered pixels pay for it,
// `deferred-tiled` culls the lights per screen tile in a compute shader first.
//
// What to try: keys 1-6 show the G-buffer's contents (the views), M steps through the modes,
// +/- double or halve the lights (1 to 65,536), 7 shows this frame's difference from the forward
// renderer's as a heat map: black wherever the mode and forward agree to the 8-bit step.
// Note: the lights are a pure function of the frame index (moving_lights.hpp), so a test rebuilds
// any frame's lights and checks the frame against the CPU reference (tests/samples).
#include <GLFW/glfw3.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "difference_heat_map.hpp"
#include "fw/base/error.hpp"
#include "fw/core/base_project.hpp"
#include "fw/core/offscreen_target.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/renderer.hpp"
#include "fw/sample/sample_main.hpp"
#include "fw/scene/scene.hpp"
#include "fw/ui/sample_overlay.hpp"
#include "fw/world/world.hpp"
#include "moving_lights.hpp"

namespace deferred_shading {

/// What the sample shows: one of the renderer's views, or the difference from forward.
enum class Show { View, DifferenceFromForward };

const char* const kKeys =
    "  1-6  the view: composite, albedo, normal, position, depth, specular (docs/rendering.md)\n"
    "  7    this frame's difference from the forward renderer's, as a heat map\n"
    "  M    the next render mode (every built one in turn)\n"
    "  + -  twice / half the lights (1 to 65,536)\n"
    "  F1   the panel: light count (1 to 65,536), mode, view, GPU time per pass (with --benchmark)\n"
    "  Esc  close\n";

class DeferredShading final : public fw::core::BaseProject {
 public:
  // ---- what a panel or a test may set; each takes effect at the next frame ----
  /// Sets the number of moving lights (clamped to kMinLights..kMaxLights).
  void setLightCount(std::uint32_t count) { wantedLights_ = std::clamp(count, kMinLights, kMaxLights); }
  /// The number of moving lights drawn.
  [[nodiscard]] std::uint32_t lightCount() const { return lights_; }
  /// Switches to render mode `mode`; throws fw::Error unless it is a fw::render::builtRenderModes() name.
  void setMode(std::string mode) {
    const std::vector<std::string>& modes = fw::render::builtRenderModes();
    if (std::find(modes.begin(), modes.end(), mode) == modes.end())
      throw fw::Error("deferred_shading: render mode '" + mode + "' is not built");
    wantedMode_ = std::move(mode);
  }
  /// The current render mode.
  [[nodiscard]] const std::string& mode() const { return mode_; }
  /// Shows renderer view `view`.
  void setView(fw::render::DebugView view) { view_ = view, show_ = Show::View; }
  /// Shows the difference from forward (key 7).
  void showDifferenceFromForward() { show_ = Show::DifferenceFromForward; }
  /// What is shown.
  [[nodiscard]] Show show() const { return show_; }
  /// The scene (its lights are this frame's).
  [[nodiscard]] const fw::scene::Scene& scene() const { return scene_; }

  [[nodiscard]] std::vector<std::pair<std::string, std::string>> reportSettings() const override {
    return {{"mode", mode_}, {"lights", std::to_string(lights_)}, {"show", showName()}};
  }

 protected:
  void setWindowParameters() override {
    const std::filesystem::path file =
        runOptions().scene.empty() ? std::filesystem::path(SAMPLE_DIR) / "scene.json" : runOptions().scene;
    scene_ = fw::scene::loadScene(file);
    windowWidth = static_cast<int>(scene_.render.width);
    windowHeight = static_cast<int>(scene_.render.height);
    windowTitle = "deferred_shading";
    mode_ = runOptions().mode.empty() ? scene_.render.mode : runOptions().mode;
    view_ = fw::render::parseDebugView(scene_.render.view);
    if (wantedMode_.empty()) wantedMode_ = mode_;  // setMode() before run() wins
  }

  // Once: the scene on the GPU (models, textures, instances) and the renderers that draw it.
  void localInit() override {
    area_ = lightArea(scene_);
    scene_.lights.points = movingLights(lights_, 0, area_);
    gpuScene_.emplace(context(), scene_);
    makeRenderers();
    world_.emplace(scene_);  // the scene's colliders: the panel lists them (wireframes off)
    overlay_.emplace(context(), target(), framesInFlight(), windowObject());
    overlay_->debugger().setEnabled(false);
    overlay_->debugger().sync(*world_);
  }

  // After every resize: the renderers rebuild their framebuffers, depth and G-buffer; the
  // difference view's offscreen frames follow the new size.
  void pipelinesAndDescriptorSetsInit() override {
    renderer_->prepareTarget();
    const VkExtent2D size = extent();
    if (difference_ &&
        (difference_->modeFrame.extent().width != size.width || difference_->modeFrame.extent().height != size.height))
      makeDifferenceRenderers();
  }

  void localCleanup() override {
    overlay_.reset();
    difference_.reset();
    renderer_.reset();
    gpuScene_.reset();
  }

  // Before each frame: keys, then this frame's lights (a function of the frame index).
  void onFrame() override {
    handleKeys();
    showPanel();
    if (wantedMode_ != mode_ || wantedLights_ != lights_) {
      context().waitIdle();  // the old renderers' frames may still be in flight
      mode_ = wantedMode_;
      lights_ = wantedLights_;
      scene_.lights.points.resize(lights_);  // forward sizes its light buffers by the scene's count
      makeRenderers();
    }
    scene_.lights.points = movingLights(lights_, frameCount(), area_);
    renderer_->setLights(scene_.lights);
    if (show_ == Show::DifferenceFromForward) {
      if (!difference_) makeDifferenceRenderers();
      difference_->mode->setLights(scene_.lights);
      difference_->forward->setLights(scene_.lights);
    }
    if (window() != nullptr && title() != shownTitle_) {
      shownTitle_ = title();
      glfwSetWindowTitle(window(), shownTitle_.c_str());
    }
  }

  void updateUniformBuffer(std::uint32_t frameIndex) override {
    frameIndex_ = frameIndex;
    if (show_ == Show::View) {
      renderer_->setView(view_);
      renderer_->update(frameIndex, scene_.camera);
    } else {
      difference_->mode->update(frameIndex, scene_.camera);
      difference_->forward->update(frameIndex, scene_.camera);
    }
  }

  // The frame, pass by pass (each renderer records its own passes: G-buffer, lighting, ...).
  void populateCommandBuffer(VkCommandBuffer cmd, std::uint32_t imageIndex) override {
    if (show_ == Show::View) {
      renderer_->record(cmd, imageIndex, frameIndex_);  // the mode's passes, straight into the window
      recordPanel(cmd, imageIndex, renderer_->depth());
      return;
    }
    // The difference view: 1. the mode into an offscreen frame, 2. forward into another,
    // 3. the heat map of the two into the window.
    difference_->mode->record(cmd, 0, frameIndex_);
    difference_->forward->record(cmd, 0, frameIndex_);
    difference_->heatMap.record(cmd, imageIndex, difference_->modeFrame.colorImage(0),
                                difference_->forwardFrame.colorImage(0));
    recordPanel(cmd, imageIndex, difference_->mode->depth());
  }

 private:
  /// The offscreen frames and renderers of the difference view, made when it is first shown.
  struct DifferenceRenderers {
    DifferenceRenderers(const fw::core::Context& context, VkExtent2D size, fw::core::RenderTarget& output)
        : modeFrame(context, size, 1), forwardFrame(context, size, 1), heatMap(context, output) {}
    fw::core::OffscreenTarget modeFrame;     // this frame in the current mode
    fw::core::OffscreenTarget forwardFrame;  // the same frame by the forward renderer
    std::unique_ptr<fw::render::Renderer> mode, forward;
    DifferenceHeatMap heatMap;
  };

  /// The renderer of the current mode into the window (or the offscreen target), and the
  /// difference view's renderers if it has been shown.
  void makeRenderers() {
    difference_.reset();
    renderer_.reset();
    renderer_ = fw::render::makeRenderer(mode_, context(), *gpuScene_, target(), {framesInFlight(), view_});
    renderer_->setPassTimer(passTimer());  // --benchmark: every pass marks its end
    if (show_ == Show::DifferenceFromForward) makeDifferenceRenderers();
  }

  void makeDifferenceRenderers() {
    difference_.reset();
    difference_ = std::make_unique<DifferenceRenderers>(context(), extent(), target());
    DifferenceRenderers* d = difference_.get();
    d->mode = fw::render::makeRenderer(mode_, context(), *gpuScene_, d->modeFrame, {framesInFlight()});
    d->forward = fw::render::makeRenderer("forward", context(), *gpuScene_, d->forwardFrame, {framesInFlight()});
    d->mode->setPassTimer(passTimer());
    d->forward->setPassTimer(passTimer());
  }

  /// The panel (F1): the light count, the mode and the view asked for there take effect next frame.
  void showPanel() {
    fw::ui::PanelData& app = overlay_->app();
    fw::ui::setChoices(app, fw::render::builtRenderModes(), mode_, fw::render::debugViewNames(),
                       static_cast<std::size_t>(view_), lights_);
    app.passTimes = lastPassTimes();
    const fw::ui::PanelRequests asked = overlay_->update(*world_, {}, extent(), input());
    if (asked.lightCount) setLightCount(*asked.lightCount);
    if (asked.mode) setMode(app.modes.at(*asked.mode));
    if (asked.view) setView(static_cast<fw::render::DebugView>(*asked.view));
  }

  /// Step 4, when shown: the panel over the finished frame (the Overlay pass, against `depth`).
  void recordPanel(VkCommandBuffer cmd, std::uint32_t imageIndex, const fw::core::Image& depth) {
    if (overlay_->panelShown()) overlay_->record(cmd, imageIndex, frameIndex_, depth, scene_.camera, extent());
  }

  void handleKeys() {
    const fw::core::InputState& in = input();
    if (in.keyPressed(GLFW_KEY_F1)) overlay_->togglePanel();
    if (in.keyDown(GLFW_KEY_ESCAPE) && windowObject() != nullptr) windowObject()->requestClose();
    for (int i = 0; i < 6; ++i)
      if (in.keyPressed(GLFW_KEY_1 + i)) setView(static_cast<fw::render::DebugView>(i));
    if (in.keyPressed(GLFW_KEY_7)) showDifferenceFromForward();
    if (in.keyPressed(GLFW_KEY_M) && !overlay_->panelShown()) {  // with the panel shown, M is the panel's
      const std::vector<std::string>& modes = fw::render::builtRenderModes();
      const auto it = std::find(modes.begin(), modes.end(), mode_);
      setMode(it == modes.end() || it + 1 == modes.end() ? modes.front() : *(it + 1));
    }
    if (in.keyPressed(GLFW_KEY_EQUAL) || in.keyPressed(GLFW_KEY_KP_ADD)) setLightCount(lights_ * 2);
    if (in.keyPressed(GLFW_KEY_MINUS) || in.keyPressed(GLFW_KEY_KP_SUBTRACT)) setLightCount(lights_ / 2);
  }

  [[nodiscard]] std::string showName() const {
    return show_ == Show::View ? std::string(fw::render::debugViewName(view_)) : "difference-from-forward";
  }

  [[nodiscard]] std::string title() const {
    return "deferred_shading - " + mode_ + " - " + showName() + " - " + std::to_string(lights_) +
           " lights  [1-7 view, M mode, +/- lights]";
  }

  fw::scene::Scene scene_;
  fw::scene::Bounds area_;                        // where the lights move (lightArea)
  std::optional<fw::render::GpuScene> gpuScene_;  // borrows scene_: its lights change per frame
  std::unique_ptr<fw::render::Renderer> renderer_;
  std::unique_ptr<DifferenceRenderers> difference_;
  std::optional<fw::world::World> world_;         // the scene's colliders, for the panel's table
  std::optional<fw::ui::SampleOverlay> overlay_;  // the panel (F1) over the frame
  std::string mode_, wantedMode_;
  std::uint32_t lights_ = kDefaultLights, wantedLights_ = kDefaultLights;
  fw::render::DebugView view_ = fw::render::DebugView::Composite;
  Show show_ = Show::View;
  std::uint32_t frameIndex_ = 0;
  std::string shownTitle_;
};

}  // namespace deferred_shading

FW_SAMPLE_MAIN(deferred_shading::DeferredShading, "deferred_shading", deferred_shading::kKeys)
