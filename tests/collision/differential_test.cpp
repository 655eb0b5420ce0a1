// Seeded random differential tests: robust against the exact oracle on every generator family
// (>= 100k pairs in all), with each family's hit rate and in-band share bounded so no test passes on
// trivial or unchecked data; contacts just outside the band; symmetry of the pair functions
// themselves; invariance under a shared rigid motion outside the band.
#include "fw/cases/cases.hpp"

#include "fw/collision/collider.hpp"
#include "fw/collision/pair_tests.hpp"
#include "oracle/cgal/oracle.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

using namespace fw::collision;
using fw::cases::Case;

constexpr int kPairsPerFamily = 11200;  // x 9 families = 100800 pairs
/// Largest in-band share per family (in familyNames() order), about 1.15x what the seeded run shows
/// (0.039, 0.165, 0.071, 0.413, 0, 0.014, 0.039, 0.097, 0.005; the seeds are fixed, so this cannot
/// flake): a band flag that grows (a 4x wider band takes parallel_faces to 0.21) fails here.
/// touching is every zero-gap contact, in band by definition; BandEdge checks its neighbourhood.
constexpr std::array<double, 9> kMaxBandShare = {0.045, 0.19, 0.082, 0.43, 0.002, 0.017, 0.045, 0.11, 0.007};

class Differential : public ::testing::TestWithParam<int> {};

TEST_P(Differential, RobustAgreesWithOracleOutsideBand) {
  const int family = GetParam();
  fw::cases::RandomSource draw(1000 + static_cast<std::uint64_t>(family));
  int hits = 0, wrong = 0, band = 0;
  std::string firstWrong;
  for (int i = 0; i < kPairsPerFamily; ++i) {
    const Case c = fw::cases::generateCase(draw, family);
    const oracle::cgal::Verdict v = oracle::cgal::judge(c.a, c.b);
    const bool robust = collidesWith(c.a, c.b, Algorithm::Robust);
    hits += v.collides;
    band += v.inBand;
    if (robust != v.collides && !v.inBand) {
      if (++wrong == 1) firstWrong = fw::cases::formatCase(c);
    }
  }
  EXPECT_EQ(wrong, 0) << "first wrong case: " << firstWrong;
  const double rate = static_cast<double>(hits) / kPairsPerFamily;
  EXPECT_GE(rate, 0.2) << "hit rate too low for a meaningful test";
  EXPECT_LE(rate, 0.8) << "hit rate too high for a meaningful test";
  RecordProperty("hit_rate", std::to_string(rate));
  RecordProperty("in_band", std::to_string(band));
  // In-band pairs are unchecked: their share is bounded per family, so a band that grew (or a
  // family that drifted onto contacts) cannot hide wrong answers. "touching" makes zero-gap
  // contacts, in band by definition; its near-band cases are checked by BandEdge below.
  const double bandShare = static_cast<double>(band) / kPairsPerFamily;
  std::printf("family %s: hit rate %.3f, in band %.4f\n",
              fw::cases::familyNames()[static_cast<std::size_t>(family)].c_str(), rate, bandShare);
  EXPECT_LE(bandShare, kMaxBandShare[static_cast<std::size_t>(family)]) << "too many unchecked (in-band) pairs";
}

INSTANTIATE_TEST_SUITE_P(Families, Differential, ::testing::Range(0, 9), [](const ::testing::TestParamInfo<int>& info) {
  return fw::cases::familyNames()[static_cast<std::size_t>(info.param)];
});

/// Calls f with the world form of a non-bvh collider (placed by its own matrix).
template <class F>
bool withWorldForm(const Collider& c, F&& f) {
  const glm::dmat4 w(c.world);
  switch (c.type) {
    case ShapeType::Point: return f(fw::collision::toWorld(c.asPoint(), w));
    case ShapeType::Sphere: return f(fw::collision::toWorld(c.asSphere(), w));
    case ShapeType::Aabb: return f(fw::collision::toWorld(c.asAabb(), w));
    case ShapeType::Obb: return f(fw::collision::toWorld(c.asObb(), w));
    case ShapeType::Capsule: return f(fw::collision::toWorld(c.asCapsule(), w));
    case ShapeType::Bvh:
    case ShapeType::Hull:
    case ShapeType::Cylinder: break;
  }
  ADD_FAILURE() << "no world form for a bvh, a hull or a cylinder here";
  return false;
}

