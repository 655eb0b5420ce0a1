// colliders_test: twelve models, their colliders, and a player that walks into them.
//
// A collider is a simple shape that stands for a model in the collision step: a sphere, a capsule,
// a box fitted to the mesh (an AABB, axis-aligned in the model's space, or an OBB, turned to fit
// tighter), a point, or a hand-made hierarchy of boxes (a BVH collider). Each frame:
//   1. the keys move the player (a capsule, role "mover" in scene.json);
//   2. fw::world::World::step() finds every collider the player touches (broad phase, then the
//      exact-as-floats narrow phase: docs/collision.md);
//   3. oracle::cgal::checkStep() judges the same pairs again with exact arithmetic (CGAL); a pair
//      where the two disagree and the exact answer is not within the oracle's band is drawn
//      magenta and logged to stderr (there should be none: this is the live proof);
//   4. the renderer draws the frame (the scene's render mode), then the Debugger draws every
//      collider's wireframe over it, depth-tested: green when free, red while in contact;
//   5. the debugger panel (F1) lists the colliders and contacts and sets the depth mode and BVH boxes.
//
// What to try: walk into the torus (hollow middle: its fitted box is not) and press 1 and 2 to see
// how an AABB and an OBB fit the same mesh differently; F1, then D for the depth modes.
// Note: the models are the thesis' twelve (scenes/assets, made by `testbed make-assets`).
#include <GLFW/glfw3.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fw/base/error.hpp"
#include "fw/collision/fit.hpp"
#include "fw/core/base_project.hpp"
#include "fw/debug/debugger.hpp"
#include "fw/debug/line_vertex.hpp"
#include "fw/render/debug_view.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/renderer.hpp"
#include "fw/sample/sample_main.hpp"
#include "fw/scene/scene.hpp"
#include "fw/ui/sample_overlay.hpp"
#include "fw/world/world.hpp"
#include "oracle/cgal/live_check.hpp"

namespace colliders_test {

const char* const kKeys =
    "  W A S D  move the player on the floor; Q / E down / up\n"
    "  1 / 2    every fitted collider an AABB / an OBB (fitted again to its mesh)\n"
    "  C        the wireframes on / off\n"
    "  X        the wireframes' depth mode: tested, x-ray, hidden-line\n"
    "  F1       the debugger panel (P pause, N step, D depth mode, B BVH boxes, M render mode)\n"
    "  Esc      close\n";

/// The player's speed, world units per second.
constexpr float kSpeed = 4.0f;
/// The colour of a collider whose verdict the exact oracle contradicts (outside its band).
constexpr std::uint32_t kDisagreementColour = fw::debug::packRgba8(255, 0, 255);
/// The name of the player's instance in scene.json.
constexpr const char* kPlayerName = "Player";

/// How a fitted collider is fitted to its mesh.
enum class Fit { Aabb, Obb };

/// Fits every model collider of `scene` that was fitted to its mesh ("AABB"/"OBB" without params)
/// again as `fit`, with the fitting functions the scene loader uses.
inline void refit(fw::scene::Scene& scene, Fit fit) {
  for (fw::scene::Model& model : scene.models) {
    if (!model.collider || !model.collider->fitted || model.collider->shape.type == fw::collision::ShapeType::Bvh)
      continue;
    if (fit == Fit::Aabb) {
      const fw::collision::FittedBox box = fw::collision::fitAABB(model.mesh.positions);
      model.collider->shape = fw::collision::Collider::aabb(box.min, box.max, box.frame);
    } else {
      const fw::collision::FittedBox box = fw::collision::fitOBB(model.mesh.positions);
      model.collider->shape = fw::collision::Collider::obb(box.min, box.max, box.frame);
    }
  }
}

class CollidersTest : public fw::core::BaseProject {
 public:
  // ---- what a panel or a test may set; each takes effect at the next frame ----
  /// How the wireframes meet the frame's depth (the panel's D key does the same).
  void setDepthMode(fw::debug::DepthMode mode) { wantedDepthMode_ = mode; }
  /// Draws the wireframes or not (key C).
  void setWireframes(bool on) { wireframes_ = on; }

