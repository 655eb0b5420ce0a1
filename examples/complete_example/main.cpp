// complete_example: everything together - a player walking among obstacles under many lights.
//
// This is the other samples joined into one small game loop. Each frame, in order:
//   1. input: WASD gives the player (a capsule, role "mover" in scene.json) a desired step;
//   2. motion: fw::world::moveAndSlide moves it as far as the exact pair tests allow (it bisects
//      the step down to a 1e-4 gap), then slides what remains along the obstacle, so the player
//      never passes into a wall (docs/motion.md); the obstacles' colliders are OBBs fitted to
//      their meshes ("collider": "OBB" in scene.json);
//   3. collision step: fw::world::World::step() (contacts with triggers, the panel's table);
//   4. camera and lights: the camera follows the player; the lights circle over the floor;
//   5. drawing: the deferred renderer (the mode scene.json names: G-buffer pass, then lighting),
//      then the Debugger's wireframes over it - the obstacles the move ran into this frame and the
//      player red, the rest green - and the debugger panel (F1) in the same overlay pass.
//
// What to try: walk into a wall at an angle and watch the player slide along it; F1 for the
// panel, M for the next render mode, K / L (or - / +) for half / twice the lights.
// Note: a blocked move leaves the player just apart from what stopped it, so the step reports no
// contact with it; the red comes from MoveResult::hits, the obstacles that blocked this move.
#include <GLFW/glfw3.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fw/base/error.hpp"
#include "fw/core/base_project.hpp"
#include "fw/debug/debugger.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/renderer.hpp"
#include "fw/sample/sample_main.hpp"
#include "fw/scene/scene.hpp"
#include "fw/ui/sample_overlay.hpp"
#include "fw/world/motion.hpp"
#include "fw/world/world.hpp"

namespace complete_example {

const char* const kKeys =
    "  W A S D  walk (the player slides along what it meets)\n"
    "  F1       the debugger panel (P pause, N step, M mode, V view, K / L lights, D depth mode)\n"
    "  + / -    twice / half the lights (1 to 65,536)\n"
    "  C        the wireframes on / off\n"
    "  X        the wireframes' depth mode: tested, x-ray, hidden-line\n"
    "  Esc      close\n";

/// The player's speed, world units per second.
constexpr float kSpeed = 6.0f;
/// The name of the player's instance in scene.json.
constexpr const char* kPlayerName = "player";
/// The fewest and the most lights.
constexpr std::uint32_t kMinLights = 1, kMaxLights = 65536;
/// Half the side of the square the lights cover (the floor inside the walls).
constexpr float kLightArea = 12.0f;

/// `count` lights over the floor at time `seconds`: a grid of ceil(sqrt(count)) columns over
/// [-kLightArea, kLightArea]^2, each light circling its grid point (a third of the spacing) at its
/// own speed, reaching 1.5 spacings; colour, intensity and height of light i are those of
/// `looks[i % size]` (scene.json's 64 lights sit on this 8 x 8 grid's points).
[[nodiscard]] inline std::vector<fw::scene::PointLight> lightsAt(std::uint32_t count, double seconds,
                                                                 const std::vector<fw::scene::PointLight>& looks) {
  if (looks.empty()) throw fw::Error("complete_example: the scene needs at least one point light");
  const auto columns = static_cast<std::uint32_t>(std::ceil(std::sqrt(double(count))));
  const float spacing = 2.0f * kLightArea / float(columns);
  std::vector<fw::scene::PointLight> out(count);
  for (std::uint32_t i = 0; i < count; ++i) {
    fw::scene::PointLight light = looks[i % looks.size()];
    const float x = -kLightArea + spacing * (float(i % columns) + 0.5f);
    const float z = -kLightArea + spacing * (float(i / columns) + 0.5f);
    const double angle = seconds * (0.6 + 0.2 * double(i % 5)) + double(i) * 2.39996;  // golden angle phase
    light.position = {x + spacing / 3.0f * float(std::cos(angle)), light.position.y,
                      z + spacing / 3.0f * float(std::sin(angle))};
    light.radius = 1.5f * spacing;
    out[i] = light;
  }
  return out;
}

class CompleteExample : public fw::core::BaseProject {
 public:
  // ---- what a panel or a test may set or read ----
  /// Sets the number of lights (clamped to 1 .. 65,536) from the next frame on.
  void setLightCount(std::uint32_t count) { wantedLights_ = std::clamp(count, kMinLights, kMaxLights); }
  /// The number of lights drawn.
  [[nodiscard]] std::uint32_t lightCount() const { return lights_; }
  /// The world as of the last step.
  [[nodiscard]] const fw::world::World& world() const { return *world_; }
  /// The player's instance id.
  [[nodiscard]] fw::world::InstanceId player() const { return player_; }
  /// The player's instance world matrix now.
  [[nodiscard]] const glm::mat4& playerWorld() const { return playerWorld_; }
  /// The last move (hits: the obstacles it ran into).
  [[nodiscard]] const fw::world::MoveResult& lastMove() const { return move_; }
  /// The scene (its camera follows the player, its lights move).
  [[nodiscard]] const fw::scene::Scene& scene() const { return scene_; }

