// Collider construction, validation, world bounds and the dispatcher.
//
// Dispatch: one 6x6 table per implementation, generated from one template (no per-pair switch
// cases). Each leaf pair is first put in a canonical order (by type, then by parameters and world
// matrix), so collidesWith(a, b) and collidesWith(b, a) run the very same computation and are
// exactly symmetric. BVHs recurse (no heap allocation): OR over the children, matrices composed in
// double. legacy prunes each BVH node with its world bounds first, as the course did.
#include "fw/collision/collider.hpp"

#include "fw/collision/pair_tests.hpp"
#include "fw/base/error.hpp"
#include "legacy.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>

namespace fw::collision {

// shapeTypeName, parseShapeType, paramCount, the factories and the typed views (asSphere, ...)
// live with the params layout table in shape_layout.cpp.

void validate(const Collider& c) {
  const std::string what(shapeTypeName(c.type));
  for (int i = 0; i < paramCount(c.type); ++i) {
    if (!std::isfinite(c.params[i])) {
      throw fw::Error(what + " collider: params[" + std::to_string(i) + "] is NaN or infinite");
    }
  }
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) {
      if (!std::isfinite(c.world[col][row])) {
        throw fw::Error(what + " collider: world matrix entry (column " + std::to_string(col) + ", row " +
                        std::to_string(row) + ") is NaN or infinite");
      }
    }
  }
  if (c.world[0][3] != 0.0f || c.world[1][3] != 0.0f || c.world[2][3] != 0.0f || c.world[3][3] != 1.0f) {
    throw fw::Error(what + " collider: world matrix is not affine (its last row must be 0 0 0 1)");
  }
  if ((c.type == ShapeType::Sphere && c.params[3] < 0.0f) || (c.type == ShapeType::Capsule && c.params[6] < 0.0f)) {
    throw fw::Error(what + " collider: negative radius");
  }
  if (c.type == ShapeType::Aabb || c.type == ShapeType::Obb) {
    for (int i = 0; i < 3; ++i) {
      if (c.params[i] > c.params[i + 3]) {
        throw fw::Error(what + " collider: min > max on axis " + std::to_string(i) + " (params are [xmin, ymin, zmin, xmax, ymax, zmax])");
      }
    }
  }
  if (c.type != ShapeType::Bvh && !c.children.empty()) {
    throw fw::Error(what + " collider: only a bvh has children");
  }
  for (const Collider& child : c.children) validate(child);
}

