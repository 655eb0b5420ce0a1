// scene_integration: a scene that lives in a JSON file, not in code, reloaded while the sample runs.
//
// Nothing here places an object, a light or the camera: models, textures, instances (with their
// transforms, colours and materials), the camera, the lights and the render mode all come from the
// scene file (docs/formats.md "Scene JSON"). Edit it while the sample runs and save: the sample
// notices the file's new modification time within a frame, loads it again with the same loader and
// checks as `testbed scene-check`, and draws the new scene.
//
// A broken edit does not stop the sample: it keeps drawing the last scene that loaded, prints
// every problem scene-check found (FILE: /json/path: what was expected) to stderr, puts the first
// one in the window title, and shows them at the top of the debugger's panel (F1; it opens by itself
// on a broken edit, and closes again with the repair). Fix the file and save again: the messages go and the repaired
// scene appears. The panel also shows the scene's colliders (a fw::world::World rebuilt with every reload).
//
// Note: the GPU copy of a scene (GpuScene) borrows the scene it was made from, so a reload waits for
// the frames in flight, then replaces the renderer, the GpuScene and the scene, in that order.
#include <GLFW/glfw3.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "fw/base/error.hpp"
#include "fw/core/base_project.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/renderer.hpp"
#include "fw/sample/sample_main.hpp"
#include "fw/scene/scene.hpp"
#include "fw/ui/sample_overlay.hpp"
#include "fw/world/world.hpp"

namespace scene_integration {

const char* const kKeys =
    "  (edit and save the scene file: it is reloaded)\n"
    "  1-6  the view: composite, albedo, normal, position, depth, specular\n"
    "  R    reload now\n"
    "  C    the colliders' wireframes\n"
    "  F1   the debugger's panel (scene-check's messages on top, the colliders, the render mode)\n"
    "  Esc  close\n";

class SceneIntegration : public fw::core::BaseProject {
 public:
  /// The scene file being watched.
  [[nodiscard]] const std::filesystem::path& sceneFile() const { return file_; }
  /// The scene being drawn: the last one that loaded.
  [[nodiscard]] const fw::scene::Scene& scene() const { return *scene_; }
  /// scene-check's messages about the file as it is now (empty while it loads).
  [[nodiscard]] const std::vector<std::string>& messages() const { return messages_; }
  /// Times a changed file loaded and replaced the scene (the first load not counted).
  [[nodiscard]] std::uint64_t reloads() const { return reloads_; }

 protected:
  void setWindowParameters() override {
    file_ = runOptions().scene.empty() ? std::filesystem::path(SAMPLE_DIR) / "scene.json" : runOptions().scene;
    scene_ = std::make_unique<fw::scene::Scene>(fw::scene::loadScene(file_));  // the first load must succeed
    stamp_ = fileStamp();
    windowWidth = static_cast<int>(scene_->render.width);
    windowHeight = static_cast<int>(scene_->render.height);
    windowTitle = title();
    clearColor = glm::vec4(scene_->render.clearColor, 1.0f);
  }

  void localInit() override {
    overlay_.emplace(context(), target(), framesInFlight(), windowObject());
    overlay_->debugger().setEnabled(false);  // C shows the colliders' wireframes
    upload();
  }
  void pipelinesAndDescriptorSetsInit() override { renderer_->prepareTarget(); }
  void localCleanup() override {
    overlay_.reset();
    renderer_.reset();
    gpuScene_.reset();
  }

  // Before each frame: has the file changed? Then load it; keep the old scene if it is broken.
  void onFrame() override {
    const fw::core::InputState& in = input();
    if (in.keyDown(GLFW_KEY_ESCAPE) && windowObject() != nullptr) windowObject()->requestClose();
    for (int i = 0; i < 6; ++i)
      if (in.keyPressed(GLFW_KEY_1 + i)) renderer_->setView(static_cast<fw::render::DebugView>(i));
    const FileStamp now = fileStamp();
    if (now != stamp_ || in.keyPressed(GLFW_KEY_R)) {
      stamp_ = now;
      reload();
    }
    if (in.keyPressed(GLFW_KEY_F1)) {
      overlay_->togglePanel();
      panelForMessages_ = false;  // the user's panel now: a repair leaves it as it is
    }
    if (in.keyPressed(GLFW_KEY_C)) overlay_->debugger().setEnabled(!overlay_->debugger().enabled());
    showPanel();
  }

  void updateUniformBuffer(std::uint32_t frameIndex) override {
    frameIndex_ = frameIndex;
    renderer_->update(frameIndex, scene_->camera);  // the camera is the scene's: nothing placed in code
  }

  void populateCommandBuffer(VkCommandBuffer cmd, std::uint32_t imageIndex) override {
    renderer_->record(cmd, imageIndex, frameIndex_);
    overlay_->record(cmd, imageIndex, frameIndex_, renderer_->depth(), scene_->camera, extent());
  }

