// tests/bvh: fw::collision::BroadPhase against brute force, Embree + the exact CGAL oracle, and an
// independent reference ray cast; refit against rebuild; degenerate trees.
#include "fw/base/error.hpp"
#include "fw/cases/cases.hpp"
#include "fw/cases/random_scene.hpp"
#include "fw/collision/broad_phase.hpp"
#include "fw/collision/ray.hpp"
#include "oracle/embree/brute_force.hpp"
#include "oracle/embree/bvh_check.hpp"
#include "oracle/embree/embree_scene.hpp"
#include "oracle/embree/reference_ray.hpp"
#include "same_tree.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace {

using namespace fw::collision;

using oracle::embree::bruteForceHit;
using oracle::embree::bruteForcePairs;

void expectSameHits(const BroadPhase& tree, const std::vector<Collider>& objects, const std::vector<Ray>& rays,
                    std::size_t* hitCount = nullptr) {
  std::size_t hits = 0;
  for (std::size_t r = 0; r < rays.size(); ++r) {
    const auto a = tree.closestHit(rays[r]);
    const auto b = bruteForceHit(objects, rays[r]);
    ASSERT_EQ(a.has_value(), b.has_value()) << "ray " << r;
    EXPECT_EQ(tree.anyHit(rays[r]), b.has_value()) << "ray " << r;
    if (a) {
      ++hits;
      EXPECT_EQ(a->id, b->id) << "ray " << r;
      EXPECT_EQ(a->t, b->t) << "ray " << r;
    }
  }
  if (hitCount) *hitCount = hits;
}

// ---------------------------------------------------------------- pairs

TEST(BvhPairs, SelfPairsEqualBruteForceOn5kObjects) {
  const auto objects = fw::cases::randomScene(5000, 11);
  const auto tree = BroadPhase::build(objects);
  const auto pairs = tree.selfPairs();
  EXPECT_EQ(pairs, bruteForcePairs(objects, true));
  EXPECT_GT(pairs.size(), objects.size() / 2);  // not a vacuous scene
  for (const auto& p : pairs) EXPECT_LT(p.a, p.b);
}

TEST(BvhPairs, SelfPairsEqualUnprunedBruteForceOn1kObjects) {
  const auto objects = fw::cases::randomScene(1000, 12);
  EXPECT_EQ(BroadPhase::build(objects).selfPairs(), bruteForcePairs(objects, false));
}

TEST(BvhPairs, SelfPairsMatchEmbreeAndExactOracleOn2kObjects) {
  const auto objects = fw::cases::randomScene(2000, 13);
  const auto rays = fw::cases::randomRays(4000, 13, objects);
  const auto report = oracle::embree::checkBvh(objects, rays, {}, 0);
  for (const auto& e : report.examples) ADD_FAILURE() << e;
  EXPECT_EQ(report.pairsMissing, 0u);
  EXPECT_EQ(report.pairsExtra, 0u);
  EXPECT_EQ(report.rayMismatches, 0u);
  EXPECT_EQ(report.embreeMissed, 0u);
  EXPECT_GT(report.truePairs, 1000u);
  // Hit-rate bounds: the rays neither all hit nor all miss.
  EXPECT_GT(report.raysHit, rays.size() / 10);
  EXPECT_LT(report.raysHit, rays.size() * 9 / 10);
}

TEST(BvhPairs, TreeAgainstTreeEqualsBruteForce) {
  const auto a = fw::cases::randomScene(800, 21);
  const auto b = fw::cases::randomScene(700, 22);
  const auto ta = BroadPhase::build(a);
  const auto tb = BroadPhase::build(b);
  std::vector<LeafPair> expected;
  for (std::uint32_t i = 0; i < a.size(); ++i) {
    for (std::uint32_t j = 0; j < b.size(); ++j) {
      if (fw::collision::collidesWith(a[i], b[j])) expected.push_back({i, j});
    }
  }
  EXPECT_EQ(ta.pairs(tb), expected);
  EXPECT_GT(expected.size(), 100u);
}

TEST(BvhQuery, OneColliderEqualsBruteForce) {
  const auto objects = fw::cases::randomScene(2000, 31);
  const auto probes = fw::cases::randomScene(200, 32);
  const auto tree = BroadPhase::build(objects);
  std::size_t total = 0;
  for (const auto& probe : probes) {
    std::vector<std::uint32_t> expected;
    for (std::uint32_t i = 0; i < objects.size(); ++i) {
      if (fw::collision::collidesWith(probe, objects[i])) expected.push_back(i);
    }
    EXPECT_EQ(tree.query(probe), expected);
    total += expected.size();
  }
  EXPECT_GT(total, 0u);
}

// ---------------------------------------------------------------- rays

TEST(BvhRays, ClosestAndAnyHitEqualBruteForce) {
  const auto objects = fw::cases::randomScene(3000, 41);
  const auto rays = fw::cases::randomRays(3000, 42, objects);
  std::size_t hits = 0;
  expectSameHits(BroadPhase::build(objects), objects, rays, &hits);
  EXPECT_GT(hits, rays.size() / 10);
  EXPECT_LT(hits, rays.size() * 9 / 10);
}

TEST(BvhRays, ClosestHitMatchesEmbreeWithin1e4Relative) {
  const auto objects = fw::cases::randomScene(1500, 43);
  const auto rays = fw::cases::randomRays(3000, 44, objects);
  const auto tree = BroadPhase::build(objects);
  const oracle::embree::EmbreeScene embree(objects);
  std::size_t both = 0, differing = 0;
  for (const auto& ray : rays) {
    const auto a = tree.closestHit(ray);
    const auto b = embree.firstHit(ray);
    EXPECT_EQ(embree.occluded(ray), b.has_value());
    if (a.has_value() != b.has_value()) {
      ++differing;
      continue;
    }
    if (!a) continue;
    ++both;
    const double tol = 1e-4 * std::max(a->t, b->t) + 1e-9;
    if (std::abs(a->t - b->t) > tol) ++differing;
  }
  // Differences are only allowed in the band (checked exactly by SelfPairsMatchEmbree...); here
  // random rays almost never graze, so at most a handful may differ.
  EXPECT_LE(differing, 3u);
  EXPECT_GT(both, rays.size() / 10);
}

