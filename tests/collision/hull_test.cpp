// Hull colliders: construction (qhull) checked exactly, degenerate inputs, the codec, verdicts and
// contacts against the exact oracle on every hull family, and a box resting on a hull face by hand.
#include "fw/cases/cases.hpp"
#include "fw/cases/exact_scale.hpp"

#include "fw/base/error.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/contact.hpp"
#include "fw/collision/shape_codec.hpp"
#include "fw/differential/implementation.hpp"
#include "oracle/cgal/contact.hpp"
#include "oracle/cgal/oracle.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace {

using fw::collision::Collider;
using fw::collision::Contact;

int hullFamily(std::size_t k) {
  return static_cast<int>(fw::cases::familyNames().size() + fw::cases::extremeFamilyNames().size() +
                          fw::cases::scaledFamilyNames().size() + k);
}

std::vector<glm::vec3> randomPoints(fw::cases::RandomSource& d, int n) {
  std::vector<glm::vec3> p;
  for (int i = 0; i < n; ++i) {
    const auto x = static_cast<float>(d.uniform(-1, 1));
    const auto y = static_cast<float>(d.uniform(-1, 1));
    const auto z = static_cast<float>(d.uniform(-1, 1));
    p.emplace_back(x, y, z);
  }
  return p;
}

TEST(HullBuild, EveryPointInsideOrOnEveryVertexAnInput) {
  fw::cases::RandomSource d(31);
  for (int trial = 0; trial < 30; ++trial) {
    const std::vector<glm::vec3> points = randomPoints(d, 4 + trial);
    const Collider hull = Collider::convexHull(points);
    const auto& shape = hull.asHull();
    ASSERT_GE(shape.vertices.size(), 4u);
    EXPECT_EQ(shape.edges.size() + 2, shape.vertices.size() + shape.faces.size());  // Euler: V - E + F = 2
    for (const glm::vec3& v : shape.vertices)
      EXPECT_NE(std::find(points.begin(), points.end(), v), points.end()) << "a vertex that is no input point";
    for (const glm::vec3& p : points) {
      // Exactly: the point's distance to the hull (0 inside or on) from the exact oracle.
      const oracle::cgal::ExactContact e = oracle::cgal::exactContact(hull, Collider::point(p));
      EXPECT_TRUE(e.verdict.collides) << "point outside by " << e.separation;
    }
  }
}

TEST(HullBuild, DegenerateInputsAreRejectedByName) {
  const auto message = [](const std::vector<glm::vec3>& p) {
    try {
      (void)Collider::convexHull(p);
    } catch (const fw::Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).find("at least 4 distinct"), std::string::npos);
  EXPECT_NE(message({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 0}}).find("at least 4 distinct"),
            std::string::npos);
  EXPECT_NE(message({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}, {3, 3, 3}}).find("collinear"), std::string::npos);
  EXPECT_NE(message({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0.5f, 0.2f, 0}}).find("flat"), std::string::npos);
  EXPECT_NE(message({{0, 0, 0}, {1, 0, 0}, {0, NAN, 0}, {0, 0, 1}}).find("NaN"), std::string::npos);
  // Duplicates of a solid set are merged: the tetrahedron's 4 vertices.
  const Collider dup = Collider::convexHull(
      std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}, {0, 0, 0}, {0.1f, 0.1f, 0.1f}});
  EXPECT_EQ(dup.asHull().vertices.size(), 4u);
}

