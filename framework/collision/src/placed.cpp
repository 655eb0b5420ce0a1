// Placing colliders once (validation, placement and world bounds in one walk), and the pair test
// of placed forms (the robust dispatcher's leaf stage).
#include "fw/collision/placed.hpp"

#include "fw/base/error.hpp"
#include "tree_walk.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace fw::collision {

namespace {

/// The index of form type F in PlacedCollider::Form (= its ShapeType's value).
template <class F>
constexpr std::size_t variantIndex() {
  using Form = PlacedCollider::Form;
  static_assert(std::variant_size_v<Form> == 7);
  if constexpr (std::is_same_v<F, std::variant_alternative_t<0, Form>>)
    return 0;
  else if constexpr (std::is_same_v<F, std::variant_alternative_t<1, Form>>)
    return 1;
  else if constexpr (std::is_same_v<F, std::variant_alternative_t<2, Form>>)
    return 2;
  else if constexpr (std::is_same_v<F, std::variant_alternative_t<3, Form>>)
    return 3;
  else if constexpr (std::is_same_v<F, std::variant_alternative_t<4, Form>>)
    return 4;
  else if constexpr (std::is_same_v<F, std::variant_alternative_t<5, Form>>)
    return 5;
  else
    return 6;
}

/// True when form y comes before form x of the same type: a strict order on their bytes (plain
/// doubles, no padding), so that (x, y) and (y, x) pick the same first argument.
template <class F>
bool bytesBefore(const F& y, const F& x) {
  if constexpr (std::is_same_v<F, PlacedObb>) {
    return bytesBefore(y.box, x.box);  // the rest derives from the box
  } else if constexpr (std::is_same_v<F, PlacedHull>) {
    // The vertex count, then the vertices' bytes (faces and edges derive from the vertices).
    const std::vector<glm::dvec3>& vy = y.hull->vertices;
    const std::vector<glm::dvec3>& vx = x.hull->vertices;
    if (vy.size() != vx.size()) return vy.size() < vx.size();
    return std::memcmp(vy.data(), vx.data(), vy.size() * sizeof(glm::dvec3)) < 0;
  } else {
    static_assert(sizeof(F) % sizeof(double) == 0, "world forms are plain doubles (no padding)");
    // The first double's bits decide almost always; the whole bytes break a tie.
    std::uint64_t ky = 0, kx = 0;
    std::memcpy(&ky, &y, sizeof ky);
    std::memcpy(&kx, &x, sizeof kx);
    if (ky != kx) return ky < kx;
    return std::memcmp(&y, &x, sizeof(F)) < 0;
  }
}

/// Throws when an explicit placing matrix is not finite and affine.
void checkWorld(const Collider& collider, const glm::dmat4& world) {
  if (const std::string problem = detail::worldMatrixProblem(world); !problem.empty()) {
    throw fw::Error(std::string(shapeTypeName(collider.type)) + " collider: placing " + problem);
  }
}

}  // namespace

PlacedCollider::Form PlacedCollider::placeForm(const Collider& c, const glm::dmat4& w) {
  switch (c.type) {
    case ShapeType::Point: return toWorld(c.asPoint(), w);
    case ShapeType::Sphere: return toWorld(c.asSphere(), w);
    case ShapeType::Aabb: return toWorld(c.asAabb(), w);
    case ShapeType::Obb: return prepare(toWorld(c.asObb(), w));
    case ShapeType::Capsule: return toWorld(c.asCapsule(), w);
    case ShapeType::Hull: return toWorld(c.hull, w);
    case ShapeType::Cylinder: return toWorld(c.asCylinder(), w);
    case ShapeType::Bvh: break;
  }
  throw fw::Error("bvh collider: a bvh has no single world form (place it whole: its leaves are placed)");
}

PlacedCollider PlacedCollider::place(const Collider& collider) {
  // validation checks collider.world: no second check of the same matrix
  return placeWalk(collider, glm::dmat4(collider.world), nullptr);
}

PlacedCollider PlacedCollider::place(const Collider& collider, const glm::dmat4& world) {
  checkWorld(collider, world);
  return placeWalk(collider, world, nullptr);
}

PlacedCollider PlacedCollider::place(const Collider& collider, const glm::dmat4& world, Aabb& bounds) {
  checkWorld(collider, world);
  Aabb b = Aabb::empty();
  PlacedCollider out = placeWalk(collider, world, &b);
  detail::checkFloatRange(collider, b);
  bounds = b;
  return out;
}

PlacedCollider PlacedCollider::placeWalk(const Collider& collider, const glm::dmat4& world, Aabb* bounds) {
  // The same walk (and so the same composed matrices) as collidesWith's; every node is checked as
  // validate() checks it, in the same order, before any verdict can use it.
  PlacedCollider out;
  auto leaves = collider.type == ShapeType::Bvh ? std::make_shared<std::vector<PlacedCollider>>() : nullptr;
  detail::forEachLeafEntering(collider, world, detail::checkNode, [&](const Collider& leaf, const glm::dmat4& w) {
    if (bounds != nullptr) *bounds = bounds->unite(detail::leafBoundsUnchecked(leaf, w));
    if (!leaves) {
      out.form_ = placeForm(leaf, w);
      return;
    }
    PlacedCollider placed;
    placed.form_ = placeForm(leaf, w);
    leaves->push_back(std::move(placed));
  });
  out.leaves_ = std::move(leaves);
  return out;
}

bool collides(const PlacedCollider::Form& a, const PlacedCollider::Form& b) {
  // Canonical order: the lower type first, equal types by their bytes.
  return std::visit(
      [](const auto& x, const auto& y) {
        constexpr std::size_t ix = variantIndex<std::decay_t<decltype(x)>>();
        constexpr std::size_t iy = variantIndex<std::decay_t<decltype(y)>>();
        if constexpr (ix < iy)
          return intersects(x, y);
        else if constexpr (ix > iy)
          return intersects(y, x);
        else {
          // Pointers swapped rather than two calls: the order is a coin flip per pair, which a
          // branch would mispredict half the time.
          const auto* first = &x;
          const auto* second = &y;
          const bool swap = bytesBefore(y, x);
          first = swap ? &y : first;
          second = swap ? &x : second;
          return intersects(*first, *second);
        }
      },
      a, b);
}

bool collides(const PlacedCollider& a, const PlacedCollider& b) {
  const bool treeA = a.type() == ShapeType::Bvh, treeB = b.type() == ShapeType::Bvh;
  if (!treeA && !treeB) return collides(a.form(), b.form());
  const std::span<const PlacedCollider> la = treeA ? a.leaves() : std::span<const PlacedCollider>(&a, 1);
  const std::span<const PlacedCollider> lb = treeB ? b.leaves() : std::span<const PlacedCollider>(&b, 1);
  for (const PlacedCollider& x : la) {
    for (const PlacedCollider& y : lb) {
      if (collides(x.form(), y.form())) return true;
    }
  }
  return false;
}

}  // namespace fw::collision
