// tests/plugin: contact plug-ins (ABI 2, testbed_contact). The textbook GJK + EPA example
// (examples/plugins/gjk_epa.c) judged by the exact contact oracle on every generator family; the
// same source built wrong on purpose (the normal reversed, the depth 10% too deep) is caught, on a
// hand-computed pair and on the families; a malformed contact answer is a failure of its case; the
// contact regression file (fuzz findings on gjk_epa, shrunk) replays.
#include "fw/cases/cases.hpp"
#include "fw/differential/implementation.hpp"
#include "fw/plugin/plugin.hpp"
#include "fw/plugin/plugin_implementation.hpp"
#include "oracle/cgal/contact.hpp"

#include "generated_cases.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace {

using fw::cases::Case;
using fw::collision::Collider;
using fw::differential::ContactAnswer;
using fw::differential::Outcome;

using plugin_tests::generated;

struct ContactScore {
  std::size_t wrong = 0, answered = 0, colliding = 0, wrongSeparation = 0, wrongNormal = 0;
};

ContactScore score(fw::differential::Implementation& impl, const std::vector<Case>& cases) {
  ContactScore s;
  const std::vector<ContactAnswer> answers = impl.contactsAll(cases);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const ContactAnswer& a = answers[i];
    EXPECT_FALSE(fw::differential::isFailure(a.answer.outcome)) << i << ": " << a.answer.detail;
    if (a.answer.outcome != Outcome::Collides && a.answer.outcome != Outcome::Separate) continue;
    ++s.answered;
    s.colliding += a.contact.overlap;
    const oracle::cgal::ContactJudgement j = oracle::cgal::judgeContact(cases[i].a, cases[i].b, a.contact);
    s.wrong += j.wrong;
    const double delta = j.exact.verdict.delta;
    s.wrongSeparation += !(j.separationError <= 2 * delta);
    s.wrongNormal += !(j.normalExcess <= 2 * delta);
  }
  return s;
}

std::unique_ptr<fw::differential::Implementation> plugin(const char* path) {
  return fw::plugin::makeImplementation(std::string("plugin:") + path);
}

TEST(ContactPlugin, TextbookGjkEpaIsRightOutsideTheBandOnEveryFamily) {
  const std::vector<Case> cases = generated(2026, 1320);  // 120 per family, scaled ones included
  auto impl = plugin(GJK_EPA_PLUGIN);
  ASSERT_TRUE(impl->hasContacts());
  const ContactScore s = score(*impl, cases);
  EXPECT_EQ(s.answered, cases.size());  // every existing shape type is supported
  EXPECT_GT(s.colliding, cases.size() / 4);
  EXPECT_GT(cases.size() - s.colliding, cases.size() / 4);  // both kinds of answer are judged
  EXPECT_EQ(s.wrong, 0u);
}

// Hulls reach version 2 plug-ins (their local points in `points`): gjk_epa's contacts on every
// hull family are right outside the band; a version 1 plug-in still answers every hull pair
// Unsupported, uncalled, and its other pairs as before.
TEST(ContactPlugin, HullsReachVersionTwoPluginsAndGjkEpaIsRightOnEveryHullFamily) {
  const int first = static_cast<int>(fw::cases::familyNames().size() + fw::cases::extremeFamilyNames().size() +
                                     fw::cases::scaledFamilyNames().size());
  const int families = static_cast<int>(fw::cases::hullFamilyNames().size());
  fw::cases::RandomSource draw(2414);
  std::vector<Case> cases;
  for (int i = 0; i < 60 * families; ++i) cases.push_back(fw::cases::generateCase(draw, first + i % families));
  auto impl = plugin(GJK_EPA_PLUGIN);
  const ContactScore s = score(*impl, cases);
  EXPECT_EQ(s.answered, cases.size());  // every hull pair is answered (no cylinder in these families)
  EXPECT_GT(s.colliding, cases.size() / 4);
  EXPECT_GT(cases.size() - s.colliding, cases.size() / 4);
  EXPECT_EQ(s.wrong, 0u);
  const auto verdicts = impl->answerAll(cases);
  for (std::size_t i = 0; i < cases.size(); ++i)
    EXPECT_TRUE(verdicts[i].outcome == Outcome::Collides || verdicts[i].outcome == Outcome::Separate) << i;
  auto v1 = plugin(CORNER_SAT_ABI1_PLUGIN);
  for (const auto& a : v1->answerAll(cases)) EXPECT_EQ(a.outcome, Outcome::Unsupported);
}

