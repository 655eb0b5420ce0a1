// The debugger panel drawn offscreen through the Overlay pass, validation layer on (any message
// fails): over a cleared frame it changes pixels inside its window's rectangle (ImGui's own record
// of it) and nowhere else; a scripted click on a control and a press of its shortcut key ask for
// the same thing, and nothing is asked for without input.
#include "panel_frame.hpp"
#include "vulkan_fixture.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace fw;
using ui_test::input;
using ui_test::PanelFrame;
using ui_test::Size;

constexpr Size kSize{480, 320};

class PanelTest : public test_vulkan::ValidatedContextTest {};

/// A panel's worth of data: three colliders (one hidden), one contact, two modes and views.
ui::PanelData sampleData() {
  ui::PanelData data;
  const collision::Aabb box{{-1.0f, -1.0f, -1.0f}, {1.0f, 1.0f, 1.0f}};
  data.colliders = {{0, "player", collision::ShapeType::Sphere, scene::InstanceRole::Mover, box, 1, 0xFF0000FFu, true},
                    {1, "crate", collision::ShapeType::Obb, scene::InstanceRole::Static, box, 1, 0xFF0000FFu, true},
                    {2, "door", collision::ShapeType::Aabb, scene::InstanceRole::Trigger, box, 0, 0xFF00FF00u, false}};
  data.contacts = {{0x1234u, 0, 1, true, false}};
  data.modes = {"forward", "deferred"};
  data.views = {"composite", "albedo", "normal"};
  data.lightCount = 4;
  data.passTimes = {{"forward", 1.25}, {"overlay", 0.5}};
  data.treeDeepest = 5;
  data.treeDepths = {0, 3};
  return data;
}

/// One scripted ImGui frame with the panel, drawn; returns the panel's requests.
ui::PanelRequests frame(const core::Context& context, PanelFrame& f, ui::ImGuiLayer& layer, ui::DebugPanel& panel,
                        const ui::PanelData& data, const ui::ScriptedInput& in) {
  layer.setInput(in);
  layer.newFrame();
  ui::PanelRequests requests = panel.draw(data);
  (void)f.draw(context, &layer);
  return requests;
}

TEST_F(PanelTest, OverAClearedFrameItChangesPixelsInsideItsWindowRectangleOnly) {
  PanelFrame f(*context, kSize);
  const std::vector<std::uint8_t> cleared = f.draw(*context, nullptr);
  ui::ImGuiLayer layer(*context, f.overlay, {.framesInFlight = 1});
  ui::DebugPanel panel;
  const ui::PanelData data = sampleData();
  std::vector<std::uint8_t> px;
  for (int i = 0; i < 3; ++i) {  // a new ImGui window settles its layout over its first frames
    layer.setInput(input(kSize));
    layer.newFrame();
    EXPECT_TRUE(panel.draw(data).empty()) << "no input, yet the panel asked for something";
    px = f.draw(*context, &layer);
  }
  const ui::ControlRect rect = ui_test::panelWindowRect(layer);
  ASSERT_GT(rect.max.x - rect.min.x, 100.0f);
  ASSERT_GT(rect.max.y - rect.min.y, 100.0f);
  ASSERT_LT(rect.max.x, float(kSize.width)) << "the panel must leave some of the frame uncovered";

  std::size_t inside = 0, changedInside = 0, changedOutside = 0;
  for (std::uint32_t y = 0; y < kSize.height; ++y) {
    for (std::uint32_t x = 0; x < kSize.width; ++x) {
      const std::size_t i = (std::size_t(y) * kSize.width + x) * 4;
      const bool changed = px[i] != cleared[i] || px[i + 1] != cleared[i + 1] || px[i + 2] != cleared[i + 2];
      const float cx = float(x) + 0.5f, cy = float(y) + 0.5f;
      if (cx > rect.min.x && cx < rect.max.x && cy > rect.min.y && cy < rect.max.y) {
        ++inside;
        if (changed) ++changedInside;
      } else if (changed) {
        ++changedOutside;
      }
    }
  }
  EXPECT_EQ(changedOutside, 0u) << "pixels changed outside the panel window's rectangle";
  EXPECT_GE(double(changedInside), 0.99 * double(inside)) << changedInside << " of " << inside << " changed";

  // Every shortcut is shown in its control's label, and every such control was drawn.
  for (const char* label : {"Pause [P]", "Step [N]", "Mode [M]", "View [V]", "Lights [K/L]", "BVH boxes [B]",
                            "BVH depths [[ ]]", "wireframe 0", "wireframe 2"}) {
    EXPECT_TRUE(panel.controlRect(label).has_value()) << label;
  }
}

