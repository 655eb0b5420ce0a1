// fuzz/bvh: libFuzzer target for fw::collision::BroadPhase. The input bytes build a small scene of
// mixed shapes (points, spheres, aabbs, obbs with shear / flat / singular matrices, capsules, small
// bvh colliders and now and then a bvh chain thousands of levels deep; coordinates from 1e-3 to 1e4
// and, rarely, towards the float limit (1e20 .. 1e37); repeated values so that shapes touch and
// coincide), drawn through fw::cases::RandomSource,
// and rays (some aimed at box corners, i.e. grazing). It reports a finding when
//  - selfPairs, query or tree-vs-tree pairs differ from brute force over the same narrow phase
//    (exact: the tree may only prune what cannot collide);
//  - closestHit / anyHit differ from casting against every object (exact, ties to the smaller id);
//  - refit after moving the objects answers differently from a rebuild, with or without a
//    PairCache (margins from the input) kept from before the motion;
//  - a per-object ray hit differs from the independent bisection reference (reference_ray.hpp) by
//    more than 1e-4 relative, unless oracle::cgal puts the disputed segment in the band;
//  - a pair verdict (up to 8 bounds-overlapping pairs per input) differs from oracle::cgal outside
//    the band (reported with the pair's case line).
// Findings are reported through fuzz/finding.hpp (abort under libFuzzer, counted by the replay driver).
#include "../finding.hpp"
#include "fw/base/error.hpp"
#include "fw/cases/cases.hpp"
#include "fw/collision/broad_phase.hpp"
#include "fw/collision/ray.hpp"
#include "fw/collision/shape_codec.hpp"
#include "oracle/cgal/oracle.hpp"
#include "oracle/embree/brute_force.hpp"
#include "oracle/embree/bvh_check.hpp"
#include "oracle/embree/reference_ray.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <vector>

namespace {

using fw::collision::BroadPhase;
using fw::collision::Collider;
using fw::collision::LeafPair;
using fw::collision::Ray;
using fw::collision::RayHit;

/// The input's random choices: fw::cases::RandomSource over the bytes (read from the front, then an engine
/// seeded by them), with the scene's value distribution on top.
class Bytes {
 public:
  explicit Bytes(std::span<const std::uint8_t> data) : draw_(data) {}
  std::uint8_t byte() { return draw_.byte(); }
  int index(int n) { return byte() % n; }
  double unit() { return (static_cast<double>(byte()) * 256.0 + byte()) / 65535.0; }
  /// A coordinate: mostly in [-1, 1] * scale, sometimes a value seen before (touching, coincident).
  float value(float scale) {
    const int kind = index(8);
    if (kind == 0 && !seen_.empty()) return seen_[byte() % seen_.size()];
    if (kind == 1) return 0.0f;
    const float v = static_cast<float>((unit() * 2.0 - 1.0) * scale);
    if (seen_.size() < 64) seen_.push_back(v);
    return v;
  }
  /// The scene's scale: mostly around 1, sometimes tiny or large, and (the extreme choices)
  /// towards the float limit, where a coordinate of [-1, 1] * scale reaches +-3e38.
  float scale() {
    constexpr float kScales[] = {1.0f, 1.0f, 2.0f, 0.5f, 1e-3f, 10.0f, 1e4f, 1.0f};
    const int k = index(8);
    if (k == 7 && index(4) == 0) return static_cast<float>(std::pow(10.0, 20.0 + 17.0 * unit()));  // 1e20 .. 1e37
    return kScales[k];
  }