// Cylinders reach version 2 plug-ins (type 7, params as the capsule's): gjk_epa answers every pair
// of the cylinder families (its support is the segment's plus the disk's) and is judged by the
// oracle's prism bracket; a version 1 plug-in answers them Unsupported, uncalled. Textbook GJK stops
// early on two near-parallel cylinder sides a hair apart (a gap ~1e-8, its normal off by up to a
// radian: in band for the verdict, not for the normal), so a few such cases may be wrong: at most
// 1 in 100 (the 360 cases of seed 2415 give 2; docs/collision.md, "Cylinders").
TEST(ContactPlugin, CylindersReachVersionTwoPluginsAndGjkEpaIsJudgedOnEveryCylinderFamily) {
  const int first = static_cast<int>(fw::cases::familyNames().size() + fw::cases::extremeFamilyNames().size() +
                                     fw::cases::scaledFamilyNames().size() + fw::cases::hullFamilyNames().size());
  const int families = static_cast<int>(fw::cases::cylinderFamilyNames().size());
  fw::cases::RandomSource draw(2415);
  std::vector<Case> cases;
  for (int i = 0; i < 60 * families; ++i) cases.push_back(fw::cases::generateCase(draw, first + i % families));
  for (const Case& c : cases)
    ASSERT_TRUE(c.a.type == fw::collision::ShapeType::Cylinder || c.b.type == fw::collision::ShapeType::Cylinder);
  auto impl = plugin(GJK_EPA_PLUGIN);
  const ContactScore s = score(*impl, cases);
  EXPECT_EQ(s.answered, cases.size());
  EXPECT_GT(s.colliding, cases.size() / 4);
  EXPECT_GT(cases.size() - s.colliding, cases.size() / 4);
  EXPECT_LE(s.wrong, cases.size() / 100);
  EXPECT_EQ(s.wrongSeparation, 0u);
  auto v1 = plugin(CORNER_SAT_ABI1_PLUGIN);
  for (const auto& a : v1->answerAll(cases)) EXPECT_EQ(a.outcome, Outcome::Unsupported);
}

/// Two unit boxes, b 0.75 along +x of a: they overlap by 0.25, and b moves out along +x.
Case overlappingBoxes() {
  Case c;
  c.a = Collider::obb({-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}, glm::mat4(1.0f));
  c.b = Collider::obb({-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f},
                      glm::translate(glm::mat4(1.0f), glm::vec3(0.75f, 0.1f, -0.05f)));
  return c;
}

TEST(ContactPlugin, HandComputedBoxPairIsAnsweredByTheBook) {
  const ContactAnswer a = plugin(GJK_EPA_PLUGIN)->contact(overlappingBoxes());
  ASSERT_EQ(a.answer.outcome, Outcome::Collides);
  EXPECT_NEAR(a.contact.depth, 0.25, 1e-9);
  EXPECT_NEAR(a.contact.normal.x, 1.0, 1e-9);
  // The witnesses are a's face x = 0.5 and b's face x = 0.25, one depth apart along the normal.
  EXPECT_NEAR(a.contact.pointA.x, 0.5, 1e-9);
  EXPECT_NEAR(a.contact.pointB.x, 0.25, 1e-9);
  const glm::dvec3 gap = a.contact.pointA - a.contact.pointB - a.contact.depth * a.contact.normal;
  EXPECT_LT(glm::length(gap), 1e-9);
}

