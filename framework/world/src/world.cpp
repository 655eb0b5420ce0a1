// fw::world::World: building the world from a scene, moving and removing colliders, the look-ups.
// The step and its events are in step.cpp.
#include "fw/world/world.hpp"

#include "fw/base/error.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <map>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace fw::world {

namespace {

/// A matrix's bytes: the key under which equal local worlds share one slot.
using MatrixBytes = std::array<std::uint32_t, 16>;

/// How many instances of `scene` have a collider in each group (movers, the others): the
/// constructor reserves exactly that, so that no vector of colliders is reallocated (and held twice)
/// while the world is made.
std::pair<std::size_t, std::size_t> groupSizes(const scene::Scene& scene) {
  std::unordered_set<std::string_view> withCollider;
  for (const scene::Model& m : scene.models) {
    if (m.collider) withCollider.insert(m.id);
  }
  std::size_t movers = 0, others = 0;
  for (const scene::Technique& technique : scene.techniques) {
    for (const scene::Instance& instance : technique.instances) {
      if (!withCollider.contains(instance.model)) continue;
      ++(instance.role == Role::Mover ? movers : others);
    }
  }
  return {movers, others};
}

}  // namespace

World::World(const scene::Scene& scene) {
  // Model id -> index into localWorld_, which holds each distinct local world once (most models'
  // colliders sit at identity: one matrix for all of them rather than one per model).
  std::unordered_map<std::string, std::uint32_t> localOf;
  std::map<MatrixBytes, std::uint32_t> slotOf;
  for (const scene::Model& m : scene.models) {
    if (!m.collider) continue;
    const glm::mat4& local = m.collider->shape.world;
    const auto [it, added] =
        slotOf.emplace(std::bit_cast<MatrixBytes>(local), static_cast<std::uint32_t>(localWorld_.size()));
    if (added) localWorld_.push_back(local);
    localOf.emplace(m.id, it->second);
  }
  localWorld_.shrink_to_fit();
  entries_.reserve(scene.instanceCount());
  std::vector<collision::Collider> moverColliders, otherColliders;
  const auto [moverCount, otherCount] = groupSizes(scene);
  moverColliders.reserve(moverCount);
  otherColliders.reserve(otherCount);
  for (const scene::Technique& technique : scene.techniques) {
    for (const scene::Instance& instance : technique.instances) {
      const auto id = static_cast<InstanceId>(entries_.size());
      Entry& e = entries_.emplace_back();
      e.name = instance.id;
      e.role = instance.role;
      const auto it = localOf.find(instance.model);
      if (it == localOf.end()) continue;
      collision::Collider c = scene.model(instance.model).collider->placed(instance.world);
      try {
        collision::validate(c);
        (void)collision::worldBounds(c);  // refuses bounds beyond the float range
      } catch (const std::exception& error) {
        throw Error("instance \"" + instance.id + "\": cannot place its collider: " + error.what());
      }
      e.model = it->second;
      e.alive = true;
      ++alive_;
      Group& group = groupOf(e);
      e.leaf = static_cast<std::uint32_t>(group.members.size());
      group.members.push_back(id);
      (e.role == Role::Mover ? moverColliders : otherColliders).push_back(std::move(c));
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

collision::PlacedCollider World::placed(InstanceId id) const { return collision::PlacedCollider::place(collider(id)); }

collision::Aabb World::bounds(InstanceId id) const { return collision::worldBounds(collider(id)); }

std::vector<InstanceId> World::colliders() const {
  std::vector<InstanceId> out;
  out.reserve(alive_);
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].alive) out.push_back(static_cast<InstanceId>(i));
  }
  return out;
}

void World::overlapping(const collision::Aabb& box, std::vector<InstanceId>& out) const {
  out.clear();
  std::vector<std::uint32_t> stack;
  for (const Group* group : {&movers_, &others_}) {
    const collision::BroadPhase& tree = group->tree;
    const auto take = [&](std::uint32_t leaf) {
      const InstanceId id = group->members[leaf];
      if (entries_[id].alive) out.push_back(id);
    };
    // The tree's bounds hold every leaf not moved since it was refit: walk it, skipping moved ones.
    const std::span<const collision::BvhNode> nodes = tree.nodes();
    if (!nodes.empty()) stack.push_back(0);
    while (!stack.empty()) {
      const collision::BvhNode& node = nodes[stack.back()];
      stack.pop_back();
      if (!node.bounds.overlaps(box)) continue;
      for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
        if (!node.isLeaf) {
          stack.push_back(k);
          continue;
        }
        const std::uint32_t leaf = tree.leafOrder()[k];
        if (!group->movedMark[leaf] && tree.leafBounds(leaf).overlaps(box)) take(leaf);
      }
    }
    for (const std::uint32_t leaf : group->moved) {
      if (collision::worldBounds(tree.leafCollider(leaf)).overlaps(box)) take(leaf);
    }
  }
  std::sort(out.begin(), out.end());
}

void World::setWorld(InstanceId id, const glm::mat4& world) {
  const Entry& e = entry(id);
  if (!e.alive) throw Error("instance \"" + e.name + "\" has no collider in the world");
  Group& group = groupOf(e);
  // The world collider of fw::scene::ModelCollider::placed: world = instance world * local world.
  // The tree refuses an invalid one, or one with bounds beyond the float range, before it changes.
  group.tree.setWorld(e.leaf, world * localWorld_[e.model]);
  group.refit = true;
  if (!group.movedMark[e.leaf]) {
    group.movedMark[e.leaf] = true;
    group.moved.push_back(e.leaf);
  }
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
  --alive_;
  groupOf(e).rebuild = true;
}

void World::buildGroup(Group& group, std::vector<collision::Collider> colliders) {
  group.tree.rebuild(std::move(colliders), kTreeOptions);  // taken over, not copied
  group.moved.clear();
  group.movedMark.assign(group.members.size(), false);
  group.rebuild = false;
  group.refit = false;
  group.refits = 0;
}

}  // namespace fw::world
