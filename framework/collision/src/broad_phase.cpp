// BVH build (binned SAH, manual hierarchies), refit, pair queries and ray casts.
#include "fw/collision/broad_phase.hpp"

#include "fw/base/error.hpp"
#include "tree_walk.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace fw::collision {
namespace {

using detail::SmallStack;

constexpr std::size_t kStack = 256;

/// Surface area (half of it: the constant factor does not matter for SAH).
double halfArea(const Aabb& b) {
  if (b.isEmpty()) return 0.0;
  const glm::dvec3 e = glm::dvec3(b.max) - glm::dvec3(b.min);
  return e.x * e.y + e.y * e.z + e.z * e.x;
}

/// The centre of a (non-empty) box in double, finite even when the box reaches +-FLT_MAX or inf.
glm::dvec3 centroidOf(const Aabb& b) {
  constexpr double kMax = std::numeric_limits<float>::max();
  const glm::dvec3 lo = glm::clamp(glm::dvec3(b.min), -kMax, kMax);
  const glm::dvec3 hi = glm::clamp(glm::dvec3(b.max), -kMax, kMax);
  return (lo + hi) * 0.5;
}

struct BuildItem {
  Aabb bounds;
  glm::dvec3 centroid;
  std::uint32_t id;
};

class SahBuilder {
 public:
  SahBuilder(std::vector<BuildItem>& items, std::vector<BvhNode>& nodes, const BuildOptions& options)
      : items_(items), nodes_(nodes), options_(options) {}

  void run() {
    if (items_.empty()) return;
    nodes_.emplace_back();
    build(0, 0, items_.size(), 0);
  }

 private:
  std::vector<BuildItem>& items_;
  std::vector<BvhNode>& nodes_;
  BuildOptions options_;
  static constexpr int kMedianDepth = 48;  // beyond it: median splits, so depth stays logarithmic

  void makeLeaf(std::size_t node, std::size_t begin, std::size_t end) {
    nodes_[node].isLeaf = true;
    nodes_[node].first = static_cast<std::uint32_t>(begin);
    nodes_[node].count = static_cast<std::uint32_t>(end - begin);
  }

  void build(std::size_t node, std::size_t begin, std::size_t end, int depth) {
    Aabb bounds = Aabb::empty();
    glm::dvec3 cmin(std::numeric_limits<double>::infinity()), cmax(-std::numeric_limits<double>::infinity());
    for (std::size_t i = begin; i < end; ++i) {
      bounds = bounds.unite(items_[i].bounds);
      cmin = glm::min(cmin, items_[i].centroid);
      cmax = glm::max(cmax, items_[i].centroid);
    }
    nodes_[node].bounds = bounds;
    const std::size_t n = end - begin;
    if (n <= 1) return makeLeaf(node, begin, end);

    std::size_t mid = begin;
    const glm::dvec3 extent = cmax - cmin;
    int axis = 0;
    if (extent.y > extent[axis]) axis = 1;
    if (extent.z > extent[axis]) axis = 2;
    if (extent[axis] <= 0.0 || depth >= kMedianDepth) {
      // Coincident centroids (or too deep): SAH cannot separate; split by count.
      if (n <= static_cast<std::size_t>(options_.maxLeafSize) && extent[axis] <= 0.0) return makeLeaf(node, begin, end);
      mid = begin + n / 2;
      std::nth_element(items_.begin() + static_cast<std::ptrdiff_t>(begin), items_.begin() + static_cast<std::ptrdiff_t>(mid),
                       items_.begin() + static_cast<std::ptrdiff_t>(end),
                       [axis](const BuildItem& a, const BuildItem& b) { return a.centroid[axis] < b.centroid[axis]; });
    } else {
      mid = sahSplit(begin, end, cmin, extent, halfArea(bounds));
      if (mid == begin || mid == end) return makeLeaf(node, begin, end);
    }
    const std::size_t left = nodes_.size();
    nodes_.emplace_back();
    nodes_.emplace_back();
    nodes_[node].isLeaf = false;
    nodes_[node].first = static_cast<std::uint32_t>(left);
    nodes_[node].count = 2;
    build(left, begin, mid, depth + 1);
    build(left + 1, mid, end, depth + 1);
  }

