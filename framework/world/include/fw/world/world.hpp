// fw::world: the colliders of a loaded scene, owned and placed per instance, and the per-frame
// collision step with its contact events. No Vulkan.
//
// Every instance whose model has a collider gets its own world collider: the model's local
// collider placed by the instance's world matrix (fw::scene::ModelCollider::placed, then
// fw::collision::PlacedCollider::place, one walk). The instance's role ("role" in the scene JSON,
// docs/formats.md) says what it is tested against. step() finds the colliding pairs (movers
// against every other collider, each pair once) through two BVH trees and the exact narrow phase,
// and reports begin / stay / end events sorted by (a, b). The trees and the pair cache are
// fw::collision::BroadPhase's (docs/broad-phase.md): the movers' tree is refit as they move (and
// its self pairs kept by a PairCache between frames of small motion), the others' tree is refit
// only when one of them moves; movers against others is one walk of the two trees (pairs(other)).
#pragma once

#include "fw/collision/aabb.hpp"
#include "fw/collision/broad_phase.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/placed.hpp"
#include "fw/scene/scene.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fw::world {

/// An instance: its position in the scene, counting the instances of every technique in order.
using InstanceId = std::uint32_t;
/// A contact's id: a hash of (a, b, the step at which the contact began), the same for as long as
/// the two stay in contact; a contact that ends and begins again gets a new one.
using PairId = std::uint64_t;
/// An instance's role in the step (fw::scene's, read from the scene JSON).
using Role = scene::InstanceRole;

/// Two instances in contact (closed sets sharing a point, the robust verdict).
struct Contact {
  PairId id = 0;         ///< stable while in contact
  InstanceId a = 0;      ///< the smaller instance id
  InstanceId b = 0;      ///< the larger instance id
  bool trigger = false;  ///< one of them is a trigger: report it, never block on it
  friend bool operator==(const Contact&, const Contact&) = default;
};

/// What one step found, each array sorted by (a, b).
struct StepResult {
  std::vector<Contact> begin;  ///< contacts new this step
  std::vector<Contact> stay;   ///< contacts that were there at the last step too
  std::vector<Contact> end;    ///< contacts of the last step gone now (moved apart, removed, teleported)
};

/// The colliders of one scene and their collision step. Owns everything it refers to: the scene
/// may be destroyed after construction.
class World {
 public:
  /// The world of `scene`: one collider per instance whose model has one, placed by the instance's
  /// world matrix, in the instance's role. fw::Error if a collider cannot be placed.
  explicit World(const scene::Scene& scene);

  /// Number of instances in the scene (ids are 0 .. instanceCount() - 1, with a collider or not).
  [[nodiscard]] std::size_t instanceCount() const { return entries_.size(); }
  /// Number of colliders in the world now (removed ones no longer count).
  [[nodiscard]] std::size_t colliderCount() const { return alive_; }
  /// The id of the instance named `name` (fw::scene::Instance::id), or nullopt.
  [[nodiscard]] std::optional<InstanceId> find(std::string_view name) const;
  /// The instance's name.
  [[nodiscard]] const std::string& name(InstanceId id) const;
  /// True while the instance has a collider in the world (false without one or after remove()).
  [[nodiscard]] bool hasCollider(InstanceId id) const;
  /// The instance's role.
  [[nodiscard]] Role role(InstanceId id) const;
  /// Its world collider: the model's local collider with world = instance world * local world.
  /// fw::Error unless hasCollider(id).
  [[nodiscard]] const collision::Collider& collider(InstanceId id) const;
  /// Its world collider placed (the exact world form in double, made on each call: the trees keep
  /// their own). fw::Error unless hasCollider(id).
  [[nodiscard]] collision::PlacedCollider placed(InstanceId id) const;
  /// Its float world bounds (rounded outward; collision::worldBounds of collider(id)). fw::Error
  /// unless hasCollider(id).
  [[nodiscard]] collision::Aabb bounds(InstanceId id) const;
  /// The instances with a collider now, in increasing order.
  [[nodiscard]] std::vector<InstanceId> colliders() const;
  /// The instances whose bounds(id) overlap `box` (closed boxes), in increasing order, into `out`
  /// (cleared first): both groups' trees walked, colliders moved since the last step tested alone.
  void overlapping(const collision::Aabb& box, std::vector<InstanceId>& out) const;

