// oracle::cgal::checkStep: the step's candidate pairs and contacts, each judged by the exact oracle.
#include "oracle/cgal/live_check.hpp"

#include <algorithm>
#include <utility>

namespace oracle::cgal {

namespace {

using fw::world::InstanceId;
using Pair = std::pair<InstanceId, InstanceId>;

/// Every pair of a mover with another collider whose world bounds overlap, a < b, each once.
std::vector<Pair> candidates(const fw::world::World& world) {
  std::vector<Pair> out;
  std::vector<InstanceId> near;
  for (const InstanceId a : world.colliders()) {
    if (world.role(a) != fw::world::Role::Mover) continue;
    world.overlapping(world.bounds(a), near);
    for (const InstanceId b : near) {
      // A pair of movers is visited from both ends: kept from the smaller one.
      if (b == a || (world.role(b) == fw::world::Role::Mover && b < a)) continue;
      out.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  return out;
}

}  // namespace

LiveCheck checkStep(const fw::world::World& world) { return checkStep(world, world.contacts()); }

LiveCheck checkStep(const fw::world::World& world, std::span<const fw::world::Contact> contacts) {
  std::vector<Pair> pairs = candidates(world);
  std::vector<Pair> touching;
  for (const fw::world::Contact& c : contacts) touching.emplace_back(c.a, c.b);
  std::sort(touching.begin(), touching.end());
  pairs.insert(pairs.end(), touching.begin(), touching.end());
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

  LiveCheck out;
  for (const auto& [a, b] : pairs) {
    const Verdict v = judge(world.collider(a), world.collider(b));
    ++out.judged;
    if (v.inBand) {
      ++out.inBand;
      continue;
    }
    const bool inContact = std::binary_search(touching.begin(), touching.end(), Pair{a, b});
    if (inContact != v.collides) out.disagreements.push_back({a, b, inContact, v});
  }
  return out;
}

std::vector<JudgedPair> judgeMoverPairs(const fw::world::World& world) {
  std::vector<JudgedPair> out;
  const std::vector<fw::world::InstanceId> ids = world.colliders();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    for (std::size_t j = i + 1; j < ids.size(); ++j) {
      const fw::world::InstanceId a = ids[i], b = ids[j];
      if (world.role(a) != fw::world::Role::Mover && world.role(b) != fw::world::Role::Mover) continue;
      out.push_back({a, b, judge(world.collider(a), world.collider(b))});
    }
  }
  return out;
}

}  // namespace oracle::cgal
