// Contacts of extremely sheared and nearly degenerate boxes and capsules (docs/collision.md, "How
// robust computes it"): the fuzzer's recorded pairs, and generated ones of the same kind, judged by
// the exact contact oracle. Their closest points sit on slivers of the cores' difference (a long
// edge beside a short one), where solving a simplex through its Gram matrix lost the points along
// the long edge and tilted the normal far outside the band.
#include "contact_checks.hpp"
#include "fw/cases/cases.hpp"
#include "fw/cases/exact_scale.hpp"

#include "fw/collision/collider.hpp"
#include "fw/collision/contact.hpp"
#include "oracle/cgal/contact.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <string>

namespace {

using fw::cases::Case;
using fw::collision::Collider;
using fw::collision::Contact;

/// The contact of case c (at its scale) is right by the contact band, in band too (its normal and
/// depth are judged there as well), its flag is the verdict and the mirror is bit-exact; returns
/// the oracle's judgement.
oracle::cgal::ContactJudgement expectRightContact(const Case& c, const std::string& what) {
  const Case scaled = fw::cases::applyScale(c);
  const Contact found = fw::cases::contactAtScale(c);
  const Contact ab = fw::collision::contact(scaled.a, scaled.b);
  EXPECT_EQ(ab.overlap, fw::collision::collidesWith(scaled.a, scaled.b)) << what;
  EXPECT_TRUE(contact_checks::sameBits(fw::collision::contact(scaled.b, scaled.a), fw::collision::mirrored(ab)))
      << what;
  const oracle::cgal::ContactJudgement j = oracle::cgal::judgeContact(c.a, c.b, found);
  EXPECT_FALSE(j.wrong) << what << "\n  separation error " << j.separationError << ", normal excess " << j.normalExcess
                        << ", delta " << j.exact.verdict.delta;
  return j;
}

// Two obbs (b's shear -51466 / -102287), an aabb flat to a segment against a capsule sheared by
// -10000, a rank-one obb against a capsule, two bvh pairs with a matrix entry of -1.39e6 (the
// normals were off by 5.7 and 5.5 world units, 110 delta, and 84,000 delta before), and two
// overlapping obbs with a common world column (a spurious separating edge axis: "separated").
TEST(ContactSheared, RecordedFuzzFindingsAreRightWellInsideTheBand) {
  const std::vector<Case> cases = contact_checks::recordedCases("sheared_contact_cases.jsonl");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string name = "line " + std::to_string(i + 1);
    const oracle::cgal::ContactJudgement j = expectRightContact(cases[i], name);
    // Well inside, not only inside: the excess is far below the band's 2 delta.
    EXPECT_LE(j.normalExcess, 1e-3 * j.exact.verdict.delta) << name;
    EXPECT_LE(j.separationError, 1e-3 * j.exact.verdict.delta) << name;
  }
  EXPECT_EQ(cases.size(), 6u);
}

/// A world matrix that shears z into x and y by up to +-10^k (k in [3, 6]), after a turn.
glm::mat4 shear(fw::cases::RandomSource& draw) {
  glm::mat4 m(1.0f);
  const auto big = [&] {
    return static_cast<float>((draw.chance(0.5) ? -1.0 : 1.0) * std::pow(10.0, draw.uniform(3.0, 6.0)));
  };
  m[2][0] = big();
  m[2][1] = draw.chance(0.5) ? big() : static_cast<float>(draw.uniform(-1.0, 1.0));
  m[0][2] = static_cast<float>(draw.uniform(-2.0, 2.0));
  m[3] = glm::vec4(static_cast<float>(draw.uniform(-3.0, 3.0)), static_cast<float>(draw.uniform(-3.0, 3.0)),
                   static_cast<float>(draw.uniform(-1.0, 1.0)), 1.0f);
  return m;
}

