// Begin / stay / end through motion, teleports and removals on a hand-made scene of unit spheres
// (distances chosen far from touching, so every verdict is plain), the roles' pairings, refused
// moves, and determinism: two runs of the same calls give the same events and state hashes.
#include "world_scenes.hpp"

#include "fw/base/error.hpp"
#include "fw/cases/cases.hpp"
#include "fw/cases/random_scene.hpp"
#include "fw/world/world.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <limits>

namespace {

using fw::world::Contact;
using fw::world::InstanceId;
using fw::world::Role;
using fw::world::StepResult;

glm::mat4 at(float x, float y = 0.0f) { return glm::translate(glm::mat4(1.0f), glm::vec3(x, y, 0.0f)); }

/// A: mover at 0; B: static at 1.5 (touching A); T: trigger at -5; S: static at -6 (touching T);
/// C: mover far away.
fw::world::World fiveSpheres() {
  const auto sphere = fw::collision::Collider::sphere(glm::vec3(0.0f), 1.0f);
  return fw::world::World(world_test::makeScene({{sphere, at(0), Role::Mover},
                                                 {sphere, at(1.5f), Role::Static},
                                                 {sphere, at(-5), Role::Trigger},
                                                 {sphere, at(-6), Role::Static},
                                                 {sphere, at(100), Role::Mover}}));
}
constexpr InstanceId kA = 0, kB = 1, kT = 2, kS = 3, kC = 4;

std::vector<std::pair<InstanceId, InstanceId>> pairsOf(const std::vector<Contact>& cs) {
  std::vector<std::pair<InstanceId, InstanceId>> out;
  for (const Contact& c : cs) out.emplace_back(c.a, c.b);
  return out;
}
using Pairs = std::vector<std::pair<InstanceId, InstanceId>>;

TEST(WorldEvents, BeginStayEndThroughMotionTeleportAndRemoval) {
  fw::world::World w = fiveSpheres();
  StepResult r = w.step();  // A touches B; T touches S, but neither is a mover: no contact
  EXPECT_EQ(pairsOf(r.begin), (Pairs{{kA, kB}}));
  EXPECT_TRUE(r.stay.empty() && r.end.empty());
  EXPECT_FALSE(r.begin[0].trigger);
  const auto ab = r.begin[0].id;

  r = w.step();  // nothing moved: the contact stays, with its id
  ASSERT_EQ(pairsOf(r.stay), (Pairs{{kA, kB}}));
  EXPECT_EQ(r.stay[0].id, ab);
  EXPECT_TRUE(r.begin.empty() && r.end.empty());

  w.setWorld(kA, at(-3.5f));  // A leaves B and touches the trigger
  r = w.step();
  EXPECT_EQ(pairsOf(r.end), (Pairs{{kA, kB}}));
  EXPECT_EQ(r.end[0].id, ab);
  ASSERT_EQ(pairsOf(r.begin), (Pairs{{kA, kT}}));
  EXPECT_TRUE(r.begin[0].trigger);
  const auto at1 = r.begin[0].id;

  w.setWorld(kA, at(-3.4f));  // a small motion: still the same contact
  r = w.step();
  ASSERT_EQ(pairsOf(r.stay), (Pairs{{kA, kT}}));
  EXPECT_EQ(r.stay[0].id, at1);

  w.teleport(kA, at(-3.45f));  // a jump that lands touching T again: the old contact ends, a new one begins
  r = w.step();
  ASSERT_EQ(pairsOf(r.end), (Pairs{{kA, kT}}));
  ASSERT_EQ(pairsOf(r.begin), (Pairs{{kA, kT}}));
  EXPECT_EQ(r.end[0].id, at1);
  EXPECT_NE(r.begin[0].id, at1);
  EXPECT_TRUE(r.stay.empty());
  const auto at2 = r.begin[0].id;

  w.setWorld(kC, at(-4.2f, 1.2f));  // the other mover touches A (mover pair, once) and T
  r = w.step();
  EXPECT_EQ(pairsOf(r.begin), (Pairs{{kA, kC}, {kT, kC}}));
  EXPECT_FALSE(r.begin[0].trigger);
  EXPECT_TRUE(r.begin[1].trigger);
  ASSERT_EQ(pairsOf(r.stay), (Pairs{{kA, kT}}));
  EXPECT_EQ(r.stay[0].id, at2);

  w.remove(kT);  // removal ends its contacts
  r = w.step();
  EXPECT_EQ(pairsOf(r.end), (Pairs{{kA, kT}, {kT, kC}}));
  EXPECT_EQ(r.end[0].id, at2);
  EXPECT_EQ(pairsOf(r.stay), (Pairs{{kA, kC}}));
  EXPECT_FALSE(w.hasCollider(kT));
  EXPECT_EQ(w.colliderCount(), 4u);

  w.teleport(kA, at(50));  // teleported away: its last contact ends
  r = w.step();
  EXPECT_EQ(pairsOf(r.end), (Pairs{{kA, kC}}));
  EXPECT_TRUE(r.begin.empty() && r.stay.empty());
  EXPECT_TRUE(w.contacts().empty());
}

TEST(WorldEvents, StaticsAndTriggersAreNeverTestedAgainstEachOther) {
  fw::world::World w = fiveSpheres();
  w.setWorld(kB, at(-5.5f));  // B now overlaps both T and S
  const StepResult r = w.step();
  for (const Contact& c : r.begin) EXPECT_TRUE(c.a == kA || c.a == kC || c.b == kA || c.b == kC);
  EXPECT_TRUE(r.begin.empty());
}

TEST(WorldEvents, RefusedMovesChangeNothing) {
  fw::world::World w = fiveSpheres();
  (void)w.step();
  const auto hash = w.stateHash();
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(w.setWorld(kA, at(nan)), fw::Error);
  glm::mat4 projective(1.0f);
  projective[0][3] = 0.5f;
  EXPECT_THROW(w.teleport(kA, projective), fw::Error);
  EXPECT_EQ(w.stateHash(), hash);
  EXPECT_THROW(w.setWorld(99, at(0)), fw::Error);
  w.remove(kB);
  EXPECT_THROW(w.remove(kB), fw::Error);
  EXPECT_THROW((void)w.collider(kB), fw::Error);
  EXPECT_EQ(w.find("i2"), std::optional<InstanceId>(kT));
  EXPECT_EQ(w.find("nobody"), std::nullopt);
}

/// A seeded random run: the events and the state hash of every frame.
std::vector<std::uint64_t> randomRun(std::uint64_t seed, std::vector<StepResult>& events) {
  fw::cases::RandomSource draw(seed);
  std::vector<world_test::Item> items;
  for (auto& c : fw::cases::randomScene(300, seed)) {
    items.push_back({std::move(c), glm::mat4(1.0f), draw.chance(0.3) ? Role::Mover : Role::Static});
  }
  fw::world::World w(world_test::makeScene(items));
  std::vector<std::uint64_t> hashes;
  for (int f = 0; f < 40; ++f) {
    events.push_back(w.step());
    hashes.push_back(w.stateHash());
    for (InstanceId id : w.colliders()) {
      if (w.role(id) != Role::Mover) continue;
      const glm::vec3 d(draw.uniform(-0.1, 0.1), draw.uniform(-0.1, 0.1), draw.uniform(-0.1, 0.1));
      const glm::mat4 m = glm::translate(glm::mat4(1.0f), d) * glm::mat4(1.0f);
      if (draw.chance(0.02))
        w.teleport(id, glm::translate(m, glm::vec3(float(f % 3))));
      else if (draw.chance(0.01))
        w.remove(id);
      else
        w.setWorld(id, glm::translate(glm::mat4(1.0f), d * float(f)));
    }
  }
  return hashes;
}

bool sameEvents(const std::vector<StepResult>& x, const std::vector<StepResult>& y) {
  if (x.size() != y.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i].begin != y[i].begin || x[i].stay != y[i].stay || x[i].end != y[i].end) return false;
  }
  return true;
}