  /// Best binned SAH split over the three axes; returns the partition point, or begin/end when a
  /// leaf is cheaper (only allowed up to maxLeafSize leaves).
  std::size_t sahSplit(std::size_t begin, std::size_t end, const glm::dvec3& cmin, const glm::dvec3& extent,
                       double parentArea) {
    constexpr int kMaxBins = 64;
    const int bins = std::clamp(options_.binCount, 2, kMaxBins);
    const std::size_t n = end - begin;
    double bestCost = std::numeric_limits<double>::infinity();
    int bestAxis = -1, bestSplit = 0;
    auto binOf = [&](const BuildItem& it, int axis) {
      const double f = (it.centroid[axis] - cmin[axis]) / extent[axis] * bins;
      return std::clamp(static_cast<int>(f), 0, bins - 1);
    };
    for (int axis = 0; axis < 3; ++axis) {
      if (!(extent[axis] > 0.0)) continue;
      std::array<Aabb, kMaxBins> binBounds;
      std::array<std::size_t, kMaxBins> binCount{};
      binBounds.fill(Aabb::empty());
      for (std::size_t i = begin; i < end; ++i) {
        const int b = binOf(items_[i], axis);
        binBounds[b] = binBounds[b].unite(items_[i].bounds);
        ++binCount[b];
      }
      // Right sweep: suffix areas and counts.
      std::array<double, kMaxBins> rightArea{};
      std::array<std::size_t, kMaxBins> rightCount{};
      Aabb acc = Aabb::empty();
      std::size_t cnt = 0;
      for (int b = bins - 1; b > 0; --b) {
        acc = acc.unite(binBounds[b]);
        cnt += binCount[b];
        rightArea[b] = halfArea(acc);
        rightCount[b] = cnt;
      }
      acc = Aabb::empty();
      cnt = 0;
      for (int b = 0; b < bins - 1; ++b) {
        acc = acc.unite(binBounds[b]);
        cnt += binCount[b];
        if (cnt == 0 || rightCount[b + 1] == 0) continue;
        const double cost = halfArea(acc) * static_cast<double>(cnt) +
                            rightArea[b + 1] * static_cast<double>(rightCount[b + 1]);
        if (cost < bestCost) {
          bestCost = cost;
          bestAxis = axis;
          bestSplit = b;
        }
      }
    }
    if (bestAxis < 0) {
      // Every item fell in one bin on every axis (huge range, clustered centroids): split by count.
      const std::size_t mid = begin + n / 2;
      int axis = 0;
      if (extent.y > extent[axis]) axis = 1;
      if (extent.z > extent[axis]) axis = 2;
      std::nth_element(items_.begin() + static_cast<std::ptrdiff_t>(begin), items_.begin() + static_cast<std::ptrdiff_t>(mid),
                       items_.begin() + static_cast<std::ptrdiff_t>(end),
                       [axis](const BuildItem& a, const BuildItem& b) { return a.centroid[axis] < b.centroid[axis]; });
      return mid;
    }
    // Leaf cost n (one test per leaf) against traversal 1 + weighted children (areas relative).
    const double splitCost = parentArea > 0.0 ? 1.0 + bestCost / parentArea : 1.0;
    if (n <= static_cast<std::size_t>(options_.maxLeafSize) && static_cast<double>(n) <= splitCost) return begin;
    auto it = std::partition(items_.begin() + static_cast<std::ptrdiff_t>(begin), items_.begin() + static_cast<std::ptrdiff_t>(end),
                             [&](const BuildItem& item) { return binOf(item, bestAxis) <= bestSplit; });
    return static_cast<std::size_t>(it - items_.begin());
  }
};

glm::dmat4 worldOf(const Collider& c) { return glm::dmat4(c.world); }

/// Depth-first walk of the tree with an explicit stack: descends into every node whose bounds pass
/// `enters`, and calls `visit(id)` for each leaf id held by an entered leaf node. A visit that
/// returns true ends the walk early, and then so does walkLeaves (it returns true).
template <class Enters, class Visit>
bool walkLeaves(std::span<const BvhNode> nodes, std::span<const std::uint32_t> leafOrder, Enters enters, Visit visit) {
  SmallStack<std::uint32_t, kStack> stack;
  stack.push(0);
  while (!stack.empty()) {
    const BvhNode& node = nodes[stack.pop()];
    if (!enters(node.bounds)) continue;
    if (!node.isLeaf) {
      for (std::uint32_t i = 0; i < node.count; ++i) stack.push(node.first + i);
      continue;
    }
    for (std::uint32_t i = 0; i < node.count; ++i) {
      if (visit(leafOrder[node.first + i])) return true;
    }
  }
  return false;
}

}  // namespace

