// fw::world::World: building the world from a scene, moving and removing colliders, the look-ups.
// The step and its events are in step.cpp.
#include "fw/world/world.hpp"

#include "fw/base/error.hpp"

#include <unordered_map>
#include <utility>

namespace fw::world {

namespace {

/// The collider of `local` placed by `instanceWorld`, with its placed form and bounds (one walk).
struct Placement {
  collision::Collider collider;
  collision::PlacedCollider placed;
  collision::Aabb bounds = collision::Aabb::empty();
};

Placement placeAt(const scene::ModelCollider& local, const glm::mat4& instanceWorld) {
  Placement p;
  p.collider = local.placed(instanceWorld);
  p.placed = collision::PlacedCollider::place(p.collider, glm::dmat4(p.collider.world), p.bounds);
  return p;
}

}  // namespace

World::World(const scene::Scene& scene) {
  std::unordered_map<std::string, std::uint32_t> localOf;  // model id -> index into locals_
  for (const scene::Model& m : scene.models) {
    if (!m.collider) continue;
    localOf.emplace(m.id, static_cast<std::uint32_t>(locals_.size()));
    locals_.push_back(*m.collider);
  }
  entries_.reserve(scene.instanceCount());
  std::vector<collision::Collider> moverColliders, otherColliders;
  for (const scene::Technique& technique : scene.techniques) {
    for (const scene::Instance& instance : technique.instances) {
      const auto id = static_cast<InstanceId>(entries_.size());
      Entry& e = entries_.emplace_back();
      e.name = instance.id;
      e.role = instance.role;
      const auto it = localOf.find(instance.model);
      if (it == localOf.end()) continue;
      Placement p;
      try {
        p = placeAt(locals_[it->second], instance.world);
      } catch (const std::exception& error) {
        throw Error("instance \"" + instance.id + "\": cannot place its collider: " + error.what());
      }
      e.model = it->second;
      e.placed = std::move(p.placed);
      e.bounds = p.bounds;
      e.alive = true;
      ++alive_;
      Group& group = groupOf(e);
      e.leaf = static_cast<std::uint32_t>(group.members.size());
      group.members.push_back(id);
      (e.role == Role::Mover ? moverColliders : otherColliders).push_back(std::move(p.collider));
    }
  }
  buildGroup(movers_, std::move(moverColliders));
  buildGroup(others_, std::move(otherColliders));
}

const World::Entry& World::entry(InstanceId id) const {
  if (id >= entries_.size()) {
    throw Error("instance id " + std::to_string(id) + " out of range (the scene has " +
                std::to_string(entries_.size()) + " instances)");
  }
  return entries_[id];
}

std::optional<InstanceId> World::find(std::string_view name) const {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].name == name) return static_cast<InstanceId>(i);
  }
  return std::nullopt;
}

const std::string& World::name(InstanceId id) const { return entry(id).name; }
bool World::hasCollider(InstanceId id) const { return id < entries_.size() && entries_[id].alive; }
Role World::role(InstanceId id) const { return entry(id).role; }

const collision::Collider& World::collider(InstanceId id) const {
  const Entry& e = entry(id);
  if (!e.alive) throw Error("instance \"" + e.name + "\" has no collider in the world");
  return groupOf(e).tree.leafCollider(e.leaf);
}

const collision::PlacedCollider& World::placed(InstanceId id) const {
  const Entry& e = entry(id);
  if (!e.alive) throw Error("instance \"" + e.name + "\" has no collider in the world");
  return e.placed;
}

const collision::Aabb& World::bounds(InstanceId id) const {
  const Entry& e = entry(id);
  if (!e.alive) throw Error("instance \"" + e.name + "\" has no collider in the world");
  return e.bounds;
}

std::vector<InstanceId> World::colliders() const {
  std::vector<InstanceId> out;
  out.reserve(alive_);
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].alive) out.push_back(static_cast<InstanceId>(i));
  }
  return out;
}

void World::setWorld(InstanceId id, const glm::mat4& world) {
  const Entry& found = entry(id);
  if (!found.alive) throw Error("instance \"" + found.name + "\" has no collider in the world");
  Entry& e = entries_[id];
  Placement p = placeAt(locals_[e.model], world);  // throws before anything changes
  Group& group = groupOf(e);
  group.tree.setWorld(e.leaf, p.collider.world);
  group.refit = true;
  e.placed = std::move(p.placed);
  e.bounds = p.bounds;
}

void World::teleport(InstanceId id, const glm::mat4& world) {
  setWorld(id, world);
  if (!entries_[id].teleported) {
    entries_[id].teleported = true;
    teleported_.push_back(id);
  }
}

void World::remove(InstanceId id) {
  const Entry& found = entry(id);
  if (!found.alive) throw Error("instance \"" + found.name + "\" has no collider in the world");
  Entry& e = entries_[id];
  e.alive = false;
  e.placed = {};
  e.bounds = collision::Aabb::empty();
  --alive_;
  groupOf(e).rebuild = true;
}

void World::buildGroup(Group& group, std::vector<collision::Collider> colliders) {
  group.tree.rebuild(colliders);
  group.rebuild = false;
  group.refit = false;
  group.refits = 0;
}

}  // namespace fw::world