/// Per shape type: our ray test against the independent bisection reference.
void checkShapeRays(const std::vector<Collider>& shapes, std::uint64_t seed, const char* what,
                    double minHitRate = 0.2) {
  fw::cases::RandomSource rng(seed);
  const auto u = [](fw::cases::RandomSource& d) { return d.uniform(-1.0, 1.0); };
  std::size_t hits = 0, total = 0, inside = 0;
  for (const auto& shape : shapes) {
    const auto b = fw::collision::worldBounds(shape);
    const glm::dvec3 c = (glm::dvec3(b.min) + glm::dvec3(b.max)) * 0.5;
    const double r = glm::length(glm::dvec3(b.max) - glm::dvec3(b.min)) + 1e-3;
    for (int k = 0; k < 40; ++k) {
      Ray ray;
      ray.origin = glm::vec3(c + r * glm::dvec3(u(rng), u(rng), u(rng)));
      const glm::dvec3 target = c + 0.5 * r * glm::dvec3(u(rng), u(rng), u(rng));
      ray.dir = glm::vec3((target - glm::dvec3(ray.origin)) * (0.5 + u(rng) * 0.4));
      ray.tmax = 4.0f;
      const auto ours = fw::collision::raycast(shape, ray);
      const auto ref = oracle::embree::referenceRaycast(shape, glm::dvec3(ray.origin), glm::dvec3(ray.dir), ray.tmax);
      ++total;
      if (ours.has_value() != ref.has_value()) {
        // Only a graze may flip: the reference's segment must then pass within 1e-6 of the shape.
        const double t = ours ? *ours : *ref;
        const auto seg = oracle::embree::segmentCollider(ray, t);
        ADD_FAILURE() << what << ": hit/miss differ (ours " << (ours ? *ours : -1.0) << ", reference "
                      << (ref ? *ref : -1.0) << ")";
        (void)seg;
        continue;
      }
      if (!ours) continue;
      ++hits;
      if (*ours == 0.0) ++inside;
      EXPECT_NEAR(*ours, *ref, 1e-4 * std::max(*ours, *ref) + 1e-7) << what;
    }
  }
  EXPECT_GT(static_cast<double>(hits), minHitRate * static_cast<double>(total)) << what;
  EXPECT_LT(hits, total) << what;
  (void)inside;
}

glm::mat4 randomPlacement(fw::cases::RandomSource& rng, bool shear) {
  const auto u = [](fw::cases::RandomSource& d) { return static_cast<float>(d.uniform(-1.0, 1.0)); };
  const auto s = [](fw::cases::RandomSource& d) { return static_cast<float>(d.uniform(0.3, 2.0)); };
  glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(u(rng), u(rng), u(rng)) * 3.0f);
  m = glm::rotate(m, u(rng) * 3.0f, glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(1e-3f)));
  m = glm::scale(m, glm::vec3(s(rng), s(rng), s(rng)));
  if (shear) m = glm::rotate(m, u(rng) * 3.0f, glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(1e-3f)));
  return m;
}

TEST(RayShapes, SphereMatchesReference) {
  fw::cases::RandomSource rng(1);
  std::vector<Collider> s;
  for (int i = 0; i < 30; ++i) s.push_back(Collider::sphere({0.1f, 0.2f, -0.1f}, 0.7f, randomPlacement(rng, true)));
  checkShapeRays(s, 2, "sphere");
}

TEST(RayShapes, AabbMatchesReference) {
  fw::cases::RandomSource rng(3);
  std::vector<Collider> s;
  for (int i = 0; i < 30; ++i)
    s.push_back(Collider::aabb({-0.5f, -0.2f, -1.0f}, {0.5f, 0.3f, 0.1f}, randomPlacement(rng, true)));
  checkShapeRays(s, 4, "aabb");
}

TEST(RayShapes, ShearedObbMatchesReference) {
  fw::cases::RandomSource rng(5);
  std::vector<Collider> s;
  for (int i = 0; i < 40; ++i)
    s.push_back(Collider::obb({-0.5f, -0.2f, -1.0f}, {0.5f, 0.3f, 0.1f}, randomPlacement(rng, true)));
  checkShapeRays(s, 6, "sheared obb");
}

TEST(RayShapes, HullMatchesReference) {
  // Random hulls (qhull) under sheared placements, and a few under rank-2 matrices (flat hulls).
  fw::cases::RandomSource rng(21);
  std::vector<Collider> s;
  for (int i = 0; i < 40; ++i) {
    std::vector<glm::vec3> points;
    for (int k = 0; k < 5 + i % 12; ++k) {
      const auto x = static_cast<float>(rng.uniform(-0.6, 0.6));
      const auto y = static_cast<float>(rng.uniform(-0.6, 0.6));
      const auto z = static_cast<float>(rng.uniform(-0.6, 0.6));
      points.emplace_back(x, y, z);
    }
    glm::mat4 m = randomPlacement(rng, true);
    if (i % 8 == 7) m[2] = glm::vec4(glm::vec3(m[0]) * 0.5f + glm::vec3(m[1]) * 0.7f, 0.0f);
    s.push_back(Collider::convexHull(points, m));
  }
  checkShapeRays(s, 22, "hull", 0.1);
}

TEST(RayShapes, CylinderMatchesReference) {
  // Random cylinders under sheared placements (elliptic, oblique axes).
  fw::cases::RandomSource rng(23);
  std::vector<Collider> s;
  for (int i = 0; i < 40; ++i) {
    const auto x = static_cast<float>(rng.uniform(-0.6, 0.6));
    const auto y = static_cast<float>(rng.uniform(-0.6, 0.6));
    const auto z = static_cast<float>(rng.uniform(-0.6, 0.6));
    const auto r = static_cast<float>(rng.uniform(0.05, 0.5));
    s.push_back(Collider::cylinder({-x, -y, -z}, {x, y, z}, r, randomPlacement(rng, true)));
  }
  checkShapeRays(s, 24, "cylinder");
}

