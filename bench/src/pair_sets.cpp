#include "pair_sets.hpp"

#include "bench_common.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace bench {

using fw::cases::RandomSource;
using fw::collision::Collider;

std::string_view pairTypeName(PairType type) {
  switch (type) {
    case PairType::ObbObb: return "obb-obb";
    case PairType::SphereObb: return "sphere-obb";
    case PairType::AabbObb: return "aabb-obb";
    case PairType::CapsuleObb: return "capsule-obb";
    case PairType::HullHull: return "hull-hull";
  }
  return "?";
}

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

/// Half extents of a box of size ~ `size`.
glm::vec3 halfExtents(RandomSource& d, double size) {
  return {d.uniform(0.2, 1.0) * size, d.uniform(0.2, 1.0) * size, d.uniform(0.2, 1.0) * size};
}

/// The largest distance of a corner of the box of half extents h under `frame` from its centre.
float boxRadius(const glm::vec3& h, const glm::mat3& frame) {
  float r = 0.0f;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner((i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z);
    r = std::max(r, glm::length(frame * corner));
  }
  return r;
}

/// Half extents of the world bounds of the box of half extents h under `frame` (sum of |frame| h).
glm::vec3 boundsHalf(const glm::vec3& h, const glm::mat3& frame) {
  glm::vec3 out(0.0f);
  for (int j = 0; j < 3; ++j) out += glm::abs(frame[j]) * h[j];
  return out;
}

/// The placement range of t (centre distance / (rA + rB)) of a set.
void distanceRange(PairSet set, double& lo, double& hi) {
  switch (set) {
    case PairSet::Separated:
      lo = 0.75;
      hi = 1.3;
      break;
    case PairSet::Overlapping:
      lo = 0.0;
      hi = 0.3;
      break;
    default:
      lo = 0.0;
      hi = 1.2;
      break;
  }
}

constexpr double kGaps[] = {-1e-3, -1e-5, 0.0, 0.0, 1e-5, 1e-3};

/// A relative gap of the near-parallel sets: 0 (twice as likely), +-1e-5 or +-1e-3.
double gap(RandomSource& d) { return kGaps[d.index(6)]; }

/// A rotation by 1e-6 .. 1e-2 rad (log-uniform) about a random axis.
glm::mat3 smallTurn(RandomSource& d) {
  const float angle = static_cast<float>(std::pow(10.0, d.uniform(-6, -2)));
  return glm::mat3(glm::rotate(glm::mat4(1.0f), angle, randomUnit(d)));
}

/// The random source of a set. The sheared set shares the random set's source, so that its pairs
/// are the random pairs with sheared frames; its shears come from a second source.
RandomSource setSource(PairType type, PairSet set, std::uint64_t seed) {
  const PairSet drawn = set == PairSet::Sheared ? PairSet::Random : set;
  return RandomSource(seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(type) * 131 +
                      static_cast<std::uint64_t>(drawn));
}

/// The first shape of a pair before placement: what it is and its size, centred at its origin.
struct FirstShape {
  glm::vec3 half{0.0f};   ///< box half extents (obb, aabb)
  glm::mat3 frame{1.0f};  ///< box frame (obb, aabb: the aabb's world rotation)
  glm::vec3 axis{0.0f};   ///< capsule: half segment (p2 = centre + axis, p1 = centre - axis)
  float radius = 0.0f;    ///< sphere, capsule radius
  float bounding = 0.0f;  ///< bounding-sphere radius (of the unsheared box in the sheared set)
};

/// The pair generator of one set: draws come from `d` (and the shears from `shear`).
class Generator {
 public:
  Generator(PairType type, PairSet set, RandomSource& d, RandomSource& shear)
      : type_(type), set_(set), d_(d), shear_(shear) {}

  ColliderPair next() {
    const glm::vec3 origin(d_.uniform(-10, 10), d_.uniform(-10, 10), d_.uniform(-10, 10));
    if (set_ == PairSet::NearParallel) return nearParallel(origin);
    const glm::vec3 hb = halfExtents(d_, d_.uniform(0.5, 1.5));
    const Frame fb = frame();
    const FirstShape a = first();
    double lo = 0, hi = 1;
    distanceRange(set_, lo, hi);
    // The bounding radii of the unsheared boxes: the sheared set keeps the random set's centres.
    const float dist = static_cast<float>(d_.uniform(lo, hi)) * (a.bounding + boxRadius(hb, fb.rotation));
    return {place(a, origin + randomUnit(d_) * dist), box(hb, fb.frame, origin)};
  }