TEST(HullCodec, RoundTripsAndNamesBadPoints) {
  const Collider hull =
      Collider::convexHull(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.7f, 0.7f, 0.7f}},
                           glm::translate(glm::mat4(1.0f), {1, 2, 3}));
  const std::string text = fw::collision::encodeShape(hull);
  const Collider back = fw::collision::decodeShape(text);
  ASSERT_EQ(back.type, fw::collision::ShapeType::Hull);
  EXPECT_EQ(back.asHull().vertices, hull.asHull().vertices);
  EXPECT_EQ(fw::collision::encodeShape(back), text);
  const auto problem = [](const std::string& json) {
    try {
      (void)fw::collision::decodeShape(json);
    } catch (const fw::Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(problem(R"({"type": "hull"})").find("/points"), std::string::npos);
  EXPECT_NE(problem(R"({"type": "hull", "points": [[0,0,0],[1,0,0],[0,1,0],[1,1,0]]})").find("flat"),
            std::string::npos);
  EXPECT_NE(problem(R"({"type": "hull", "points": [[0,0,0],[1,0,0],[0,1,0],[0,0,"x"]]})").find("/points/3/2"),
            std::string::npos);
  EXPECT_NE(problem(R"({"type": "sphere", "params": [0,0,0,1], "points": [[0,0,0]]})").find("/points"),
            std::string::npos);
}

bool sameBits(const Contact& x, const Contact& y) {
  return x.overlap == y.overlap && std::memcmp(&x.depth, &y.depth, sizeof(double)) == 0 &&
         std::memcmp(&x.distance, &y.distance, sizeof(double)) == 0 && x.normal == y.normal && x.pointA == y.pointA &&
         x.pointB == y.pointB;
}

// Every hull family: robust's verdict and contact against the exact oracle (outside the band),
// the contact's flag is the verdict, and the mirror is bit-exact; the families must hit both ways.
TEST(HullOracle, EveryHullFamilyIsRightOutsideTheBand) {
  for (std::size_t k = 0; k < fw::cases::hullFamilyNames().size(); ++k) {
    SCOPED_TRACE(fw::cases::hullFamilyNames()[k]);
    fw::cases::RandomSource d(100 + k);
    int hits = 0, misses = 0;
    for (int i = 0; i < 40; ++i) {
      const fw::cases::Case c = fw::cases::generateCase(d, hullFamily(k));
      SCOPED_TRACE(fw::cases::formatCase(c));
      const oracle::cgal::Verdict v = oracle::cgal::judge(c.a, c.b);
      const bool robust = fw::collision::collidesWith(c.a, c.b);
      if (!v.inBand) {
        EXPECT_EQ(robust, v.collides);
      }
      (v.collides ? hits : misses) += 1;
      const Contact ab = fw::collision::contact(c.a, c.b);
      EXPECT_EQ(ab.overlap, robust);
      const Contact ba = fw::collision::contact(c.b, c.a);
      const bool identical = fw::collision::encodeShape(c.a) == fw::collision::encodeShape(c.b);
      if (!identical) {
        EXPECT_TRUE(sameBits(ba, fw::collision::mirrored(ab)));
      }
      const oracle::cgal::ContactJudgement j = oracle::cgal::judgeContact(c.a, c.b, ab);
      EXPECT_FALSE(j.wrong) << "separation error " << j.separationError << ", normal excess " << j.normalExcess
                            << ", delta " << j.exact.verdict.delta;
    }
    EXPECT_GT(hits, 0);
    EXPECT_GT(misses, 0);
  }
}

// A unit box resting on the top face (z = 1) of a hull (a square frustum), sunk by 0.25: by hand,
// depth 0.25, normal +z, the box's witness on its bottom face, the hull's on its top face.
TEST(HullHand, BoxRestingOnAHullFace) {
  const Collider frustum = Collider::convexHull(std::vector<glm::vec3>{
      {-2, -2, -1}, {2, -2, -1}, {-2, 2, -1}, {2, 2, -1}, {-1, -1, 1}, {1, -1, 1}, {-1, 1, 1}, {1, 1, 1}});
  const Collider box = Collider::obb({-0.5f, -0.5f, 0.75f}, {0.5f, 0.5f, 1.75f});
  const Contact c = fw::collision::contact(frustum, box);
  ASSERT_TRUE(c.overlap);
  EXPECT_NEAR(c.depth, 0.25, 1e-9);
  EXPECT_NEAR(c.normal.z, 1.0, 1e-9);
  EXPECT_NEAR(c.pointA.z, 1.0, 1e-6);   // on the hull's top face
  EXPECT_NEAR(c.pointB.z, 0.75, 1e-6);  // on the box's bottom face
  EXPECT_LE(std::abs(c.pointA.x), 0.5 + 1e-6);
  const Collider lifted = Collider::obb({-0.5f, -0.5f, 1.125f}, {0.5f, 0.5f, 2.125f});
  const Contact gap = fw::collision::contact(frustum, lifted);
  ASSERT_FALSE(gap.overlap);
  EXPECT_NEAR(gap.distance, 0.125, 1e-9);
  EXPECT_TRUE(fw::collision::collidesWith(frustum, Collider::obb({-0.5f, -0.5f, 1.0f}, {0.5f, 0.5f, 2.0f})));
  EXPECT_FALSE(fw::collision::legacySupports(frustum));
  EXPECT_THROW((void)fw::collision::collidesWith(frustum, box, fw::collision::Algorithm::Legacy), fw::Error);
}

// legacy knows no hull (answerKnownShapes): such a pair is Unsupported without asking, and the
// other pairs are asked for in one call, in order. (Plug-ins are asked about hulls:
// tests/plugin/contact_plugin_test.cpp.)
TEST(HullUnsupported, LegacyIsNotAskedAboutHulls) {
  const Collider hull = Collider::convexHull(std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  const Collider box = Collider::obb({0, 0, 0}, {1, 1, 1});
  const Collider far = Collider::obb({5, 5, 5}, {6, 6, 6});
  const Collider tree = Collider::bvh({box, hull});
  const std::vector<fw::differential::ColliderPair> pairs = {{&hull, &box}, {&box, &far}, {&tree, &box}, {&box, &box}};
  std::vector<fw::differential::ColliderPair> asked;
  const auto answers =
      fw::differential::answerKnownShapes(pairs, [&](std::span<const fw::differential::ColliderPair> p) {
        asked.assign(p.begin(), p.end());
        return std::vector<fw::differential::Answer>(p.size(), {fw::differential::Outcome::Collides, {}});
      });
  ASSERT_EQ(answers.size(), 4u);
  EXPECT_EQ(answers[0].outcome, fw::differential::Outcome::Unsupported);
  EXPECT_EQ(answers[1].outcome, fw::differential::Outcome::Collides);
  EXPECT_EQ(answers[2].outcome, fw::differential::Outcome::Unsupported);
  ASSERT_EQ(asked.size(), 2u);
  EXPECT_EQ(asked[0], pairs[1]);
  EXPECT_EQ(asked[1], pairs[3]);
  const auto legacy = fw::differential::makeBuiltin("legacy");
  const auto out = legacy->answer(pairs);
  EXPECT_EQ(out[0].outcome, fw::differential::Outcome::Unsupported);
  EXPECT_EQ(out[1].outcome, fw::differential::Outcome::Separate);
  EXPECT_EQ(out[3].outcome, fw::differential::Outcome::Collides);
  EXPECT_EQ(fw::differential::makeBuiltin("robust")->answer(hull, box).outcome, fw::differential::Outcome::Collides);
}

}  // namespace
