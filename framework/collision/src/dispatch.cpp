// The dispatcher: collidesWith, and the unchecked verdict of two colliders placed by explicit
// matrices that the broad phase's legacy pair tests use.
//
// One 6x6 table per algorithm, generated from one template (no per-pair switch cases). Each leaf
// pair is first put in a canonical order (by type, then by parameters and world matrix), so
// collidesWith(a, b) and collidesWith(b, a) run the very same computation and are exactly
// symmetric. BVHs are walked with explicit stacks (tree_walk.hpp; no recursion on depth): robust ORs
// over all leaf pairs, matrices composed in double; legacy prunes each BVH node with its aggregate
// world bounds first, as the course did (bounds computed once per tree, linear time).
#include "dispatch.hpp"

#include "fw/base/error.hpp"
#include "fw/collision/pair_tests.hpp"
#include "fw/collision/placed.hpp"
#include "legacy.hpp"
#include "tree_walk.hpp"

#include <array>
#include <cstring>
#include <utility>
#include <vector>

namespace fw::collision {

namespace {

/// A test between two placed non-bvh leaves.
using PairFn = bool (*)(const Collider&, const glm::dmat4&, const Collider&, const glm::dmat4&);
constexpr int kLeafTypeCount = kShapeTypeCount - 1;  // every type but bvh

/// The row / column of a leaf type in the tables (bvh has none).
constexpr int leafIndex(ShapeType type) {
  return static_cast<int>(type) < static_cast<int>(ShapeType::Bvh) ? static_cast<int>(type)
                                                                   : static_cast<int>(type) - 1;
}
/// The leaf type of a table row / column.
constexpr ShapeType leafType(int index) { return PlacedCollider::formType(static_cast<std::size_t>(index)); }

template <ShapeType T>
auto placedLegacy(const Collider& c, const glm::dmat4& w) {
  const glm::mat4 wf(w);
  if constexpr (T == ShapeType::Point)
    return legacy::place(c.asPoint(), wf);
  else if constexpr (T == ShapeType::Sphere)
    return legacy::place(c.asSphere(), wf);
  else if constexpr (T == ShapeType::Aabb)
    return legacy::place(c.asAabb(), wf);
  else
    return legacy::place(c.asObb(), wf);
}

/// The placed forms' test (placed.cpp): the very computation collides() runs on PlacedColliders.
template <ShapeType A, ShapeType B>
bool robustPair(const Collider& a, const glm::dmat4& wa, const Collider& b, const glm::dmat4& wb) {
  return collides(PlacedCollider::placeForm(a, wa), PlacedCollider::placeForm(b, wb));
}

template <ShapeType A, ShapeType B>
bool legacyPair(const Collider& a, const glm::dmat4& wa, const Collider& b, const glm::dmat4& wb) {
  if constexpr (A == ShapeType::Hull || B == ShapeType::Hull || A == ShapeType::Cylinder || B == ShapeType::Cylinder)
    throw fw::Error("legacy (the course's pair tests) has no hull or cylinder: ask robust, or see legacySupports()");
  else if constexpr (A == ShapeType::Capsule || B == ShapeType::Capsule)
    return robustPair<A, B>(a, wa, b, wb);
  else if constexpr (A <= B)
    return legacy::test(placedLegacy<A>(a, wa), placedLegacy<B>(b, wb));
  else
    return legacy::test(placedLegacy<B>(b, wb), placedLegacy<A>(a, wa));
}

template <int... Is>
constexpr std::array<PairFn, kLeafTypeCount * kLeafTypeCount> robustTable(std::integer_sequence<int, Is...>) {
  return {&robustPair<leafType(Is / kLeafTypeCount), leafType(Is % kLeafTypeCount)>...};
}
template <int... Is>
constexpr std::array<PairFn, kLeafTypeCount * kLeafTypeCount> legacyTable(std::integer_sequence<int, Is...>) {
  return {&legacyPair<leafType(Is / kLeafTypeCount), leafType(Is % kLeafTypeCount)>...};
}

constexpr auto kRobust = robustTable(std::make_integer_sequence<int, kLeafTypeCount * kLeafTypeCount>{});
constexpr auto kLegacy = legacyTable(std::make_integer_sequence<int, kLeafTypeCount * kLeafTypeCount>{});

/// Strict order on placed colliders: type, then the bytes of the params and of the matrix.
bool before(const Collider& a, const glm::dmat4& wa, const Collider& b, const glm::dmat4& wb) {
  if (a.type != b.type) return a.type < b.type;
  const int p = std::memcmp(a.params.data(), b.params.data(), sizeof(float) * a.params.size());
  if (p != 0) return p < 0;
  return std::memcmp(&wa, &wb, sizeof(glm::dmat4)) < 0;
}

/// Two placed non-bvh leaves, put in the canonical order first, so that (a, b) and (b, a) run the
/// very same computation.
bool leafPair(const Collider& a, const glm::dmat4& wa, const Collider& b, const glm::dmat4& wb, Algorithm algorithm) {
  const bool swap = before(b, wb, a, wa);
  const Collider& x = swap ? b : a;
  const Collider& y = swap ? a : b;
  const glm::dmat4& wx = swap ? wb : wa;
  const glm::dmat4& wy = swap ? wa : wb;
  const auto& table = algorithm == Algorithm::Robust ? kRobust : kLegacy;
  return table[leafIndex(x.type) * kLeafTypeCount + leafIndex(y.type)](x, wx, y, wy);
}

/// The course's walk of a flattened tree: every bvh node is first tested as its aggregate AABB (an
/// aabb collider, identity world) with `keepNode` and its subtree skipped on a miss (an empty node
/// is skipped too); true at the first leaf for which `leafHits(node)` is true.
template <class KeepNode, class LeafHits>
bool anyLeafOfPrunedTree(const std::vector<detail::FlatNode>& tree, KeepNode keepNode, LeafHits leafHits) {
  std::size_t i = 0;
  while (i < tree.size()) {
    const detail::FlatNode& node = tree[i];
    if (node.collider->type == ShapeType::Bvh) {
      i = !node.bounds.isEmpty() && keepNode(Collider::aabb(node.bounds.min, node.bounds.max)) ? i + 1 : node.end;
      continue;
    }
    if (leafHits(node)) return true;
    ++i;
  }
  return false;
}

/// The course's BVH test of one placed leaf against a flattened tree: bvh nodes pruned by their
/// aggregate box against the leaf, the remaining leaves tested directly.
bool legacyLeafVsTree(const Collider& leaf, const glm::dmat4& wl, const std::vector<detail::FlatNode>& tree) {
  return anyLeafOfPrunedTree(
      tree, [&](const Collider& box) { return leafPair(box, glm::dmat4(1.0), leaf, wl, Algorithm::Legacy); },
      [&](const detail::FlatNode& node) { return leafPair(*node.collider, node.world, leaf, wl, Algorithm::Legacy); });
}

/// legacy with at least one bvh. Against a leaf: legacyLeafVsTree. Two bvhs: the first (in the
/// canonical order, so the answer is symmetric) is walked node by node; each of its bvh nodes is
/// pruned by its aggregate box against the second tree's aggregate box, each of its leaves tested
/// against the second tree as above (linear in the first tree's nodes plus its leaves times the
/// second's nodes: a deep chain against a deep chain stays linear).
bool legacyTree(const Collider& a, const glm::dmat4& wa, const Collider& b, const glm::dmat4& wb) {
  const bool swap = before(b, wb, a, wa);
  const Collider& x = swap ? b : a;
  const Collider& y = swap ? a : b;
  const glm::dmat4& wx = swap ? wb : wa;
  const glm::dmat4& wy = swap ? wa : wb;
  if (x.type != ShapeType::Bvh) return legacyLeafVsTree(x, wx, detail::flatten(y, wy));
  if (y.type != ShapeType::Bvh) return legacyLeafVsTree(y, wy, detail::flatten(x, wx));
  const std::vector<detail::FlatNode> tx = detail::flatten(x, wx), ty = detail::flatten(y, wy);
  if (ty[0].bounds.isEmpty()) return false;
  const Collider boxY = Collider::aabb(ty[0].bounds.min, ty[0].bounds.max);
  return anyLeafOfPrunedTree(
      tx, [&](const Collider& box) { return leafPair(box, glm::dmat4(1.0), boxY, glm::dmat4(1.0), Algorithm::Legacy); },
      [&](const detail::FlatNode& node) { return legacyLeafVsTree(*node.collider, node.world, ty); });
}

}  // namespace

bool detail::collidesPlaced(const Collider& a, const glm::dmat4& wa, const Collider& b, const glm::dmat4& wb,
                            Algorithm algorithm) {
  if (a.type != ShapeType::Bvh && b.type != ShapeType::Bvh) return leafPair(a, wa, b, wb, algorithm);
  if (algorithm == Algorithm::Legacy) return legacyTree(a, wa, b, wb);
  // robust: a bvh collides iff one of its leaves does; OR over all leaf pairs, each pair ordered.
  return detail::anyLeaf(a, wa, [&](const Collider& la, const glm::dmat4& wla) {
    return detail::anyLeaf(b, wb, [&](const Collider& lb, const glm::dmat4& wlb) {
      return leafPair(la, wla, lb, wlb, Algorithm::Robust);
    });
  });
}

bool legacySupports(const Collider& collider) {
  return !detail::anyLeaf(collider, glm::dmat4(1.0), [](const Collider& leaf, const glm::dmat4&) {
    return leaf.type == ShapeType::Hull || leaf.type == ShapeType::Cylinder;
  });
}

bool collidesWith(const Collider& a, const Collider& b, Algorithm algorithm) {
  validate(a);
  validate(b);
  if (algorithm == Algorithm::Legacy && !(legacySupports(a) && legacySupports(b)))
    throw fw::Error("legacy (the course's pair tests) has no hull or cylinder: the pair is unsupported there");
  return detail::collidesPlaced(a, glm::dmat4(a.world), b, glm::dmat4(b.world), algorithm);
}

}  // namespace fw::collision
