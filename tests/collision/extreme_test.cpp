// The whole finite float range: world coordinates from ~1e-68 to ~1e77 (finite params under finite
// world matrices). robust must give the exact verdict on clear cases at every magnitude, the
// oracle must not call a clear case "in band" (its band flag once overflowed from ~1e35), world
// bounds must be exact or refused (never +-inf), and rays must hit where the formulas say.
//
// Expectations are independent of the code under test: the clear cases are built around a
// separating plane x = 0 with a known relative gap (5-60% of the size), so the verdict is known by
// construction; the generator families are judged by the exact oracle at unit scale and then scaled
// by exact powers of two (which change no verdict).
#include "fw/cases/cases.hpp"
#include "fw/cases/exact_scale.hpp"

#include "fw/base/error.hpp"
#include "fw/collision/broad_phase.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/ray.hpp"
#include "oracle/cgal/oracle.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <fstream>
#include <string>

namespace {

using fw::collision::Collider;
using fw::collision::collidesWith;
using fw::collision::ShapeType;

/// s times a rotation by `angle` about x: the x column is exactly (s, 0, 0), so every plane x = c
/// stays the plane x = s c whatever the float rounding of the other entries.
glm::mat4 scaledTurnAboutX(float s, float angle) {
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(s, 0, 0, 0);
  m[1] = glm::vec4(0, s * std::cos(angle), s * std::sin(angle), 0);
  m[2] = glm::vec4(0, -s * std::sin(angle), s * std::cos(angle), 0);
  return m;
}

void expectClear(const Collider& a, const Collider& b, bool expected, bool bandMeaningful, const std::string& what) {
  SCOPED_TRACE(what);
  const fw::cases::Case c{a, b, ""};
  const oracle::cgal::Verdict v = oracle::cgal::judge(a, b);
  EXPECT_EQ(v.collides, expected) << "oracle: " << fw::cases::formatCase(c);
  if (bandMeaningful) {
    EXPECT_FALSE(v.inBand) << "a clear case is not in band: " << fw::cases::formatCase(c);
  }
  EXPECT_EQ(collidesWith(a, b), expected) << fw::cases::formatCase(c);
  EXPECT_EQ(collidesWith(b, a), expected) << fw::cases::formatCase(c);
}

// The reported failure: params +-2e38 under a world scale of 3e38 (world coordinates ~6e76), an
// OBB against a sphere and a capsule 17% of their size apart (and the same overlapping by 17%).
TEST(FloatRange, ObbAgainstSphereAndCapsuleAt1e77) {
  const float u = 1e38f;
  const glm::mat4 w = scaledTurnAboutX(3e38f, 0.3f);
  const Collider box = Collider::obb({-2 * u, -u, -u}, {0, u, u}, w);  // x in [-2u, 0]
  for (float gap : {0.34f, -0.34f}) {                                  // 17% of the size 2u
    const bool expected = gap < 0;
    expectClear(box, Collider::sphere({(1 + gap) * u, 0, 0}, u, w), expected, true,
                "sphere gap " + std::to_string(gap));
    expectClear(box, Collider::capsule({(1 + gap) * u, -u, 0}, {(1 + gap) * u, u, 0}, u, w), expected, true,
                "capsule gap " + std::to_string(gap));
    expectClear(box, Collider::obb({gap * u, -u, -u}, {(gap + 2) * u, u, u}, scaledTurnAboutX(3e38f, 1.1f)), expected,
                true, "obb gap " + std::to_string(gap));
  }
}

// Random OBBs (params up to 3.3e38, world scale up to 3.4e38: coordinates ~1e77) against capsules
// and boxes, the 29 of 23,000 where the old robust said "collides": the exact verdict is
// "separated" (old oracle: 5 of them outside the band, the other 24 wrongly flagged in band).
TEST(FloatRange, RecordedOldFailuresNear1e77AreSeparated) {
  std::ifstream in(std::string(COLLISION_TEST_DATA) + "/float_limit_cases.jsonl");
  ASSERT_TRUE(in.good());
  std::string line;
  int count = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const fw::cases::Case c = fw::cases::parseCase(line);
    SCOPED_TRACE("line " + std::to_string(count + 1));
    expectClear(c.a, c.b, false, true, line.substr(0, 80));
    ++count;
  }
  EXPECT_EQ(count, 29);
}