/// The pair test function itself, called as intersects(world a, world b): no dispatcher, no
/// canonical ordering (for (aabb, sphere) this reaches the generic hull test, for (sphere, aabb)
/// the clamp: both orders of every pair function are exercised).
bool pairFunction(const Collider& a, const Collider& b) {
  return withWorldForm(a, [&](const auto& wa) {
    return withWorldForm(b, [&](const auto& wb) { return fw::collision::intersects(wa, wb); });
  });
}

/// A random leaf of the given type near the origin, under a random rotation, scale and sometimes
/// shear (for the type pairs the generator families do not make, e.g. point-point).
Collider randomLeaf(fw::cases::RandomSource& draw, ShapeType type) {
  auto v = [&](double r) {
    return glm::vec3(static_cast<float>(draw.uniform(-r, r)), static_cast<float>(draw.uniform(-r, r)),
                     static_cast<float>(draw.uniform(-r, r)));
  };
  glm::mat4 w = glm::translate(glm::mat4(1.0f), v(1.5)) *
                glm::rotate(glm::mat4(1.0f), static_cast<float>(draw.uniform(0, 6.28)),
                            glm::normalize(v(1) + glm::vec3(0, 0, 1.5f))) *
                glm::scale(glm::mat4(1.0f), glm::vec3(0.5f) + glm::abs(v(1)));
  if (draw.chance(0.3)) w[1][0] += static_cast<float>(draw.uniform(-1, 1));
  const glm::vec3 c = v(0.5), h = glm::abs(v(1)) + glm::vec3(0.05f);
  const float r = static_cast<float>(draw.uniform(0.05, 1.0));
  switch (type) {
    case ShapeType::Point:
      return Collider::point(draw.chance(0.1) ? glm::vec3(0) : c, draw.chance(0.1) ? glm::mat4(1.0f) : w);
    case ShapeType::Sphere: return Collider::sphere(c, r, w);
    case ShapeType::Aabb: return Collider::aabb(c - h, c + h, w);
    case ShapeType::Obb: return Collider::obb(c - h, c + h, w);
    default: return Collider::capsule(c - h, c + h, r, w);
  }
}

TEST(Symmetry, PairFunctionsAgreeInBothArgumentOrders) {
  // The dispatcher orders every pair before testing, so symmetry is only a property worth testing
  // on the pair functions: both orders must give the exact verdict outside the band.
  fw::cases::RandomSource draw(77);
  int checked = 0;
  std::array<int, 25> perTypePair{};
  for (int i = 0; i < 9000 + 25 * 120; ++i) {
    Case c;
    if (i < 9000) {
      c = fw::cases::generateCase(draw, i % 9);
    } else {
      const int combo = (i - 9000) % 25;
      c.a = randomLeaf(draw, static_cast<ShapeType>(combo / 5));
      c.b = randomLeaf(draw, static_cast<ShapeType>(combo % 5));
    }
    if (c.a.type == ShapeType::Bvh || c.b.type == ShapeType::Bvh) continue;
    const oracle::cgal::Verdict v = oracle::cgal::judge(c.a, c.b);
    if (v.inBand) continue;
    ASSERT_EQ(pairFunction(c.a, c.b), v.collides) << "intersects(a, b): " << fw::cases::formatCase(c);
    ASSERT_EQ(pairFunction(c.b, c.a), v.collides) << "intersects(b, a): " << fw::cases::formatCase(c);
    ++perTypePair[static_cast<std::size_t>(static_cast<int>(c.a.type) * 5 + static_cast<int>(c.b.type))];
    ++checked;
  }
  EXPECT_GT(checked, 7000);
  // Every ordered pair of leaf types must have been reached outside the band.
  for (int x = 0; x < 5; ++x) {
    for (int y = 0; y < 5; ++y) {
      EXPECT_GT(perTypePair[static_cast<std::size_t>(x * 5 + y)], 20)
          << fw::collision::shapeTypeName(static_cast<ShapeType>(x)) << "-"
          << fw::collision::shapeTypeName(static_cast<ShapeType>(y));
    }
  }
}