/// Clicks the control labelled `label`: the cursor onto it, the left button down, up. Returns the
/// requests of every frame from the press on.
std::vector<ui::PanelRequests> click(const core::Context& context, const char* label, const ui::PanelData& data) {
  PanelFrame f(context, kSize);
  ui::ImGuiLayer layer(context, f.overlay, {.framesInFlight = 1});
  ui::DebugPanel panel;
  std::vector<ui::PanelRequests> after;
  for (int i = 0; i < 2; ++i) EXPECT_TRUE(frame(context, f, layer, panel, data, input(kSize)).empty());
  const std::optional<ui::ControlRect> rect = panel.controlRect(label);
  if (!rect) {
    ADD_FAILURE() << "no control " << label;
    return after;
  }
  const glm::vec2 at = rect->centre();
  EXPECT_TRUE(frame(context, f, layer, panel, data, input(kSize, at)).empty()) << "hovering asks for nothing";
  after.push_back(frame(context, f, layer, panel, data, input(kSize, at, true)));
  after.push_back(frame(context, f, layer, panel, data, input(kSize, at, false)));
  after.push_back(frame(context, f, layer, panel, data, input(kSize, at, false)));
  return after;
}

/// The requests of the one frame of `after` that asked for anything (exactly one expected).
std::optional<ui::PanelRequests> theOneRequest(const std::vector<ui::PanelRequests>& after) {
  std::optional<ui::PanelRequests> found;
  int count = 0;
  for (const ui::PanelRequests& r : after) {
    if (r.empty()) continue;
    ++count;
    found = r;
  }
  EXPECT_EQ(count, 1) << "one click must ask once";
  return count == 1 ? found : std::nullopt;
}

TEST_F(PanelTest, AClickOnAControlFlipsItsRequest) {
  ui::PanelData data = sampleData();
  for (const bool paused : {false, true}) {
    data.paused = paused;
    const std::optional<ui::PanelRequests> r = theOneRequest(click(*context, "Pause [P]", data));
    ASSERT_TRUE(r);
    EXPECT_EQ(r->paused, std::optional<bool>(!paused));
  }
  const std::optional<ui::PanelRequests> step = theOneRequest(click(*context, "Step [N]", data));
  ASSERT_TRUE(step);
  EXPECT_TRUE(step->step);
  const std::optional<ui::PanelRequests> shown =
      theOneRequest(click(*context, "wireframe 2", data));  // hidden: show it
  ASSERT_TRUE(shown);
  EXPECT_EQ(shown->wireframes, (std::vector<ui::WireframeRequest>{{2, true}}));
  const std::optional<ui::PanelRequests> hidden = theOneRequest(click(*context, "wireframe 1", data));
  ASSERT_TRUE(hidden);
  EXPECT_EQ(hidden->wireframes, (std::vector<ui::WireframeRequest>{{1, false}}));
  const std::optional<ui::PanelRequests> xray = theOneRequest(click(*context, "x-ray", data));
  ASSERT_TRUE(xray);
  EXPECT_EQ(xray->depthMode, std::optional<debug::DepthMode>(debug::DepthMode::XRay));
}