 private:
  /// A box frame: a random rotation R, or R * H (H a shear) in the sheared set.
  struct Frame {
    glm::mat3 rotation;  ///< R
    glm::mat3 frame;     ///< R, or R * H in the sheared set
  };
  Frame frame() {
    const glm::mat3 r = randomRotation(d_);
    if (set_ != PairSet::Sheared) return {r, r};
    glm::mat3 h(1.0f);  // columns: h[1].x, h[2].x, h[2].y above the unit diagonal
    h[1].x = static_cast<float>(shear_.uniform(-0.5, 0.5));
    h[2].x = static_cast<float>(shear_.uniform(-0.5, 0.5));
    h[2].y = static_cast<float>(shear_.uniform(-0.5, 0.5));
    return {r, r * h};
  }

  static Collider box(const glm::vec3& h, const glm::mat3& frame, const glm::vec3& centre) {
    return Collider::obb(-h, h, affine(frame, centre));
  }

  /// Draws the first shape of the pair type (sizes as those of the obb's).
  FirstShape first() {
    FirstShape s;
    switch (type_) {
      case PairType::ObbObb:
      case PairType::AabbObb: {
        s.half = halfExtents(d_, 1.0);
        const Frame f = frame();
        s.frame = f.frame;
        s.bounding =
            type_ == PairType::ObbObb ? boxRadius(s.half, f.rotation) : glm::length(boundsHalf(s.half, f.rotation));
        break;
      }
      case PairType::SphereObb:
        s.radius = static_cast<float>(d_.uniform(0.2, 1.0) * d_.uniform(0.5, 1.5));
        s.bounding = s.radius;
        break;
      case PairType::HullHull:  // hullPairs draws these
      case PairType::CapsuleObb: {
        const float halfLength = static_cast<float>(d_.uniform(0.2, 1.0));
        s.axis = randomUnit(d_) * halfLength;
        s.radius = static_cast<float>(d_.uniform(0.1, 0.5));
        s.bounding = halfLength + s.radius;
        break;
      }
    }
    return s;
  }

  /// The first shape's collider, centred at `centre`.
  Collider place(const FirstShape& s, const glm::vec3& centre) const {
    switch (type_) {
      case PairType::ObbObb: return box(s.half, s.frame, centre);
      case PairType::AabbObb: return Collider::aabb(-s.half, s.half, affine(s.frame, centre));
      case PairType::SphereObb: return Collider::sphere(centre, s.radius);
      case PairType::HullHull:
      case PairType::CapsuleObb: return Collider::capsule(centre - s.axis, centre + s.axis, s.radius);
    }
    return {};
  }

