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
  const std::vector<InstanceId> ids = world.colliders();
  std::vector<fw::collision::Aabb> bounds;
  bounds.reserve(ids.size());
  for (InstanceId id : ids) bounds.push_back(world.bounds(id));
  std::vector<Pair> out;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (world.role(ids[i]) != fw::world::Role::Mover) continue;
    for (std::size_t j = 0; j < ids.size(); ++j) {
      if (j == i || !bounds[i].overlaps(bounds[j])) continue;
      // A pair of movers is visited from both ends: kept from the smaller one.
      if (world.role(ids[j]) == fw::world::Role::Mover && j < i) continue;
      out.emplace_back(std::min(ids[i], ids[j]), std::max(ids[i], ids[j]));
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

}  // namespace oracle::cgal
