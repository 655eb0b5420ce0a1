// The collider debugger in `testbed render` and `testbed view` (see colliders.hpp).
#include "colliders.hpp"

#include <GLFW/glfw3.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <memory>
#include <span>

#include "command.hpp"
#include "fw/render/debug_view.hpp"

namespace testbed {

static_assert(ViewColliders::kToggleKey == GLFW_KEY_C && ViewColliders::kDepthModeKey == GLFW_KEY_X,
              "GLFW's letter keys are their upper-case ASCII codes");

namespace {

/// A 64-bit id as 16 hexadecimal digits (JSON numbers lose integers above 2^53 in many readers).
std::string hex64(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

/// One event array of a step: {"pair", "a", "b", "trigger"} per contact, in the step's order.
nlohmann::ordered_json eventsJson(const fw::world::World& world, std::span<const fw::world::Contact> contacts) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (const fw::world::Contact& c : contacts) {
    out.push_back({{"pair", hex64(c.id)}, {"a", world.name(c.a)}, {"b", world.name(c.b)}, {"trigger", c.trigger}});
  }
  return out;
}

fw::debug::DepthMode depthModeOf(const ColliderArgs& args) {
  return args.depthMode.empty() ? fw::debug::DepthMode::Tested : fw::debug::parseDepthMode(args.depthMode);
}

/// Frames Dear ImGui lays a new panel out over before the one drawn offscreen.
constexpr int kPanelLayoutFrames = 3;

/// The program's part of the panel: the built modes and the views (the current ones selected) and
/// the scene's light count.
void fillPanelApp(fw::ui::PanelData& app, std::string_view mode, fw::render::DebugView view,
                  const fw::scene::Scene& scene) {
  app.modes = fw::render::builtRenderModes();
  const auto current = std::find(app.modes.begin(), app.modes.end(), mode);
  app.mode = current == app.modes.end() ? 0 : static_cast<std::size_t>(current - app.modes.begin());
  app.views = fw::render::debugViewNames();
  app.view = static_cast<std::size_t>(view);
  app.lightCount = static_cast<std::uint32_t>(scene.lights.points.size());
}

}  // namespace

ContactLog::ContactLog(const std::string& path) : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw UsageError("--dump-contacts " + path + ": cannot open the file for writing");
}

void ContactLog::write(const fw::world::World& world, const fw::world::StepResult& events) {
  nlohmann::ordered_json line;
  line["frame"] = world.frame();
  line["begin"] = eventsJson(world, events.begin);
  line["stay"] = eventsJson(world, events.stay);
  line["end"] = eventsJson(world, events.end);
  line["hash"] = hex64(world.stateHash());
  out_ << line.dump() << '\n' << std::flush;
  if (!out_) throw UsageError("--dump-contacts " + path_ + ": writing failed");
}

fw::render::RenderedImage renderWithColliders(const fw::scene::Scene& scene, const FrameSettings& frame,
                                              const DeviceArgs& device, const ColliderArgs& args) {
  fw::core::ContextOptions options;
  options.applicationName = "testbed render";
  options.deviceName = device.device;
  options.validation = device.validation;
  const fw::core::Context context(options);
  return renderWithColliders(context, scene, frame, args);
}

fw::render::RenderedImage renderWithColliders(const fw::core::Context& context, const fw::scene::Scene& scene,
                                              const FrameSettings& frame, const ColliderArgs& args) {
  const std::uint32_t before = context.validationMessageCount();
  fw::world::World world(scene);
  const fw::world::StepResult events = world.step();
  if (!args.dumpContacts.empty()) ContactLog(args.dumpContacts).write(world, events);
  // Made for the target, destroyed before the context (the panel before the debugger it draws over).
  std::optional<fw::debug::Debugger> debugger;
  std::optional<fw::ui::DebuggerPanel> panel;
  fw::render::OverFrame over;
  over.prepare = [&](const fw::render::Renderer& renderer, const fw::core::RenderTarget& target) {
    debugger.emplace(context, target, 1);
    debugger->setDepthMode(depthModeOf(args));
    debugger->setEnabled(args.colliders);
    debugger->setContactsShown(args.contactsOn);
    debugger->sync(world);
    debugger->setCamera(scene.camera, target.extent());
    if (!args.panel) return;
    panel.emplace(context, *debugger, fw::ui::ImGuiLayerOptions{.framesInFlight = 1});
    fillPanelApp(panel->app(), renderer.mode(), renderer.view(), scene);
    // Dear ImGui sizes a new window over its first frames: the last of them is the one drawn.
    for (int i = 0; i < kPanelLayoutFrames; ++i) {
      panel->setInput({.displaySize = {float(target.extent().width), float(target.extent().height)}});
      (void)panel->update(world, events, *debugger);
    }
  };
  over.record = [&](VkCommandBuffer cmd, const fw::render::Renderer& renderer, const fw::core::RenderTarget&) {
    debugger->upload(0);
    debugger->beginOverlay(cmd, 0, renderer.depth());
    debugger->recordLines(cmd);
    if (panel) panel->record(cmd);
    fw::debug::Debugger::endOverlay(cmd);
  };
  fw::render::RenderedImage image =
      fw::render::renderOffscreen(context, scene, frame.width, frame.height, fw::render::parseDebugView(frame.view),
                                  frame.mode, args.colliders || args.panel ? over : fw::render::OverFrame{});
  context.waitIdle();
  panel.reset();
  debugger.reset();
  if (const std::uint32_t messages = context.validationMessageCount() - before; messages > 0) {
    throw fw::Error("the validation layer reported " + std::to_string(messages) +
                    " message(s) while rendering (printed above)");
  }
  return image;
}