  [[nodiscard]] std::vector<std::pair<std::string, std::string>> reportSettings() const override {
    return {{"mode", mode_}, {"lights", std::to_string(lights_)}};
  }

 protected:
  void setWindowParameters() override {
    const std::filesystem::path file =
        runOptions().scene.empty() ? std::filesystem::path(SAMPLE_DIR) / "scene.json" : runOptions().scene;
    scene_ = fw::scene::loadScene(file);
    windowWidth = static_cast<int>(scene_.render.width);
    windowHeight = static_cast<int>(scene_.render.height);
    windowTitle = "complete_example";
    mode_ = runOptions().mode.empty() ? scene_.render.mode : runOptions().mode;
    looks_ = scene_.lights.points;
    lights_ = wantedLights_ = std::clamp(static_cast<std::uint32_t>(looks_.size()), kMinLights, kMaxLights);
    cameraOffset_ = scene_.camera.position - scene_.camera.target;
    view_ = wantedView_ = fw::render::parseDebugView(scene_.render.view);
  }

  // Once: the world of the scene's colliders (the player found by name), the scene on the GPU,
  // the renderer, the debugger and its panel.
  void localInit() override {
    world_.emplace(scene_);
    player_ = fw::ui::requirePlayer(*world_, kPlayerName, "complete_example");
    playerWorld_ = fw::ui::instanceAt(scene_, player_).world;
    scene_.lights.points = lightsAt(lights_, 0.0, looks_);
    gpuScene_.emplace(context(), scene_);
    makeRenderer();
    overlay_.emplace(context(), target(), framesInFlight(), windowObject());
  }

  void pipelinesAndDescriptorSetsInit() override { renderer_->prepareTarget(); }

  void localCleanup() override {
    overlay_.reset();
    renderer_.reset();
    gpuScene_.reset();
  }

  void onFrame() override {
    handleKeys();
    if (!paused_ || std::exchange(stepOnce_, false)) {  // the panel's pause (P) and step (N)
      walk();                                           // 1 + 2
      last_ = world_->step();                           // 3
    }
    followAndLight();                    // 4
    overlay_->debugger().sync(*world_);  // 5: green everywhere (the player is kept apart) ...
    showHits();                          // ... red on this move's blockers and the player
    updatePanel();
  }

  void updateUniformBuffer(std::uint32_t frameIndex) override {
    frameIndex_ = frameIndex;
    renderer_->update(frameIndex, scene_.camera);
  }

  // The frame: the render mode's passes, then one Overlay pass with the wireframes and the panel.
  void populateCommandBuffer(VkCommandBuffer cmd, std::uint32_t imageIndex) override {
    renderer_->record(cmd, imageIndex, frameIndex_);
    overlay_->record(cmd, imageIndex, frameIndex_, renderer_->depth(), scene_.camera, extent());
  }

 private:
  void makeRenderer() {
    renderer_.reset();
    scene_.lights.points.resize(lights_);  // a renderer sizes its light buffers by the scene's count
    renderer_ = fw::render::makeRenderer(mode_, context(), *gpuScene_, target(), {framesInFlight(), view_});
    renderer_->setPassTimer(passTimer());  // --benchmark: every pass marks its end
  }

  void handleKeys() {
    const fw::core::InputState& in = input();
    if (in.keyDown(GLFW_KEY_ESCAPE) && windowObject() != nullptr) windowObject()->requestClose();
    fw::debug::Debugger& debugger = overlay_->debugger();
    if (in.keyPressed(GLFW_KEY_F1)) overlay_->togglePanel();
    if (in.keyPressed(GLFW_KEY_C)) debugger.setEnabled(!debugger.enabled());
    // With the panel shown, X is the panel's (the same next depth mode).
    if (in.keyPressed(GLFW_KEY_X) && !overlay_->panelShown())
      debugger.setDepthMode(fw::debug::nextDepthMode(debugger.depthMode()));
    if (in.keyPressed(GLFW_KEY_EQUAL) || in.keyPressed(GLFW_KEY_KP_ADD)) setLightCount(wantedLights_ * 2);
    if (in.keyPressed(GLFW_KEY_MINUS) || in.keyPressed(GLFW_KEY_KP_SUBTRACT)) setLightCount(wantedLights_ / 2);
    if (wantedMode_.empty() && wantedLights_ == lights_ && wantedView_ == view_) return;
    context().waitIdle();  // the old renderer's frames may still be in flight
    if (!wantedMode_.empty()) mode_ = std::exchange(wantedMode_, std::string());
    lights_ = wantedLights_;
    view_ = wantedView_;
    makeRenderer();
    renderer_->prepareTarget();
  }