TEST(RayShapes, FlatObbMatchesReference) {
  fw::cases::RandomSource rng(7);
  std::vector<Collider> s;
  for (int i = 0; i < 40; ++i)
    s.push_back(Collider::obb({-0.5f, -0.2f, 0.0f}, {0.5f, 0.3f, 0.0f}, randomPlacement(rng, true)));
  checkShapeRays(s, 8, "flat obb", 0.1);
}

TEST(RayShapes, SingularMatrixObbMatchesReference) {
  // A rank-2 world matrix: the box collapses into a plane hexagon (all three edges nonzero).
  fw::cases::RandomSource rng(9);
  std::vector<Collider> s;
  for (int i = 0; i < 30; ++i) {
    glm::mat4 m = randomPlacement(rng, true);
    m[2] = glm::vec4(glm::vec3(m[0]) * 0.5f + glm::vec3(m[1]) * 0.7f, 0.0f);
    s.push_back(Collider::obb({-0.5f, -0.2f, -1.0f}, {0.5f, 0.3f, 0.1f}, m));
  }
  checkShapeRays(s, 10, "singular obb", 0.1);
}

TEST(RayShapes, CapsuleMatchesReference) {
  fw::cases::RandomSource rng(11);
  std::vector<Collider> s;
  for (int i = 0; i < 30; ++i)
    s.push_back(Collider::capsule({-0.5f, 0.1f, 0.0f}, {0.6f, -0.3f, 0.2f}, 0.3f, randomPlacement(rng, true)));
  checkShapeRays(s, 12, "capsule");
}

TEST(RayShapes, BvhColliderMatchesReference) {
  fw::cases::RandomSource rng(13);
  std::vector<Collider> s;
  for (int i = 0; i < 20; ++i) {
    std::vector<Collider> kids;
    kids.push_back(Collider::sphere({0.5f, 0, 0}, 0.3f));
    kids.push_back(Collider::obb({-0.3f, -0.3f, -0.3f}, {0.3f, 0.3f, 0.3f}, randomPlacement(rng, true)));
    kids.push_back(Collider::capsule({-1, 0, 0}, {-0.5f, 0.5f, 0}, 0.2f));
    s.push_back(Collider::bvh(std::move(kids), randomPlacement(rng, false)));
  }
  checkShapeRays(s, 14, "bvh", 0.05);
}

TEST(RayShapes, RayStartingInsideHitsAtZero) {
  const Ray ray{{0.1f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, 10.0f};
  const glm::mat4 shear = glm::rotate(
      glm::scale(glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0, 0, 1)), {3.0f, 0.5f, 1.0f}), 0.4f, glm::vec3(1, 0, 0));
  for (const Collider& c :
       {Collider::sphere({}, 1.0f), Collider::aabb(glm::vec3(-1.0f), glm::vec3(1.0f)),
        Collider::obb(glm::vec3(-1.0f), glm::vec3(1.0f), shear), Collider::capsule({-1, 0, 0}, {1, 0, 0}, 0.5f),
        Collider::bvh({Collider::sphere({5, 0, 0}, 1.0f), Collider::sphere({}, 1.0f)})}) {
    const auto t = fw::collision::raycast(c, ray);
    ASSERT_TRUE(t.has_value()) << fw::collision::shapeTypeName(c.type);
    EXPECT_EQ(*t, 0.0) << fw::collision::shapeTypeName(c.type);
  }
}

TEST(RayShapes, NonUnitDirectionScalesT) {
  // t is in units of dir: doubling dir halves t; a hit beyond tmax is a miss.
  const Collider s = Collider::sphere({5, 0, 0}, 1.0f);
  const auto t1 = fw::collision::raycast(s, Ray{{0, 0, 0}, {1, 0, 0}, 100.0f});
  const auto t2 = fw::collision::raycast(s, Ray{{0, 0, 0}, {2, 0, 0}, 100.0f});
  ASSERT_TRUE(t1 && t2);
  EXPECT_DOUBLE_EQ(*t1, 4.0);
  EXPECT_DOUBLE_EQ(*t2, 2.0);
  EXPECT_FALSE(fw::collision::raycast(s, Ray{{0, 0, 0}, {1, 0, 0}, 3.9f}).has_value());
}

TEST(RayShapes, InvalidRayIsRejected) {
  const auto tree = BroadPhase::build(std::vector<Collider>{Collider::sphere({}, 1.0f)});
  EXPECT_THROW((void)tree.closestHit(Ray{{NAN, 0, 0}, {1, 0, 0}, 1.0f}), fw::Error);
  EXPECT_THROW((void)tree.closestHit(Ray{{0, 0, 0}, {1, 0, 0}, -1.0f}), fw::Error);
  EXPECT_THROW((void)tree.closestHit(Ray{{0, 0, 0}, {0, 0, 0}, 1.0f}), fw::Error);   // no direction
  EXPECT_THROW((void)tree.anyHit(Ray{{0, 0, 0}, {1e-45f, 0, 0}, 1.0f}), fw::Error);  // |dir|^2 underflows
  EXPECT_NO_THROW((void)tree.closestHit(Ray{{0, 0, 0}, {1e-19f, 0, 0}, 1.0f}));      // tiny but valid
}

// ---------------------------------------------------------------- analytic world-space hits
// Expected t from textbook formulas written here (the quadratic with its discriminant; slabs in
// the box's own local space through the hand-inverted matrix), sharing no code with ray.cpp.

/// First t >= 0 of |o + t d - c| = r (or 0 inside), by the plain quadratic formula.
std::optional<double> quadraticHit(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& c, double r,
                                   double tmax) {
  const glm::dvec3 f = o - c;
  const double a = glm::dot(d, d), b = glm::dot(d, f), k = glm::dot(f, f) - r * r;
  if (k <= 0) return 0.0;
  const double disc = b * b - a * k;
  if (disc < 0 || b > 0) return std::nullopt;
  const double t = (-b - std::sqrt(disc)) / a;
  return t <= tmax ? std::optional<double>(t) : std::nullopt;
}

