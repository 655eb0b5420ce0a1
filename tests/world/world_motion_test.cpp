// fw::world::moveAndSlide: scripted walks of a sphere, a capsule and a box into and along
// axis-aligned and rotated walls, judged after every step by the exact oracle (oracle::cgal: the
// mover overlaps no obstacle's interior; contact within the band is allowed) and against analytic
// end positions (the wall plane minus the radius, the projection of the pushed position onto the
// wall); triggers are reported by the step and never block; 200 random obstacles and 300 random
// moves never leave the mover inside one.
#include "world_scenes.hpp"

#include "fw/cases/cases.hpp"
#include "fw/cases/random_scene.hpp"
#include "fw/world/motion.hpp"
#include "fw/world/world.hpp"
#include "oracle/cgal/oracle.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace {

using fw::collision::Collider;
using fw::world::InstanceId;
using fw::world::Role;

constexpr double kTolerance = 1e-4;  // the moves' bisection tolerance (MoveOptions' default)

glm::mat4 at(glm::vec3 p) { return glm::translate(glm::mat4(1.0f), p); }

/// The obstacles whose interior the mover overlaps by the exact oracle (outside its band), with the
/// oracle's verdict in words; triggers are not obstacles.
std::string insideObstacles(const fw::world::World& w, InstanceId mover) {
  std::string out;
  const fw::collision::Aabb mb = w.bounds(mover);
  for (InstanceId id : w.colliders()) {
    if (id == mover || w.role(id) == Role::Trigger) continue;
    fw::collision::Aabb b = w.bounds(id);
    const glm::vec3 pad = 1e-3f * (b.max - b.min + mb.max - mb.min) + 1e-6f;
    b.min -= pad, b.max += pad;
    if (!b.overlaps(mb)) continue;
    const oracle::cgal::Verdict v = oracle::cgal::judge(w.collider(mover), w.collider(id));
    if (v.collides && !v.inBand) out += " " + w.name(id);
  }
  return out;
}

/// A world of obstacles (static unless given) and one mover, the last instance.
struct Walk {
  fw::world::World world;
  InstanceId mover;
  glm::mat4 moverWorld;

  Walk(std::vector<world_test::Item> items, const Collider& moverShape, glm::vec3 start)
      : world(scene(std::move(items), moverShape, start)),
        mover(static_cast<InstanceId>(world.instanceCount() - 1)),
        moverWorld(at(start)) {}

  static fw::scene::Scene scene(std::vector<world_test::Item> items, const Collider& moverShape, glm::vec3 start) {
    items.push_back({moverShape, at(start), Role::Mover});
    return world_test::makeScene(items);
  }
  /// `steps` moves by `step` each, every one checked by the oracle; the last move's result.
  fw::world::MoveResult walk(glm::vec3 step, int steps) {
    fw::world::MoveResult r;
    for (int k = 0; k < steps; ++k) {
      r = fw::world::moveAndSlide(world, mover, moverWorld, step);
      moverWorld = r.world;
      (void)world.step();
      const std::string inside = insideObstacles(world, mover);
      EXPECT_TRUE(inside.empty()) << "after step " << k << " the mover is inside:" << inside;
      EXPECT_TRUE(r.startInside.empty());
    }
    return r;
  }
  [[nodiscard]] glm::vec3 position() const { return glm::vec3(moverWorld[3]); }
};

/// An axis-aligned wall filling x in [x0, x0 + 1], |y|, |z| <= 20.
world_test::Item wallX(float x0) { return {Collider::aabb({x0, -20, -20}, {x0 + 1, 20, 20})}; }

TEST(MoveAndSlide, SphereStopsAtAnAxisAlignedWallWithinTheTolerance) {
  Walk w({wallX(2.0f)}, Collider::sphere({0, 0, 0}, 0.5f), {0, 0, 0});
  const fw::world::MoveResult r = w.walk({0.25f, 0, 0}, 12);
  ASSERT_FALSE(r.hits.empty());
  EXPECT_EQ(r.hits.back().id, 0u);
  // Free means apart by the robust test, exact outside the band: the centre is within the
  // tolerance before the plane x = 2 - r, or at most the band beyond it.
  EXPECT_NEAR(w.position().x, 1.5, kTolerance + 1e-4);
  EXPECT_LT(w.position().x, 1.5 + 1e-4);
  EXPECT_NEAR(r.hits.back().normal.x, -1.0, 1e-9);
}

