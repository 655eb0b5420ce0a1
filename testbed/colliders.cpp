// The collider debugger in `testbed render` and `testbed view` (see colliders.hpp).
#include "colliders.hpp"

#include <GLFW/glfw3.h>

#include <nlohmann/json.hpp>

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
  fw::world::World world(scene);
  const fw::world::StepResult events = world.step();
  if (!args.dumpContacts.empty()) ContactLog(args.dumpContacts).write(world, events);

  fw::core::ContextOptions options;
  options.applicationName = "testbed render";
  options.deviceName = device.device;
  options.validation = device.validation;
  const fw::core::Context context(options);
  std::optional<fw::debug::Debugger> debugger;  // made for the target, destroyed before the context
  const fw::render::AfterFrame drawColliders = [&](VkCommandBuffer cmd, const fw::render::Renderer& renderer,
                                                   const fw::core::RenderTarget& target) {
    debugger.emplace(context, target, 1);
    debugger->setDepthMode(depthModeOf(args));
    debugger->sync(world);
    debugger->setCamera(scene.camera, target.extent());
    debugger->upload(0);
    debugger->record(cmd, 0, renderer.depth());
  };
  fw::render::RenderedImage image =
      fw::render::renderOffscreen(context, scene, frame.width, frame.height, fw::render::parseDebugView(frame.view),
                                  frame.mode, args.colliders ? drawColliders : fw::render::AfterFrame{});
  context.waitIdle();
  debugger.reset();
  if (context.validationMessageCount() > 0) {
    throw fw::Error("the validation layer reported " + std::to_string(context.validationMessageCount()) +
                    " message(s) while rendering (printed above)");
  }
  return image;
}

ViewColliders::ViewColliders(const fw::scene::Scene& scene, const ColliderArgs& args)
    : world_(scene), mode_(depthModeOf(args)), on_(args.colliders) {
  if (!args.dumpContacts.empty()) log_.emplace(args.dumpContacts);
}

void ViewColliders::init(const fw::core::Context& context, const fw::core::RenderTarget& target,
                         std::uint32_t framesInFlight) {
  debugger_.emplace(context, target, framesInFlight);
  debugger_->setDepthMode(mode_);
  debugger_->setEnabled(on_);
}

void ViewColliders::step() {
  const fw::world::StepResult events = world_.step();
  if (log_) log_->write(world_, events);
  if (debugger_) debugger_->sync(world_);
}

bool ViewColliders::handleInput(const fw::core::InputState& input) {
  bool changed = false;
  if (input.keyPressed(kToggleKey)) {
    on_ = !on_;
    changed = true;
  }
  if (input.keyPressed(kDepthModeKey)) {
    mode_ = fw::debug::nextDepthMode(mode_);
    changed = true;
  }
  if (changed && debugger_) {
    debugger_->setEnabled(on_);
    debugger_->setDepthMode(mode_);
  }
  return changed;
}

void ViewColliders::record(VkCommandBuffer cmd, std::uint32_t imageIndex, std::uint32_t frameIndex,
                           const fw::render::Renderer& renderer, const fw::scene::Camera& camera,
                           const fw::core::RenderTarget& target) {
  if (!debugger_ || !on_) return;  // the show keeps its changes for the next upload
  debugger_->setCamera(camera, target.extent());
  debugger_->upload(frameIndex);
  debugger_->record(cmd, imageIndex, renderer.depth());
}

std::string ViewColliders::titlePart() const {
  return on_ ? " - colliders " + std::string(fw::debug::depthModeName(mode_)) : std::string(" - colliders off");
}

}  // namespace testbed