// ---------------------------------------------------------------- build / refit

BroadPhase BroadPhase::build(std::span<const Collider> objects, const BuildOptions& options) {
  if (objects.size() >= std::numeric_limits<std::uint32_t>::max()) throw fw::Error("BroadPhase: too many objects");
  BroadPhase tree;
  tree.leaves_.resize(objects.size());
  tree.colliders_.reserve(objects.size());
  std::vector<BuildItem> items;
  items.reserve(objects.size());
  for (std::size_t i = 0; i < objects.size(); ++i) {
    Leaf& leaf = tree.leaves_[i];
    try {
      validate(objects[i]);
      leaf.world = worldOf(objects[i]);
      leaf.bounds = worldBounds(objects[i], leaf.world);
    } catch (const fw::Error& e) {
      throw fw::Error("BroadPhase: object " + std::to_string(i) + ": " + e.what());
    }
    tree.colliders_.push_back(objects[i]);
    // Leaves with empty bounds (empty bvh colliders) collide with nothing: they stay out of the tree.
    if (!leaf.bounds.isEmpty()) items.push_back({leaf.bounds, centroidOf(leaf.bounds), static_cast<std::uint32_t>(i)});
  }
  SahBuilder(items, tree.nodes_, options).run();
  tree.leafOrder_.reserve(items.size());
  for (const BuildItem& it : items) tree.leafOrder_.push_back(it.id);
  return tree;
}

void BroadPhase::placeHierarchy(const Collider& root, std::vector<Collider>& colliders, std::vector<Leaf>& leaves) {
  colliders.clear();
  leaves.clear();
  detail::forEachLeaf(root, worldOf(root), [&](const Collider& c, const glm::dmat4& w) {
    Leaf leaf;
    leaf.world = w;
    try {
      leaf.bounds = worldBounds(c, w);
    } catch (const fw::Error& e) {
      throw fw::Error("BroadPhase: leaf " + std::to_string(leaves.size()) + " of the hierarchy: " + e.what());
    }
    leaves.push_back(leaf);
    colliders.push_back(c);  // a leaf: no children, a shallow copy
  });
}

BroadPhase BroadPhase::fromHierarchy(const Collider& root) {
  validate(root);
  BroadPhase tree;
  tree.manual_ = true;
  placeHierarchy(root, tree.colliders_, tree.leaves_);
  // Nodes, breadth by breadth of each bvh: the children of a bvh are allocated together wherever the
  // array ends, which is always after their parent; a non-bvh child becomes a one-leaf leaf node.
  // Leaf ids must be the depth-first order of placeHierarchy, so the walk is depth first with an
  // explicit stack of (collider, node) whose children are pushed in reverse.
  std::uint32_t nextLeaf = 0;
  std::vector<std::pair<const Collider*, std::size_t>> stack{{&root, 0}};
  tree.nodes_.emplace_back();
  while (!stack.empty()) {
    const auto [c, node] = stack.back();
    stack.pop_back();
    if (c->type != ShapeType::Bvh) {
      tree.nodes_[node].isLeaf = true;
      tree.nodes_[node].first = static_cast<std::uint32_t>(tree.leafOrder_.size());
      tree.nodes_[node].count = 1;
      tree.leafOrder_.push_back(nextLeaf++);
      continue;
    }
    const std::size_t first = tree.nodes_.size();
    if (first + c->children.size() >= std::numeric_limits<std::uint32_t>::max()) {
      throw fw::Error("BroadPhase: the hierarchy has too many nodes");
    }
    tree.nodes_.resize(first + c->children.size());
    tree.nodes_[node].isLeaf = false;
    tree.nodes_[node].first = static_cast<std::uint32_t>(first);
    tree.nodes_[node].count = static_cast<std::uint32_t>(c->children.size());
    for (std::size_t i = c->children.size(); i-- > 0;) stack.emplace_back(&c->children[i], first + i);
  }
  tree.refitNodes();
  return tree;
}