TEST(MoveAndSlide, CapsulePushedDiagonallySlidesAlongTheWall) {
  Walk w({wallX(2.0f)}, Collider::capsule({0, -0.5f, 0}, {0, 0.5f, 0}, 0.3f), {0, 0, 0});
  (void)w.walk({0.2f, 0, 0.2f}, 20);
  // x stops at the wall plane minus the radius; z, along the wall, takes the whole push.
  EXPECT_NEAR(w.position().x, 1.7, kTolerance + 1e-4);
  EXPECT_NEAR(w.position().z, 4.0, 1e-4);
  EXPECT_NEAR(w.position().y, 0.0, 1e-6);
}

TEST(MoveAndSlide, SphereSlidesToTheProjectionOntoARotatedWall) {
  // An obb wall whose face x = 0 (local) is turned 30 degrees about y, so its outward normal n is
  // the local -x turned. Pushed along +x, the sphere ends on the plane at distance r from the face,
  // at the projection of its pushed centre onto that plane (each slide removes only the normal part).
  const glm::mat4 rot = glm::rotate(at({3, 0, 0}), glm::radians(30.0f), glm::vec3(0, 1, 0));
  Walk w({{Collider::obb({0, -20, -20}, {1, 20, 20}), rot}}, Collider::sphere({0, 0, 0}, 0.5f), {0, 0, 0});
  (void)w.walk({0.25f, 0, 0}, 16);
  const glm::dvec3 n = glm::normalize(glm::dvec3(glm::dmat3(glm::dmat4(rot)) * glm::dvec3(-1, 0, 0)));
  const glm::dvec3 face(3, 0, 0);
  const glm::dvec3 pushed(4, 0, 0);
  const glm::dvec3 expected = pushed - (glm::dot(pushed - face, n) - 0.5) * n;
  EXPECT_NEAR(glm::length(glm::dvec3(w.position()) - expected), 0.0, 2 * kTolerance + 1e-4);
  EXPECT_GT(std::abs(w.position().z), 0.5f) << "it did not slide";
}

TEST(MoveAndSlide, BoxStopsInACornerOfTwoWalls) {
  const world_test::Item wallZ{Collider::aabb({-20, -20, 2}, {20, 20, 3})};
  Walk w({wallX(2.0f), wallZ}, Collider::obb({-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}), {0, 0, 0});
  const fw::world::MoveResult r = w.walk({0.3f, 0, 0.2f}, 20);
  EXPECT_NEAR(w.position().x, 1.5, kTolerance + 1e-4);
  EXPECT_NEAR(w.position().z, 1.5, kTolerance + 1e-4);
  EXPECT_FALSE(r.hits.empty());
}

TEST(MoveAndSlide, TriggersAreReportedAndNeverBlock) {
  // A trigger region across the path, then a wall: the mover passes the trigger whole, the step
  // reports the trigger contact while it is inside, and the wall stops it.
  world_test::Item trigger{Collider::aabb({1, -1, -1}, {2, 1, 1}), glm::mat4(1.0f), Role::Trigger};
  Walk w({trigger, wallX(4.0f)}, Collider::sphere({0, 0, 0}, 0.25f), {0, 0, 0});
  bool reported = false;
  for (int k = 0; k < 20; ++k) {
    const fw::world::MoveResult r = fw::world::moveAndSlide(w.world, w.mover, w.moverWorld, {0.25f, 0, 0});
    w.moverWorld = r.world;
    (void)w.world.step();
    for (const fw::world::Contact& c : w.world.contacts()) {
      if (c.a == 0 && c.b == w.mover) reported = reported || c.trigger;
    }
    for (const fw::world::MoveHit& h : r.hits) EXPECT_NE(h.id, 0u) << "the trigger blocked";
  }
  EXPECT_TRUE(reported);
  EXPECT_NEAR(w.position().x, 3.75, kTolerance + 1e-4);
}

TEST(MoveAndSlide, AMoverStartedInsideWalksOut) {
  Walk w({{Collider::aabb({-1, -1, -1}, {1, 1, 1})}}, Collider::sphere({0, 0, 0}, 0.25f), {0.5f, 0, 0});
  const fw::world::MoveResult r = fw::world::moveAndSlide(w.world, w.mover, w.moverWorld, {3, 0, 0});
  ASSERT_EQ(r.startInside.size(), 1u);
  EXPECT_FLOAT_EQ(glm::vec3(r.world[3]).x, 3.5f);
}

TEST(MoveAndSlide, BadArgumentsAreRefused) {
  Walk w({wallX(2.0f)}, Collider::sphere({0, 0, 0}, 0.5f), {0, 0, 0});
  const float nan = std::nanf("");
  EXPECT_THROW((void)fw::world::moveAndSlide(w.world, w.mover, w.moverWorld, {nan, 0, 0}), std::exception);
  fw::world::MoveOptions bad;
  bad.tolerance = 0.0;
  EXPECT_THROW((void)fw::world::moveAndSlide(w.world, w.mover, w.moverWorld, {1, 0, 0}, bad), std::exception);
  EXPECT_THROW((void)fw::world::moveAndSlide(w.world, 99, w.moverWorld, {1, 0, 0}), std::exception);
}

