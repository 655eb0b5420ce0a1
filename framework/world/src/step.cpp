// fw::world::World::step: the trees brought up to date, the colliding pairs (movers against movers
// through the movers' tree and its pair cache, movers against the others through one walk of the
// two trees, both with the exact robust narrow phase), then the comparison with the last step's
// contacts that makes begin / stay / end; and the state hash.
#include "fw/world/world.hpp"

#include <algorithm>
#include <bit>
#include <utility>

namespace fw::world {

namespace {

/// The movers' tree is refit as they move; after this many refits it is built again, since a
/// refit tree prunes worse as its leaves drift apart (docs/broad-phase.md, "Refit").
constexpr std::uint32_t kRefitsBeforeRebuild = 64;

/// splitmix64's finaliser: a bijective 64-bit mix.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

/// Folds `value` into the running hash `h`.
std::uint64_t combine(std::uint64_t h, std::uint64_t value) { return mix(h ^ mix(value)); }

/// The id of the contact of a < b that began at step `frame`.
PairId pairId(InstanceId a, InstanceId b, std::uint64_t frame) {
  return combine(mix(frame), (static_cast<std::uint64_t>(a) << 32) | b);
}

bool byPair(const Contact& x, const Contact& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; }

}  // namespace

void World::updateTrees() {
  for (Group* group : {&movers_, &others_}) {
    if (group->rebuild) {
      std::vector<InstanceId> members;
      std::vector<collision::Collider> colliders;
      for (InstanceId id : group->members) {
        Entry& e = entries_[id];
        if (!e.alive) continue;
        colliders.push_back(group->tree.leafCollider(e.leaf));
        e.leaf = static_cast<std::uint32_t>(members.size());
        members.push_back(id);
      }
      group->members = std::move(members);
      buildGroup(*group, std::move(colliders));
    } else if (group->refit) {
      if (++group->refits >= kRefitsBeforeRebuild) {
        group->tree.rebuild(kTreeOptions);
        group->refits = 0;
      } else {
        group->tree.refit();
      }
      group->refit = false;
      for (const std::uint32_t leaf : group->moved) group->movedMark[leaf] = false;
      group->moved.clear();
    }
  }
}

std::vector<Contact> World::findContacts() {
  std::vector<Contact> now;
  const auto add = [&](InstanceId x, InstanceId y) {
    Contact c;
    c.a = std::min(x, y);
    c.b = std::max(x, y);
    c.trigger = entries_[x].role == Role::Trigger || entries_[y].role == Role::Trigger;
    now.push_back(c);
  };
  if (movers_.tree.leafCount() > 1) {
    for (const collision::LeafPair& p : movers_.tree.selfPairs(movers_.cache)) {
      add(movers_.members[p.a], movers_.members[p.b]);
    }
  }
  if (movers_.tree.leafCount() > 0 && others_.tree.leafCount() > 0) {
    for (const collision::LeafPair& p : movers_.tree.pairs(others_.tree)) {
      add(movers_.members[p.a], others_.members[p.b]);
    }
  }
  std::sort(now.begin(), now.end(), byPair);
  return now;
}

StepResult World::compare(std::vector<Contact> now) {
  StepResult out;
  const auto teleported = [&](const Contact& c) { return entries_[c.a].teleported || entries_[c.b].teleported; };
  std::size_t i = 0, j = 0;
  while (i < contacts_.size() || j < now.size()) {
    const bool takeOld = j == now.size() || (i < contacts_.size() && byPair(contacts_[i], now[j]));
    const bool takeNew = i == contacts_.size() || (j < now.size() && byPair(now[j], contacts_[i]));
    if (takeOld) {
      out.end.push_back(contacts_[i++]);
    } else if (takeNew) {
      now[j].id = pairId(now[j].a, now[j].b, frame_);
      out.begin.push_back(now[j++]);
    } else if (teleported(now[j])) {  // the same pair, but one of them jumped: a new contact
      out.end.push_back(contacts_[i++]);
      now[j].id = pairId(now[j].a, now[j].b, frame_);
      out.begin.push_back(now[j++]);
    } else {
      now[j].id = contacts_[i++].id;
      out.stay.push_back(now[j++]);
    }
  }
  for (InstanceId id : teleported_) entries_[id].teleported = false;
  teleported_.clear();
  contacts_ = std::move(now);
  return out;
}

StepResult World::step() {
  updateTrees();
  StepResult result = compare(findContacts());
  ++frame_;
  return result;
}

std::uint64_t World::stateHash() const {
  std::uint64_t h = mix(frame_);
  for (const Contact& c : contacts_) {
    h = combine(h, c.id);
    h = combine(h, (static_cast<std::uint64_t>(c.a) << 32) | c.b);
    h = combine(h, c.trigger ? 1 : 0);
  }
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = entries_[i];
    if (!e.alive) continue;
    const collision::Aabb& b = groupOf(e).tree.leafBounds(e.leaf);  // as the last step's refit left them
    h = combine(h, i);
    for (int k = 0; k < 3; ++k) {
      h = combine(h, (static_cast<std::uint64_t>(std::bit_cast<std::uint32_t>(b.min[k])) << 32) |
                         std::bit_cast<std::uint32_t>(b.max[k]));
    }
  }
  return h;
}

}  // namespace fw::world
