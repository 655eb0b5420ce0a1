// oracle::cgal::checkStep, the live check of a step's verdicts: a planted wrong verdict (a contact
// taken out, a contact put in) is reported exactly, as that pair with both verdicts; on seeded random
// moving scenes the step's own verdicts give no disagreement, with enough pairs judged that the
// check is not vacuous.
#include "world_scenes.hpp"

#include "fw/cases/cases.hpp"
#include "fw/cases/random_scene.hpp"
#include "fw/world/world.hpp"
#include "oracle/cgal/live_check.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <vector>

namespace {

using fw::collision::Collider;
using fw::world::Contact;
using fw::world::Role;

glm::mat4 at(glm::vec3 p) { return glm::translate(glm::mat4(1.0f), p); }

/// A mover sphere deep in box 0, near the corner of box 1 (bounds overlap, shapes clearly apart), and
/// far from box 2; a trigger it sits in (3).
fw::world::World plantedScene() {
  const Collider box = Collider::aabb({-1, -1, -1}, {1, 1, 1});
  std::vector<world_test::Item> items = {
      {box, at({0, 0, 0})},
      {box, at({2.5f, 2.5f, 2.5f})},
      {box, at({10, 0, 0})},
      {Collider::sphere({0, 0, 0}, 2.0f), at({1, 1, 1}), Role::Trigger},
      {Collider::sphere({0, 0, 0}, 0.5f), at({1.2f, 1.2f, 1.2f}), Role::Mover},
  };
  fw::world::World w(world_test::makeScene(items));
  (void)w.step();
  return w;
}

/// The check found exactly one disagreement: pair (a, b), the step saying `inContact`, the oracle
/// the opposite outside its band.
void expectOnly(const oracle::cgal::LiveCheck& check, fw::world::InstanceId a, fw::world::InstanceId b,
                bool inContact) {
  ASSERT_EQ(check.disagreements.size(), 1u);
  const oracle::cgal::Disagreement& d = check.disagreements[0];
  EXPECT_EQ(d.a, a);
  EXPECT_EQ(d.b, b);
  EXPECT_EQ(d.world, inContact);
  EXPECT_EQ(d.oracle.collides, !inContact);
  EXPECT_FALSE(d.oracle.inBand);
}

TEST(LiveCheck, TheStepsOwnVerdictsAgreeWithTheOracle) {
  const fw::world::World w = plantedScene();
  const oracle::cgal::LiveCheck check = oracle::cgal::checkStep(w);
  EXPECT_TRUE(check.disagreements.empty());
  // Judged: the box it is in, the box whose bounds it meets, the trigger; not the far box.
  EXPECT_EQ(check.judged, 3u);
  ASSERT_EQ(w.contacts().size(), 2u);
}

TEST(LiveCheck, AContactTakenOutIsReportedAsThatPair) {
  const fw::world::World w = plantedScene();
  std::vector<Contact> planted(w.contacts().begin(), w.contacts().end());
  const auto missing = std::find_if(planted.begin(), planted.end(), [](const Contact& c) { return c.a == 0; });
  ASSERT_NE(missing, planted.end());
  planted.erase(missing);
  expectOnly(oracle::cgal::checkStep(w, planted), 0, 4, false);
}

TEST(LiveCheck, AContactPutInIsReportedAsThatPair) {
  const fw::world::World w = plantedScene();
  std::vector<Contact> planted(w.contacts().begin(), w.contacts().end());
  Contact wrong;
  wrong.a = 1;
  wrong.b = 4;
  planted.push_back(wrong);
  std::sort(planted.begin(), planted.end(),
            [](const Contact& x, const Contact& y) { return x.a != y.a ? x.a < y.a : x.b < y.b; });
  expectOnly(oracle::cgal::checkStep(w, planted), 1, 4, true);
}

TEST(LiveCheck, RandomMovingScenesGiveNoDisagreement) {
  std::size_t judged = 0, touching = 0;
  for (std::uint64_t seed = 2301; seed <= 2303; ++seed) {
    fw::cases::RandomSource draw(seed, fw::cases::RandomSource::Resolution::Bits53);
    std::vector<world_test::Item> items;
    for (Collider& c : fw::cases::randomScene(150, seed)) {
      const double r = draw.unit();
      items.push_back({std::move(c), glm::mat4(1.0f), r < 0.1 ? Role::Mover : r < 0.2 ? Role::Trigger : Role::Static});
    }
    fw::world::World w(world_test::makeScene(items));
    std::vector<glm::vec3> offset(items.size(), glm::vec3(0.0f));
    for (int frame = 0; frame < 20; ++frame) {
      (void)w.step();
      const oracle::cgal::LiveCheck check = oracle::cgal::checkStep(w);
      ASSERT_TRUE(check.disagreements.empty()) << "seed " << seed << ", frame " << frame << ": pair "
                                               << check.disagreements[0].a << ", " << check.disagreements[0].b;
      judged += check.judged;
      touching += w.contacts().size();
      for (fw::world::InstanceId id : w.colliders()) {
        if (w.role(id) != Role::Mover) continue;
        offset[id] += glm::vec3(draw.uniform(-0.1, 0.1), draw.uniform(-0.1, 0.1), draw.uniform(-0.1, 0.1));
        w.setWorld(id, at(offset[id]));
      }
    }
  }
  // Hit-rate bound: the scenes had contacts, and more candidates than contacts.
  EXPECT_GT(touching, 50u);
  EXPECT_GT(judged, touching);
}

}  // namespace