/// Slabs against [-1, 1]^3 in local coordinates (o, d already mapped by the inverse matrix).
std::optional<double> localSlabs(const glm::dvec3& o, const glm::dvec3& d, double tmax) {
  double enter = -INFINITY, exit = INFINITY;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0) {
      if (std::abs(o[i]) > 1) return std::nullopt;
      continue;
    }
    double t1 = (-1 - o[i]) / d[i], t2 = (1 - o[i]) / d[i];
    if (t1 > t2) std::swap(t1, t2);
    enter = std::max(enter, t1);
    exit = std::min(exit, t2);
  }
  if (enter > exit || exit < 0 || enter > tmax) return std::nullopt;
  return std::max(enter, 0.0);
}

void expectSameT(const std::optional<double>& got, const std::optional<double>& want, const Ray& ray) {
  ASSERT_EQ(got.has_value(), want.has_value())
      << "origin " << ray.origin.x << " " << ray.origin.y << " " << ray.origin.z << " dir " << ray.dir.x << " "
      << ray.dir.y << " " << ray.dir.z;
  if (want) {
    EXPECT_NEAR(*got, *want, 1e-9 * (1 + *want));
  }
}

/// The worked example of a test: `ray` hits `shape` at `t` (worked out by hand).
void expectHitAt(const Collider& shape, const Ray& ray, double t) {
  const auto got = fw::collision::raycast(shape, ray);
  ASSERT_TRUE(got.has_value());
  EXPECT_NEAR(*got, t, 1e-12);
}

/// A float uniform in [-1, 1).
float signedUnit(fw::cases::RandomSource& d) { return static_cast<float>(d.uniform(-1.0, 1.0)); }

/// Casts 2000 rays made by `makeRay(rng)` (one fw::cases::RandomSource seeded `seed`) at `shape` and
/// compares each hit with `want(ray)`, the test's own answer; returns how many of them `want` hits.
template <class MakeRay, class Want>
int castRandomRays(const Collider& shape, std::uint64_t seed, MakeRay makeRay, Want want) {
  fw::cases::RandomSource rng(seed);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const Ray ray = makeRay(rng);
    const std::optional<double> expected = want(ray);
    expectSameT(fw::collision::raycast(shape, ray), expected, ray);
    hits += expected.has_value();
  }
  return hits;
}

TEST(RayAnalytic, ScaledSphereHitsWhereTheQuadraticSays) {
  // centre (1, 2, 3) under translate(4, 0, 0) * scale(2, 3, 1): (6, 6, 3); radius 0.5 * 3 (largest column).
  const glm::mat4 w =
      glm::translate(glm::mat4(1.0f), glm::vec3(4, 0, 0)) * glm::scale(glm::mat4(1.0f), glm::vec3(2, 3, 1));
  const Collider ball = Collider::sphere({1, 2, 3}, 0.5f, w);
  const glm::dvec3 c(6, 6, 3);
  const double r = 1.5;
  // By hand: from (0, 6, 3) along (2, 0, 0), (2t - 6)^2 = 2.25 at t = 2.25.
  expectHitAt(ball, Ray{{0, 6, 3}, {2, 0, 0}, 10.0f}, 2.25);
  const auto u = signedUnit;
  const int hits = castRandomRays(
      ball, 91,
      [&](fw::cases::RandomSource& rng) {
        const glm::vec3 origin(6 + 6 * u(rng), 6 + 6 * u(rng), 3 + 6 * u(rng));
        const glm::vec3 target(6 + 2 * u(rng), 6 + 2 * u(rng), 3 + 2 * u(rng));
        return Ray{origin, (target - origin) * (0.5f + u(rng) * 0.25f), 4.0f};
      },
      [&](const Ray& ray) { return quadraticHit(glm::dvec3(ray.origin), glm::dvec3(ray.dir), c, r, ray.tmax); });
  EXPECT_GT(hits, 400);
  EXPECT_LT(hits, 1800);
}

TEST(RayAnalytic, ShearedBoxHitsWhereLocalSlabsSay) {
  // x' = x + 2y (then scaled by (1, 1, 0.5) and moved by (1, -2, 3)): the local box [-1, 1]^3 is a
  // parallelepiped. Its inverse, by hand: x = x' - 2y', y = y', z = 2 z' (after the translation).
  glm::mat4 shear(1.0f);
  shear[1][0] = 2.0f;
  const glm::mat4 w =
      glm::translate(glm::mat4(1.0f), glm::vec3(1, -2, 3)) * shear * glm::scale(glm::mat4(1.0f), glm::vec3(1, 1, 0.5f));
  const Collider box = Collider::obb(glm::vec3(-1), glm::vec3(1), w);
  auto toLocal = [](const glm::dvec3& p) {
    const glm::dvec3 q = p - glm::dvec3(1, -2, 3);
    return glm::dvec3(q.x - 2 * q.y, q.y, 2 * q.z);
  };
  auto dirToLocal = [](const glm::dvec3& d) { return glm::dvec3(d.x - 2 * d.y, d.y, 2 * d.z); };
  // By hand: along +x at y' = -1.5 (local y = 0.5), z' = 3: x' = x + 2 * 0.5 + 1 enters at local x = -1,
  // i.e. x' = 1, so from x' = -10 at t = 11.
  expectHitAt(box, Ray{{-10, -1.5f, 3}, {1, 0, 0}, 100.0f}, 11.0);
  const auto u = signedUnit;
  const int hits = castRandomRays(
      box, 92,
      [&](fw::cases::RandomSource& rng) {
        const glm::vec3 origin(1 + 8 * u(rng), -2 + 8 * u(rng), 3 + 8 * u(rng));
        const glm::vec3 target(1 + 3 * u(rng), -2 + 1.5f * u(rng), 3 + 0.6f * u(rng));
        return Ray{origin, target - origin, 1.5f};
      },
      [&](const Ray& ray) {
        return localSlabs(toLocal(glm::dvec3(ray.origin)), dirToLocal(glm::dvec3(ray.dir)), ray.tmax);
      });
  EXPECT_GT(hits, 400);
  EXPECT_LT(hits, 1800);
}