/// One clear pair around the plane x = 0: A (obb or aabb) spans x in [-2, 0], B starts at x = gap
/// (in units of m, the params' magnitude, under a world scale s); |gap| in [0.1, 1.2].
struct ClearPair {
  Collider a, b;
  bool collides;
};

ClearPair clearPair(fw::cases::RandomSource& rng, ShapeType typeB, float m, float s) {
  const auto unit = [](fw::cases::RandomSource& d) { return static_cast<float>(d.unit()); };
  const bool separated = unit(rng) < 0.5f;
  const float gap = (0.1f + 1.1f * unit(rng)) * (separated ? 1.0f : -1.0f);
  const float y0 = unit(rng) - 0.5f, z0 = unit(rng) - 0.5f;
  const glm::mat4 wa = scaledTurnAboutX(s, 6.28f * unit(rng)), wb = scaledTurnAboutX(s, 6.28f * unit(rng));
  ClearPair out;
  out.collides = !separated;
  out.a = unit(rng) < 0.5f ? Collider::obb({-2 * m, -m, -m}, {0, m, m}, wa)
                           : Collider::aabb({-2 * m, -m, -m}, {0, m, m}, wa);
  switch (typeB) {
    case ShapeType::Obb: out.b = Collider::obb({gap * m, -m, -m}, {(gap + 2) * m, m, m}, wb); break;
    case ShapeType::Aabb: out.b = Collider::aabb({gap * m, -m, -m}, {(gap + 2) * m, m, m}, wb); break;
    case ShapeType::Sphere: out.b = Collider::sphere({(gap + 1) * m, y0 * m, z0 * m}, m, wb); break;
    case ShapeType::Capsule:
      out.b =
          Collider::capsule({(gap + 1) * m, (y0 - 0.5f) * m, z0 * m}, {(gap + 1) * m, (y0 + 0.5f) * m, z0 * m}, m, wb);
      break;
    default: out.b = Collider::point({gap * m, y0 * m, z0 * m}, wb); break;
  }
  return out;
}

TEST(FloatRange, ClearCasesAreRightAndOutOfBandAtEveryMagnitude) {
  // (params magnitude, world scale): world coordinates from 1e-68 to 3e76.
  const std::vector<std::pair<float, float>> magnitudes = {
      {1.0f, 1.0f},   {1e30f, 1.0f},    {1.0f, 1e35f},    {1e35f, 1.0f},   {1e36f, 10.0f},
      {1e37f, 10.0f}, {1e38f, 1.0f},    {1e19f, 1e19f},   {1e38f, 3e38f},  {5e37f, 3.4e38f},
      {1e-38f, 1.0f}, {1e-30f, 1e-30f}, {1e-38f, 1e-30f}, {1e-20f, 1e-25f}};
  const std::vector<ShapeType> types = {ShapeType::Obb, ShapeType::Aabb, ShapeType::Sphere, ShapeType::Capsule,
                                        ShapeType::Point};
  fw::cases::RandomSource rng(2024);
  int cases = 0;
  for (const auto& [m, s] : magnitudes) {
    for (ShapeType t : types) {
      for (int k = 0; k < 12; ++k) {
        const ClearPair p = clearPair(rng, t, m, s);
        // The band's half-width has an absolute floor (1e-5 at world coordinates below 1): only
        // from there is "not in band" a property of the relative gap.
        const bool bandMeaningful = static_cast<double>(m) * s >= 1e-3;
        expectClear(
            p.a, p.b, p.collides, bandMeaningful,
            "m " + std::to_string(m) + " s " + std::to_string(s) + " " + std::string(fw::collision::shapeTypeName(t)));
        ++cases;
      }
    }
  }
  EXPECT_EQ(cases, 14 * 5 * 12);
}