  // ---- what a test reads ----
  /// The world as of the last step.
  [[nodiscard]] const fw::world::World& world() const { return *world_; }
  /// The scene (the player's instance world follows its moves).
  [[nodiscard]] const fw::scene::Scene& scene() const { return scene_; }
  /// The player's instance id.
  [[nodiscard]] fw::world::InstanceId player() const { return player_; }
  /// The player's offset from where the scene put it.
  [[nodiscard]] const glm::vec3& offset() const { return offset_; }
  /// How the fitted colliders are fitted now (nullopt: as scene.json says, some of each).
  [[nodiscard]] std::optional<Fit> fit() const { return fit_; }
  /// Every disagreement of the live check so far (also logged to stderr).
  [[nodiscard]] const std::vector<oracle::cgal::Disagreement>& disagreements() const { return disagreements_; }
  /// Pairs the live check judged so far, over every frame.
  [[nodiscard]] std::size_t judged() const { return judged_; }
  /// The debugger (its show holds the wireframes' colours); from init() to cleanup() only.
  [[nodiscard]] const fw::debug::Debugger& debugger() const { return overlay_->debugger(); }
  /// True while the panel is drawn.
  [[nodiscard]] bool panelShown() const { return overlay_ && overlay_->panelShown(); }

  [[nodiscard]] std::vector<std::pair<std::string, std::string>> reportSettings() const override {
    return {{"mode", mode_},
            {"fit", !fit_                ? "scene"
                    : *fit_ == Fit::Aabb ? "aabb"
                                         : "obb"},
            {"panel", panelShown() ? "on" : "off"}};
  }

 protected:
  void setWindowParameters() override {
    const std::filesystem::path file =
        runOptions().scene.empty() ? std::filesystem::path(SAMPLE_DIR) / "scene.json" : runOptions().scene;
    scene_ = fw::scene::loadScene(file);
    windowWidth = static_cast<int>(scene_.render.width);
    windowHeight = static_cast<int>(scene_.render.height);
    windowTitle = "colliders_test";
    mode_ = runOptions().mode.empty() ? scene_.render.mode : runOptions().mode;
  }

