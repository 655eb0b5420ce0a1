// fw::debug::Debugger on the device (validation layer on, any message fails): sync() follows the
// World through moves, teleports and removals (the show's matrices are the world's, red exactly
// on the step's contacts); with two frames in flight each slot draws the state of its own upload
// (a slot that missed changes draws the same pixels as a fresh debugger of that state); disabled,
// it leaves the renderer's frame untouched; the tree boxes follow the world's tree; shown contacts
// are the step's, as fw::collision::contact gives them.
#include "vulkan_fixture.hpp"

#include "fw/collision/contact.hpp"
#include "fw/core/offscreen_target.hpp"
#include "fw/debug/debugger.hpp"
#include "fw/render/gpu_scene.hpp"
#include "fw/render/renderer.hpp"
#include "fw/scene/scene.hpp"
#include "fw/world/world.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cstring>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace {

using namespace fw;

const std::string kScene = std::string(TESTBED_SOURCE_DIR) + "/scenes/checks/colliders_overlay.json";
constexpr VkExtent2D kExtent{160, 120};

class DebuggerTest : public test_vulkan::ValidatedContextTest {};

/// Expects the show to hold exactly the world's colliders, placed as the world places them, red
/// exactly on the last step's contacts.
void expectShowIsWorld(const debug::Debugger& debugger, const world::World& world) {
  std::set<world::InstanceId> contact;
  for (const world::Contact& c : world.contacts()) contact.insert({c.a, c.b});
  for (world::InstanceId id = 0; id < world.instanceCount(); ++id) {
    ASSERT_EQ(debugger.show().present(id), world.hasCollider(id)) << world.name(id);
    if (!world.hasCollider(id)) {
      EXPECT_TRUE(debugger.show().range(id).empty()) << world.name(id);
      continue;
    }
    EXPECT_EQ(std::memcmp(&debugger.show().collider(id).world, &world.collider(id).world, sizeof(glm::mat4)), 0)
        << world.name(id);
    EXPECT_EQ(debugger.show().inContact(id), contact.count(id) != 0) << world.name(id);
  }
}

TEST_F(DebuggerTest, SyncFollowsTheWorldThroughMovesTeleportsAndRemovals) {
  const scene::Scene scene = scene::loadScene(kScene);
  world::World world(scene);
  core::OffscreenTarget target(*context, kExtent, 1);
  debug::Debugger debugger(*context, target, 1);
  const auto sync = [&] {
    debugger.sync(world);
    debugger.upload(0);  // the show's update(): ranges and tree as of this sync
  };
  const world::InstanceId ball = *world.find("mover-ball"), pill = *world.find("mover-pill");
  const world::InstanceId box = *world.find("rotated-box"), trigger = *world.find("trigger-box");

  (void)world.step();
  sync();
  expectShowIsWorld(debugger, world);
  EXPECT_TRUE(debugger.show().inContact(ball) && debugger.show().inContact(box));
  EXPECT_TRUE(debugger.show().inContact(pill) && debugger.show().inContact(trigger));

  world.setWorld(ball, glm::translate(glm::mat4(1.0f), glm::vec3(-3.3f, 4.0f, 3.0f)));  // lifted off the box
  world.remove(pill);
  (void)world.step();
  sync();
  expectShowIsWorld(debugger, world);
  EXPECT_FALSE(debugger.show().present(pill));
  EXPECT_FALSE(debugger.show().inContact(ball) || debugger.show().inContact(box) || debugger.show().inContact(trigger));

  world.teleport(ball, glm::translate(glm::mat4(1.0f), glm::vec3(-3.3f, 0.0f, 3.0f)));  // back onto it
  (void)world.step();
  sync();
  expectShowIsWorld(debugger, world);
  EXPECT_TRUE(debugger.show().inContact(ball) && debugger.show().inContact(box));

  debugger.setTree(debug::TreeShown::Others);
  sync();
  EXPECT_EQ(debugger.show().treeRange().count, 24u * world.treeNodes(false).size()) << "12 edges per node box";
  debugger.setTree(debug::TreeShown::None);
  sync();
  EXPECT_TRUE(debugger.show().treeRange().empty());
}

/// The lines every contact of the world's last step should have: appendContact of contact() of its
/// two placed colliders, in world.contacts() order.
std::vector<debug::LineVertex> expectedContactLines(const world::World& world) {
  std::vector<debug::LineVertex> out;
  for (const world::Contact& c : world.contacts())
    debug::appendContact(out, collision::contact(world.placed(c.a), world.placed(c.b)), debug::Palette{});
  return out;
}