/// A small box near the origin, solid or flat to a segment (an aabb with two zero extents).
Collider smallBox(fw::cases::RandomSource& draw) {
  const auto u = [&](double lo, double hi) { return static_cast<float>(draw.uniform(lo, hi)); };
  if (draw.chance(0.3)) return Collider::aabb({0, 0, u(-0.5, -0.1)}, {0, 0, u(0.0, 0.3)});
  const glm::vec3 lo(u(-0.5, -0.1), u(-0.5, -0.1), u(-0.5, -0.1));
  return Collider::obb(lo, lo + glm::vec3(u(0.1, 1.0), u(0.1, 1.0), u(0.1, 1.0)),
                       glm::mat4(glm::vec4(1, 0, u(-1, 1), 0), glm::vec4(0, 1, 0, 0), glm::vec4(u(-1, 1), 0, 1, 0),
                                 glm::vec4(0, 0, 0, 1)));
}

/// A thin capsule or box, sheared so that it spans 10^3 to 10^6 and passes near the origin.
Collider shearedShape(fw::cases::RandomSource& draw) {
  const auto u = [&](double lo, double hi) { return static_cast<float>(draw.uniform(lo, hi)); };
  const glm::mat4 w = shear(draw);
  if (draw.chance(0.5)) return Collider::capsule({0, 0, u(0.1, 0.5)}, {u(0, 0.5), 0, u(-0.5, -0.1)}, u(0.0, 0.01f), w);
  const glm::vec3 lo(u(-0.3, 0), u(-0.5, 0), u(-0.5, -0.1));
  return Collider::obb(lo, lo + glm::vec3(u(0.01, 0.4), u(0.1, 0.9), u(0.2, 1.0)), w);
}

// Generated pairs of the recorded kind: every one right by the contact band (in band too).
TEST(ContactSheared, GeneratedShearedPairsAreRightByTheBand) {
  fw::cases::RandomSource draw(2425);
  int separated = 0, judged = 0;
  for (int i = 0; i < 300; ++i) {
    Case c;
    c.a = smallBox(draw);
    c.b = shearedShape(draw);
    const oracle::cgal::ContactJudgement j = expectRightContact(c, fw::cases::formatCase(c));
    separated += j.exact.separation > 0.0 ? 1 : 0;
    ++judged;
  }
  EXPECT_GT(separated, judged / 4);  // mostly separated pairs: the closest points are what is judged
  EXPECT_LT(separated, judged);
}

// Two boxes whose frames share two world columns (a third one differs): their edges along the
// common columns are parallel, so the cross axes of those edge pairs are rounding noise.
TEST(ContactSheared, BoxesWithCommonWorldColumnsAreRightByTheBand) {
  fw::cases::RandomSource draw(2426);
  const auto u = [&](double lo, double hi) { return static_cast<float>(draw.uniform(lo, hi)); };
  int colliding = 0, judged = 0;
  for (int i = 0; i < 300; ++i) {
    const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), u(0, 6.28f), glm::normalize(glm::vec3(u(-1, 1), u(-1, 1), 1)));
    glm::mat4 wa = turn, wb = turn;
    wb[0] = glm::vec4(u(-1, 1), u(-1, 1), u(-1, 1), 0);
    wb[3] = glm::vec4(u(-0.5, 0.5), u(-0.5, 0.5), u(-0.5, 0.5), 1);
    Case c;
    c.a = Collider::obb({0, u(-1, 0), u(-1, -0.1)}, {u(0, 1), u(0, 1), -static_cast<float>(std::pow(10.0, u(-6, -2)))},
                        wa);
    c.b = Collider::obb({u(-1, 0), u(-1, 0), u(-1, 0)}, {u(0, 1), u(0, 1), u(0, 1)}, wb);
    const oracle::cgal::ContactJudgement j = expectRightContact(c, fw::cases::formatCase(c));
    colliding += j.exact.separation < 0.0 ? 1 : 0;
    ++judged;
  }
  EXPECT_GT(colliding, judged / 4);
  EXPECT_LT(colliding, judged);
}

}  // namespace