TEST_F(PanelTest, ASelectorOpensOnAClickAndAsksForTheEntryClickedNext) {
  const ui::PanelData data = sampleData();
  PanelFrame f(*context, kSize);
  ui::ImGuiLayer layer(*context, f.overlay, {.framesInFlight = 2});
  ui::DebugPanel panel;
  const auto clickAt = [&](glm::vec2 at) {
    std::vector<ui::PanelRequests> after;
    after.push_back(frame(*context, f, layer, panel, data, input(kSize, at)));
    after.push_back(frame(*context, f, layer, panel, data, input(kSize, at, true)));
    after.push_back(frame(*context, f, layer, panel, data, input(kSize, at, false)));
    after.push_back(frame(*context, f, layer, panel, data, input(kSize, at, false)));
    return after;
  };
  for (int i = 0; i < 2; ++i) (void)frame(*context, f, layer, panel, data, input(kSize));
  EXPECT_FALSE(panel.controlRect("View albedo")) << "a closed selector draws no entries";
  const std::optional<ui::ControlRect> combo = panel.controlRect("View [V]");
  ASSERT_TRUE(combo);
  // Opening it asks for nothing; its entries are drawn then.
  for (const ui::PanelRequests& r : clickAt(combo->centre())) EXPECT_TRUE(r.empty());
  const std::optional<ui::ControlRect> entry = panel.controlRect("View normal");
  ASSERT_TRUE(entry) << "the open selector shows its entries";
  const std::optional<ui::PanelRequests> r = theOneRequest(clickAt(entry->centre()));
  ASSERT_TRUE(r);
  EXPECT_EQ(r->view, std::optional<std::size_t>(2));
  EXPECT_FALSE(panel.controlRect("View normal")) << "choosing closes it";
}

TEST_F(PanelTest, ALongTableDrawsOnlyItsVisibleRowsAndStaysValid) {
  ui::PanelData data = sampleData();
  data.colliders.resize(10000, data.colliders[0]);
  for (std::uint32_t id = 0; id < data.colliders.size(); ++id) data.colliders[id].id = id;
  PanelFrame f(*context, kSize);
  ui::ImGuiLayer layer(*context, f.overlay, {.framesInFlight = 2});
  ui::DebugPanel panel;
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(frame(*context, f, layer, panel, data, input(kSize)).empty());
  EXPECT_TRUE(panel.controlRect("wireframe 0"));
  EXPECT_FALSE(panel.controlRect("wireframe 9999")) << "rows scrolled away are not drawn";
  std::size_t drawnRows = 0;
  for (std::uint32_t id = 0; id < 100; ++id) drawnRows += panel.controlRect("wireframe " + std::to_string(id)) ? 1 : 0;
  EXPECT_LT(drawnRows, 20u);
}

/// A shortcut key and what its press must ask for, given sampleData().
struct KeyCase {
  int key;
  std::function<bool(const ui::PanelRequests&)> asks;
  const char* what;
};