void BroadPhase::refitNodes() {
  for (std::size_t k = nodes_.size(); k-- > 0;) {
    BvhNode& node = nodes_[k];
    Aabb b = Aabb::empty();
    if (node.isLeaf) {
      for (std::uint32_t i = 0; i < node.count; ++i) b = b.unite(leaves_[leafOrder_[node.first + i]].bounds);
    } else {
      for (std::uint32_t i = 0; i < node.count; ++i) b = b.unite(nodes_[node.first + i].bounds);
    }
    node.bounds = b;
  }
}

void BroadPhase::setWorld(std::uint32_t id, const glm::mat4& world) {
  if (manual_) throw fw::Error("BroadPhase::setWorld: this tree mirrors a hierarchy; use refit(root)");
  if (id >= colliders_.size()) {
    throw fw::Error("BroadPhase::setWorld: leaf id " + std::to_string(id) + " out of range (" +
                    std::to_string(colliders_.size()) + " leaves)");
  }
  Collider moved = colliders_[id];
  moved.world = world;
  validate(moved);
  colliders_[id].world = world;
}

void BroadPhase::refit() {
  for (std::size_t i = 0; i < leaves_.size(); ++i) {
    // Manual trees keep their composed matrices (refit(root) replaces them).
    if (!manual_) leaves_[i].world = worldOf(colliders_[i]);
    try {
      leaves_[i].bounds = worldBounds(colliders_[i], leaves_[i].world);
    } catch (const fw::Error& e) {
      throw fw::Error("BroadPhase::refit: leaf " + std::to_string(i) + ": " + e.what());
    }
    // A leaf left out of the tree at build (empty bounds) stays out; it still collides with nothing.
  }
  refitNodes();
}

void BroadPhase::refit(std::span<const Collider> objects) {
  if (manual_) throw fw::Error("BroadPhase::refit(objects): this tree mirrors a hierarchy; use refit(root)");
  if (objects.size() != leaves_.size()) {
    throw fw::Error("BroadPhase::refit: " + std::to_string(objects.size()) + " objects given, the tree was built over " +
                    std::to_string(leaves_.size()) + "; build a new tree");
  }
  for (std::size_t i = 0; i < objects.size(); ++i) {
    try {
      validate(objects[i]);
    } catch (const fw::Error& e) {
      throw fw::Error("BroadPhase::refit: object " + std::to_string(i) + ": " + e.what());
    }
  }
  for (std::size_t i = 0; i < objects.size(); ++i) colliders_[i] = objects[i];
  refit();
}

void BroadPhase::refit(const Collider& root) {
  if (!manual_) throw fw::Error("BroadPhase::refit(root): this tree was built over objects; use refit(objects)");
  validate(root);
  std::vector<Collider> colliders;
  std::vector<Leaf> leaves;
  colliders.reserve(colliders_.size());
  leaves.reserve(leaves_.size());
  placeHierarchy(root, colliders, leaves);
  if (leaves.size() != leaves_.size()) {
    throw fw::Error("BroadPhase::refit: the hierarchy changed shape (" + std::to_string(leaves.size()) +
                    " leaves, the tree has " + std::to_string(leaves_.size()) + "); build a new tree");
  }
  colliders_ = std::move(colliders);
  leaves_ = std::move(leaves);
  refitNodes();
}