ViewColliders::ViewColliders(const fw::scene::Scene& scene, const ColliderArgs& args)
    : scene_(scene), world_(scene), mode_(depthModeOf(args)), on_(args.colliders), panelOn_(args.panel) {
  contactLines_ = args.contactsOn;
  if (!args.dumpContacts.empty()) log_.emplace(args.dumpContacts);
}

void ViewColliders::init(const fw::core::Context& context, const fw::core::RenderTarget& target,
                         std::uint32_t framesInFlight, fw::core::Window* window) {
  debugger_.emplace(context, target, framesInFlight);
  debugger_->setDepthMode(mode_);
  debugger_->setEnabled(on_);
  debugger_->setContactsShown(contactLines_);
  panel_.emplace(context, *debugger_, fw::ui::ImGuiLayerOptions{.framesInFlight = framesInFlight, .window = window});
  for (std::uint32_t i = 0; i < framesInFlight; ++i) timers_.push_back(std::make_unique<fw::core::PassTimer>(context));
  timed_.assign(framesInFlight, false);
}

void ViewColliders::cleanup() {
  timers_.clear();
  panel_.reset();
  debugger_.reset();
}

ViewRequests ViewColliders::step(std::string_view mode, fw::render::DebugView view) {
  if (!paused_ || stepOnce_) {
    last_ = world_.step();
    if (log_) log_->write(world_, last_);
    stepOnce_ = false;
  }
  ViewRequests out;
  if (!debugger_) return out;
  debugger_->sync(world_);
  if (!panel_ || !panelOn_) return out;
  fw::ui::PanelData& app = panel_->app();
  fillPanelApp(app, mode, view, scene_);
  app.paused = paused_;
  const fw::ui::PanelRequests asked = panel_->update(world_, last_, *debugger_);
  mode_ = debugger_->depthMode();
  if (asked.paused) paused_ = *asked.paused;
  if (asked.step) stepOnce_ = true;
  if (asked.mode) out.mode = app.modes.at(*asked.mode);
  if (asked.view) out.view = static_cast<fw::render::DebugView>(*asked.view);
  return out;
}

bool ViewColliders::handleInput(const fw::core::InputState& input) {
  bool changed = false;
  if (input.keyPressed(kToggleKey)) {
    on_ = !on_;
    changed = true;
  }
  if (input.keyPressed(kDepthModeKey) && !panelOn_) {  // with the panel shown, X is the panel's
    mode_ = fw::debug::nextDepthMode(mode_);
    changed = true;
  }
  if (input.keyPressed(kPanelKey)) {
    panelOn_ = !panelOn_;
    changed = true;
  }
  if (changed && debugger_) {
    debugger_->setEnabled(on_);
    debugger_->setDepthMode(mode_);
  }
  return changed;
}

bool ViewColliders::panelWantsMouse() const { return panel_ && panelOn_ && panel_->layer().wantsMouse(); }

void ViewColliders::beginFrame(VkCommandBuffer cmd, std::uint32_t frameIndex, fw::render::Renderer& renderer) {
  if (!panelOn_ || timers_.empty()) {
    renderer.setPassTimer(nullptr);
    return;
  }
  fw::core::PassTimer& timer = *timers_.at(frameIndex);
  // The frame loop waited for this slot's previous frame: its queries are ready.
  if (timed_[frameIndex] && panel_) panel_->app().passTimes = timer.read();
  timer.begin(cmd);
  timed_[frameIndex] = true;
  renderer.setPassTimer(&timer);
}

void ViewColliders::record(VkCommandBuffer cmd, std::uint32_t imageIndex, std::uint32_t frameIndex,
                           const fw::render::Renderer& renderer, const fw::scene::Camera& camera,
                           const fw::core::RenderTarget& target) {
  const bool panel = panel_ && panelOn_;
  if (!debugger_ || (!on_ && !panel)) return;  // the show keeps its changes for the next upload
  debugger_->setCamera(camera, target.extent());
  debugger_->upload(frameIndex);
  debugger_->beginOverlay(cmd, imageIndex, renderer.depth());
  debugger_->recordLines(cmd);
  if (panel) panel_->record(cmd);
  fw::debug::Debugger::endOverlay(cmd);
  if (panel) timers_.at(frameIndex)->mark(cmd, "overlay");
}

std::string ViewColliders::titlePart() const {
  std::string part =
      on_ ? " - colliders " + std::string(fw::debug::depthModeName(mode_)) : std::string(" - colliders off");
  return panelOn_ ? part + " - panel" : part;
}

}  // namespace testbed