TEST(FloatRange, GeneratorFamiliesScaledByPowersOfTwoKeepTheirVerdicts) {
  // Every family, judged exactly at unit scale, then all world coordinates multiplied by 2^e. The
  // oracle must give the same verdict (an exact property), and robust the right one outside the
  // unit-scale band (the scaled pair is the same geometry).
  int checked = 0;
  for (int family = 0; family < static_cast<int>(fw::cases::familyNames().size()); ++family) {
    fw::cases::RandomSource draw(4200 + static_cast<std::uint64_t>(family));
    for (int i = 0; i < 60; ++i) {
      const fw::cases::Case unit = fw::cases::generateCase(draw, family);
      const oracle::cgal::Verdict v = oracle::cgal::judge(unit.a, unit.b);
      for (int e : {-110, -90, 90, 115}) {
        fw::cases::Case scaled = unit;
        if (!fw::cases::scaleWorldExactly(scaled.a, e) || !fw::cases::scaleWorldExactly(scaled.b, e)) continue;
        SCOPED_TRACE("family " + fw::cases::familyNames()[static_cast<std::size_t>(family)] + ", 2^" +
                     std::to_string(e) + ": " + fw::cases::formatCase(unit));
        EXPECT_EQ(oracle::cgal::judge(scaled.a, scaled.b).collides, v.collides);
        if (!v.inBand) {
          EXPECT_EQ(collidesWith(scaled.a, scaled.b), v.collides);
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(FloatRange, WorldBoundsAreExactNearTheLimitAndRefusedBeyondIt) {
  // 1e38 * 3 = 3e38 < FLT_MAX: finite bounds, rounded outward by at most two float steps, all axes.
  const Collider near =
      Collider::obb(glm::vec3(-1e38f), glm::vec3(1e38f), glm::scale(glm::mat4(1.0f), glm::vec3(3.0f, 2.0f, 1.0f)));
  const fw::collision::Aabb b = fw::collision::worldBounds(near);
  const double scale[3] = {3.0, 2.0, 1.0};
  for (int i = 0; i < 3; ++i) {
    const double exact = static_cast<double>(1e38f) * scale[i];
    ASSERT_TRUE(std::isfinite(b.min[i]) && std::isfinite(b.max[i])) << "axis " << i;
    EXPECT_LE(b.min[i], -exact) << "axis " << i;
    EXPECT_GE(b.max[i], exact) << "axis " << i;
    EXPECT_GE(b.min[i], std::nextafter(std::nextafter(static_cast<float>(-exact), -INFINITY), -INFINITY))
        << "axis " << i;
    EXPECT_LE(b.max[i], std::nextafter(std::nextafter(static_cast<float>(exact), INFINITY), INFINITY)) << "axis " << i;
  }
  // 2e38 under 3e38: world coordinates ~6e76 cannot be float bounds: an error, never +-inf.
  const Collider far = Collider::sphere({2e38f, 0, 0}, 1e38f, glm::scale(glm::mat4(1.0f), glm::vec3(3e38f)));
  EXPECT_THROW((void)fw::collision::worldBounds(far), fw::Error);
  EXPECT_THROW((void)fw::collision::worldBounds(Collider::bvh({Collider::point({0, 0, 0}), far})), fw::Error);
  EXPECT_THROW((void)fw::collision::BroadPhase::build(std::vector<Collider>{far}), fw::Error);
  EXPECT_THROW((void)fw::collision::BroadPhase::fromHierarchy(Collider::bvh({far})), fw::Error);
  // The pair tests themselves take it.
  EXPECT_TRUE(collidesWith(far, Collider::point({2e38f, 0, 0}, glm::scale(glm::mat4(1.0f), glm::vec3(3e38f)))));
}

TEST(FloatRange, RaysHitHugeShapesWhereTheFormulasSay) {
  const glm::mat4 w = glm::scale(glm::mat4(1.0f), glm::vec3(3e38f));
  // Sphere: centre 6e76 on x, radius 3e76; from the origin along dir (3e38, 0, 0) the entry is at
  // x = 3e76, t = 3e76 / 3e38 = 1e38.
  const Collider sphere = Collider::sphere({2e38f, 0, 0}, 1e38f, w);
  const auto t = fw::collision::raycast(sphere, {{0, 0, 0}, {3e38f, 0, 0}, 3e38f});
  ASSERT_TRUE(t.has_value());
  const double r = static_cast<double>(1e38f) * static_cast<double>(3e38f);
  const double expectedT = (static_cast<double>(2e38f) * static_cast<double>(3e38f) - r) / static_cast<double>(3e38f);
  EXPECT_NEAR(*t / expectedT, 1.0, 1e-12);
  // A flat sheared square (rank 2): |u|, |v| <= 3e38 mapped by 3e38 * [[1, .5], [.5, 1]] into z = 0.
  glm::mat4 shear(1.0f);
  shear[0] = glm::vec4(3e38f, 1.5e38f, 0, 0);
  shear[1] = glm::vec4(1.5e38f, 3e38f, 0, 0);
  shear[2] = glm::vec4(0, 0, 3e38f, 0);
  const Collider flat = Collider::obb({-3e38f, -3e38f, 0}, {3e38f, 3e38f, 0}, shear);
  // From (0, 0, 2e38) with dir (dx, 0, -1) the plane z = 0 is reached at t = 2e38, at x = 2e38 dx, y = 0.
  // The square's points with y = 0: 1.5e38 u + 3e38 v = 0, x = 3e38 u + 1.5e38 v = 2.25e38 u, so
  // |x| <= 2.25e38 * 3e38 = 6.75e76: dx = 3.3e38 reaches x = 6.6e76 (hit), dx = 3.4e38 6.8e76 (miss).
  const auto hit = fw::collision::raycast(flat, {{0, 0, 2e38f}, {3.3e38f, 0, -1}, 3e38f});
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(*hit / static_cast<double>(2e38f), 1.0, 1e-9);
  EXPECT_FALSE(fw::collision::raycast(flat, {{0, 0, 2e38f}, {3.4e38f, 0, -1}, 3e38f}).has_value());
  // A tiny copy: entries 2^-100 * [[1, .5], [.5, 1]], params +-2^-100, so world coordinates ~2^-200
  // (6e-61). At y = 0, x = 0.75 * 2^-100 * u, |x| <= 0.75 * 2^-200. From (0, 0, 2^-100) with dir
  // (dx, 0, -1) the plane is reached at t = 2^-100, at x = dx * 2^-100: dx = 0.73 * 2^-100 hits,
  // 0.77 * 2^-100 misses.
  const float q = std::ldexp(1.0f, -100);
  glm::mat4 tinyShear(1.0f);
  tinyShear[0] = glm::vec4(q, 0.5f * q, 0, 0);
  tinyShear[1] = glm::vec4(0.5f * q, q, 0, 0);
  tinyShear[2] = glm::vec4(0, 0, q, 0);
  const Collider tiny = Collider::obb({-q, -q, 0}, {q, q, 0}, tinyShear);
  const auto tinyHit = fw::collision::raycast(tiny, {{0, 0, q}, {0.73f * q, 0, -1}, 1.0f});
  ASSERT_TRUE(tinyHit.has_value());
  EXPECT_NEAR(*tinyHit / static_cast<double>(q), 1.0, 1e-9);
  EXPECT_FALSE(fw::collision::raycast(tiny, {{0, 0, q}, {0.77f * q, 0, -1}, 1.0f}).has_value());
}

}  // namespace
