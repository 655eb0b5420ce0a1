// tests/plugin: plug-in ABI versions. The example plug-ins built unchanged against the version 1
// header (tests/plugin/abi1, a copy of include/testbed/collider_plugin.h as version 1 left it) load
// and answer every case exactly as the same sources built against version 2; a version 1 plug-in
// is never handed a hull or a cylinder; the version 2 shape carries a hull's points to the worker.
#include "fw/cases/cases.hpp"
#include "fw/differential/implementation.hpp"
#include "fw/plugin/plugin.hpp"
#include "fw/plugin/plugin_implementation.hpp"

#include "generated_cases.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using fw::cases::Case;
using fw::differential::Outcome;

using plugin_tests::generated;

TEST(PluginAbi, VersionOnePluginsAnswerExactlyAsTheirVersionTwoBuilds) {
  const std::vector<Case> cases = generated(77, 1500);
  const std::pair<const char*, const char*> builds[] = {{CORNER_SAT_ABI1_PLUGIN, CORNER_SAT_PLUGIN},
                                                        {ERICSON_SAT_ABI1_PLUGIN, ERICSON_SAT_PLUGIN}};
  for (const auto& [v1, v2] : builds) {
    SCOPED_TRACE(v1);
    EXPECT_EQ(fw::plugin::Library::open(v1).abiVersion(), 1u);
    EXPECT_EQ(fw::plugin::Library::open(v2).abiVersion(), 2u);
    auto old = fw::plugin::makeImplementation(std::string("plugin:") + v1);
    auto now = fw::plugin::makeImplementation(std::string("plugin:") + v2);
    const auto a = old->answerAll(cases), b = now->answerAll(cases);  // ericson_sat: through its batch entry
    ASSERT_EQ(a.size(), b.size());
    std::size_t answered = 0;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      EXPECT_EQ(a[i].outcome, b[i].outcome) << "case " << i << ": " << fw::cases::formatCase(cases[i]);
      answered += a[i].outcome == Outcome::Collides || a[i].outcome == Outcome::Separate;
    }
    EXPECT_GT(answered, cases.size() / 2);  // the layout really reaches the plug-in (bvh children too)
    // Version 1 has no contact entry point: every contact is unsupported, never a failure.
    EXPECT_FALSE(old->hasContacts());
    for (const auto& c : old->contactsAll(std::span(cases).first(20)))
      EXPECT_EQ(c.answer.outcome, Outcome::Unsupported);
  }
}

TEST(PluginAbi, VersionOnePluginIsNeverHandedAHullOrACylinder) {
  const auto lib = fw::plugin::Library::open(CORNER_SAT_ABI1_PLUGIN);
  // A point at the origin, and the same point inside a hull / a cylinder (types it does not know).
  testbed_shape point{};
  point.type = TESTBED_SHAPE_POINT;
  for (int i = 0; i < 4; ++i) point.world[5 * i] = 1.0f;
  ASSERT_EQ(lib.collide(&point, &point), 1);
  const float corners[] = {-1, -1, -1, 1, -1, -1, 0, 1, -1, 0, 0, 1};
  testbed_shape hull = point, cylinder = point;
  hull.type = TESTBED_SHAPE_HULL;
  hull.points = corners;
  hull.point_count = 4;
  cylinder.type = TESTBED_SHAPE_CYLINDER;
  cylinder.params[5] = 1.0f;
  cylinder.params[6] = 1.0f;
  EXPECT_EQ(lib.collide(&hull, &point), TESTBED_COLLIDE_UNSUPPORTED);
  EXPECT_EQ(lib.collide(&point, &cylinder), TESTBED_COLLIDE_UNSUPPORTED);
  // Also inside a bvh, and through the batch path.
  testbed_shape bvh{};
  bvh.type = TESTBED_SHAPE_BVH;
  bvh.world[0] = bvh.world[5] = bvh.world[10] = bvh.world[15] = 1.0f;
  const testbed_shape children[] = {point, hull};
  bvh.children = children;
  bvh.child_count = 2;
  EXPECT_EQ(lib.collide(&point, &bvh), TESTBED_COLLIDE_UNSUPPORTED);
  const auto ericson = fw::plugin::Library::open(ERICSON_SAT_ABI1_PLUGIN);
  ASSERT_TRUE(ericson.hasBatch());
  const testbed_pair pairs[] = {{&point, &point}, {&hull, &point}, {&point, &point}};
  int answers[3] = {7, 7, 7};
  EXPECT_EQ(ericson.collideBatch(pairs, 3, answers), 0);
  EXPECT_EQ(answers[0], 1);
  EXPECT_EQ(answers[1], TESTBED_COLLIDE_UNSUPPORTED);
  EXPECT_EQ(answers[2], 1);
}

TEST(PluginAbi, HullPointsSurviveTheWireAndACorruptCountIsDropped) {
  testbed_shape bvh{}, hull{};
  bvh.type = TESTBED_SHAPE_BVH;
  bvh.child_count = 1;
  hull.type = TESTBED_SHAPE_HULL;
  hull.point_count = 2;
  const std::vector<float> points{1, 2, 3, 4, 5, 6};
  const auto tree = fw::plugin::CShapeTree::fromWire({bvh, hull}, {1, 0}, points);
  const testbed_shape* h = tree.root()->children;
  ASSERT_EQ(h->point_count, 2u);
  ASSERT_NE(h->points, nullptr);
  EXPECT_EQ(std::vector<float>(h->points, h->points + 6), points);
  const fw::plugin::CShapeTree copy = tree;  // a copy points into its own storage
  EXPECT_NE(copy.root()->children->points, h->points);
  EXPECT_EQ(copy.root()->children->points[5], 6.0f);
  hull.point_count = 3;  // more points than the message holds
  const auto corrupt = fw::plugin::CShapeTree::fromWire({hull}, {0}, points);
  EXPECT_EQ(corrupt.root()->point_count, 0u);
  EXPECT_EQ(corrupt.root()->points, nullptr);
}

}  // namespace