/// Contacts moved just outside the band, both ways: a box [-1, 1]^3 (rotated, moved) and a shape
/// placed by the same matrix touching its +x face (or a corner), then pushed out or in by 4 delta
/// (delta from the oracle for the touching pair). The verdict is known by construction; it must
/// not be in band, and robust and the oracle must both get it.
TEST(BandEdge, ContactsFourDeltaOutsideTheBandAreRight) {
  fw::cases::RandomSource draw(4321);
  int checked = 0;
  for (int i = 0; i < 400; ++i) {
    const glm::mat4 w = glm::translate(glm::mat4(1.0f),
                                       glm::vec3(draw.uniform(-50, 50), draw.uniform(-50, 50), draw.uniform(-50, 50))) *
                        glm::rotate(glm::mat4(1.0f), static_cast<float>(draw.uniform(0, 6.28)),
                                    glm::normalize(glm::vec3(draw.uniform(-1, 1), draw.uniform(-1, 1), 1)));
    const Collider box = Collider::obb(glm::vec3(-1), glm::vec3(1), w);
    const float y0 = static_cast<float>(draw.uniform(-0.8, 0.8)), z0 = static_cast<float>(draw.uniform(-0.8, 0.8));
    const float r = static_cast<float>(draw.uniform(0.1, 2.0));
    const int kind = i % 5;
    auto make = [&](float gap) {
      switch (kind) {
        case 0: return Collider::sphere({1 + r + gap, y0, z0}, r, w);
        case 1: return Collider::point({1 + gap, y0, z0}, w);
        case 2: return Collider::obb({1 + gap, -1, -1}, {3 + gap, 1, 1}, w);  // face on face
        case 3: return Collider::capsule({1 + r + gap, -1, z0}, {1 + r + gap, 1, z0}, r, w);
        default: {  // a sphere off a corner, along the diagonal: the corner is its closest point
          const float d = (r + gap) / std::sqrt(3.0f);
          return Collider::sphere({1 + d, 1 + d, 1 + d}, r, w);
        }
      }
    };
    const double delta = oracle::cgal::judge(box, make(0.0f)).delta;
    for (const double sign : {1.0, -1.0}) {
      const Collider other = make(static_cast<float>(4.0 * delta * sign));
      const bool expected = sign < 0;
      const oracle::cgal::Verdict v = oracle::cgal::judge(box, other);
      const Case c{box, other, ""};
      EXPECT_EQ(v.collides, expected) << fw::cases::formatCase(c);
      EXPECT_FALSE(v.inBand) << fw::cases::formatCase(c);
      EXPECT_EQ(collidesWith(box, other), expected) << fw::cases::formatCase(c);
      EXPECT_EQ(pairFunction(other, box), expected) << fw::cases::formatCase(c);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 800);
}

TEST(RigidMotion, SharedRotationAndTranslationKeepTheVerdictOutsideBand) {
  fw::cases::RandomSource draw(99);
  int checked = 0;
  for (int i = 0; i < 4000; ++i) {
    Case c = fw::cases::generateCase(draw, i % 9);
    const oracle::cgal::Verdict before = oracle::cgal::judge(c.a, c.b);
    const glm::mat4 motion =
        glm::translate(glm::mat4(1.0f), glm::vec3(draw.uniform(-5, 5), draw.uniform(-5, 5), draw.uniform(-5, 5))) *
        glm::rotate(glm::mat4(1.0f), static_cast<float>(draw.uniform(0, 6.28)), glm::normalize(glm::vec3(1, 2, 3)));
    c.a.world = motion * c.a.world;
    c.b.world = motion * c.b.world;
    const oracle::cgal::Verdict after = oracle::cgal::judge(c.a, c.b);
    // The float rounding of the moved matrices perturbs the shapes by far less than the band; aabbs
    // change shape under rotation (their world bounds), so they are excluded.
    if (before.inBand || after.inBand) continue;
    const bool hasAabb = fw::cases::formatCase(c).find("\"aabb\"") != std::string::npos;
    if (hasAabb) continue;
    ++checked;
    EXPECT_EQ(collidesWith(c.a, c.b), before.collides) << fw::cases::formatCase(c);
  }
  EXPECT_GT(checked, 1000);
}

}  // namespace