 private:
  /// What tells a changed file: its modification time and size (either may be all that changes).
  struct FileStamp {
    std::filesystem::file_time_type time{};
    std::uintmax_t size = 0;
    bool operator==(const FileStamp&) const = default;
  };

  [[nodiscard]] FileStamp fileStamp() const {
    std::error_code timeError, sizeError;
    const auto time = std::filesystem::last_write_time(file_, timeError);
    const auto size = std::filesystem::file_size(file_, sizeError);
    if (timeError || sizeError) return {};  // gone for a moment (an editor saving): reload() says so
    return {time, size};
  }

  /// The GPU side of scene_: its models, textures and instances, and the renderer of its mode.
  void upload() {
    gpuScene_.emplace(context(), *scene_);
    const std::string mode = runOptions().mode.empty() ? scene_->render.mode : runOptions().mode;
    renderer_ = fw::render::makeRenderer(mode, context(), *gpuScene_, target(),
                                         {framesInFlight(), fw::render::parseDebugView(scene_->render.view)});
    renderer_->setPassTimer(passTimer());
    world_.emplace(*scene_);  // the colliders of this scene, for the panel and the wireframes
    last_ = world_->step();
    overlay_->debugger().clear();
    overlay_->debugger().sync(*world_);
  }

  /// The panel: scene-check's messages first, the scene's colliders, mode and view (a mode or view
  /// asked for there is applied; the scene file stays the only place that places anything).
  void showPanel() {
    fw::ui::PanelData& app = overlay_->app();
    app.messages = messages_;
    fw::ui::setChoices(app, {std::string(renderer_->mode())}, renderer_->mode(), fw::render::debugViewNames(),
                       static_cast<std::size_t>(renderer_->view()),
                       static_cast<std::uint32_t>(scene_->lights.points.size()));
    app.passTimes = lastPassTimes();
    const fw::ui::PanelRequests asked = overlay_->update(*world_, last_, extent(), input());
    if (asked.view) renderer_->setView(static_cast<fw::render::DebugView>(*asked.view));
  }

  void reload() {
    std::unique_ptr<fw::scene::Scene> next;
    try {
      next = std::make_unique<fw::scene::Scene>(fw::scene::loadScene(file_));
    } catch (const fw::scene::SceneError& e) {
      report(e.problems);
      return;
    } catch (const fw::Error& e) {
      report({e.what()});
      return;
    }
    context().waitIdle();  // the frames in flight still read the old renderer and GpuScene
    renderer_.reset();
    gpuScene_.reset();
    std::swap(scene_, next);
    try {
      upload();
    } catch (const fw::Error& e) {  // e.g. a texture that decodes but cannot be uploaded
      renderer_.reset();
      gpuScene_.reset();
      std::swap(scene_, next);
      upload();
      report({e.what()});
      return;
    }
    messages_.clear();
    if (std::exchange(panelForMessages_, false) && overlay_->panelShown()) overlay_->togglePanel();  // opened for them
    ++reloads_;
    std::fprintf(stderr, "scene_integration: reloaded %s\n", file_.string().c_str());
    setTitle();
  }

  /// Keeps the last good scene and shows what is wrong with the file.
  void report(std::vector<std::string> problems) {
    messages_ = std::move(problems);
    if (!overlay_->panelShown()) {  // the messages are on its first lines
      overlay_->togglePanel();
      panelForMessages_ = true;
    }
    std::fprintf(stderr, "scene_integration: %s has %zu problem(s); still showing the last scene that loaded\n",
                 file_.string().c_str(), messages_.size());
    for (const std::string& m : messages_) std::fprintf(stderr, "  %s\n", m.c_str());
    setTitle();
  }

  [[nodiscard]] std::string title() const {
    std::string t = "scene_integration - " + file_.filename().string();
    if (!messages_.empty()) {
      t += " - BROKEN: " + messages_.front();
      if (messages_.size() > 1) t += " (+" + std::to_string(messages_.size() - 1) + " more)";
    }
    return t;
  }

  void setTitle() const {
    if (window() != nullptr) glfwSetWindowTitle(window(), title().c_str());
  }

  std::filesystem::path file_;
  std::unique_ptr<fw::scene::Scene> scene_;       // heap: GpuScene borrows it, reload() swaps it
  std::optional<fw::render::GpuScene> gpuScene_;  // borrows *scene_
  std::unique_ptr<fw::render::Renderer> renderer_;
  std::optional<fw::world::World> world_;         // the scene's colliders (rebuilt with the scene)
  fw::world::StepResult last_;                    // its one step
  std::optional<fw::ui::SampleOverlay> overlay_;  // the wireframes (off) and the panel
  std::vector<std::string> messages_;
  bool panelForMessages_ = false;  // the panel was opened by a broken edit (a repair closes it)
  FileStamp stamp_;
  std::uint64_t reloads_ = 0;
  std::uint32_t frameIndex_ = 0;
};

}  // namespace scene_integration

FW_SAMPLE_MAIN(scene_integration::SceneIntegration, "scene_integration", scene_integration::kKeys)
