// fillWorldRows against the World it copies (ids, names, types, roles, bounds from the World's own
// accessors; contact counts and rows from brute force over the step's events) and one row against
// the analytic bounds of a known sphere; the wireframe switches survive a refill.
#include "world_scenes.hpp"

#include "fw/ui/panel_rows.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <map>

namespace {

using namespace fw;
using collision::Collider;
using scene::InstanceRole;

glm::mat4 at(glm::vec3 p) { return glm::translate(glm::mat4(1.0f), p); }

/// A mover sphere (r 1 at x = 3) overlapping a rotated static box; a trigger far away; a static
/// capsule touching nothing.
std::vector<world_test::Item> items() {
  return {{Collider::sphere({0, 0, 0}, 1.0f), at({3, 0, 0}), InstanceRole::Mover},
          {Collider::obb({-1, -1, -1}, {1, 1, 1}), glm::rotate(at({1.5f, 0, 0}), 0.4f, glm::vec3(0, 0, 1)),
           InstanceRole::Static},
          {Collider::aabb({-1, -1, -1}, {1, 1, 1}), at({20, 0, 0}), InstanceRole::Trigger},
          {Collider::capsule({0, -1, 0}, {0, 1, 0}, 0.5f), at({0, 0, -10}), InstanceRole::Static}};
}

TEST(PanelRows, RowsCopyTheWorldAndItsStep) {
  world::World world(world_test::makeScene(items()));
  const world::StepResult first = world.step();
  ui::PanelData data;
  const debug::Palette palette;
  ui::fillWorldRows(data, world, first, palette);

  EXPECT_EQ(data.frame, world.frame());
  const std::vector<world::InstanceId> ids = world.colliders();
  ASSERT_EQ(data.colliders.size(), ids.size());
  std::map<world::InstanceId, std::uint32_t> count;  // brute force over the step's events
  for (const auto* events : {&first.begin, &first.stay}) {
    for (const world::Contact& c : *events) ++count[c.a], ++count[c.b];
  }
  for (std::size_t k = 0; k < ids.size(); ++k) {
    const ui::ColliderRow& row = data.colliders[k];
    EXPECT_EQ(row.id, ids[k]);
    EXPECT_EQ(row.name, world.name(ids[k]));
    EXPECT_EQ(row.type, world.collider(ids[k]).type);
    EXPECT_EQ(row.role, world.role(ids[k]));
    EXPECT_EQ(row.bounds.min, world.bounds(ids[k]).min);
    EXPECT_EQ(row.bounds.max, world.bounds(ids[k]).max);
    EXPECT_EQ(row.contacts, count[ids[k]]);
    EXPECT_EQ(row.rgba8, count[ids[k]] > 0 ? palette.contact : palette.free);
    EXPECT_TRUE(row.wireframe);
  }
  // The sphere, analytically: centre (3, 0, 0), radius 1 (float bounds rounded outward).
  const ui::ColliderRow& sphere = data.colliders[0];
  EXPECT_EQ(sphere.name, "i0");
  EXPECT_EQ(sphere.type, collision::ShapeType::Sphere);
  EXPECT_EQ(sphere.role, InstanceRole::Mover);
  for (int axis = 0; axis < 3; ++axis) {
    const float centre = axis == 0 ? 3.0f : 0.0f;
    EXPECT_NEAR(sphere.bounds.min[axis], centre - 1.0f, 1e-5f) << axis;
    EXPECT_NEAR(sphere.bounds.max[axis], centre + 1.0f, 1e-5f) << axis;
    EXPECT_LE(sphere.bounds.min[axis], centre - 1.0f);
    EXPECT_GE(sphere.bounds.max[axis], centre + 1.0f);
  }
  // The sphere reaches x = 2; the box rotated 0.4 about z from x = 1.5 reaches past x = 2.5: one contact.
  ASSERT_EQ(data.contacts.size(), 1u);
  EXPECT_EQ(data.contacts[0].a, 0u);
  EXPECT_EQ(data.contacts[0].b, 1u);
  EXPECT_TRUE(data.contacts[0].began);
  EXPECT_EQ(data.contacts[0].pair, first.begin.at(0).id);
  EXPECT_EQ(data.colliders[2].contacts, 0u);
  EXPECT_EQ(data.colliders[3].contacts, 0u);

  // The next step: the same contact stays; a switched-off wireframe stays off.
  data.colliders[1].wireframe = false;
  const world::StepResult second = world.step();
  ui::fillWorldRows(data, world, second, palette);
  ASSERT_EQ(data.contacts.size(), 1u);
  EXPECT_FALSE(data.contacts[0].began);
  EXPECT_EQ(data.contacts[0].pair, first.begin.at(0).id);
  EXPECT_FALSE(data.colliders[1].wireframe);
  EXPECT_TRUE(data.colliders[0].wireframe);

  // Removed: its row goes, the contact's end leaves the table.
  world.remove(1);
  ui::fillWorldRows(data, world, world.step(), palette);
  ASSERT_EQ(data.colliders.size(), ids.size() - 1);
  EXPECT_EQ(data.colliders[1].id, 2u);
  EXPECT_TRUE(data.contacts.empty());
  EXPECT_EQ(data.colliders[0].rgba8, palette.free);
}

}  // namespace
