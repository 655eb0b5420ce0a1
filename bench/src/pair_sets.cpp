#include "pair_sets.hpp"

#include "bench_common.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace bench {

using fw::cases::Draw;
using fw::collision::Collider;

std::string_view pairTypeName(PairType type) { return type == PairType::ObbObb ? "obb-obb" : "sphere-obb"; }

std::string_view pairSetName(PairSet set) {
  switch (set) {
    case PairSet::Random: return "random";
    case PairSet::Separated: return "separated";
    case PairSet::Overlapping: return "overlapping";
    case PairSet::NearParallel: return "near_parallel";
    case PairSet::Sheared: return "sheared";
  }
  return "?";
}

bool peersCanTake(PairSet set) { return set != PairSet::Sheared; }

namespace {

/// A box frame: a rotation, or R1 * S * R2 for the sheared set.
glm::mat3 boxFrame(Draw& d, bool sheared) {
  if (!sheared) return randomRotation(d);
  const glm::vec3 s(d.uniform(0.5, 1.5), d.uniform(0.5, 1.5), d.uniform(0.5, 1.5));
  return randomRotation(d) * glm::mat3(glm::scale(glm::mat4(1.0f), s)) * randomRotation(d);
}

/// Half extents of a box of size ~ `size`.
glm::vec3 halfExtents(Draw& d, double size) {
  return {d.uniform(0.2, 1.0) * size, d.uniform(0.2, 1.0) * size, d.uniform(0.2, 1.0) * size};
}

/// The box of half extents h centred at the local origin, placed by frame L at centre c.
Collider box(const glm::vec3& h, const glm::mat3& frame, const glm::vec3& centre) {
  return Collider::obb(-h, h, affine(frame, centre));
}

/// The largest distance of a corner from the centre (the bounding-sphere radius).
float boxRadius(const glm::vec3& h, const glm::mat3& frame) {
  float r = 0.0f;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner((i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z);
    r = std::max(r, glm::length(frame * corner));
  }
  return r;
}

/// The placement range of t (centre distance / (rA + rB)) of a set.
void distanceRange(PairSet set, double& lo, double& hi) {
  switch (set) {
    case PairSet::Separated: lo = 0.75; hi = 1.3; break;
    case PairSet::Overlapping: lo = 0.0; hi = 0.3; break;
    default: lo = 0.0; hi = 1.2; break;
  }
}

constexpr double kGaps[] = {-1e-3, -1e-5, 0.0, 0.0, 1e-5, 1e-3};

ColliderPair obbPair(Draw& d, PairSet set) {
  const glm::vec3 origin(d.uniform(-10, 10), d.uniform(-10, 10), d.uniform(-10, 10));
  const glm::vec3 ha = halfExtents(d, 1.0), hb = halfExtents(d, d.uniform(0.5, 1.5));
  if (set == PairSet::NearParallel) {
    const glm::mat3 ra = randomRotation(d);
    const float angle = static_cast<float>(std::pow(10.0, d.uniform(-6, -2)));
    const glm::mat3 rb = glm::mat3(glm::rotate(glm::mat4(1.0f), angle, randomUnit(d))) * ra;
    const int axis = d.index(3);
    glm::vec3 offset(d.uniform(-0.5, 0.5) * ha.x, d.uniform(-0.5, 0.5) * ha.y, d.uniform(-0.5, 0.5) * ha.z);
    offset[axis] = static_cast<float>((ha[axis] + hb[axis]) * (1.0 + kGaps[d.index(6)])) * (d.chance(0.5) ? 1.0f : -1.0f);
    return {box(ha, ra, origin), box(hb, rb, origin + ra * offset)};
  }
  const bool sheared = set == PairSet::Sheared;
  const glm::mat3 fa = boxFrame(d, sheared), fb = boxFrame(d, sheared);
  double lo = 0, hi = 1;
  distanceRange(set, lo, hi);
  const float dist = static_cast<float>(d.uniform(lo, hi)) * (boxRadius(ha, fa) + boxRadius(hb, fb));
  return {box(ha, fa, origin), box(hb, fb, origin + randomUnit(d) * dist)};
}

ColliderPair sphereObbPair(Draw& d, PairSet set) {
  const glm::vec3 origin(d.uniform(-10, 10), d.uniform(-10, 10), d.uniform(-10, 10));
  const glm::vec3 h = halfExtents(d, 1.0);
  const float r = static_cast<float>(d.uniform(0.2, 1.0) * d.uniform(0.5, 1.5));
  if (set == PairSet::NearParallel) {
    // Tangent to a face, anywhere over it (so also near its edges and corners).
    const glm::mat3 frame = randomRotation(d);
    const int axis = d.index(3);
    const float side = d.chance(0.5) ? 1.0f : -1.0f;
    glm::vec3 local(d.uniform(-1, 1) * h.x, d.uniform(-1, 1) * h.y, d.uniform(-1, 1) * h.z);
    local[axis] = side * (h[axis] + static_cast<float>(r * (1.0 + kGaps[d.index(6)])));
    return {Collider::sphere(origin + frame * local, r), box(h, frame, origin)};
  }
  const glm::mat3 frame = boxFrame(d, set == PairSet::Sheared);
  double lo = 0, hi = 1;
  distanceRange(set, lo, hi);
  const float dist = static_cast<float>(d.uniform(lo, hi)) * (boxRadius(h, frame) + r);
  return {Collider::sphere(origin + randomUnit(d) * dist, r), box(h, frame, origin)};
}

}  // namespace

std::vector<ColliderPair> makePairSet(PairType type, PairSet set, std::size_t count, std::uint64_t seed) {
  Draw d(seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(type) * 131 + static_cast<std::uint64_t>(set));
  std::vector<ColliderPair> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) out.push_back(type == PairType::ObbObb ? obbPair(d, set) : sphereObbPair(d, set));
  // Fisher-Yates with the same source: the stored order is the streamed order. (The pairs are
  // independent draws already; the shuffle keeps that true for any generator change.)
  for (std::size_t i = count; i > 1; --i) {
    const std::uint64_t hi = d.bits();
    const std::uint64_t r = hi << 32 | d.bits();
    std::swap(out[i - 1], out[static_cast<std::size_t>(r % i)]);
  }
  return out;
}

}  // namespace bench