  // 1 + 2. The desired step from the keys, then as far as the obstacles allow, sliding.
  void walk() {
    const fw::core::InputState& in = input();
    glm::vec3 push(0.0f);
    push.x = static_cast<float>(in.keyDown(GLFW_KEY_D)) - static_cast<float>(in.keyDown(GLFW_KEY_A));
    push.z = static_cast<float>(in.keyDown(GLFW_KEY_S)) - static_cast<float>(in.keyDown(GLFW_KEY_W));
    move_ = {};
    if (push == glm::vec3(0.0f)) return;
    const glm::vec3 step = glm::normalize(push) * kSpeed * static_cast<float>(deltaTime());
    move_ = fw::world::moveAndSlide(*world_, player_, playerWorld_, step);
    playerWorld_ = move_.world;
    gpuScene_->setWorld(player_, playerWorld_);
  }

  // 4. The camera keeps scene.json's offset from the player; the lights move with time.
  void followAndLight() {
    const glm::vec3 at(playerWorld_[3]);
    scene_.camera.target = at;
    scene_.camera.position = at + cameraOffset_;
    scene_.lights.points = lightsAt(lights_, time(), looks_);
    renderer_->setLights(scene_.lights);
  }

  // 5. Red on what this move ran into and on the player; every other colour is sync()'s.
  void showHits() {
    fw::debug::Debugger& debugger = overlay_->debugger();
    for (const fw::world::InstanceId id : red_) debugger.setColour(id, std::nullopt);
    red_.clear();
    for (const fw::world::MoveHit& hit : move_.hits) red_.push_back(hit.id);
    if (!red_.empty()) red_.push_back(player_);
    for (const fw::world::InstanceId id : red_) debugger.setColour(id, fw::debug::Palette{}.contact);
  }

  // The panel: rows from the world; the debugger's toggles are applied by the panel itself, the
  // mode, view and light count here (at the next frame).
  void updatePanel() {
    fw::ui::PanelData& app = overlay_->app();
    fw::ui::setChoices(app, fw::render::builtRenderModes(), mode_, fw::render::debugViewNames(),
                       static_cast<std::size_t>(view_), lights_);
    app.frame = world_->frame();
    app.paused = paused_;
    const fw::ui::PanelRequests asked = overlay_->update(*world_, last_, extent(), input());
    if (asked.paused) paused_ = *asked.paused;
    stepOnce_ |= asked.step;
    if (asked.mode) wantedMode_ = app.modes.at(*asked.mode);
    if (asked.view) wantedView_ = static_cast<fw::render::DebugView>(*asked.view);
    if (asked.lightCount) setLightCount(*asked.lightCount);
  }

  fw::scene::Scene scene_;
  std::vector<fw::scene::PointLight> looks_;  // scene.json's lights: colours, intensities, heights
  std::optional<fw::world::World> world_;
  std::optional<fw::render::GpuScene> gpuScene_;  // borrows scene_
  std::unique_ptr<fw::render::Renderer> renderer_;
  std::optional<fw::ui::SampleOverlay> overlay_;  // the Debugger and its panel
  fw::world::StepResult last_;
  fw::world::MoveResult move_;
  fw::world::InstanceId player_ = 0;
  glm::mat4 playerWorld_{1.0f};
  glm::vec3 cameraOffset_{0.0f};
  std::vector<fw::world::InstanceId> red_;  // drawn red this frame (the move's blockers, the player)
  std::string mode_, wantedMode_;
  fw::render::DebugView view_ = fw::render::DebugView::Composite, wantedView_ = fw::render::DebugView::Composite;
  std::uint32_t lights_ = 1, wantedLights_ = 1;
  std::uint32_t frameIndex_ = 0;
  bool paused_ = false, stepOnce_ = false;
};

}  // namespace complete_example

FW_SAMPLE_MAIN(complete_example::CompleteExample, "complete_example", complete_example::kKeys)