namespace {

using PairFn = bool (*)(const Collider&, const glm::dmat4&, const Collider&, const glm::dmat4&);

// ---- world forms per type ----
template <ShapeType T>
auto placed(const Collider& c, const glm::dmat4& w) {
  if constexpr (T == ShapeType::Point) return toWorld(c.asPoint(), w);
  else if constexpr (T == ShapeType::Sphere) return toWorld(c.asSphere(), w);
  else if constexpr (T == ShapeType::Aabb) return toWorld(c.asAabb(), w);
  else if constexpr (T == ShapeType::Obb) return toWorld(c.asObb(), w);
  else return toWorld(c.asCapsule(), w);
}

template <ShapeType T>
auto placedLegacy(const Collider& c, const glm::dmat4& w) {
  const glm::mat4 wf(w);
  if constexpr (T == ShapeType::Point) return legacy::place(c.asPoint(), wf);
  else if constexpr (T == ShapeType::Sphere) return legacy::place(c.asSphere(), wf);
  else if constexpr (T == ShapeType::Aabb) return legacy::place(c.asAabb(), wf);
  else return legacy::place(c.asObb(), wf);
}

bool dispatch(const Collider& a, const glm::dmat4& wa, const Collider& b, const glm::dmat4& wb, Impl impl);

/// Any pair with a bvh: OR over the bvh's children (the first bvh argument is expanded).
template <Impl I>
bool bvhPair(const Collider& a, const glm::dmat4& wa, const Collider& b, const glm::dmat4& wb) {
  const bool expandA = a.type == ShapeType::Bvh;
  const Collider& node = expandA ? a : b;
  const glm::dmat4& wn = expandA ? wa : wb;
  const Collider& other = expandA ? b : a;
  const glm::dmat4& wo = expandA ? wb : wa;
  if constexpr (I == Impl::Legacy) {
    // The course's pruning: the target against the node's aggregate AABB first.
    const Aabb bounds = worldBounds(node, wn);
    if (bounds.isEmpty()) return false;
    Collider box = Collider::aabb(bounds.min, bounds.max);
    if (!dispatch(box, glm::dmat4(1.0), other, wo, I)) return false;
  }
  for (const Collider& child : node.children) {
    if (dispatch(child, wn * glm::dmat4(child.world), other, wo, I)) return true;
  }
  return false;
}

template <ShapeType A, ShapeType B>
bool robustPair(const Collider& a, const glm::dmat4& wa, const Collider& b, const glm::dmat4& wb) {
  if constexpr (A == ShapeType::Bvh || B == ShapeType::Bvh) return bvhPair<Impl::Robust>(a, wa, b, wb);
  else if constexpr (A <= B) return intersects(placed<A>(a, wa), placed<B>(b, wb));
  else return intersects(placed<B>(b, wb), placed<A>(a, wa));
}

template <ShapeType A, ShapeType B>
bool legacyPair(const Collider& a, const glm::dmat4& wa, const Collider& b, const glm::dmat4& wb) {
  if constexpr (A == ShapeType::Bvh || B == ShapeType::Bvh) return bvhPair<Impl::Legacy>(a, wa, b, wb);
  else if constexpr (A == ShapeType::Capsule || B == ShapeType::Capsule) return robustPair<A, B>(a, wa, b, wb);
  else if constexpr (A <= B) return legacy::test(placedLegacy<A>(a, wa), placedLegacy<B>(b, wb));
  else return legacy::test(placedLegacy<B>(b, wb), placedLegacy<A>(a, wa));
}

template <int... Is>
constexpr std::array<PairFn, kShapeTypeCount * kShapeTypeCount> robustTable(std::integer_sequence<int, Is...>) {
  return {&robustPair<static_cast<ShapeType>(Is / kShapeTypeCount), static_cast<ShapeType>(Is % kShapeTypeCount)>...};
}
template <int... Is>
constexpr std::array<PairFn, kShapeTypeCount * kShapeTypeCount> legacyTable(std::integer_sequence<int, Is...>) {
  return {&legacyPair<static_cast<ShapeType>(Is / kShapeTypeCount), static_cast<ShapeType>(Is % kShapeTypeCount)>...};
}

constexpr auto kRobust = robustTable(std::make_integer_sequence<int, kShapeTypeCount * kShapeTypeCount>{});
constexpr auto kLegacy = legacyTable(std::make_integer_sequence<int, kShapeTypeCount * kShapeTypeCount>{});

/// Strict order on placed leaves: type, then the bytes of the params and of the matrix.
bool before(const Collider& a, const glm::dmat4& wa, const Collider& b, const glm::dmat4& wb) {
  if (a.type != b.type) return a.type < b.type;
  const int p = std::memcmp(a.params.data(), b.params.data(), sizeof(float) * a.params.size());
  if (p != 0) return p < 0;
  return std::memcmp(&wa, &wb, sizeof(glm::dmat4)) < 0;
}

bool dispatch(const Collider& a, const glm::dmat4& wa, const Collider& b, const glm::dmat4& wb, Impl impl) {
  const bool swap = before(b, wb, a, wa);
  const Collider& x = swap ? b : a;
  const Collider& y = swap ? a : b;
  const glm::dmat4& wx = swap ? wb : wa;
  const glm::dmat4& wy = swap ? wa : wb;
  const auto& table = impl == Impl::Robust ? kRobust : kLegacy;
  return table[static_cast<int>(x.type) * kShapeTypeCount + static_cast<int>(y.type)](x, wx, y, wy);
}

/// Outward rounding of double bounds to float.
Aabb toFloatOutward(const glm::dvec3& lo, const glm::dvec3& hi) {
  Aabb out;
  for (int i = 0; i < 3; ++i) {
    float l = static_cast<float>(lo[i]), h = static_cast<float>(hi[i]);
    if (static_cast<double>(l) > lo[i]) l = std::nextafter(l, -std::numeric_limits<float>::infinity());
    if (static_cast<double>(h) < hi[i]) h = std::nextafter(h, std::numeric_limits<float>::infinity());
    out.min[i] = l;
    out.max[i] = h;
  }
  return out;
}

}  // namespace

bool collidesWithPlaced(const Collider& a, const glm::dmat4& worldA, const Collider& b, const glm::dmat4& worldB,
                        Impl impl) {
  return dispatch(a, worldA, b, worldB, impl);
}

bool collidesWith(const Collider& a, const Collider& b, Impl impl) {
  validate(a);
  validate(b);
  return dispatch(a, glm::dmat4(a.world), b, glm::dmat4(b.world), impl);
}

Aabb worldBounds(const Collider& c, const glm::dmat4& w) {
  switch (c.type) {
    case ShapeType::Bvh: {
      Aabb out = Aabb::empty();
      for (const Collider& child : c.children) out = out.unite(worldBounds(child, w * glm::dmat4(child.world)));
      return out;
    }
    case ShapeType::Point: {
      const WorldPoint p = toWorld(c.asPoint(), w);
      return toFloatOutward(p.position, p.position);
    }
    case ShapeType::Sphere: {
      const WorldSphere s = toWorld(c.asSphere(), w);
      return toFloatOutward(s.centre - s.radius, s.centre + s.radius);
    }
    case ShapeType::Capsule: {
      const WorldCapsule s = toWorld(c.asCapsule(), w);
      return toFloatOutward(glm::min(s.p1, s.p2) - s.radius, glm::max(s.p1, s.p2) + s.radius);
    }
    case ShapeType::Aabb:
    case ShapeType::Obb: {
      const Aabb local{{c.params[0], c.params[1], c.params[2]}, {c.params[3], c.params[4], c.params[5]}};
      const WorldAabb b = toWorld(local, w);
      // Rounding in toWorld is ~1e-16 relative: widen by a few ulps of double before rounding out.
      const glm::dvec3 pad = (glm::abs(b.min) + glm::abs(b.max)) * 1e-15;
      return toFloatOutward(b.min - pad, b.max + pad);
    }
  }
  return Aabb::empty();
}

Aabb worldBounds(const Collider& c) { return worldBounds(c, glm::dmat4(c.world)); }

}  // namespace fw::collision