int BroadPhase::depth() const {
  if (nodes_.empty()) return 0;
  std::vector<int> d(nodes_.size(), 1);
  int best = 1;
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    best = std::max(best, d[k]);
    if (!nodes_[k].isLeaf) {
      for (std::uint32_t i = 0; i < nodes_[k].count; ++i) d[nodes_[k].first + i] = d[k] + 1;
    }
  }
  return best;
}

// ---------------------------------------------------------------- pair queries

std::vector<std::uint32_t> BroadPhase::query(const Collider& collider, Impl impl) const {
  validate(collider);
  std::vector<std::uint32_t> out;
  const glm::dmat4 w = worldOf(collider);
  const Aabb box = worldBounds(collider, w);
  if (nodes_.empty() || box.isEmpty()) return out;
  walkLeaves(
      nodes_, leafOrder_, [&](const Aabb& bounds) { return bounds.overlaps(box); },
      [&](std::uint32_t id) {
        const Leaf& leaf = leaves_[id];
        if (leaf.bounds.overlaps(box) && collidesWithPlaced(colliders_[id], leaf.world, collider, w, impl)) out.push_back(id);
        return false;
      });
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

struct NodePair {
  std::uint32_t a, b;
};

/// Simultaneous descent of two trees (or one tree with itself when `self`): prune node pairs whose
/// bounds are disjoint, expand the side that is not a leaf (the larger one when both are inner), and
/// test leaf pairs by their bounds, then the narrow phase.
template <class LeafTest>
void descend(std::span<const BvhNode> na, std::span<const BvhNode> nb, bool self, LeafTest&& leafPair) {
  if (na.empty() || nb.empty()) return;
  SmallStack<NodePair, kStack> stack;
  stack.push({0, 0});
  while (!stack.empty()) {
    const NodePair p = stack.pop();
    const BvhNode& A = na[p.a];
    const BvhNode& B = nb[p.b];
    if (self && p.a == p.b) {
      if (A.isLeaf) {
        leafPair(A, B, true);
        continue;
      }
      for (std::uint32_t i = 0; i < A.count; ++i) {
        stack.push({A.first + i, A.first + i});
        for (std::uint32_t j = i + 1; j < A.count; ++j) {
          if (na[A.first + i].bounds.overlaps(na[A.first + j].bounds)) stack.push({A.first + i, A.first + j});
        }
      }
      continue;
    }
    if (!A.bounds.overlaps(B.bounds)) continue;
    if (A.isLeaf && B.isLeaf) {
      leafPair(A, B, false);
      continue;
    }
    const bool splitA = !A.isLeaf && (B.isLeaf || halfArea(A.bounds) >= halfArea(B.bounds));
    if (splitA) {
      for (std::uint32_t i = 0; i < A.count; ++i) {
        if (na[A.first + i].bounds.overlaps(B.bounds)) stack.push({A.first + i, p.b});
      }
    } else {
      for (std::uint32_t i = 0; i < B.count; ++i) {
        if (nb[B.first + i].bounds.overlaps(A.bounds)) stack.push({p.a, B.first + i});
      }
    }
  }
}

}  // namespace