TEST(WorldEvents, TwoRunsGiveTheSameEventsAndStateHashes) {
  std::vector<StepResult> e1, e2, e3;
  const auto h1 = randomRun(77, e1), h2 = randomRun(77, e2), h3 = randomRun(78, e3);
  EXPECT_EQ(h1, h2);
  EXPECT_TRUE(sameEvents(e1, e2));
  EXPECT_NE(h1, h3);  // the hash sees the state: another run differs
  std::size_t events = 0;
  for (const auto& r : e1) events += r.begin.size() + r.end.size();
  EXPECT_GT(events, 0u);
}

/// World::bounds of every collider overlapping `box`, in id order: the brute force.
std::vector<InstanceId> overlappingByScan(const fw::world::World& w, const fw::collision::Aabb& box) {
  std::vector<InstanceId> out;
  for (InstanceId id : w.colliders()) {
    if (w.bounds(id).overlaps(box)) out.push_back(id);
  }
  return out;
}

TEST(WorldOverlapping, EqualsTheScanOverBoundsOnRandomMovingScenes) {
  for (const std::uint64_t seed : {5u, 6u, 7u}) {
    fw::cases::RandomSource draw(seed);
    std::vector<world_test::Item> items;
    for (auto& c : fw::cases::randomScene(300, seed)) {
      items.push_back({std::move(c), glm::mat4(1.0f), draw.chance(0.3) ? Role::Mover : Role::Static});
    }
    fw::world::World w(world_test::makeScene(items));
    std::vector<InstanceId> got;
    std::size_t found = 0;
    for (int f = 0; f < 12; ++f) {
      // Queries between steps see moved and removed colliders (the trees refit only at the step).
      for (int q = 0; q < 20; ++q) {
        const glm::vec3 c(draw.uniform(-12, 12), draw.uniform(-12, 12), draw.uniform(-12, 12));
        const float h = static_cast<float>(draw.uniform(0.0, 4.0));
        const fw::collision::Aabb box{c - h, c + h};
        w.overlapping(box, got);
        const std::vector<InstanceId> want = overlappingByScan(w, box);
        ASSERT_EQ(got, want) << "seed " << seed << " frame " << f << " query " << q;
        found += want.size();
      }
      for (InstanceId id : w.colliders()) {
        if (draw.chance(0.05)) {
          w.remove(id);
        } else if (draw.chance(0.3)) {
          const glm::vec3 d(draw.uniform(-2, 2), draw.uniform(-2, 2), draw.uniform(-2, 2));
          w.setWorld(id, glm::translate(glm::mat4(1.0f), d));
        }
      }
      if (f % 2 == 1) (void)w.step();
    }
    EXPECT_GT(found, 100u) << "seed " << seed;  // the queries met colliders
  }
}

}  // namespace
