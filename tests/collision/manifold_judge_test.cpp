// oracle::cgal::judgeManifold, the judge of `collide --contacts --manifold`: robust's manifold of a
// box resting on a box (4 points) and of a ball on a box (1 point) passes every rule, and each rule
// catches a manifold broken on purpose by more than its 2 delta: a point lifted off its shape, a
// depth that no longer matches its pair's gap, a deepest point shallower than the contact, a
// repeated pair, and a count the contact does not allow. And the manifolds the judge first found
// wrong (`collide --contacts --manifold`): flat and rank-one boxes whose clipped face missed the
// contact's deepest point.
#include "fw/collision/collider.hpp"
#include "fw/collision/contact.hpp"
#include "oracle/cgal/contact.hpp"
#include "oracle/cgal/manifold.hpp"

#include "contact_checks.hpp"
#include "fw/cases/cases.hpp"
#include "fw/cases/exact_scale.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <string>

namespace {

using fw::collision::Collider;
using fw::collision::Manifold;
using fw::collision::PlacedCollider;

struct Pair {
  Collider a, b;
  Manifold m;
  double delta = 0.0;
};

Pair judged(const Collider& a, const Collider& b) {
  return {a, b, fw::collision::contactManifold(PlacedCollider::place(a), PlacedCollider::place(b)),
          oracle::cgal::judge(a, b).delta};
}

/// A unit box resting 0.1 deep on a wide one: a face contact.
Pair restingBoxes() {
  return judged(
      Collider::obb({-2, -2, -1}, {2, 2, 0}),
      Collider::obb({-0.5f, -0.5f, -0.1f}, {0.5f, 0.5f, 0.9f}, glm::rotate(glm::mat4(1.0f), 0.3f, glm::vec3(0, 0, 1))));
}

std::string rule(const Pair& p, const Manifold& m) { return oracle::cgal::judgeManifold(p.a, p.b, m, p.delta).rule; }

TEST(ManifoldJudge, RobustsManifoldsPassEveryRule) {
  const Pair boxes = restingBoxes();
  ASSERT_EQ(boxes.m.count, 4);
  const oracle::cgal::ManifoldJudgement j = oracle::cgal::judgeManifold(boxes.a, boxes.b, boxes.m, boxes.delta);
  EXPECT_FALSE(j.wrong) << j.rule;
  EXPECT_LE(j.worst, 2.0);
  EXPECT_EQ(j.unjudgedPoints, 0);
  const Pair ball = judged(Collider::aabb({-1, -1, -1}, {1, 1, 1}), Collider::sphere({0.5f, 0, 1.5f}, 0.75f));
  ASSERT_EQ(ball.m.count, 1);
  EXPECT_FALSE(oracle::cgal::judgeManifold(ball.a, ball.b, ball.m, ball.delta).wrong);
  const Pair apart = judged(Collider::aabb({-1, -1, -1}, {1, 1, 1}), Collider::sphere({0, 0, 3}, 0.5f));
  ASSERT_EQ(apart.m.count, 0);
  EXPECT_FALSE(oracle::cgal::judgeManifold(apart.a, apart.b, apart.m, apart.delta).wrong);
}

TEST(ManifoldJudge, EachRuleCatchesAManifoldBrokenBeyondTheBand) {
  const Pair p = restingBoxes();
  const glm::dvec3 up = p.m.contact.normal;  // a -> b: out of a, into b
  const double step = 10.0 * p.delta;

  Manifold lifted = p.m;  // point_a and point_b both moved 10 delta out of a: point_a leaves a
  lifted.points[1].pointA += step * up;
  lifted.points[1].pointB += step * up;
  EXPECT_EQ(rule(p, lifted), "surfaces");

  Manifold gap = p.m;  // the depth no longer the pair's distance along the normal
  gap.points[2].depth += step;
  EXPECT_EQ(rule(p, gap), "gap");

  Manifold negative = p.m;
  negative.points[0].depth = -negative.points[0].depth;
  EXPECT_EQ(rule(p, negative), "gap");

  Manifold shallow = p.m;  // every point fine, but the contact says deeper than any of them
  shallow.contact.depth += step;
  EXPECT_EQ(rule(p, shallow), "deepest");

  Manifold repeated = p.m;
  repeated.points[3] = repeated.points[0];
  EXPECT_EQ(rule(p, repeated), "distinct");

  Manifold none = p.m;  // colliding, but no point
  none.count = 0;
  EXPECT_EQ(rule(p, none), "count");
  Manifold five = p.m;
  five.count = 5;
  EXPECT_EQ(rule(p, five), "count");
  const Pair apart = judged(Collider::aabb({-1, -1, -1}, {1, 1, 1}), Collider::sphere({0, 0, 3}, 0.5f));
  Manifold ghost = apart.m;  // separated, yet a point
  ghost.count = 1;
  EXPECT_EQ(rule(apart, ghost), "count");
}

// Shrunk from `collide --generate 20000 --seed 77 --contacts --manifold --oracle cgal` (5 cases of the
// singular and tiny_scale families) and a rank-one obb under a sheared aabb (--generate 600 --seed 31):
// each manifold's deepest point was 0 to 0.05 of the contact's depth (up to 25,000 delta short).
TEST(ManifoldJudge, RecordedFlatAndRankOneBoxesKeepTheContactsDeepestPoint) {
  const std::vector<fw::cases::Case> cases = contact_checks::recordedCases("manifold_degenerate_cases.jsonl");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fw::cases::Case& k = cases[i];
    const fw::collision::Manifold m = fw::cases::manifoldAtScale(k);
    ASSERT_TRUE(m.contact.overlap) << "line " << i + 1;
    const oracle::cgal::ManifoldJudgement j =
        oracle::cgal::judgeManifold(k.a, k.b, m, oracle::cgal::judge(k.a, k.b).delta);
    EXPECT_FALSE(j.wrong) << "line " << i + 1 << ": " << j.rule << ", " << j.worst << " delta";
  }
  EXPECT_EQ(cases.size(), 6u);
}

}  // namespace