TEST(RayAnalytic, SingularBoxHitsInsideItsPlaneHexagon) {
  // A bvh whose world matrix has a zero second column (rank 2) holding a rotated, sheared box: the
  // placed box is a hexagon in the plane of the parent's first and third columns, flat to double
  // rounding, and its three cross-product normals are all that plane's normal up to rounding. Every
  // ray aimed at a point c + sum s_i e_i with |s_i| <= 0.8 (strictly inside the hexagon) from off the
  // plane must hit it where it crosses the plane, by hand: t = n . (c - o) / n . d, n = W0 x W2.
  // (fuzz/bvh found a miss here: the thin slabs of the three normals were intersected together and
  // their rounded intervals, e.g. [2.569344699720951, 2.569344699720952], did not overlap.)
  fw::cases::RandomSource rng(93);
  const auto u = [](fw::cases::RandomSource& d) { return d.uniform(-1.0, 1.0); };
  const glm::vec3 lo(-0.5f, -0.2f, -1.0f), hi(0.5f, 0.3f, 0.1f);
  int rays = 0;
  for (int b = 0; b < 400; ++b) {
    glm::mat4 parent = randomPlacement(rng, true);
    parent[1] = glm::vec4(0.0f);
    const glm::mat4 child = randomPlacement(rng, true);
    const Collider tree = Collider::bvh({Collider::obb(lo, hi, child)}, parent);
    const glm::dmat4 w = glm::dmat4(parent) * glm::dmat4(child);
    const glm::dvec3 c = glm::dvec3(w * glm::dvec4((glm::dvec3(lo) + glm::dvec3(hi)) * 0.5, 1.0));
    std::array<glm::dvec3, 3> e{};
    for (int i = 0; i < 3; ++i) e[i] = glm::dvec3(w[i]) * ((static_cast<double>(hi[i]) - lo[i]) * 0.5);
    const glm::dvec3 n =
        glm::normalize(glm::cross(glm::dvec3(glm::dmat4(parent)[0]), glm::dvec3(glm::dmat4(parent)[2])));
    for (int k = 0; k < 50; ++k) {
      const glm::dvec3 target = c + 0.8 * (u(rng) * e[0] + u(rng) * e[1] + u(rng) * e[2]);
      const glm::vec3 origin = glm::vec3(c + 4.0 * glm::dvec3(u(rng), u(rng), u(rng)));
      const Ray ray{origin, glm::vec3((target - glm::dvec3(origin)) * 0.5), 4.0f};
      const glm::dvec3 d(ray.dir), o(ray.origin);
      if (std::abs(glm::dot(n, d)) < 0.1 * glm::length(d)) continue;  // keep well clear of grazing
      const double want = glm::dot(n, c - o) / glm::dot(n, d);
      const auto got = fw::collision::raycast(tree, ray);
      ++rays;
      ASSERT_TRUE(got.has_value()) << "box " << b << " ray " << k << " should hit at t = " << want;
      EXPECT_NEAR(*got, want, 1e-9 * (1.0 + want)) << "box " << b << " ray " << k;
    }
  }
  EXPECT_GT(rays, 10000);
}

// ---------------------------------------------------------------- refit

TEST(BvhRefit, RefitAfterMotionAnswersAsRebuild) {
  auto objects = fw::cases::randomScene(3000, 51);
  auto tree = BroadPhase::build(objects);
  fw::cases::RandomSource rng(52);
  const auto u = [](fw::cases::RandomSource& d) { return static_cast<float>(d.uniform(-3.0, 3.0)); };
  for (auto& c : objects) {
    c.world = glm::translate(glm::mat4(1.0f), glm::vec3(u(rng), u(rng), u(rng))) * c.world;
    if (u(rng) > 2.0f) c.world = c.world * glm::rotate(glm::mat4(1.0f), u(rng), glm::vec3(0, 1, 0));
  }
  tree.refit(objects);
  const auto rebuilt = BroadPhase::build(objects);
  EXPECT_EQ(tree.selfPairs(), rebuilt.selfPairs());
  EXPECT_EQ(tree.selfPairs(), bruteForcePairs(objects, true));
  const auto rays = fw::cases::randomRays(1000, 53, objects);
  for (const auto& ray : rays) {
    const auto a = tree.closestHit(ray);
    const auto b = rebuilt.closestHit(ray);
    ASSERT_EQ(a.has_value(), b.has_value());
    if (a) {
      EXPECT_EQ(a->id, b->id);
      EXPECT_EQ(a->t, b->t);
    }
  }
  // refit(objects) after the vector moved (a copy) gives the same answers too.
  const auto copy = objects;
  tree.refit(copy);
  EXPECT_EQ(tree.selfPairs(), rebuilt.selfPairs());
  EXPECT_THROW(tree.refit(std::span<const Collider>(copy.data(), copy.size() - 1)), fw::Error);
}

// ---------------------------------------------------------------- pair cache (small motion)

/// Every object moved by `step` along a fixed random direction of its own (turning a little too).
void drift(std::vector<Collider>& objects, float step, std::uint64_t seed) {
  fw::cases::RandomSource rng(seed);
  for (auto& c : objects) {
    const glm::vec3 d(static_cast<float>(rng.uniform(-1.0, 1.0)), static_cast<float>(rng.uniform(-1.0, 1.0)),
                      static_cast<float>(rng.uniform(-1.0, 1.0)));
    c.world =
        glm::translate(glm::mat4(1.0f), step * d) * c.world * glm::rotate(glm::mat4(1.0f), step, glm::vec3(0, 0, 1));
  }
}

