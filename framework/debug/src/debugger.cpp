// Debugger: a World's colliders into a ColliderShow, and the Overlay pass that draws them
// (docs/debugger.md, "The debugger").
#include "fw/debug/debugger.hpp"

#include "fw/base/error.hpp"

#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cstring>
#include <string>
#include <utility>

namespace fw::debug {

const std::vector<std::string>& depthModeNames() {
  static const std::vector<std::string> names = {"tested", "xray", "hidden-line"};
  return names;
}

std::string_view depthModeName(DepthMode mode) { return depthModeNames().at(static_cast<std::size_t>(mode)); }

DepthMode parseDepthMode(std::string_view name) {
  const auto& names = depthModeNames();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    std::string expected;
    for (const std::string& n : names) expected += (expected.empty() ? "" : "|") + n;
    throw Error("unknown depth mode '" + std::string(name) + "': expected " + expected);
  }
  return static_cast<DepthMode>(it - names.begin());
}

DepthMode nextDepthMode(DepthMode mode) {
  return static_cast<DepthMode>((static_cast<std::size_t>(mode) + 1) % depthModeNames().size());
}

Debugger::Debugger(const core::Context& context, const core::RenderTarget& target, std::uint32_t framesInFlight,
                   Palette palette)
    : target_(&target),
      pass_(context, gpu::RenderPassPreset::Overlay, target),
      show_(std::move(palette)),
      lines_(context, pass_, framesInFlight) {}

void Debugger::sync(const world::World& world) {
  const auto count = static_cast<world::InstanceId>(world.instanceCount());
  contact_.assign(count, 0);
  for (const world::Contact& c : world.contacts()) contact_[c.a] = contact_[c.b] = 1;
  for (world::InstanceId id = 0; id < count; ++id) {
    if (!world.hasCollider(id)) {
      show_.remove(id);  // nothing when it never had one
      continue;
    }
    const collision::Collider& placed = world.collider(id);
    if (!show_.present(id)) {
      show_.set(id, placed);
    } else if (std::memcmp(&show_.collider(id).world, &placed.world, sizeof placed.world) != 0) {
      show_.setWorld(id, placed.world);
    }
    show_.setContact(id, contact_[id] != 0);
  }
  for (world::InstanceId id = count; id < show_.slots(); ++id) show_.remove(id);
  if (tree_ != TreeShown::None) {
    show_.setTree(world.treeNodes(tree_ == TreeShown::Movers), treeDepths_);
    treeDrawn_ = true;
  } else if (treeDrawn_) {
    show_.setTree({}, treeDepths_);
    treeDrawn_ = false;
  }
  if (contactsShown_) {
    std::vector<collision::Contact> contacts;
    contacts.reserve(world.contacts().size());
    for (const world::Contact& c : world.contacts())
      contacts.push_back(collision::contact(world.placed(c.a), world.placed(c.b)));
    show_.setContacts(contacts, contactStyle_);
    contactsDrawn_ = true;
  } else if (contactsDrawn_) {
    show_.setContacts({});
    contactsDrawn_ = false;
  }
}

void Debugger::setContactsShown(bool shown, const ContactStyle& style) {
  contactsShown_ = shown;
  contactStyle_ = style;
}

void Debugger::clear() {
  for (world::InstanceId id = 0; id < show_.slots(); ++id) show_.remove(id);
}

void Debugger::setTree(TreeShown tree, const DepthRange& depths) {
  tree_ = tree;
  treeDepths_ = depths;
}

void Debugger::setCamera(const scene::Camera& camera, VkExtent2D extent) {
  const float aspect = extent.height == 0 ? 1.0f : static_cast<float>(extent.width) / static_cast<float>(extent.height);
  clipFromWorld_ = camera.projection(aspect) * camera.view();
  // Pixels per radian of the vertical field of view: a point's cross keeps its size on screen.
  const double fovY = glm::radians(static_cast<double>(camera.fovYDegrees));
  show_.setView(camera.position, static_cast<double>(extent.height) / fovY);
}

void Debugger::upload(std::uint32_t frameIndex) {
  show_.update();
  lines_.upload(show_, frameIndex);
}

void Debugger::beginOverlay(VkCommandBuffer cmd, std::uint32_t imageIndex, const core::Image& depth) {
  pass_.prepare(*target_, {&depth});
  pass_.begin(cmd, imageIndex);
}

void Debugger::recordLines(VkCommandBuffer cmd) const {
  if (enabled_) lines_.record(cmd, clipFromWorld_);
}

void Debugger::record(VkCommandBuffer cmd, std::uint32_t imageIndex, const core::Image& depth) {
  if (!enabled_) return;
  beginOverlay(cmd, imageIndex, depth);
  recordLines(cmd);
  endOverlay(cmd);
}

}  // namespace fw::debug