  /// Face-touching pairs (see pair_sets.hpp); the obb (second) is the reference box of the
  /// sphere and capsule pairs, the first box that of obb-obb and aabb-obb.
  ColliderPair nearParallel(const glm::vec3& origin) {
    const float side = d_.chance(0.5) ? 1.0f : -1.0f;
    const int axis = d_.index(3);
    if (type_ == PairType::ObbObb || type_ == PairType::AabbObb) {
      const glm::vec3 ha = halfExtents(d_, 1.0), hb = halfExtents(d_, d_.uniform(0.5, 1.5));
      const glm::mat3 ra = randomRotation(d_);
      // An aabb's faces are the world axes: the obb is turned from those, its offset in world axes.
      const glm::mat3 axes = type_ == PairType::AabbObb ? glm::mat3(1.0f) : ra;
      const glm::vec3 faceHalf = type_ == PairType::AabbObb ? boundsHalf(ha, ra) : ha;
      const glm::mat3 rb = smallTurn(d_) * axes;
      glm::vec3 offset(d_.uniform(-0.5, 0.5) * faceHalf.x, d_.uniform(-0.5, 0.5) * faceHalf.y,
                       d_.uniform(-0.5, 0.5) * faceHalf.z);
      offset[axis] = static_cast<float>((faceHalf[axis] + hb[axis]) * (1.0 + gap(d_))) * side;
      const Collider a = type_ == PairType::AabbObb ? Collider::aabb(-ha, ha, affine(ra, origin)) : box(ha, ra, origin);
      return {a, box(hb, rb, origin + axes * offset)};
    }
    const glm::vec3 h = halfExtents(d_, 1.0);
    const glm::mat3 frame = randomRotation(d_);
    // A point over the face (anywhere on it, so also near its edges and corners), at height `lift`.
    const auto overFace = [&](float lift) {
      glm::vec3 local(d_.uniform(-1, 1) * h.x, d_.uniform(-1, 1) * h.y, d_.uniform(-1, 1) * h.z);
      local[axis] = side * (h[axis] + lift);
      return local;
    };
    if (type_ == PairType::SphereObb) {
      const float r = static_cast<float>(d_.uniform(0.2, 1.0) * d_.uniform(0.5, 1.5));
      return {Collider::sphere(origin + frame * overFace(static_cast<float>(r * (1.0 + gap(d_)))), r),
              box(h, frame, origin)};
    }
    // Capsule: the lower end p1 at r (1 + gap) over the face, p2 over the face too and raised by
    // |p2 - p1| tan(angle), so the segment is tilted by the angle away from the face and p1 is its
    // point nearest to the box.
    const float r = static_cast<float>(d_.uniform(0.1, 0.5));
    const glm::vec3 p1 = overFace(static_cast<float>(r * (1.0 + gap(d_))));
    glm::vec3 p2 = overFace(0.0f);
    p2[axis] = p1[axis];
    const float angle = static_cast<float>(std::pow(10.0, d_.uniform(-6, -2)));
    p2[axis] += side * glm::length(p2 - p1) * std::tan(angle);
    return {Collider::capsule(origin + frame * p1, origin + frame * p2, r), box(h, frame, origin)};
  }

  PairType type_;
  PairSet set_;
  RandomSource& d_;
  RandomSource& shear_;
};

/// How many distinct hull shapes a hull-hull set draws from.
constexpr int kHullPool = 512;

/// A hull of 12 .. 32 points near an ellipsoid of half axes ~ `size` (so most are vertices).
Collider randomHull(RandomSource& d, double size) {
  const glm::vec3 h = halfExtents(d, size);
  std::vector<glm::vec3> points(static_cast<std::size_t>(12 + d.index(21)));
  for (glm::vec3& p : points) p = randomUnit(d) * h * static_cast<float>(d.uniform(0.8, 1.0));
  return Collider::convexHull(points);
}

/// The largest distance of a hull's local vertex from its origin.
float hullRadius(const Collider& c) {
  float r = 0.0f;
  for (const glm::vec3& v : c.hull->vertices) r = std::max(r, glm::length(v));
  return r;
}