TEST(BvhPairCache, SmallMotionAnswersAsBruteForceAndRefillsOnlyWhenALeafEscapes) {
  auto objects = fw::cases::randomScene(3000, 61);
  auto tree = BroadPhase::build(objects);
  PairCache cache(0.1f, 0.01f);  // the absolute part covers points (no size) and turns of far leaves
  std::size_t frames = 0;
  for (int f = 0; f < 12; ++f) {
    // Tiny steps first (far inside a tenth of any box's size), then large ones that leave it.
    drift(objects, f < 6 ? 1e-4f : 0.5f, 62);
    tree.refit(objects);
    const auto cached = tree.selfPairs(cache);
    ASSERT_EQ(cached, bruteForcePairs(objects, true)) << "frame " << f;
    ASSERT_EQ(cached, tree.selfPairs()) << "frame " << f;
    ++frames;
    if (f < 6) {
      EXPECT_EQ(cache.fills(), 1u) << "frame " << f << ": no leaf left its grown bounds";
    }
  }
  EXPECT_GT(cache.fills(), 1u);  // the large steps did leave them
  EXPECT_LE(cache.fills(), frames);
  EXPECT_GE(cache.size(), tree.selfPairs().size());
}

TEST(BvhPairCache, AFewEscapedLeavesAreRegrownOneByOne) {
  auto objects = fw::cases::randomScene(3000, 67);
  auto tree = BroadPhase::build(objects);
  PairCache cache(0.1f, 0.01f);
  ASSERT_EQ(tree.selfPairs(cache), tree.selfPairs());
  fw::cases::RandomSource rng(68);
  for (int f = 0; f < 5; ++f) {
    // Ten objects (some the same twice, so pairs of two escaped leaves occur) jump across the scene.
    for (int k = 0; k < 10; ++k) {
      Collider& c = objects[static_cast<std::size_t>(rng.uniform(0.0, 299.0)) * 10 % objects.size()];
      c.world =
          glm::translate(glm::mat4(1.0f), glm::vec3(static_cast<float>(rng.uniform(-5.0, 5.0)), 0.0f, 0.0f)) * c.world;
    }
    tree.refit(objects);
    ASSERT_EQ(tree.selfPairs(cache), bruteForcePairs(objects, true)) << "frame " << f;
  }
  EXPECT_EQ(cache.fills(), 1u);
  EXPECT_GE(cache.regrown(), 5u);
  EXPECT_LE(cache.regrown(), 50u);
}

TEST(BvhPairCache, RebuildOtherTreeAndLegacyAnswerAsWithoutCache) {
  auto objects = fw::cases::randomScene(1500, 63);
  auto tree = BroadPhase::build(objects);
  PairCache cache(0.0f, 0.05f);
  EXPECT_EQ(tree.selfPairs(cache), tree.selfPairs());
  // A rebuilt tree has a new topology: the cache must not reuse its slot pairs.
  drift(objects, 0.01f, 64);
  tree.rebuild(objects);
  EXPECT_EQ(tree.selfPairs(cache), bruteForcePairs(objects, true));
  EXPECT_EQ(cache.fills(), 2u);
  // Another tree over other objects, then back: each use refills for its own tree.
  const auto others = fw::cases::randomScene(800, 65);
  const auto otherTree = BroadPhase::build(others);
  EXPECT_EQ(otherTree.selfPairs(cache), bruteForcePairs(others, true));
  EXPECT_EQ(tree.selfPairs(cache, Algorithm::Legacy), tree.selfPairs(Algorithm::Legacy));
  EXPECT_EQ(cache.fills(), 4u);
  // A copy of a tree refitted to other positions: same topology, the containment test decides.
  auto copy = tree;
  drift(objects, 2.0f, 66);
  copy.refit(objects);
  EXPECT_EQ(copy.selfPairs(cache), bruteForcePairs(objects, true));
  // The empty tree and a manual hierarchy.
  EXPECT_TRUE(BroadPhase().selfPairs(cache).empty());
  const auto manual =
      BroadPhase::fromHierarchy(Collider::bvh(std::vector<Collider>(objects.begin(), objects.begin() + 200)));
  EXPECT_EQ(manual.selfPairs(cache), manual.selfPairs());
  EXPECT_THROW(PairCache(-1.0f), fw::Error);
  EXPECT_THROW(PairCache(0.1f, std::nanf("")), fw::Error);
}

TEST(BvhStableIds, TreeOutlivesAndIgnoresTheCallersVector) {
  // The tree refers to its colliders by id and owns copies: the vector it was built from may grow
  // (reallocate), change or die without the tree's answers changing.
  auto objects = std::make_unique<std::vector<Collider>>(fw::cases::randomScene(500, 81));
  const std::vector<Collider> reference = *objects;
  const auto tree = BroadPhase::build(*objects);
  const auto expected = bruteForcePairs(reference, false);
  objects->reserve(objects->capacity() * 4 + 1);  // every element moves
  for (auto& c : *objects) c = Collider::point({1e4f, 1e4f, 1e4f});
  EXPECT_EQ(tree.selfPairs(), expected);
  objects.reset();  // and dies
  EXPECT_EQ(tree.selfPairs(), expected);
  for (std::uint32_t i = 0; i < tree.leafCount(); ++i) {
    EXPECT_EQ(tree.leafCollider(i).type, reference[i].type);
    EXPECT_EQ(tree.leafCollider(i).params, reference[i].params);
  }
  expectSameHits(tree, reference, fw::cases::randomRays(200, 82, reference));
}

using bvh_test::expectSameTree;

TEST(BvhStableIds, SetWorldByIdAnswersAsRebuild) {
  // setWorld, then refit() (topology kept) or rebuild() (a new tree in place): the pairs of a
  // fresh build, and for rebuild() the fresh build's very tree.
  auto objects = fw::cases::randomScene(800, 83);
  auto tree = BroadPhase::build(objects);
  auto rebuilt = BroadPhase::build(objects);
  fw::cases::RandomSource rng(84);
  const auto u = [](fw::cases::RandomSource& d) { return static_cast<float>(d.uniform(-3.0, 3.0)); };
  for (std::uint32_t i = 0; i < objects.size(); i += 3) {
    objects[i].world = glm::translate(glm::mat4(1.0f), glm::vec3(u(rng), u(rng), u(rng))) * objects[i].world;
    tree.setWorld(i, objects[i].world);
    rebuilt.setWorld(i, objects[i].world);
  }
  tree.refit();
  rebuilt.rebuild();
  const auto fresh = BroadPhase::build(objects);
  EXPECT_EQ(tree.selfPairs(), bruteForcePairs(objects, false));
  EXPECT_EQ(tree.selfPairs(), fresh.selfPairs());
  expectSameTree(rebuilt, fresh);
  EXPECT_THROW(tree.setWorld(static_cast<std::uint32_t>(objects.size()), glm::mat4(1.0f)), fw::Error);
  glm::mat4 bad(1.0f);
  bad[0][0] = NAN;
  EXPECT_THROW(tree.setWorld(0, bad), fw::Error);
}