TEST_F(DebuggerTest, ContactsShownAreTheStepsContactsAsContactGivesThem) {
  const scene::Scene scene = scene::loadScene(kScene);
  world::World world(scene);
  core::OffscreenTarget target(*context, kExtent, 1);
  debug::Debugger debugger(*context, target, 1);
  const auto contactLines = [&] {
    debugger.sync(world);
    debugger.upload(0);
    const debug::LineRange r = debugger.show().contactRange();
    return std::vector<debug::LineVertex>(debugger.show().vertices().begin() + r.first,
                                          debugger.show().vertices().begin() + r.end());
  };
  (void)world.step();
  ASSERT_GE(world.contacts().size(), 2u);
  EXPECT_TRUE(contactLines().empty());  // off at first
  debugger.setContactsShown(true);
  const auto compare = [&](const std::vector<debug::LineVertex>& got) {
    const std::vector<debug::LineVertex> want = expectedContactLines(world);
    ASSERT_EQ(got.size(), want.size());
    EXPECT_GE(want.size(), 14u * world.contacts().size());  // two crosses and a shaft each, at least
    for (std::size_t i = 0; i < want.size(); ++i) {
      EXPECT_EQ(got[i].position, want[i].position) << i;
      EXPECT_EQ(got[i].rgba8, want[i].rgba8) << i;
    }
  };
  compare(contactLines());
  // The ball lifted off the box: its contact goes, the others stay.
  const std::size_t before = world.contacts().size();
  world.setWorld(*world.find("mover-ball"), glm::translate(glm::mat4(1.0f), glm::vec3(-3.3f, 4.0f, 3.0f)));
  (void)world.step();
  ASSERT_LT(world.contacts().size(), before);
  compare(contactLines());
  debugger.setContactsShown(false);
  EXPECT_TRUE(contactLines().empty());
}

/// The forward renderer of the scene into a two-image target, and a way to draw one frame.
struct Frames {
  const core::Context& context;
  scene::Scene scene = scene::loadScene(kScene);
  core::OffscreenTarget target;
  render::GpuScene gpuScene;
  std::unique_ptr<render::Renderer> renderer;

  explicit Frames(const core::Context& c)
      : context(c),
        target(c, kExtent, 2),
        gpuScene(c, scene),
        renderer(render::makeRenderer("forward", c, gpuScene, target, {2, render::DebugView::Composite})) {}

  /// Frame slot `slot` into image `slot`, with `debugger` (if any) uploading and drawing that slot.
  std::vector<std::uint8_t> draw(std::uint32_t slot, debug::Debugger* debugger) {
    renderer->update(slot, scene.camera);
    if (debugger != nullptr) {
      debugger->setCamera(scene.camera, kExtent);
      debugger->upload(slot);
    }
    context.submitImmediate([&](VkCommandBuffer cmd) {
      renderer->record(cmd, slot, slot);
      if (debugger != nullptr) debugger->record(cmd, slot, renderer->depth());
    });
    return target.readback(slot);
  }
};

TEST_F(DebuggerTest, EachFrameInFlightDrawsTheStateOfItsOwnUploadAndDisabledDrawsNothing) {
  Frames frames(*context);
  world::World world(frames.scene);
  debug::Debugger debugger(*context, frames.target, 2);
  debugger.setDepthMode(debug::DepthMode::XRay);
  const world::InstanceId ball = *world.find("mover-ball");
  const auto place = [&](float y) {
    world.setWorld(ball, glm::translate(glm::mat4(1.0f), glm::vec3(-3.3f, y, 3.0f)));
    (void)world.step();
    debugger.sync(world);
  };
  /// What a fresh one-slot debugger draws for the world as it is now.
  const auto fresh = [&] {
    debug::Debugger once(*context, frames.target, 2);
    once.setDepthMode(debug::DepthMode::XRay);
    once.sync(world);
    return frames.draw(1, &once);
  };

  place(3.0f);  // apart
  const std::vector<std::uint8_t> apart = frames.draw(0, &debugger);
  EXPECT_EQ(apart, fresh());
  place(0.0f);  // in contact: slot 1 draws it
  const std::vector<std::uint8_t> touching = frames.draw(1, &debugger);
  EXPECT_NE(touching, apart);
  EXPECT_EQ(touching, fresh());
  place(3.0f);  // apart again: slot 0 missed the contact and its end, and must draw "apart"
  EXPECT_EQ(frames.draw(0, &debugger), apart);

  const std::vector<std::uint8_t> plain = frames.draw(0, nullptr);
  EXPECT_NE(plain, apart);
  debugger.setEnabled(false);
  EXPECT_EQ(frames.draw(0, &debugger), plain) << "a disabled debugger changed the frame";
}

TEST(DepthModes, NamesRoundTripAndAnUnknownNameIsAnErrorListingThem) {
  for (const std::string& name : debug::depthModeNames()) {
    EXPECT_EQ(debug::depthModeName(debug::parseDepthMode(name)), name);
  }
  EXPECT_EQ(debug::nextDepthMode(debug::DepthMode::HiddenLine), debug::DepthMode::Tested);
  try {
    (void)debug::parseDepthMode("wire");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'wire': expected tested|xray|hidden-line"), std::string::npos) << e.what();
  }
}

}  // namespace