  /// Moves the instance: its collider is placed again by `world` (finite, affine: fw::Error
  /// otherwise, and nothing changes). Its contacts continue if it still touches.
  void setWorld(InstanceId id, const glm::mat4& world);
  /// A jump rather than a motion: setWorld(), and the next step ends every contact it had (with
  /// new ids for those it has at the new place).
  void teleport(InstanceId id, const glm::mat4& world);
  /// Takes the instance's collider out of the world; the next step ends its contacts.
  void remove(InstanceId id);

  /// One collision step: every colliding pair of a mover with any other collider (mover pairs
  /// once), compared with the last step's. Deterministic: the same calls give the same results.
  [[nodiscard]] StepResult step();
  /// The contacts found by the last step, sorted by (a, b).
  [[nodiscard]] std::span<const Contact> contacts() const { return contacts_; }
  /// Steps taken so far.
  [[nodiscard]] std::uint64_t frame() const { return frame_; }
  /// A 64-bit hash of the last step: its frame number, its contact set and every collider's bounds
  /// as that step saw them. Two runs that agree on it agree on the state.
  [[nodiscard]] std::uint64_t stateHash() const;
  /// The nodes of the movers' broad-phase tree (`movers`) or of the others' (statics and
  /// triggers), as the last step left them (for the debugger's tree boxes).
  [[nodiscard]] std::span<const collision::BvhNode> treeNodes(bool movers) const {
    return (movers ? movers_ : others_).tree.nodes();
  }

 private:
  /// One instance's slot.
  struct Entry {
    std::string name;
    Role role = Role::Static;
    bool alive = false;       // has a collider in the world now
    bool teleported = false;  // teleported since the last step
    std::uint32_t model = 0;  // index into localWorld_ (its model's collider's local world)
    std::uint32_t leaf = 0;   // leaf id in its group's tree (which owns the world collider)
  };
  /// The colliders of one tree: the movers, or the others (statics and triggers).
  struct Group {
    collision::BroadPhase tree;
    std::vector<InstanceId> members;   // by leaf id
    collision::PairCache cache;        // the movers' self pairs between frames of small motion
    bool rebuild = false;              // a member left: build the tree again at the next step
    bool refit = false;                // a member moved: refit at the next step
    std::uint32_t refits = 0;          // refits since the last build
    std::vector<std::uint32_t> moved;  // leaf ids moved since the tree was last refit or built
    std::vector<bool> movedMark;       // by leaf id: in `moved` (the tree's bounds are stale)
  };

  [[nodiscard]] const Entry& entry(InstanceId id) const;
  [[nodiscard]] Group& groupOf(const Entry& e) { return e.role == Role::Mover ? movers_ : others_; }
  [[nodiscard]] const Group& groupOf(const Entry& e) const { return e.role == Role::Mover ? movers_ : others_; }
  /// How the trees are built: no wide ray nodes (the step casts no ray; they would cost memory and
  /// every refit).
  static constexpr collision::BuildOptions kTreeOptions{.rayNodes = false};
  /// Builds `group`'s tree over its live members' current colliders (leaf ids renumbered).
  void buildGroup(Group& group, std::vector<collision::Collider> colliders);
  /// Brings both trees up to date with the moves and removals since the last step.
  void updateTrees();
  /// The colliding pairs of this frame as contacts without ids, sorted by (a, b).
  [[nodiscard]] std::vector<Contact> findContacts();
  /// Splits the new contacts into begin / stay / end against the last step's, giving ids.
  [[nodiscard]] StepResult compare(std::vector<Contact> now);

  std::vector<Entry> entries_;         // by instance id
  std::vector<glm::mat4> localWorld_;  // each distinct local world of a model's collider once
  Group movers_, others_;
  std::vector<Contact> contacts_;       // the last step's, sorted
  std::vector<InstanceId> teleported_;  // teleported since the last step
  std::size_t alive_ = 0;
  std::uint64_t frame_ = 0;
};

}  // namespace fw::world