std::vector<LeafPair> BroadPhase::selfPairs(Impl impl) const {
  std::vector<LeafPair> out;
  descend(nodes_, nodes_, true, [&](const BvhNode& A, const BvhNode& B, bool same) {
    for (std::uint32_t i = 0; i < A.count; ++i) {
      const std::uint32_t ia = leafOrder_[A.first + i];
      for (std::uint32_t j = same ? i + 1 : 0; j < B.count; ++j) {
        const std::uint32_t ib = leafOrder_[B.first + j];
        const Leaf& la = leaves_[ia];
        const Leaf& lb = leaves_[ib];
        if (la.bounds.overlaps(lb.bounds) &&
            collidesWithPlaced(colliders_[ia], la.world, colliders_[ib], lb.world, impl)) {
          out.push_back({std::min(ia, ib), std::max(ia, ib)});
        }
      }
    }
  });
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<LeafPair> BroadPhase::pairs(const BroadPhase& other, Impl impl) const {
  std::vector<LeafPair> out;
  descend(nodes_, other.nodes_, false, [&](const BvhNode& A, const BvhNode& B, bool) {
    for (std::uint32_t i = 0; i < A.count; ++i) {
      const std::uint32_t ia = leafOrder_[A.first + i];
      const Leaf& la = leaves_[ia];
      for (std::uint32_t j = 0; j < B.count; ++j) {
        const std::uint32_t ib = other.leafOrder_[B.first + j];
        const Leaf& lb = other.leaves_[ib];
        if (la.bounds.overlaps(lb.bounds) &&
            collidesWithPlaced(colliders_[ia], la.world, other.colliders_[ib], lb.world, impl)) {
          out.push_back({ia, ib});
        }
      }
    }
  });
  std::sort(out.begin(), out.end());
  return out;
}

// ---------------------------------------------------------------- rays

namespace {
struct RayEntry {
  std::uint32_t node;
  double t;
};
}  // namespace

std::optional<RayHit> BroadPhase::closestHit(const Ray& ray) const {
  validate(ray);
  std::optional<RayHit> best;
  if (nodes_.empty()) return best;
  const glm::dvec3 o(ray.origin), d(ray.dir);
  double limit = ray.tmax;
  const auto rootT = rayBoxEntry(nodes_[0].bounds, o, d, limit);
  if (!rootT) return best;
  SmallStack<RayEntry, kStack> stack;
  stack.push({0, *rootT});
  while (!stack.empty()) {
    const RayEntry e = stack.pop();
    if (e.t > limit) continue;  // equal entries are kept: a tie may have a smaller id
    const BvhNode& node = nodes_[e.node];
    if (node.isLeaf) {
      for (std::uint32_t i = 0; i < node.count; ++i) {
        const std::uint32_t id = leafOrder_[node.first + i];
        const Leaf& leaf = leaves_[id];
        if (!rayBoxEntry(leaf.bounds, o, d, limit)) continue;
        const auto t = raycast(colliders_[id], leaf.world, ray);
        if (t && *t <= limit && (!best || *t < best->t || (*t == best->t && id < best->id))) {
          best = RayHit{id, *t};
          limit = *t;
        }
      }
      continue;
    }
    // Push the children far to near, so the nearest is visited first.
    std::array<RayEntry, 8> local{};
    std::uint32_t k = 0;
    for (std::uint32_t i = 0; i < node.count; ++i) {
      const auto t = rayBoxEntry(nodes_[node.first + i].bounds, o, d, limit);
      if (!t) continue;
      if (k == local.size()) {  // wide manual node: no ordering for the rest
        stack.push({node.first + i, *t});
        continue;
      }
      local[k++] = {node.first + i, *t};
    }
    for (std::uint32_t i = 1; i < k; ++i) {  // insertion sort, far first
      for (std::uint32_t j = i; j > 0 && local[j - 1].t < local[j].t; --j) std::swap(local[j - 1], local[j]);
    }
    for (std::uint32_t i = 0; i < k; ++i) stack.push(local[i]);
  }
  return best;
}

bool BroadPhase::anyHit(const Ray& ray) const {
  validate(ray);
  if (nodes_.empty()) return false;
  const glm::dvec3 o(ray.origin), d(ray.dir);
  const double limit = ray.tmax;
  return walkLeaves(
      nodes_, leafOrder_, [&](const Aabb& bounds) { return rayBoxEntry(bounds, o, d, limit).has_value(); },
      [&](std::uint32_t id) {
        const Leaf& leaf = leaves_[id];
        return rayBoxEntry(leaf.bounds, o, d, limit) && raycast(colliders_[id], leaf.world, ray);
      });
}

}  // namespace fw::collision