TEST_F(PanelTest, AKeyPressAsksForWhatItsControlDoesOnceAPress) {
  const ui::PanelData data = sampleData();
  const std::vector<KeyCase> cases = {
      {ui::keys::kPause, [](const ui::PanelRequests& r) { return r.paused == std::optional<bool>(true); }, "pause"},
      {ui::keys::kStep, [](const ui::PanelRequests& r) { return r.step; }, "step"},
      {ui::keys::kMode, [](const ui::PanelRequests& r) { return r.mode == std::optional<std::size_t>(1); }, "mode"},
      {ui::keys::kView, [](const ui::PanelRequests& r) { return r.view == std::optional<std::size_t>(1); }, "view"},
      {ui::keys::kMoreLights,
       [](const ui::PanelRequests& r) { return r.lightCount == std::optional<std::uint32_t>(8); }, "more lights"},
      {ui::keys::kFewerLights,
       [](const ui::PanelRequests& r) { return r.lightCount == std::optional<std::uint32_t>(2); }, "fewer lights"},
      {ui::keys::kDepthMode,
       [](const ui::PanelRequests& r) {
         return r.depthMode == std::optional<debug::DepthMode>(debug::DepthMode::XRay);
       },
       "depth mode"},
      {ui::keys::kTree, [](const ui::PanelRequests& r) { return r.treeShown == std::optional<bool>(true); }, "tree"},
      {ui::keys::kDeeper,
       [](const ui::PanelRequests& r) { return r.treeDepths && r.treeDepths->min == 0 && r.treeDepths->max == 4; },
       "deeper"},
      {ui::keys::kShallower,
       [](const ui::PanelRequests& r) { return r.treeDepths && r.treeDepths->min == 0 && r.treeDepths->max == 2; },
       "shallower"},
  };
  PanelFrame f(*context, kSize);
  ui::ImGuiLayer layer(*context, f.overlay, {.framesInFlight = 2});
  ui::DebugPanel panel;
  EXPECT_TRUE(frame(*context, f, layer, panel, data, input(kSize)).empty());
  for (const KeyCase& c : cases) {
    const ui::PanelRequests pressed = frame(*context, f, layer, panel, data, input(kSize, {-1, -1}, false, {c.key}));
    EXPECT_TRUE(c.asks(pressed)) << c.what;
    EXPECT_TRUE(frame(*context, f, layer, panel, data, input(kSize, {-1, -1}, false, {c.key})).empty())
        << c.what << ": a held key asks once";
    EXPECT_TRUE(frame(*context, f, layer, panel, data, input(kSize)).empty()) << c.what << ": released";
  }
  // At their limits the keys ask for nothing: one light, the deepest depth, one mode.
  ui::PanelData limits = data;
  limits.lightCount = 1;
  limits.treeDepths = {2, 5};
  limits.modes = {"forward"};
  for (const int key : {ui::keys::kFewerLights, ui::keys::kDeeper, ui::keys::kMode}) {
    EXPECT_TRUE(frame(*context, f, layer, panel, limits, input(kSize, {-1, -1}, false, {key})).empty()) << key;
    EXPECT_TRUE(frame(*context, f, layer, panel, limits, input(kSize)).empty());
  }
  limits.lightCount = ui::kMaxLights;
  limits.treeDepths = {2, 2};
  for (const int key : {ui::keys::kMoreLights, ui::keys::kShallower}) {
    EXPECT_TRUE(frame(*context, f, layer, panel, limits, input(kSize, {-1, -1}, false, {key})).empty()) << key;
    EXPECT_TRUE(frame(*context, f, layer, panel, limits, input(kSize)).empty());
  }
}

TEST_F(PanelTest, OffscreenInputIsCheckedAndRequired) {
  PanelFrame f(*context, kSize);
  ui::ImGuiLayer layer(*context, f.overlay);
  EXPECT_THROW(layer.newFrame(), Error) << "offscreen, the first frame needs setInput";
  EXPECT_THROW((void)f.draw(*context, &layer), Error) << "render() needs a frame";
  ui::ScriptedInput bad = input(kSize);
  bad.displaySize = {0.0f, 10.0f};
  EXPECT_THROW(layer.setInput(bad), Error);
  bad = input(kSize);
  bad.deltaSeconds = 0.0f;
  EXPECT_THROW(layer.setInput(bad), Error);
  layer.setInput(input(kSize));
  layer.newFrame();
  layer.newFrame();  // the first frame was never rendered: dropped
  (void)f.draw(*context, &layer);
  EXPECT_THROW(ui::ImGuiLayer(*context, f.overlay, {.subpass = 1}), Error);
  EXPECT_THROW(ui::ImGuiLayer(*context, f.overlay, {.framesInFlight = 0}), Error);
}

}  // namespace