// ---------------------------------------------------------------- rebuild in place, parallel build

TEST(BvhParallel, SameTreeOnAnyThreadCount) {
  // 40k objects: the top levels split on the caller, then several dozen subtree tasks.
  const auto objects = fw::cases::randomScene(40000, 91);
  const auto serial = BroadPhase::build(objects, {.threads = 1});
  std::size_t nonEmpty = 0;  // empty bvh colliders stay out of the tree
  for (const auto& c : objects) nonEmpty += worldBounds(c).isEmpty() ? 0 : 1;
  ASSERT_EQ(serial.leafOrder().size(), nonEmpty);
  for (const int threads : {2, 3, 8, 0}) {
    SCOPED_TRACE(threads);
    expectSameTree(BroadPhase::build(objects, {.threads = threads}), serial);
    BroadPhase inPlace = BroadPhase::build(fw::cases::randomScene(100, 92));
    inPlace.rebuild(objects, {.threads = threads});
    expectSameTree(inPlace, serial);
  }
  // And that tree answers as the brute force does (the stitched tasks keep every leaf reachable).
  std::vector<int> seen(objects.size(), 0);
  for (const std::uint32_t id : serial.leafOrder()) ++seen[id];
  for (std::size_t i = 0; i < objects.size(); ++i) ASSERT_EQ(seen[i], worldBounds(objects[i]).isEmpty() ? 0 : 1) << i;
  const std::span<const Collider> part(objects.data(), 6000);
  const auto partTree = BroadPhase::build(part, {.threads = 0});
  EXPECT_EQ(partTree.selfPairs(), bruteForcePairs(std::vector<Collider>(part.begin(), part.end()), true));
}

TEST(BvhRebuild, InPlaceEqualsFreshBuildAtAnySize) {
  const auto small = fw::cases::randomScene(700, 93);
  const auto large = fw::cases::randomScene(9000, 94);
  BroadPhase tree = BroadPhase::build(small);
  tree.rebuild(large);  // grows every array
  expectSameTree(tree, BroadPhase::build(large));
  EXPECT_EQ(tree.selfPairs(), bruteForcePairs(large, true));
  tree.rebuild(small);  // shrinks (capacity kept)
  expectSameTree(tree, BroadPhase::build(small));
  EXPECT_EQ(tree.selfPairs(), BroadPhase::build(small).selfPairs());
  EXPECT_EQ(tree.leafCount(), small.size());
  // A manual tree rebuilt over objects becomes a build() tree.
  BroadPhase manual = BroadPhase::fromHierarchy(Collider::bvh(small));
  manual.rebuild(large);
  expectSameTree(manual, BroadPhase::build(large));
  manual.setWorld(0, large[0].world);  // allowed on a build() tree only
  EXPECT_THROW(BroadPhase::fromHierarchy(Collider::bvh(small)).rebuild(), fw::Error);
}

TEST(BvhRebuild, RefusedObjectLeavesTheEmptyTreeOnRebuildAndRefit) {
  auto objects = fw::cases::randomScene(500, 97);
  BroadPhase tree = BroadPhase::build(objects);
  objects[321].world[3][0] = NAN;
  try {
    tree.rebuild(objects);
    ADD_FAILURE() << "a NaN matrix was accepted";
  } catch (const fw::Error& e) {
    EXPECT_NE(std::string(e.what()).find("object 321"), std::string::npos) << e.what();
  }
  EXPECT_EQ(tree.leafCount(), 0u);
  EXPECT_TRUE(tree.nodes().empty());
  EXPECT_TRUE(tree.selfPairs().empty());
  // refit(objects) refuses it the same way.
  BroadPhase refitted = BroadPhase::build(fw::cases::randomScene(500, 97));
  EXPECT_THROW(refitted.refit(objects), fw::Error);
  EXPECT_EQ(refitted.leafCount(), 0u);
  EXPECT_TRUE(refitted.selfPairs().empty());
}

// ---------------------------------------------------------------- degenerate trees

TEST(BvhDegenerate, EmptyTreeAnswersNothing) {
  const BroadPhase empty = BroadPhase::build({});
  EXPECT_TRUE(empty.selfPairs().empty());
  EXPECT_TRUE(empty.query(Collider::sphere({}, 1e6f)).empty());
  EXPECT_FALSE(empty.closestHit(Ray{{0, 0, 0}, {1, 0, 0}, 1e6f}).has_value());
  EXPECT_FALSE(empty.anyHit(Ray{{0, 0, 0}, {1, 0, 0}, 1e6f}));
  EXPECT_EQ(empty.depth(), 0);
  const BroadPhase other = BroadPhase::build(std::vector<Collider>{Collider::sphere({}, 1.0f)});
  EXPECT_TRUE(empty.pairs(other).empty());
  EXPECT_TRUE(other.pairs(empty).empty());
  // Empty bvh colliders are leaves that collide with nothing.
  const std::vector<Collider> hollow = {Collider::bvh({}), Collider::sphere({}, 1.0f), Collider::bvh({})};
  const auto t = BroadPhase::build(hollow);
  EXPECT_TRUE(t.selfPairs().empty());
  EXPECT_EQ(t.query(Collider::sphere({}, 2.0f)), std::vector<std::uint32_t>{1});
}