/// A rotation taking unit u to unit v.
glm::mat3 rotationTaking(const glm::vec3& u, const glm::vec3& v) {
  const glm::vec3 axis = glm::cross(u, v);
  const float s = glm::length(axis), c = glm::dot(u, v);
  if (s < 1e-6f) {
    if (c > 0.0f) return glm::mat3(1.0f);
    const glm::vec3 any = std::abs(u.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::mat3(glm::rotate(glm::mat4(1.0f), 3.14159265f, glm::normalize(glm::cross(u, any))));
  }
  return glm::mat3(glm::rotate(glm::mat4(1.0f), std::atan2(s, c), axis / s));
}

/// A triangle of a hull: its outward unit normal and centroid in the local frame.
std::pair<glm::vec3, glm::vec3> hullFace(const Collider& c, std::size_t face) {
  const auto& f = c.hull->faces[face];
  const glm::vec3 a = c.hull->vertices[f[0]], b = c.hull->vertices[f[1]], e = c.hull->vertices[f[2]];
  return {glm::normalize(glm::cross(b - a, e - a)), (a + b + e) / 3.0f};
}

/// The hull-hull pair generator: shapes from a pool, frames and placement as the box sets'.
class HullGenerator {
 public:
  HullGenerator(PairSet set, RandomSource& d, RandomSource& shear) : set_(set), d_(d), shear_(shear) {
    pool_.reserve(kHullPool);
    for (int i = 0; i < kHullPool; ++i) pool_.push_back(randomHull(d_, d_.uniform(0.5, 1.5)));
  }

  ColliderPair next() {
    const glm::vec3 origin(d_.uniform(-10, 10), d_.uniform(-10, 10), d_.uniform(-10, 10));
    Collider a = pool_[static_cast<std::size_t>(d_.index(kHullPool))];
    Collider b = pool_[static_cast<std::size_t>(d_.index(kHullPool))];
    if (set_ == PairSet::NearParallel) return nearParallel(std::move(a), std::move(b), origin);
    const glm::mat3 ra = randomRotation(d_), rb = randomRotation(d_);
    double lo = 0, hi = 1;
    distanceRange(set_, lo, hi);
    const float dist = static_cast<float>(d_.uniform(lo, hi)) * (hullRadius(a) + hullRadius(b));
    a.world = affine(ra * shear(), origin);
    b.world = affine(rb * shear(), origin + randomUnit(d_) * dist);
    return {std::move(a), std::move(b)};
  }

 private:
  /// A shear (unit diagonal, three terms in [-0.5, 0.5]) in the sheared set, else the identity.
  glm::mat3 shear() {
    glm::mat3 h(1.0f);
    if (set_ != PairSet::Sheared) return h;
    h[1].x = static_cast<float>(shear_.uniform(-0.5, 0.5));
    h[2].x = static_cast<float>(shear_.uniform(-0.5, 0.5));
    h[2].y = static_cast<float>(shear_.uniform(-0.5, 0.5));
    return h;
  }

  /// b's face turned against a's face and by a small angle, centroids over each other, b's lowest
  /// point along a's face normal at a's support there plus the relative gap.
  ColliderPair nearParallel(Collider a, Collider b, const glm::vec3& origin) {
    const glm::mat3 ra = randomRotation(d_);
    const auto [na, ca] = hullFace(a, static_cast<std::size_t>(d_.index(static_cast<int>(a.hull->faces.size()))));
    const auto [nb, cb] = hullFace(b, static_cast<std::size_t>(d_.index(static_cast<int>(b.hull->faces.size()))));
    const glm::vec3 n = ra * na;
    const glm::mat3 rb = smallTurn(d_) * rotationTaking(nb, -na);
    const glm::mat3 rbWorld = ra * rb;
    float supportA = -1e30f, lowB = 1e30f;
    for (const glm::vec3& v : a.hull->vertices) supportA = std::max(supportA, glm::dot(ra * v, n));
    for (const glm::vec3& v : b.hull->vertices) lowB = std::min(lowB, glm::dot(rbWorld * v, n));
    const float size = 0.5f * (hullRadius(a) + hullRadius(b));
    glm::vec3 centre = ra * ca - rbWorld * cb;  // the centroids over each other
    centre += (supportA - lowB + static_cast<float>(gap(d_)) * size - glm::dot(centre, n)) * n;
    a.world = affine(ra, origin);
    b.world = affine(rbWorld, origin + centre);
    return {std::move(a), std::move(b)};
  }

  PairSet set_;
  RandomSource& d_;
  RandomSource& shear_;
  std::vector<Collider> pool_;
};

std::vector<ColliderPair> hullPairs(PairSet set, std::size_t count, RandomSource& d, RandomSource& shear) {
  HullGenerator generate(set, d, shear);
  std::vector<ColliderPair> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) out.push_back(generate.next());
  return out;
}

}  // namespace

std::vector<ColliderPair> makePairSet(PairType type, PairSet set, std::size_t count, std::uint64_t seed) {
  RandomSource d = setSource(type, set, seed);
  RandomSource shear(seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(type) * 131 + 977);
  std::vector<ColliderPair> out;
  if (type == PairType::HullHull) {
    out = hullPairs(set, count, d, shear);
  } else {
    Generator generate(type, set, d, shear);
    out.reserve(count);
    for (std::size_t i = 0; i < count; ++i) out.push_back(generate.next());
  }
  // Fisher-Yates with the same source: the stored order is the streamed order (and the sheared
  // set's order is the random set's). The pairs are independent draws already; the shuffle keeps
  // that true for any generator change.
  for (std::size_t i = count; i > 1; --i) {
    const std::uint64_t hi = d.bits();
    const std::uint64_t r = hi << 32 | d.bits();
    std::swap(out[i - 1], out[static_cast<std::size_t>(r % i)]);
  }
  return out;
}

}  // namespace bench
