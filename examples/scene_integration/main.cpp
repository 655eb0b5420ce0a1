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
// one in the window title, and keeps them in messages() for a panel to show. Fix the file and save
// again: the messages go and the repaired scene appears.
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

namespace scene_integration {

const char* const kKeys =
    "  (edit and save the scene file: it is reloaded)\n"
    "  1-6  the view: composite, albedo, normal, position, depth, specular\n"
    "  R    reload now\n"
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

  void localInit() override { upload(); }
  void pipelinesAndDescriptorSetsInit() override { renderer_->prepareTarget(); }
  void localCleanup() override {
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
  }

  void updateUniformBuffer(std::uint32_t frameIndex) override {
    frameIndex_ = frameIndex;
    renderer_->update(frameIndex, scene_->camera);  // the camera is the scene's: nothing placed in code
  }

  void populateCommandBuffer(VkCommandBuffer cmd, std::uint32_t imageIndex) override {
    renderer_->record(cmd, imageIndex, frameIndex_);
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
    ++reloads_;
    std::fprintf(stderr, "scene_integration: reloaded %s\n", file_.string().c_str());
    setTitle();
  }

  /// Keeps the last good scene and shows what is wrong with the file.
  void report(std::vector<std::string> problems) {
    messages_ = std::move(problems);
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
  std::vector<std::string> messages_;
  FileStamp stamp_;
  std::uint64_t reloads_ = 0;
  std::uint32_t frameIndex_ = 0;
};

}  // namespace scene_integration

FW_SAMPLE_MAIN(scene_integration::SceneIntegration, "scene_integration", scene_integration::kKeys)