  // Once: the scene on the GPU and its renderer, the world of its colliders, the debugger over
  // the render target and its panel.
  void localInit() override {
    world_.emplace(scene_);
    player_ = fw::ui::requirePlayer(*world_, kPlayerName, "colliders_test");
    playerStart_ = fw::ui::instanceAt(scene_, player_).world;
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

  // Before each frame: keys, the player's move, the step, the live check, the wireframes, the panel.
  void onFrame() override {
    handleKeys();
    if (!paused_ || std::exchange(stepOnce_, false)) {  // the panel's pause (P) and step (N)
      movePlayer();
      last_ = world_->step();
    }
    const std::vector<fw::world::InstanceId> wasMagenta = std::exchange(magenta_, liveCheck());
    fw::debug::Debugger& debugger = overlay_->debugger();
    debugger.sync(*world_);
    for (const fw::world::InstanceId id : wasMagenta)
      if (debugger.show().present(id)) debugger.setColour(id, std::nullopt);
    for (const fw::world::InstanceId id : magenta_) debugger.setColour(id, kDisagreementColour);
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
    renderer_ = fw::render::makeRenderer(mode_, context(), *gpuScene_, target(), {framesInFlight()});
    renderer_->setPassTimer(passTimer());  // --benchmark: every pass marks its end
  }

  void handleKeys() {
    const fw::core::InputState& in = input();
    if (in.keyDown(GLFW_KEY_ESCAPE) && windowObject() != nullptr) windowObject()->requestClose();
    if (in.keyPressed(GLFW_KEY_F1)) overlay_->togglePanel();
    if (in.keyPressed(GLFW_KEY_C)) wireframes_ = !wireframes_;
    fw::debug::Debugger& debugger = overlay_->debugger();
    // With the panel shown, X is the panel's (the same next depth mode).
    if (in.keyPressed(GLFW_KEY_X) && !overlay_->panelShown())
      debugger.setDepthMode(fw::debug::nextDepthMode(debugger.depthMode()));
    if (wantedDepthMode_) debugger.setDepthMode(*std::exchange(wantedDepthMode_, std::nullopt));
    debugger.setEnabled(wireframes_);
    if (in.keyPressed(GLFW_KEY_1)) setFit(Fit::Aabb);
    if (in.keyPressed(GLFW_KEY_2)) setFit(Fit::Obb);
  }

  // 1. WASD on the floor (x, z), Q / E along y; the player goes wherever it is pushed (the step
  // reports what it touches; nothing here stops it: complete_example does that).
  void movePlayer() {
    const fw::core::InputState& in = input();
    glm::vec3 push(0.0f);
    push.x += static_cast<float>(in.keyDown(GLFW_KEY_D)) - static_cast<float>(in.keyDown(GLFW_KEY_A));
    push.z += static_cast<float>(in.keyDown(GLFW_KEY_S)) - static_cast<float>(in.keyDown(GLFW_KEY_W));
    push.y += static_cast<float>(in.keyDown(GLFW_KEY_E)) - static_cast<float>(in.keyDown(GLFW_KEY_Q));
    if (push == glm::vec3(0.0f)) return;
    offset_ += glm::normalize(push) * kSpeed * static_cast<float>(deltaTime());
    const glm::mat4 world = glm::translate(glm::mat4(1.0f), offset_) * playerStart_;
    fw::ui::instanceAt(scene_, player_).world = world;  // kept for a world rebuilt by setFit
    world_->setWorld(player_, world);
    gpuScene_->setWorld(player_, world);
  }

  // Keys 1 / 2: every fitted collider fitted again, and the world rebuilt from the scene (the
  // player where it is now); the debugger forgets the old shapes.
  void setFit(Fit fit) {
    if (fit_ == fit) return;
    fit_ = fit;
    refit(scene_, fit);
    world_.emplace(scene_);
    overlay_->debugger().clear();
    magenta_.clear();
  }

  // 3. The exact oracle over the step's pairs; a disagreement is logged; returns the colliders
  // to draw magenta.
  [[nodiscard]] std::vector<fw::world::InstanceId> liveCheck() {
    std::vector<fw::world::InstanceId> magenta;
    const oracle::cgal::LiveCheck check = oracle::cgal::checkStep(*world_);
    judged_ += check.judged;
    for (const oracle::cgal::Disagreement& d : check.disagreements) {
      std::fprintf(stderr, "colliders_test: frame %llu: %s / %s: the step says %s, the exact oracle %s\n",
                   static_cast<unsigned long long>(world_->frame()), world_->name(d.a).c_str(),
                   world_->name(d.b).c_str(), d.world ? "contact" : "apart", d.oracle.collides ? "contact" : "apart");
      disagreements_.push_back(d);
      magenta.push_back(d.a);
      magenta.push_back(d.b);
    }
    return magenta;
  }

  // 5. The panel: rows from the world, the debugger's toggles applied by the panel itself, the
  // rest (pause, step, mode) here.
  void updatePanel() {
    fw::ui::PanelData& app = overlay_->app();
    fw::ui::setChoices(app, fw::render::builtRenderModes(), mode_, fw::render::debugViewNames(), 0,
                       static_cast<std::uint32_t>(scene_.lights.points.size()));
    app.paused = paused_;
    app.frame = world_->frame();
    const fw::ui::PanelRequests asked = overlay_->update(*world_, last_, extent(), input());
    if (asked.paused) paused_ = *asked.paused;
    stepOnce_ |= asked.step;
    if (asked.mode) {
      context().waitIdle();  // the old renderer's frames may still be in flight
      mode_ = app.modes.at(*asked.mode);
      makeRenderer();
      renderer_->prepareTarget();
    }
  }

  fw::scene::Scene scene_;
  std::optional<fw::world::World> world_;
  std::optional<fw::render::GpuScene> gpuScene_;  // borrows scene_
  std::unique_ptr<fw::render::Renderer> renderer_;
  std::optional<fw::ui::SampleOverlay> overlay_;  // the Debugger and its panel
  fw::world::StepResult last_;
  fw::world::InstanceId player_ = 0;
  glm::mat4 playerStart_{1.0f};
  glm::vec3 offset_{0.0f};
  std::optional<Fit> fit_;  // nullopt: scene.json's mix of AABBs and OBBs, until 1 or 2
  std::vector<oracle::cgal::Disagreement> disagreements_;
  std::vector<fw::world::InstanceId> magenta_;  // drawn magenta this frame
  std::size_t judged_ = 0;
  std::string mode_;
  std::uint32_t frameIndex_ = 0;
  bool wireframes_ = true;
  bool paused_ = false, stepOnce_ = false;
  std::optional<fw::debug::DepthMode> wantedDepthMode_;
};

}  // namespace colliders_test

FW_SAMPLE_MAIN(colliders_test::CollidersTest, "colliders_test", colliders_test::kKeys)
