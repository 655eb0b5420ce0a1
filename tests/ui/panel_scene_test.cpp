// The panel over a rendered scene, as `testbed render --panel` will draw it: the forward renderer's
// frame (timed by core::PassTimer), the collider wireframes (fw::debug) and the panel filled from
// the world, all in the Overlay pass. The panel changes pixels inside its window's rectangle only
// (the frame without it is the reference); validation layer on. With TESTBED_PANEL_SHOT=FILE.png
// the frame is also written there (the screenshot in docs/debugger.md's "Panel").
#include "panel_frame.hpp"
#include "test_scenes.hpp"
#include "vulkan_fixture.hpp"

#include "fw/core/pass_timer.hpp"
#include "fw/debug/collider_lines.hpp"
#include "fw/debug/collider_show.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/png.hpp"
#include "fw/ui/panel_rows.hpp"
#include "fw/world/world.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

namespace {

using namespace fw;

constexpr ui_test::Size kSize{1280, 720};

class PanelSceneTest : public test_vulkan::ValidatedContextTest {};

/// The lit test scene with colliders: the floor a thin static box, the cube a mover resting on it
/// (so the two touch), a trigger box around the cube's corner.
scene::Scene sceneWithColliders() {
  scene::Scene s = test_scenes::colouredLightsScene();
  for (scene::Model& m : s.models) {
    if (m.id == "floor") m.collider = scene::ModelCollider{collision::Collider::aabb({-3, -0.05f, -3}, {3, 0, 3})};
    if (m.id == "cube")
      m.collider = scene::ModelCollider{collision::Collider::obb({-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f})};
  }
  for (scene::Instance& i : s.techniques.at(0).instances) {
    if (i.id == "cube") i.role = scene::InstanceRole::Mover;
  }
  return s;
}

TEST_F(PanelSceneTest, OverAForwardFrameWithWireframesItChangesItsWindowRectangleOnly) {
  const scene::Scene scene = sceneWithColliders();
  world::World world(scene);
  ui::PanelData data;
  ui::fillWorldRows(data, world, world.step());
  ASSERT_EQ(data.contacts.size(), 1u) << "the cube rests on the floor";

  core::OffscreenTarget target(*context, VkExtent2D{kSize.width, kSize.height}, 1);
  const render::GpuScene gpuScene(*context, scene);
  const std::unique_ptr<render::Renderer> renderer = render::makeRenderer("forward", *context, gpuScene, target, {1});
  renderer->prepareTarget();
  gpu::RenderPass overlay(*context, gpu::RenderPassPreset::Overlay, target);
  overlay.prepare(target, {&renderer->depth()});
  renderer->update(0, scene.camera);
  const glm::mat4 clip = scene.camera.projection(float(kSize.width) / float(kSize.height)) * scene.camera.view();

  debug::ColliderShow show;
  for (const ui::ColliderRow& row : data.colliders) {
    show.set(row.id, world.collider(row.id));
    show.setContact(row.id, row.contacts > 0);
  }
  show.setView(scene.camera.position, kSize.height / glm::radians(scene.camera.fovYDegrees));
  show.update();
  debug::ColliderLines lines(*context, overlay, 1);
  lines.upload(show, 0);
  lines.setDepthMode(debug::DepthMode::HiddenLine);

  core::PassTimer timer(*context);
  renderer->setPassTimer(&timer);
  ui::ImGuiLayer layer(*context, overlay, {.framesInFlight = 1});
  ui::DebugPanel panel;
  data.modes = render::builtRenderModes();
  data.views = {"composite"};
  data.lightCount = static_cast<std::uint32_t>(scene.lights.points.size());
  data.depthMode = lines.depthMode();
  const auto frame = [&](bool withPanel) {
    context->submitImmediate([&](VkCommandBuffer cmd) {
      timer.begin(cmd);
      renderer->record(cmd, 0, 0);
      overlay.begin(cmd, 0);
      lines.record(cmd, clip);
      if (withPanel) layer.render(cmd);
      gpu::RenderPass::end(cmd);
      timer.mark(cmd, "overlay");
    });
    data.passTimes = timer.read();
    return target.readback(0);
  };
  const std::vector<std::uint8_t> without = frame(false);
  std::vector<std::uint8_t> with;
  for (int i = 0; i < 3; ++i) {
    layer.setInput(ui_test::input(kSize));
    layer.newFrame();
    EXPECT_TRUE(panel.draw(data).empty());
    with = frame(true);
  }
  EXPECT_FALSE(data.passTimes.empty());

  const ui::ControlRect rect = ui_test::panelWindowRect(layer);
  std::size_t outside = 0, changedOutside = 0;
  for (std::uint32_t y = 0; y < kSize.height; ++y) {
    for (std::uint32_t x = 0; x < kSize.width; ++x) {
      const float cx = float(x) + 0.5f, cy = float(y) + 0.5f;
      if (cx > rect.min.x && cx < rect.max.x && cy > rect.min.y && cy < rect.max.y) continue;
      ++outside;
      const std::size_t i = (std::size_t(y) * kSize.width + x) * 4;
      if (with[i] != without[i] || with[i + 1] != without[i + 1] || with[i + 2] != without[i + 2]) ++changedOutside;
    }
  }
  EXPECT_GT(outside, std::size_t(kSize.width) * kSize.height / 3);
  EXPECT_EQ(changedOutside, 0u) << "the panel changed pixels outside its window";
  if (const char* shot = std::getenv("TESTBED_PANEL_SHOT")) {
    scene::writePng(shot, int(kSize.width), int(kSize.height), with);
  }
}

}  // namespace