TEST(BvhDegenerate, OneLeaf) {
  const std::vector<Collider> one = {Collider::obb({-1, -1, -1}, {1, 1, 1})};
  const auto tree = BroadPhase::build(one);
  EXPECT_EQ(tree.depth(), 1);
  EXPECT_TRUE(tree.selfPairs().empty());
  EXPECT_EQ(tree.query(Collider::point({1, 1, 1})), std::vector<std::uint32_t>{0});  // touching counts
  EXPECT_TRUE(tree.query(Collider::point({1, 1, 1.001f})).empty());
  const auto hit = tree.closestHit(Ray{{-3, 0, 0}, {1, 0, 0}, 10.0f});
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->id, 0u);
  EXPECT_DOUBLE_EQ(hit->t, 2.0);
}

TEST(BvhDegenerate, AllLeavesCoincident) {
  const std::vector<Collider> same(300, Collider::capsule({0, 0, 0}, {1, 0, 0}, 0.25f));
  const auto tree = BroadPhase::build(same);
  const auto pairs = tree.selfPairs();
  EXPECT_EQ(pairs.size(), 300u * 299u / 2u);
  EXPECT_EQ(pairs, bruteForcePairs(same, false));
  EXPECT_LE(tree.depth(), 20);
  const auto hit = tree.closestHit(Ray{{0.5f, 3, 0}, {0, -1, 0}, 10.0f});
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->id, 0u);  // ties go to the smallest id
  EXPECT_DOUBLE_EQ(hit->t, 2.75);
}

TEST(BvhDegenerate, HugeAndTinyObjectsMixed) {
  std::vector<Collider> objects = fw::cases::randomScene(1500, 61);
  fw::cases::RandomSource rng(62);
  const auto u = [](fw::cases::RandomSource& d) { return static_cast<float>(d.uniform(-20.0, 20.0)); };
  for (int i = 0; i < 100; ++i) objects.push_back(Collider::sphere({u(rng), u(rng), u(rng)}, 1e-6f));
  for (int i = 0; i < 100; ++i) objects.push_back(Collider::point({u(rng), u(rng), u(rng)}));
  objects.push_back(Collider::aabb(glm::vec3(-1e6f), glm::vec3(1e6f)));  // contains everything
  objects.push_back(Collider::obb(glm::vec3(-3e4f, -1e-3f, -3e4f), glm::vec3(3e4f, 1e-3f, 3e4f)));  // huge thin slab
  const auto tree = BroadPhase::build(objects);
  const auto pairs = tree.selfPairs();
  EXPECT_EQ(pairs, bruteForcePairs(objects, false));
  std::size_t withHuge = 0, nonEmpty = 0;
  for (const auto& p : pairs) withHuge += (p.a == objects.size() - 2 || p.b == objects.size() - 2) ? 1 : 0;
  for (const auto& c : objects) nonEmpty += fw::collision::worldBounds(c).isEmpty() ? 0 : 1;
  EXPECT_EQ(withHuge, nonEmpty - 1);  // the huge box touches everything but itself (and empty bvhs)
  expectSameHits(tree, objects, fw::cases::randomRays(500, 63, objects));
}

/// A chain of nested bvh nodes `depth` deep: an obb per level (overlapping its neighbours), a sphere at the bottom.
Collider chain(int depth) {
  Collider node = Collider::bvh({Collider::sphere({0, 0, 0}, 0.3f)});
  for (int d = 1; d < depth; ++d) {
    const glm::mat4 step = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0.0f, 0.0f));
    node = Collider::bvh({Collider::obb({-0.3f, -0.3f, -0.3f}, {0.3f, 0.3f, 0.3f}), std::move(node)}, step);
  }
  return node;
}

TEST(BvhDegenerate, DeepManualHierarchyMatchesFlatLeaves) {
  const int kDepth = 400;
  const Collider root = chain(kDepth);
  const auto tree = BroadPhase::fromHierarchy(root);
  EXPECT_EQ(tree.leafCount(), static_cast<std::size_t>(kDepth));
  EXPECT_EQ(tree.depth(), kDepth + 1);
  // The same leaves as a flat list of placed colliders: brute force on them.
  std::vector<Collider> flat;
  for (std::uint32_t i = 0; i < tree.leafCount(); ++i) {
    Collider c = tree.leafCollider(i);
    c.world = glm::mat4(tree.leafWorld(i));
    flat.push_back(c);
  }
  EXPECT_EQ(tree.selfPairs(), bruteForcePairs(flat, false));
  EXPECT_GE(tree.selfPairs().size(), static_cast<std::size_t>(kDepth - 2));
  const auto rays = fw::cases::randomRays(300, 71, flat);
  expectSameHits(tree, flat, rays);
  // A query against the hierarchy collides iff the whole bvh collider does.
  for (const Collider& probe : fw::cases::randomScene(100, 72)) {
    EXPECT_EQ(!tree.query(probe).empty(), fw::collision::collidesWith(root, probe));
  }
}

TEST(BvhDegenerate, ManualHierarchyRefitFollowsParentMatrix) {
  Collider root = chain(30);
  auto tree = BroadPhase::fromHierarchy(root);
  const Collider probe = Collider::sphere({100.0f, 0, 0}, 1.0f);
  EXPECT_TRUE(tree.query(probe).empty());
  root.world = glm::translate(glm::mat4(1.0f), glm::vec3(100.0f, 0, 0));
  tree.refit();  // the tree owns its leaves: the caller's motion is not seen without refit(root)
  EXPECT_TRUE(tree.query(probe).empty());
  tree.refit(root);
  EXPECT_FALSE(tree.query(probe).empty());
  EXPECT_EQ(!tree.query(probe).empty(), fw::collision::collidesWith(root, probe));
  root.children.pop_back();
  EXPECT_THROW(tree.refit(root), fw::Error);
  EXPECT_THROW(tree.refit(std::vector<Collider>{}), fw::Error);  // a manual tree takes no object list
}

TEST(BvhDegenerate, InvalidObjectIsRejected) {
  const std::vector<Collider> bad = {Collider::sphere({}, 1.0f), Collider::sphere({NAN, 0, 0}, 1.0f)};
  EXPECT_THROW((void)BroadPhase::build(bad), fw::Error);
}

}  // namespace