TEST(MoveAndSlide, ARefusedTrialLeavesTheMoverAtItsStart) {
  // The end of the step leaves the float range (2e38 + 3e38): World::setWorld refuses that trial.
  Walk w({wallX(2.0f)}, Collider::sphere({0, 0, 0}, 0.5f), {2e38f, 0, 0});
  const glm::mat4 before = w.world.collider(w.mover).world;
  EXPECT_THROW((void)fw::world::moveAndSlide(w.world, w.mover, w.moverWorld, {3e38f, 0, 0}), std::exception);
  EXPECT_EQ(w.world.collider(w.mover).world, before);
}

/// Random walks of `moverShape` among 200 random obstacles (a tenth of them triggers; the huge ones left out): after
/// every move the oracle finds it inside none, and a second run gives the same matrices.
void randomWalk(const Collider& moverShape, int moves, std::uint64_t seed) {
  fw::cases::RandomSource draw(seed, fw::cases::RandomSource::Resolution::Bits53);
  std::vector<world_test::Item> items;
  for (Collider& c : fw::cases::randomScene(240, seed)) {
    if (items.size() == 200) break;
    // The scene's rare huge objects (ten times the usual size) fill the whole cube: left out, so
    // that there is free room to walk in.
    const fw::collision::Aabb b = fw::collision::worldBounds(c);
    if (glm::length(b.max - b.min) > 6.0f) continue;
    items.push_back({std::move(c), glm::mat4(1.0f), draw.chance(0.1) ? Role::Trigger : Role::Static});
  }
  const double half = 0.5 * std::cbrt(200.0 * 4.0);
  // A free start: the first drawn position where the oracle finds the mover inside nothing.
  glm::vec3 start(0.0f);
  int tries = 0;
  for (; tries < 1000; ++tries) {
    start = glm::vec3(draw.uniform(-half, half), draw.uniform(-half, half), draw.uniform(-half, half));
    Walk probe(items, moverShape, start);
    const bool robustFree =
        fw::world::moveAndSlide(probe.world, probe.mover, probe.moverWorld, glm::vec3(0.0f)).startInside.empty();
    if (robustFree && insideObstacles(probe.world, probe.mover).empty()) break;
  }
  ASSERT_LT(tries, 1000) << "no free start found";
  // Each move heads for a target (a new one every ten moves) by up to one unit, so that the walk
  // crosses the scene instead of drifting out of it.
  std::vector<glm::dvec3> targets;
  std::vector<double> lengths;
  for (int k = 0; k < moves; ++k) {
    if (k % 10 == 0)
      targets.emplace_back(draw.uniform(-half, half), draw.uniform(-half, half), draw.uniform(-half, half));
    lengths.push_back(draw.uniform(0.0, 1.0));
  }
  std::vector<glm::mat4> first;
  std::size_t blocked = 0;
  for (int run = 0; run < 2; ++run) {
    Walk w(items, moverShape, start);
    for (int k = 0; k < moves; ++k) {
      const glm::dvec3 toward = targets[static_cast<std::size_t>(k / 10)] - glm::dvec3(w.position());
      const glm::vec3 step(glm::length(toward) > 0.0 ? toward * (lengths[k] / glm::length(toward)) : toward);
      const fw::world::MoveResult r = fw::world::moveAndSlide(w.world, w.mover, w.moverWorld, step);
      w.moverWorld = r.world;
      if (run == 1) {
        ASSERT_EQ(r.world, first[k]) << "move " << k << " differs between two runs";
        continue;
      }
      first.push_back(r.world);
      blocked += r.hits.empty() ? 0 : 1;
      ASSERT_TRUE(r.startInside.empty()) << "move " << k << " started inside";
      const std::string inside = insideObstacles(w.world, w.mover);
      ASSERT_TRUE(inside.empty()) << "after move " << k << " the mover is inside:" << inside;
    }
  }
  // Hit-rate bound: a walk that never met an obstacle would prove nothing.
  EXPECT_GT(blocked, static_cast<std::size_t>(moves) / 5) << blocked << " of " << moves << " moves blocked";
}

TEST(MoveAndSlide, RandomWalksAmongRandomObstaclesNeverEndInside) {
  randomWalk(Collider::capsule({0, -0.4f, 0}, {0, 0.4f, 0}, 0.25f), 300, 2201);
  randomWalk(Collider::sphere({0, 0, 0}, 0.3f), 100, 2202);
  randomWalk(Collider::obb({-0.3f, -0.2f, -0.25f}, {0.3f, 0.2f, 0.25f}), 100, 2203);
}

}  // namespace