TEST(ContactPlugin, ReversedNormalAndTooDeepDepthAreCaught) {
  const Case boxes = overlappingBoxes();
  const auto flipped = plugin(GJK_EPA_FLIPPED_PLUGIN), deep = plugin(GJK_EPA_DEEP_PLUGIN);
  const oracle::cgal::ContactJudgement jf =
      oracle::cgal::judgeContact(boxes.a, boxes.b, flipped->contact(boxes).contact);
  const oracle::cgal::ContactJudgement jd = oracle::cgal::judgeContact(boxes.a, boxes.b, deep->contact(boxes).contact);
  EXPECT_TRUE(jf.wrong);
  EXPECT_GT(jf.normalExcess, 0.4);  // moving b along -x takes 1.75, not 0.25: excess 1.5
  EXPECT_TRUE(jd.wrong);
  EXPECT_NEAR(jd.separationError, 0.025, 1e-9);
  // On the families: every wrong one is wrong for its flaw (the depth stays right when the normal
  // is reversed, and the other way round), and there are many.
  const std::vector<Case> cases = generated(99, 440);
  const ContactScore f = score(*flipped, cases), d = score(*deep, cases);
  EXPECT_GT(f.wrong, cases.size() / 8);
  EXPECT_EQ(f.wrongSeparation, 0u);
  EXPECT_EQ(f.wrongNormal, f.wrong);
  EXPECT_GT(d.wrong, cases.size() / 8);
  EXPECT_EQ(d.wrongSeparation, d.wrong);
}

TEST(ContactPlugin, MalformedContactAnswersAreGarbage) {
  testbed_contact_result r{};
  r.depth = 0.5;
  r.normal[2] = 1.0;
  EXPECT_EQ(fw::plugin::fromContactValue(1, r).answer.outcome, Outcome::Collides);
  EXPECT_EQ(fw::plugin::fromContactValue(1, r).contact.depth, 0.5);
  EXPECT_EQ(fw::plugin::fromContactValue(TESTBED_COLLIDE_UNSUPPORTED, r).answer.outcome, Outcome::Unsupported);
  EXPECT_EQ(fw::plugin::fromContactValue(2, r).answer.outcome, Outcome::Garbage);
  auto bad = r;
  bad.point_a[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(fw::plugin::fromContactValue(1, bad).answer.outcome, Outcome::Garbage);
  bad = r;
  bad.depth = -1e-3;
  EXPECT_EQ(fw::plugin::fromContactValue(1, bad).answer.outcome, Outcome::Garbage);
  bad = r;
  bad.normal[2] = 0.9;
  EXPECT_EQ(fw::plugin::fromContactValue(0, bad).answer.outcome, Outcome::Garbage);
  bad = r;
  bad.distance = std::numeric_limits<double>::infinity();  // to an empty bvh: allowed
  EXPECT_EQ(fw::plugin::fromContactValue(0, bad).answer.outcome, Outcome::Separate);
}

TEST(ContactPlugin, EmptyBvhIsSeparatedByInfinityAsTheOracleSays) {
  Case c;
  c.a = Collider::bvh({});
  c.b = Collider::sphere({0, 0, 0}, 1.0f);
  const ContactAnswer a = plugin(GJK_EPA_PLUGIN)->contact(c);
  ASSERT_EQ(a.answer.outcome, Outcome::Separate);
  EXPECT_FALSE(oracle::cgal::judgeContact(c.a, c.b, a.contact).wrong);
}

TEST(ContactRegression, ShrunkGjkEpaFindingsStayWrongByTheirRuleAndRobustIsRight) {
  // data/regress_contacts.jsonl: fuzz_sat findings on gjk_epa (extreme shears from raw overwrites),
  // shrunk by `collide --contacts --regress`; "contact_rule" names the rule each broke.
  std::ifstream in(std::string(PLUGIN_DATA_DIR) + "/regress_contacts.jsonl");
  auto gjk = plugin(GJK_EPA_PLUGIN), robust = fw::plugin::makeImplementation("robust");
  std::string line;
  std::size_t replayed = 0;
  while (std::getline(in, line)) {
    SCOPED_TRACE(line);
    const Case c = fw::cases::parseCase(line);
    const auto rule = line.substr(line.find("\"contact_rule\": \"") + 17);
    const oracle::cgal::ContactJudgement j = oracle::cgal::judgeContact(c.a, c.b, gjk->contact(c).contact);
    EXPECT_TRUE(j.wrong);
    if (rule.starts_with("verdict")) {
      EXPECT_TRUE(j.verdictWrong);
    }
    if (rule.starts_with("normal")) {
      EXPECT_GT(j.normalExcess, 2 * j.exact.verdict.delta);
    }
    EXPECT_FALSE(oracle::cgal::judgeContact(c.a, c.b, robust->contact(c).contact).wrong);
    ++replayed;
  }
  EXPECT_GE(replayed, 3u);
}

}  // namespace
