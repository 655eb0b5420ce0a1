// The step's contacts against a brute force over every pair of the world's colliders, each judged
// by the exact oracle (oracle::cgal; pairs in its band are left out of the comparison), on seeded
// random moving scenes (fw::cases::randomScene, a quarter movers and a tenth triggers), with small
// random motion and a few teleports every frame. Sizes 1 to 500 run 100 frames; 2,000 runs 20,
// so that the oracle's brute force (O(n^2) bounds tests) stays within a few seconds.
#include "world_scenes.hpp"

#include "fw/cases/cases.hpp"
#include "fw/cases/random_scene.hpp"
#include "fw/world/world.hpp"
#include "oracle/cgal/oracle.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <set>
#include <utility>

namespace {

using fw::world::Contact;
using fw::world::InstanceId;
using fw::world::Role;
using PairSet = std::set<std::pair<InstanceId, InstanceId>>;

/// The random scene of `count` objects as a world: each object is a model's collider (placed at
/// identity), roles drawn from `draw`.
struct MovingScene {
  std::vector<world_test::Item> items;
  double half = 1.0;  // the half side of the cube the objects are spread in
};

MovingScene movingScene(std::size_t count, std::uint64_t seed, fw::cases::RandomSource& draw) {
  MovingScene s;
  for (fw::collision::Collider& c : fw::cases::randomScene(count, seed)) {
    const double r = draw.unit();
    const Role role = r < 0.25 ? Role::Mover : r < 0.35 ? Role::Trigger : Role::Static;
    s.items.push_back({std::move(c), glm::mat4(1.0f), role});
  }
  s.half = 0.5 * std::cbrt(static_cast<double>(std::max<std::size_t>(count, 1)) * 4.0);
  return s;
}

/// Whether the step tests the pair at all: one of them is a mover.
bool tested(Role a, Role b) { return a == Role::Mover || b == Role::Mover; }

/// Every tested pair whose (padded) bounds overlap, judged exactly; pairs in the band go to `band`.
PairSet bruteForce(const fw::world::World& w, PairSet& band) {
  PairSet out;
  const std::vector<InstanceId> ids = w.colliders();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    for (std::size_t j = i + 1; j < ids.size(); ++j) {
      const InstanceId a = ids[i], b = ids[j];
      if (!tested(w.role(a), w.role(b))) continue;
      // A cheap pre-test by the collision module's outward-rounded bounds, padded: the exact
      // shapes lie inside them (tests/collision checks that), so no colliding pair is skipped.
      auto ba = fw::collision::worldBounds(w.collider(a)), bb = fw::collision::worldBounds(w.collider(b));
      const glm::vec3 pad = 1e-3f * (ba.max - ba.min + bb.max - bb.min) + 1e-6f;
      ba.min -= pad, ba.max += pad;
      if (!ba.overlaps(bb)) continue;
      const oracle::cgal::Verdict v = oracle::cgal::judge(w.collider(a), w.collider(b));
      if (v.inBand)
        band.insert({a, b});
      else if (v.collides)
        out.insert({a, b});
    }
  }
  return out;
}

/// Small random motion for every mover, a teleport for about one in fifty; a few triggers move too.
void moveAll(fw::world::World& w, const MovingScene& s, std::vector<glm::vec3>& offset, fw::cases::RandomSource& draw) {
  for (InstanceId id : w.colliders()) {
    if (w.role(id) == Role::Static) continue;
    if (w.role(id) == Role::Trigger && !draw.chance(0.05)) continue;
    glm::vec3& o = offset[id];
    if (draw.chance(0.02)) {
      o = glm::vec3(draw.uniform(-s.half, s.half), draw.uniform(-s.half, s.half), draw.uniform(-s.half, s.half));
      w.teleport(id, glm::translate(glm::mat4(1.0f), o));
    } else {
      o += glm::vec3(draw.uniform(-0.05, 0.05), draw.uniform(-0.05, 0.05), draw.uniform(-0.05, 0.05));
      w.setWorld(id, glm::translate(glm::mat4(1.0f), o));
    }
  }
}

PairSet asSet(std::span<const Contact> cs) {
  PairSet out;
  for (const Contact& c : cs) out.insert({c.a, c.b});
  return out;
}

void runScene(std::size_t count, int frames, std::uint64_t seed) {
  fw::cases::RandomSource draw(seed, fw::cases::RandomSource::Resolution::Bits53);
  const MovingScene s = movingScene(count, seed, draw);
  fw::world::World w(world_test::makeScene(s.items));
  std::vector<glm::vec3> offset(count, glm::vec3(0.0f));
  std::size_t compared = 0;
  for (int f = 0; f < frames; ++f) {
    const std::vector<Contact> before(w.contacts().begin(), w.contacts().end());
    const fw::world::StepResult r = w.step();
    PairSet band;
    PairSet want = bruteForce(w, band);
    PairSet got = asSet(w.contacts());
    for (const auto& p : band) got.erase(p);
    ASSERT_EQ(got, want) << count << " colliders, frame " << f;
    compared += want.size();
    // The events partition the contacts: stay and begin are now, stay and end (teleports aside) were before.
    PairSet now = asSet(r.stay), old = asSet(r.stay);
    for (const Contact& c : r.begin) now.insert({c.a, c.b});
    for (const Contact& c : r.end) old.insert({c.a, c.b});
    EXPECT_EQ(now, asSet(w.contacts()));
    EXPECT_EQ(old, asSet(before));
    for (const Contact& c : w.contacts()) {
      EXPECT_LT(c.a, c.b);
      EXPECT_EQ(c.trigger, w.role(c.a) == Role::Trigger || w.role(c.b) == Role::Trigger);
    }
    moveAll(w, s, offset, draw);
  }
  if (count >= 100) {
    EXPECT_GT(compared, 0u) << "the scene never had a contact: the test would prove nothing";
  }
}

TEST(WorldStep, ContactsEqualOracleBruteForceOnRandomMovingScenes) {
  const std::vector<std::pair<std::size_t, int>> runs = {{1, 100},   {2, 100},   {10, 100},
                                                         {100, 100}, {500, 100}, {2000, 20}};
  std::uint64_t seed = 2100;
  for (const auto& [count, frames] : runs) runScene(count, frames, ++seed);
}

}  // namespace