 private:
  fw::cases::RandomSource draw_;
  std::vector<float> seen_;
};

/// This input's scene is at the extreme scale (1e20 .. 1e37). Until robust is right over the whole
/// float range (docs/collision.md, "Extreme inputs"), a mismatch there is not a finding unless FUZZ_EXTREME_CHECKS is
/// set: such inputs still run every check, so crashes, hangs and UB are caught.
bool gExtremeScale = false;
struct NotAFinding {};
/// The input's objects, printed as a shapes file (the codec's SHAPE lines) with a finding.
const std::vector<Collider>* gObjects = nullptr;

bool extremeChecks() {
  static const bool on = std::getenv("FUZZ_EXTREME_CHECKS") != nullptr;
  return on;
}

/// Reports a mismatch (fuzz/finding.hpp) with the input's objects as a shapes file and, for a pair
/// verdict, the pair's case line.
[[noreturn]] void fail(const std::string& what, const std::string& caseLine = {}) {
  if (gExtremeScale && !extremeChecks()) throw NotAFinding{};
  std::string details;
  if (gObjects != nullptr) {
    details = "the objects (a shapes file for `testbed pairs` / `testbed raycast`):";
    for (const Collider& c : *gObjects) {
      details += '\n';  // (not "\n" + ...: operator+ on a literal trips GCC 12's -Wrestrict)
      details += fw::collision::encodeShape(c);
    }
  }
  fuzz::report({"mismatch: " + what, caseLine, details});
}

glm::mat4 matrix(Bytes& in, float scale) {
  glm::mat4 m(1.0f);
  switch (in.index(6)) {
    case 0: break;
    case 1:  // rotation + scale
      m = glm::rotate(m, static_cast<float>(in.unit() * 6.3),
                      glm::normalize(glm::vec3(in.value(1), in.value(1), in.value(1)) + glm::vec3(1e-3f, 0, 0)));
      m = glm::scale(m,
                     glm::vec3(0.2f + static_cast<float>(in.unit()) * 2.0f, 0.2f + static_cast<float>(in.unit()) * 2.0f,
                               0.2f + static_cast<float>(in.unit()) * 2.0f));
      break;
    case 2:  // any linear map (shear)
    case 3:
      for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) m[c][r] = in.value(1.5f);
      break;
    case 4:  // singular: a zero column or a dependent one
      for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) m[c][r] = in.value(1.5f);
      if (in.index(2) == 0)
        m[in.index(3)] = glm::vec4(0, 0, 0, 0);
      else
        m[2] = glm::vec4(glm::vec3(m[0]) * in.value(1) + glm::vec3(m[1]) * in.value(1), 0.0f);
      break;
    default:  // scale only, possibly zero on an axis
      m = glm::scale(m, glm::vec3(in.value(2), in.value(2), in.value(2)));
      break;
  }
  m[3] = glm::vec4(in.value(4.0f * scale), in.value(4.0f * scale), in.value(4.0f * scale), 1.0f);
  return m;
}

Collider shape(Bytes& in, float scale, int depth) {
  const glm::mat4 w = matrix(in, scale);
  auto p = [&] { return glm::vec3(in.value(scale), in.value(scale), in.value(scale)); };
  switch (in.index(depth > 1 ? 5 : 6)) {
    case 0: return Collider::point(p(), w);
    case 1: return Collider::sphere(p(), std::abs(in.value(scale)), w);
    case 2:
    case 3: {
      const glm::vec3 a = p(), b = p();
      return in.index(2) == 0 ? Collider::aabb(glm::min(a, b), glm::max(a, b), w)
                              : Collider::obb(glm::min(a, b), glm::max(a, b), w);
    }
    case 4: return Collider::capsule(p(), p(), std::abs(in.value(scale)), w);
    default: {
      if (depth == 0 && in.index(16) == 0) {
        // Deep nesting: a chain of 100 .. 5200 bvh levels around one leaf, built bottom-up
        // (iteratively), each level the identity or a small translation.
        Collider node = shape(in, scale, 2);
        const int levels = 100 + 20 * in.byte();
        for (int i = 0; i < levels; ++i) {
          std::vector<Collider> kids;
          kids.push_back(std::move(node));
          const glm::mat4 m = in.index(2) == 0
                                  ? glm::mat4(1.0f)
                                  : glm::translate(glm::mat4(1.0f), glm::vec3(in.value(scale), 0.0f, 0.0f) * 1e-3f);
          node = Collider::bvh(std::move(kids), m);
        }
        node.world = w;
        return node;
      }
      std::vector<Collider> kids;
      const int n = in.index(4);
      for (int i = 0; i < n; ++i) kids.push_back(shape(in, scale, depth + 1));
      return Collider::bvh(std::move(kids), w);
    }
  }
}

void checkRays(const BroadPhase& tree, const std::vector<Collider>& objects, const std::vector<Ray>& rays,
               const char* when) {
  for (std::size_t r = 0; r < rays.size(); ++r) {
    const auto a = tree.closestHit(rays[r]);
    const auto b = oracle::embree::bruteForceHit(objects, rays[r]);
    if (a.has_value() != b.has_value() || (a && (a->id != b->id || a->t != b->t))) {
      fail(std::string(when) + ": closestHit differs from brute force on ray " + std::to_string(r));
    }
    if (tree.anyHit(rays[r]) != b.has_value()) fail(std::string(when) + ": anyHit differs on ray " + std::to_string(r));
  }
}

int testOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in(std::span<const std::uint8_t>(data, size));
  const float scale = in.scale();
  gExtremeScale = scale > 1e19f;
  std::vector<Collider> objects;
  const int n = 1 + in.index(24);
  for (int i = 0; i < n; ++i) objects.push_back(shape(in, scale, 0));
  gObjects = &objects;
  for (const Collider& c : objects) {
    try {
      fw::collision::validate(c);
      (void)fw::collision::worldBounds(c);  // world bounds beyond the float range: refused (documented)
    } catch (const fw::Error&) {
      return 0;  // e.g. overflow to inf at 1e4 scale: rejected inputs are not answered
    }
  }
  std::vector<Ray> rays;
  const int nr = 1 + in.index(12);
  for (int i = 0; i < nr; ++i) {
    Ray ray;
    ray.origin = glm::vec3(in.value(5.0f * scale), in.value(5.0f * scale), in.value(5.0f * scale));
    if (in.index(3) == 0) {  // aim at a corner of some object's bounds: grazing rays
      const auto b = fw::collision::worldBounds(objects[in.index(static_cast<int>(objects.size()))]);
      if (!b.isEmpty())
        ray.dir = glm::vec3(in.index(2) ? b.min.x : b.max.x, in.index(2) ? b.min.y : b.max.y,
                            in.index(2) ? b.min.z : b.max.z) -
                  ray.origin;
    } else {
      ray.dir = glm::vec3(in.value(1), in.value(1), in.value(1));
    }
    ray.tmax = static_cast<float>(in.unit() * 3.0);
    if (!std::isfinite(ray.dir.x + ray.dir.y + ray.dir.z)) continue;
    if (glm::dot(ray.dir, ray.dir) == 0.0f) continue;  // no direction: rejected by validate(Ray)
    rays.push_back(ray);
  }

  // ---- tree against brute force
  BroadPhase tree = BroadPhase::build(objects);
  const auto pairs = tree.selfPairs();
  if (pairs != oracle::embree::bruteForcePairs(objects, false)) fail("selfPairs differs from brute force");
  // A pair cache with margins from the input (zero included); checked again after the motion below.
  fw::collision::PairCache cache(static_cast<float>(in.unit() * 0.5),
                                 static_cast<float>(in.unit() * in.unit() * scale));
  if (tree.selfPairs(cache) != pairs) fail("selfPairs(cache) differs from selfPairs");
  {
    std::vector<std::uint32_t> expected;
    for (std::uint32_t i = 0; i < objects.size(); ++i)
      if (fw::collision::collidesWith(objects[0], objects[i])) expected.push_back(i);
    if (tree.query(objects[0]) != expected) fail("query differs from brute force");
    std::vector<LeafPair> cross;
    for (std::uint32_t i = 0; i < objects.size(); ++i)
      for (std::uint32_t j = 0; j < objects.size(); ++j)
        if (fw::collision::collidesWith(objects[i], objects[j])) cross.push_back({i, j});
    if (tree.pairs(tree) != cross) fail("tree-vs-tree pairs differ from brute force");
  }
  checkRays(tree, objects, rays, "built");

  // ---- manual hierarchy: the scene as one bvh collider, against brute force over its placed leaves
  {
    const Collider root = Collider::bvh(objects);
    const BroadPhase manual = BroadPhase::fromHierarchy(root);
    if (manual.query(objects[0]).empty() == fw::collision::collidesWith(root, objects[0])) {
      fail("manual hierarchy query differs from collidesWith");
    }
    std::vector<LeafPair> expected;
    std::vector<fw::collision::PlacedCollider> leaves;
    for (std::uint32_t i = 0; i < manual.leafCount(); ++i)
      leaves.push_back(fw::collision::PlacedCollider::place(manual.leafCollider(i), manual.leafWorld(i)));
    for (std::uint32_t i = 0; i < manual.leafCount(); ++i)
      for (std::uint32_t j = i + 1; j < manual.leafCount(); ++j)
        if (fw::collision::collides(leaves[i], leaves[j])) expected.push_back({i, j});
    if (manual.selfPairs() != expected) fail("manual hierarchy selfPairs differ from brute force over its leaves");
    for (std::size_t r = 0; r < rays.size(); ++r) {
      const auto a = manual.closestHit(rays[r]);
      std::optional<RayHit> b;
      for (std::uint32_t i = 0; i < manual.leafCount(); ++i) {
        const auto t = fw::collision::raycast(manual.leafCollider(i), manual.leafWorld(i), rays[r]);
        if (t && (!b || *t < b->t)) b = RayHit{i, *t};
      }
      if (a.has_value() != b.has_value() || (a && (a->id != b->id || a->t != b->t))) {
        fail("manual hierarchy closestHit differs from brute force over its leaves on ray " + std::to_string(r));
      }
    }
  }

  // ---- per-object rays against the independent reference
  for (std::size_t r = 0; r < rays.size(); ++r) {
    const Ray& ray = rays[r];
    const double dirLength = glm::length(glm::dvec3(ray.dir));
    for (std::uint32_t i = 0; i < objects.size(); ++i) {
      const auto a = fw::collision::raycast(objects[i], ray);
      const auto b =
          oracle::embree::referenceRaycast(objects[i], glm::dvec3(ray.origin), glm::dvec3(ray.dir), ray.tmax);
      if (!a && !b) continue;
      const auto bounds = fw::collision::worldBounds(objects[i]);
      if (a && b) {
        const double tol =
            1e-4 * std::max(*a, *b) + oracle::embree::rayDelta(ray, std::max(*a, *b), bounds) / dirLength;
        if (std::abs(*a - *b) <= tol) continue;
      }
      const double early = std::min(a ? *a : INFINITY, b ? *b : INFINITY);
      const double late = std::min(std::max(a ? *a : INFINITY, b ? *b : INFINITY), static_cast<double>(ray.tmax));
      const double tol = 1e-4 * early + oracle::embree::rayDelta(ray, early, bounds) / dirLength;
      const auto v = oracle::cgal::judge(oracle::embree::segmentCollider(ray, std::min(early + tol, late)), objects[i]);
      if (!v.inBand) {
        fail("ray " + std::to_string(r) + " object " + std::to_string(i) + ": ours " +
             (a ? std::to_string(*a) : "miss") + ", reference " + (b ? std::to_string(*b) : "miss") +
             ", outside the band");
      }
    }
  }

  // ---- a few pair verdicts against the exact oracle
  int judged = 0;
  for (std::uint32_t i = 0; i < objects.size() && judged < 8; ++i) {
    for (std::uint32_t j = i + 1; j < objects.size() && judged < 8; ++j) {
      if (!fw::collision::worldBounds(objects[i]).overlaps(fw::collision::worldBounds(objects[j]))) continue;
      ++judged;
      const auto v = oracle::cgal::judge(objects[i], objects[j]);
      const bool ours = std::binary_search(pairs.begin(), pairs.end(), LeafPair{i, j});
      if (ours != v.collides && !v.inBand)
        fail("pair (" + std::to_string(i) + ", " + std::to_string(j) + ") differs from the exact oracle",
             fw::cases::formatCase({objects[i], objects[j], {}, 0}));
    }
  }

  // ---- refit after motion answers as a rebuild
  for (Collider& c : objects) c.world[3] += glm::vec4(in.value(scale), in.value(scale), in.value(scale), 0.0f);
  for (const Collider& c : objects) {
    try {
      fw::collision::validate(c);
      (void)fw::collision::worldBounds(c);
    } catch (const fw::Error&) {
      return 0;
    }
  }
  tree.refit(objects);
  const BroadPhase rebuilt = BroadPhase::build(objects);
  if (tree.selfPairs() != rebuilt.selfPairs()) fail("refit pairs differ from rebuild");
  if (tree.selfPairs(cache) != rebuilt.selfPairs()) fail("selfPairs(cache) after the motion differs from a rebuild");
  checkRays(tree, objects, rays, "refit");
  return 0;
}

}  // namespace

const fuzz::TargetInfo& fuzz::targetInfo() {
  static const TargetInfo kInfo{"fuzz_bvh",
                                "the broad-phase target: bytes -> a scene of shapes and rays, the BVH checked against "
                                "brute force, Embree and the exact oracle",
                                nullptr};
  return kInfo;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    return testOneInput(data, size);
  } catch (const NotAFinding&) {
    return 0;  // a mismatch at the extreme scale, not counted yet (see gExtremeScale)
  }
}
