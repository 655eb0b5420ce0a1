// BVH build (binned SAH, manual hierarchies), refit, pair queries and ray casts.
#include "fw/collision/broad_phase.hpp"

#include "fw/base/error.hpp"
#include "batch_run.hpp"
#include "tree_walk.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>

#if FW_HAVE_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

namespace fw::collision {
namespace {

using detail::SmallStack;

constexpr std::size_t kStack = 256;
#if FW_HAVE_TBB
constexpr bool kHaveTbb = true;
#else
constexpr bool kHaveTbb = false;
#endif

using detail::BuildItem;
using detail::BuildTask;

constexpr int kMaxBins = 64;
constexpr int kMedianDepth = 48;         // beyond it: median splits, so depth stays logarithmic
constexpr std::uint32_t kTaskItems = 4096;  // a subtree of at most this many items is one task
// SAH: the cost of visiting a node, in units of one leaf pair's bounds test (measured on
// bench_broad: 2 halves the node count against 1 at no cost to selfPairs).
constexpr double kTraversalCost = 2.0;

// Four floats in one register (GCC/Clang vector extensions): the build's bounds and centroids.
// Lane 3 carries no coordinate (an item's id bits, or whatever min/max made of them); every
// result drops it.
using F4 = float __attribute__((vector_size(16)));
using I4 = std::int32_t __attribute__((vector_size(16)));

F4 splat(float v) { return F4{v, v, v, v}; }
F4 vmin(F4 a, F4 b) { return a < b ? a : b; }
F4 vmax(F4 a, F4 b) { return a > b ? a : b; }
F4 load(const float* p) {
  F4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
/// The SAH's surface measure within one node: halfArea() of [lo, hi] times s^2, where s is
/// 1 / the node's largest extent, so every coordinate difference is at most 1 and nothing
/// overflows in float (scaling before subtracting: +-3e38 bounds stay finite); 0 when empty.
float scaledHalfArea(F4 lo, F4 hi, float s) {
  const F4 e = vmax(hi * s - lo * s, splat(0.0f));
  return e[0] * e[1] + e[1] * e[2] + e[2] * e[0];
}
Aabb toAabb(F4 lo, F4 hi) { return {{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}}; }
F4 toF4(const glm::vec3& v) { return F4{v.x, v.y, v.z, 0.0f}; }

/// A leaf's build item (its bounds are finite: worldBounds refuses anything else).
BuildItem makeItem(const Aabb& b, std::uint32_t id) {
  return {{b.min.x, b.min.y, b.min.z, std::bit_cast<float>(id)}, {b.max.x, b.max.y, b.max.z, 0.0f}};
}
std::uint32_t idOf(const BuildItem& it) { return std::bit_cast<std::uint32_t>(it.lo[3]); }
/// The centre of an item's bounds, halves first (the sum of two +-3e38 coordinates would overflow).
F4 centroidOf(const BuildItem& it) { return load(it.lo) * 0.5f + load(it.hi) * 0.5f; }

/// The bounds of a run of items and of their centroids.
struct NodeStats {
  F4 lo = splat(std::numeric_limits<float>::infinity()), hi = -lo;  // bounds
  F4 clo = lo, chi = hi;                                           // centroids
  void add(const BuildItem& it) {
    lo = vmin(lo, load(it.lo));
    hi = vmax(hi, load(it.hi));
    const F4 c = centroidOf(it);
    clo = vmin(clo, c);
    chi = vmax(chi, c);
  }
};

NodeStats statsOf(const BuildItem* first, const BuildItem* last) {
  NodeStats s;
  for (; first != last; ++first) s.add(*first);
  return s;
}

/// A node waiting to be split: its slot, its items [begin, end) in buffer `buf`, its depth and
/// their stats.
struct Pending {
  std::uint32_t node, begin, end;
  int depth;
  NodeStats stats;
  int buf = 0;
};

/// The binned SAH split of one node. Bin of a centroid c on an axis: (c - min) * k with the scale
/// k = bins / extent computed once per node and axis (in double, then held in float and capped at
/// FLT_MAX, so it is finite and > 0, or 0 on an axis of zero extent where c - min is 0), clamped to
/// the last bin; c - min >= 0, so the product is >= 0 or +inf, and NaN (only in lane 3) clamps to
/// the last bin too. Binning and partition use the same float expression (binsOf), so an item
/// lands on the side its bin was counted on.
class SahBuilder {
 public:
  /// Items start in `items`; `spare` (as large) is where a split writes its children's items (each
  /// level moves them to the other buffer); a leaf writes its ids to leafOrder (as large).
  SahBuilder(std::vector<BuildItem>& items, std::vector<BuildItem>& spare, std::vector<std::uint32_t>& leafOrder,
             const BuildOptions& options)
      : buffers_{items.data(), spare.data()},
        leafOrder_(leafOrder.data()),
        bins_(std::clamp(options.binCount, 2, kMaxBins)),
        maxLeaf_(options.maxLeafSize) {}

  /// Builds the subtree of `root` into `nodes` (root.node already allocated there). With `tasks`,
  /// a node of at most kTaskItems items is not split but handed out as a task.
  void grow(std::vector<BvhNode>& nodes, const Pending& root, std::vector<BuildTask>* tasks) const {
    SmallStack<Pending, 128> stack;
    stack.push(root);
    while (!stack.empty()) {
      const Pending p = stack.pop();
      BvhNode& node = nodes[p.node];
      node.bounds = toAabb(p.stats.lo, p.stats.hi);
      if (tasks != nullptr && p.end - p.begin <= kTaskItems) {
        tasks->push_back({p.node, p.begin, p.end, p.depth, node.bounds, toAabb(p.stats.clo, p.stats.chi), p.buf});
        continue;
      }
      Pending left{0, p.begin, 0, p.depth + 1, {}, 1 - p.buf}, right{0, 0, p.end, p.depth + 1, {}, 1 - p.buf};
      if (!split(p, left, right)) {
        node.isLeaf = true;
        node.first = p.begin;
        node.count = p.end - p.begin;
        for (std::uint32_t i = p.begin; i < p.end; ++i) leafOrder_[i] = idOf(buffers_[p.buf][i]);
        continue;
      }
      left.node = static_cast<std::uint32_t>(nodes.size());
      right.node = left.node + 1;
      node.isLeaf = false;
      node.first = left.node;
      node.count = 2;
      nodes.emplace_back();  // `node` is not used after this
      nodes.emplace_back();
      stack.push(right);
      stack.push(left);  // depth first, left subtree first
    }
  }

  /// A task's root as a pending node (its stats from the task).
  static Pending taskRoot(const BuildTask& t) {
    Pending p{0, t.begin, t.end, t.depth, {}, t.buffer};
    p.stats.lo = toF4(t.bounds.min);
    p.stats.hi = toF4(t.bounds.max);
    p.stats.clo = toF4(t.centroids.min);
    p.stats.chi = toF4(t.centroids.max);
    return p;
  }

 private:
  std::array<BuildItem*, 2> buffers_;
  std::uint32_t* leafOrder_;
  int bins_;
  int maxLeaf_;

  /// One bin per axis: the union of its items' bounds. Trivial, so an array of bins costs nothing
  /// until the bins in use are set.
  struct Bin {
    F4 lo, hi;
  };

  /// The bin of an item on each axis (lanes 0..2).
  struct Binning {
    F4 cmin, k, last;
    I4 of(const BuildItem& it) const {
      const F4 f = (centroidOf(it) - cmin) * k;
      return __builtin_convertvector(f < last ? f : last, I4);
    }
  };

  /// Splits p's items into left [begin, mid) and right [mid, end) (sets mid and both stats), or
  /// returns false when p stays a leaf.
  bool split(const Pending& p, Pending& left, Pending& right) const {
    const std::uint32_t n = p.end - p.begin;
    if (n <= 1) return false;
    // The extent in double: a float difference of +-3e38 centroids would overflow.
    glm::dvec3 extent;
    for (int a = 0; a < 3; ++a) extent[a] = static_cast<double>(p.stats.chi[a]) - static_cast<double>(p.stats.clo[a]);
    int axis = 0;
    if (extent.y > extent[axis]) axis = 1;
    if (extent.z > extent[axis]) axis = 2;
    if (extent[axis] <= 0.0 || p.depth >= kMedianDepth) {
      // Coincident centroids (or too deep): SAH cannot separate; split by count.
      if (n <= static_cast<std::uint32_t>(maxLeaf_) && extent[axis] <= 0.0) return false;
      return medianSplit(p, axis, left, right);
    }
    // A small node gets as many bins as it has items (at least 2): more could only be empty, and
    // the per-node work (initialising and sweeping the bins) is what small nodes cost.
    const int binCount = static_cast<int>(std::min<std::uint32_t>(static_cast<std::uint32_t>(bins_), std::max(n, 2u)));
    Binning binning{p.stats.clo, splat(0.0f), splat(static_cast<float>(binCount - 1))};
    binning.cmin[3] = 0.0f;
    for (int a = 0; a < 3; ++a) {
      if (extent[a] > 0.0) {
        binning.k[a] =
            static_cast<float>(std::min(binCount / extent[a], static_cast<double>(std::numeric_limits<float>::max())));
      }
    }
    // One pass bins all three axes (an axis with zero extent puts everything in bin 0 and is
    // skipped). Only the bins in use are initialised: this runs for every node, most of them small.
    const NodeStats empty;
    Bin bins[3][kMaxBins];
    std::uint32_t counts[3][kMaxBins];
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < binCount; ++b) {
        bins[a][b] = {empty.lo, empty.hi};
        counts[a][b] = 0;
      }
    }
    const BuildItem* src = buffers_[p.buf];
    for (std::uint32_t i = p.begin; i < p.end; ++i) {
      const BuildItem& it = src[i];
      const F4 lo = load(it.lo), hi = load(it.hi);
      const I4 b = binning.of(it);
      for (int a = 0; a < 3; ++a) {
        Bin& bin = bins[a][b[a]];
        bin.lo = vmin(bin.lo, lo);
        bin.hi = vmax(bin.hi, hi);
        ++counts[a][b[a]];
      }
    }
    double maxExtent = 0.0;
    for (int a = 0; a < 3; ++a) maxExtent = std::max(maxExtent, static_cast<double>(p.stats.hi[a]) - p.stats.lo[a]);
    const float scale = maxExtent > 0.0 ? static_cast<float>(1.0 / maxExtent) : 1.0f;
    float bestCost = std::numeric_limits<float>::infinity();
    int bestAxis = -1, bestSplit = 0;
    float rightArea[kMaxBins];
    std::uint32_t rightCount[kMaxBins];
    for (int a = 0; a < 3; ++a) {
      if (!(extent[a] > 0.0)) continue;
      // Right sweep: suffix areas and counts; then the left sweep evaluates each split.
      F4 lo = empty.lo, hi = empty.hi;
      std::uint32_t cnt = 0;
      for (int b = binCount - 1; b > 0; --b) {
        lo = vmin(lo, bins[a][b].lo);
        hi = vmax(hi, bins[a][b].hi);
        cnt += counts[a][b];
        rightArea[b] = scaledHalfArea(lo, hi, scale);
        rightCount[b] = cnt;
      }
      lo = empty.lo;
      hi = empty.hi;
      cnt = 0;
      for (int b = 0; b < binCount - 1; ++b) {
        lo = vmin(lo, bins[a][b].lo);
        hi = vmax(hi, bins[a][b].hi);
        cnt += counts[a][b];
        if (cnt == 0 || rightCount[b + 1] == 0) continue;
        const float cost = scaledHalfArea(lo, hi, scale) * static_cast<float>(cnt) +
                           rightArea[b + 1] * static_cast<float>(rightCount[b + 1]);
        if (cost < bestCost) {
          bestCost = cost;
          bestAxis = a;
          bestSplit = b;
        }
      }
    }
    // Every item fell in one bin on every axis (huge range, clustered centroids): split by count.
    if (bestAxis < 0) return medianSplit(p, axis, left, right);
    // Leaf cost n (one test per leaf) against traversal + weighted children (areas relative).
    const float parentArea = scaledHalfArea(p.stats.lo, p.stats.hi, scale);
    const double splitCost = kTraversalCost + (parentArea > 0.0f ? static_cast<double>(bestCost) / parentArea : 0.0);
    if (n <= static_cast<std::uint32_t>(maxLeaf_) && static_cast<double>(n) <= splitCost) return false;
    // Partition into the other buffer without a branch on the side (it is as good as random):
    // left items fill [begin, mid) upwards, right ones [mid, end) downwards; each side's stats
    // are gathered on the way.
    BuildItem* dst = buffers_[1 - p.buf];
    std::uint32_t i = p.begin, j = p.end;
    for (std::uint32_t k = p.begin; k < p.end; ++k) {
      const BuildItem& it = src[k];
      const bool toLeft = binning.of(it)[bestAxis] <= bestSplit;
      dst[toLeft ? i : j - 1] = it;
      i += toLeft ? 1 : 0;
      j -= toLeft ? 0 : 1;
      (toLeft ? left : right).stats.add(it);
    }
    if (i == p.begin || i == p.end) return false;  // cannot happen: both sides of the best split hold items
    left.end = right.begin = i;
    return true;
  }

  /// Split by count at the median centroid along `axis`.
  bool medianSplit(const Pending& p, int axis, Pending& left, Pending& right) const {
    const std::uint32_t mid = p.begin + (p.end - p.begin) / 2;
    BuildItem* items = buffers_[p.buf];  // the children stay in this buffer
    std::nth_element(items + p.begin, items + mid, items + p.end, [axis](const BuildItem& a, const BuildItem& b) {
      return centroidOf(a)[axis] < centroidOf(b)[axis];
    });
    left.end = right.begin = mid;
    left.buf = right.buf = p.buf;
    left.stats = statsOf(items + p.begin, items + mid);
    right.stats = statsOf(items + mid, items + p.end);
    return true;
  }
};

glm::dmat4 worldOf(const Collider& c) { return glm::dmat4(c.world); }

/// Depth-first walk of the tree with an explicit stack: descends into every node whose bounds pass
/// `enters`, and calls `visit(slot)` for each leaf slot (position in leafOrder) held by an entered
/// leaf node. A visit that returns true ends the walk early, and then so does walkSlots (it
/// returns true).
template <class Enters, class Visit>
bool walkSlots(std::span<const BvhNode> nodes, Enters enters, Visit visit) {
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
      if (visit(node.first + i)) return true;
    }
  }
  return false;
}

}  // namespace

// ---------------------------------------------------------------- build / refit

bool parallelBuildAvailable() { return kHaveTbb; }

namespace {

/// Every node bound of `nodes`, bottom-up, from the leaf bounds in node order.
void refitBounds(std::span<BvhNode> nodes, std::span<const Aabb> leafBounds) {
  for (std::size_t k = nodes.size(); k-- > 0;) {
    BvhNode& node = nodes[k];
    Aabb b = Aabb::empty();
    if (node.isLeaf) {
      for (std::uint32_t i = 0; i < node.count; ++i) b = b.unite(leafBounds[node.first + i]);
    } else {
      for (std::uint32_t i = 0; i < node.count; ++i) b = b.unite(nodes[node.first + i].bounds);
    }
    node.bounds = b;
  }
}

/// A number no tree has had: every build takes one, so a PairCache knows its tree's topology.
std::uint64_t newGeneration() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

/// `to = from`, without the copy-and-swap of the children when neither has any (every non-bvh
/// collider): the per-frame copy of a rebuild or refit(objects).
void assignCollider(Collider& to, const Collider& from) {
  if (to.children.empty() && from.children.empty()) {
    to.type = from.type;
    to.params = from.params;
    to.world = from.world;
  } else {
    to = from;
  }
}

/// Runs body(i) for i in [0, count): on TBB with up to `threads` threads (0: its default) when
/// available and threads != 1, else in order on the caller.
template <class Body>
void forEachTask(std::size_t count, int threads, Body&& body) {
#if FW_HAVE_TBB
  if (threads != 1 && count > 1) {
    tbb::task_arena arena(threads <= 0 ? tbb::task_arena::automatic : threads);
    arena.execute([&] {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) body(i);
      });
    });
    return;
  }
#else
  (void)threads;
#endif
  for (std::size_t i = 0; i < count; ++i) body(i);
}

}  // namespace

BroadPhase BroadPhase::build(std::span<const Collider> objects, const BuildOptions& options) {
  BroadPhase tree;
  tree.rebuild(objects, options);
  return tree;
}

void BroadPhase::rebuild(std::span<const Collider> objects, const BuildOptions& options) {
  if (objects.size() >= std::numeric_limits<std::uint32_t>::max()) throw fw::Error("BroadPhase: too many objects");
  manual_ = false;
  colliders_.resize(objects.size());
  leaves_.resize(objects.size());
  // One pass per object (copy, validate and place, bounds): the arrays are streamed once.
  for (std::size_t i = 0; i < objects.size(); ++i) {
    try {
      assignCollider(colliders_[i], objects[i]);
      leaves_[i].world = worldOf(colliders_[i]);
      leaves_[i].place(colliders_[i]);  // validates
    } catch (const fw::Error& e) {
      *this = BroadPhase();  // documented: a failed rebuild leaves the empty tree
      throw fw::Error("BroadPhase: object " + std::to_string(i) + ": " + e.what());
    }
  }
  buildNodes(options);
}

void BroadPhase::rebuild(const BuildOptions& options) {
  if (manual_) throw fw::Error("BroadPhase::rebuild: this tree mirrors a hierarchy; use fromHierarchy or refit(root)");
  placeLeaves("BroadPhase::rebuild: leaf ");  // colliders were validated by build / setWorld
  buildNodes(options);
}

void BroadPhase::Leaf::place(const Collider& collider) {
  placed = PlacedCollider::place(collider, world);  // validates
  bounds = worldBounds(collider, world);
  box = detail::compactBox(placed);
}

void BroadPhase::placeLeaves(const char* who, std::span<const Collider> from) {
  for (std::size_t i = 0; i < leaves_.size(); ++i) {
    if (!from.empty()) assignCollider(colliders_[i], from[i]);
    // Manual trees keep their composed matrices (refit(root) replaces them).
    if (!manual_) leaves_[i].world = worldOf(colliders_[i]);
    try {
      leaves_[i].place(colliders_[i]);
    } catch (const fw::Error& e) {
      throw fw::Error(who + std::to_string(i) + ": " + e.what());
    }
  }
}

void BroadPhase::buildNodes(const BuildOptions& options) {
  generation_ = newGeneration();
  nodes_.clear();
  leafOrder_.clear();
  items_.clear();
  tasks_.clear();
  NodeStats root;
  for (std::size_t i = 0; i < leaves_.size(); ++i) {
    // Leaves with empty bounds (empty bvh colliders) collide with nothing: they stay out of the tree.
    const Aabb& b = leaves_[i].bounds;
    if (b.isEmpty()) continue;
    items_.push_back(makeItem(b, static_cast<std::uint32_t>(i)));
    root.add(items_.back());
  }
  if (items_.empty()) return;
  spare_.resize(items_.size());
  leafOrder_.resize(items_.size());
  const SahBuilder builder(items_, spare_, leafOrder_, options);
  // The top levels on this thread; every subtree of at most kTaskItems items becomes a task.
  nodes_.emplace_back();
  builder.grow(nodes_, {0, 0, static_cast<std::uint32_t>(items_.size()), 0, root}, &tasks_);
  if (taskNodes_.size() < tasks_.size()) taskNodes_.resize(tasks_.size());
  forEachTask(tasks_.size(), options.threads, [&](std::size_t t) {
    const BuildTask& task = tasks_[t];
    std::vector<BvhNode>& local = taskNodes_[t];
    local.clear();
    local.emplace_back();
    builder.grow(local, SahBuilder::taskRoot(task), nullptr);
  });
  // Stitch in task order (independent of the thread count): the task's root goes to its slot, the
  // rest is appended; local node j >= 1 becomes base + j - 1.
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    const std::vector<BvhNode>& local = taskNodes_[t];
    const auto base = static_cast<std::uint32_t>(nodes_.size());
    const auto place = [base](BvhNode node) {
      if (!node.isLeaf) node.first = base + node.first - 1;
      return node;
    };
    nodes_[tasks_[t].node] = place(local[0]);
    for (std::size_t j = 1; j < local.size(); ++j) nodes_.push_back(place(local[j]));
  }
  orderLeafBounds();
}

void BroadPhase::placeHierarchy(const Collider& root, std::vector<Collider>& colliders, std::vector<Leaf>& leaves) {
  colliders.clear();
  leaves.clear();
  detail::forEachLeaf(root, worldOf(root), [&](const Collider& c, const glm::dmat4& w) {
    Leaf leaf;
    leaf.world = w;
    try {
      leaf.place(c);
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
  tree.generation_ = newGeneration();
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

void BroadPhase::orderLeafBounds() {
  orderedBounds_.resize(leafOrder_.size());
  orderedBoxes_.resize(leafOrder_.size());
  for (std::size_t k = 0; k < leafOrder_.size(); ++k) {
    const Leaf& leaf = leaves_[leafOrder_[k]];
    orderedBounds_[k] = leaf.bounds;
    orderedBoxes_[k] = leaf.box;
  }
}

void BroadPhase::refitNodes() {
  orderLeafBounds();
  refitBounds(nodes_, orderedBounds_);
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
  // A leaf left out of the tree at build (empty bounds) stays out; it still collides with nothing.
  placeLeaves("BroadPhase::refit: leaf ");
  refitNodes();
}

void BroadPhase::refit(std::span<const Collider> objects) {
  if (manual_) throw fw::Error("BroadPhase::refit(objects): this tree mirrors a hierarchy; use refit(root)");
  if (objects.size() != leaves_.size()) {
    throw fw::Error("BroadPhase::refit: " + std::to_string(objects.size()) + " objects given, the tree was built over " +
                    std::to_string(leaves_.size()) + "; build a new tree");
  }
  // Copied, validated and placed in one pass (PlacedCollider::place validates), then the nodes
  // bottom-up.
  try {
    placeLeaves("BroadPhase::refit: object ", objects);
  } catch (...) {
    *this = BroadPhase();  // documented: a refused object leaves the empty tree
    throw;
  }
  refitNodes();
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

namespace {

/// A growable array used as a stack or an append buffer, one per thread and element type, reused
/// so that a query allocates only its result once the buffer has grown. An element is written
/// first and kept only where `keep` (size advances by 0 or 1), so the walks need no branch per
/// tested pair; reserve() makes room for a node pair's worth of elements beforehand.
template <class T>
struct GrowBuffer {
  std::vector<T> slots;
  std::size_t size = 0;

  /// The calling thread's buffer, emptied.
  static GrowBuffer& get() {
    thread_local GrowBuffer buffer;
    buffer.size = 0;
    return buffer;
  }
  void reserve(std::size_t more) {
    if (size + more > slots.size()) slots.resize(std::max<std::size_t>(2 * slots.size(), size + more + 64));
  }
  void pushIf(const T& v, bool keep) {
    slots[size] = v;
    size += keep ? 1u : 0u;
  }
  [[nodiscard]] T pop() { return slots[--size]; }
  [[nodiscard]] std::span<const T> view() const { return {slots.data(), size}; }
};

/// The batch the robust narrow phase runs (one pair of placed leaves and one verdict per
/// candidate), per thread and reused like the candidates.
struct Batch {
  std::vector<PlacedPair> pairs;
  std::unique_ptr<bool[]> verdicts;  // std::vector<bool> has no span
  std::size_t capacity = 0;

  /// The calling thread's batch, with room for n pairs; pairs cleared.
  static Batch& get(std::size_t n) {
    thread_local Batch batch;
    batch.pairs.clear();
    batch.pairs.reserve(n);
    return batch;
  }
  /// n verdict slots (reused).
  std::span<bool> verdictsFor(std::size_t n) {
    if (capacity < n) {
      verdicts = std::make_unique<bool[]>(n);
      capacity = n;
    }
    return {verdicts.get(), n};
  }
  /// collideBatch over the pairs added; the verdict of pair k.
  std::span<const bool> run() {
    const std::span<bool> out = verdictsFor(pairs.size());
    collideBatch(pairs, out);
    return out;
  }
};

}  // namespace

std::vector<std::uint32_t> BroadPhase::query(const Collider& collider, Impl impl) const {
  const PlacedCollider placed = PlacedCollider::place(collider);  // validates
  std::vector<std::uint32_t> out;
  const glm::dmat4 w = worldOf(collider);
  const Aabb box = worldBounds(collider, w);
  if (nodes_.empty() || box.isEmpty()) return out;
  // Candidates (bounds overlap) first, as leaf pairs with the query as b, then one narrow pass.
  GrowBuffer<std::uint32_t>& candidates = GrowBuffer<std::uint32_t>::get();
  walkSlots(
      nodes_, [&](const Aabb& bounds) { return bounds.overlaps(box); },
      [&](std::uint32_t slot) {
        candidates.reserve(1);
        candidates.pushIf(leafOrder_[slot], orderedBounds_[slot].overlaps(box));
        return false;
      });
  if (impl == Impl::Robust) {
    Batch& batch = Batch::get(candidates.size);
    for (const std::uint32_t id : candidates.view()) batch.pairs.push_back({&leaves_[id].placed, &placed});
    const std::span<const bool> verdicts = batch.run();
    for (std::size_t k = 0; k < candidates.size; ++k) {
      if (verdicts[k]) out.push_back(candidates.slots[k]);
    }
  } else {
    for (const std::uint32_t id : candidates.view()) {
      if (collidesWithPlaced(colliders_[id], leaves_[id].world, collider, w, impl)) out.push_back(id);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

struct NodePair {
  std::uint32_t a, b;
};

/// Aabb::overlaps without branches (the walks run it on every node pair; its verdict is as
/// random as the scene).
bool touch(const Aabb& a, const Aabb& b) {
  return (a.min.x <= b.max.x) & (b.min.x <= a.max.x) & (a.min.y <= b.max.y) & (b.min.y <= a.max.y) &
         (a.min.z <= b.max.z) & (b.min.z <= a.max.z);
}

/// Simultaneous descent of two trees (or one tree with itself when `self`): a node pair is kept
/// only when its bounds overlap (so a popped pair is never tested again), the inner side is opened
/// (both sides at once when both are inner), and leaf pairs go to `leafPair`, which tests their
/// leaves' bounds. The stack grows as needed, so any depth and arity is walked.
template <class LeafTest>
void descend(std::span<const BvhNode> na, std::span<const BvhNode> nb, bool self, LeafTest&& leafPair) {
  if (na.empty() || nb.empty()) return;
  if (!self && !touch(na[0].bounds, nb[0].bounds)) return;
  GrowBuffer<NodePair>& stack = GrowBuffer<NodePair>::get();
  stack.reserve(1);
  stack.pushIf({0, 0}, true);
  while (stack.size > 0) {
    const NodePair p = stack.pop();
    const BvhNode& A = na[p.a];
    const BvhNode& B = nb[p.b];
    if (self && p.a == p.b) {
      if (A.isLeaf) {
        leafPair(A, B, true);
        continue;
      }
      stack.reserve(std::size_t{A.count} * (A.count + 1) / 2);
      for (std::uint32_t i = 0; i < A.count; ++i) {
        stack.pushIf({A.first + i, A.first + i}, true);
        const Aabb& ai = na[A.first + i].bounds;
        for (std::uint32_t j = i + 1; j < A.count; ++j) stack.pushIf({A.first + i, A.first + j}, touch(ai, na[A.first + j].bounds));
      }
      continue;
    }
    if (A.isLeaf && B.isLeaf) {
      leafPair(A, B, false);
      continue;
    }
    // Open the inner side(s): both at once when both are inner (every child pair tested here).
    if (A.isLeaf) {
      stack.reserve(B.count);
      for (std::uint32_t j = 0; j < B.count; ++j) stack.pushIf({p.a, B.first + j}, touch(A.bounds, nb[B.first + j].bounds));
    } else if (B.isLeaf) {
      stack.reserve(A.count);
      for (std::uint32_t i = 0; i < A.count; ++i) stack.pushIf({A.first + i, p.b}, touch(na[A.first + i].bounds, B.bounds));
    } else {
      stack.reserve(std::size_t{A.count} * B.count);
      for (std::uint32_t i = 0; i < A.count; ++i) {
        const Aabb& ai = na[A.first + i].bounds;
        for (std::uint32_t j = 0; j < B.count; ++j) stack.pushIf({A.first + i, B.first + j}, touch(ai, nb[B.first + j].bounds));
      }
    }
  }
}

}  // namespace

namespace {

/// Appends the slot pairs (a of leaf node A, b of leaf node B; b after a when `same`, a leaf node
/// with itself) whose leaf bounds touch.
void appendTouching(const BvhNode& A, std::span<const Aabb> boundsA, const BvhNode& B, std::span<const Aabb> boundsB,
                    bool same, GrowBuffer<LeafPair>& out) {
  out.reserve(std::size_t{A.count} * B.count);
  for (std::uint32_t i = 0; i < A.count; ++i) {
    const Aabb& ba = boundsA[A.first + i];
    for (std::uint32_t j = same ? i + 1 : 0; j < B.count; ++j) {
      out.pushIf({A.first + i, B.first + j}, touch(ba, boundsB[B.first + j]));
    }
  }
}

}  // namespace

std::vector<LeafPair> BroadPhase::collidingSlots(std::span<const LeafPair> candidates, const BroadPhase& other,
                                                 Impl impl, bool self) const {
  const std::span<bool> verdicts = Batch::get(0).verdictsFor(candidates.size());
  const auto leafA = [&](std::size_t i) { return leafOrder_[candidates[i].a]; };
  const auto leafB = [&](std::size_t i) { return other.leafOrder_[candidates[i].b]; };
  if (impl != Impl::Robust) {
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      const std::uint32_t a = leafA(i), b = leafB(i);
      verdicts[i] = collidesWithPlaced(colliders_[a], leaves_[a].world, other.colliders_[b], other.leaves_[b].world, impl);
    }
  } else {
    // Both sides' compact boxes are in node order, so that spatially close candidates read close
    // memory; only the undecided lanes and the other pair types read the placed leaves.
    detail::runBatch(
        candidates.size(),
        [&](std::size_t i) {
          return detail::filterTakes(orderedBoxes_[candidates[i].a].kind, other.orderedBoxes_[candidates[i].b].kind);
        },
        [&](std::size_t i, detail::BoxLaneBlock& block, std::size_t lane) {
          detail::fillLane(block, lane, orderedBoxes_[candidates[i].a], other.orderedBoxes_[candidates[i].b]);
        },
        [&](std::size_t i) { return collides(leaves_[leafA(i)].placed, other.leaves_[leafB(i)].placed); }, verdicts,
        nullptr);
  }
  // Sorted as one 64-bit key per pair (a in the high half), which sorts faster than the pairs.
  thread_local std::vector<std::uint64_t> keys;
  keys.clear();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (!verdicts[i]) continue;
    std::uint32_t a = leafA(i), b = leafB(i);
    if (self && b < a) std::swap(a, b);
    keys.push_back((std::uint64_t{a} << 32) | b);
  }
  std::sort(keys.begin(), keys.end());
  std::vector<LeafPair> out(keys.size());
  for (std::size_t k = 0; k < keys.size(); ++k) {
    out[k] = {static_cast<std::uint32_t>(keys[k] >> 32), static_cast<std::uint32_t>(keys[k])};
  }
  return out;
}

std::vector<LeafPair> BroadPhase::selfPairs(Impl impl) const {
  GrowBuffer<LeafPair>& candidates = GrowBuffer<LeafPair>::get();
  descend(nodes_, nodes_, true, [&](const BvhNode& A, const BvhNode& B, bool same) {
    appendTouching(A, orderedBounds_, B, orderedBounds_, same, candidates);
  });
  return collidingSlots(candidates.view(), *this, impl, true);
}

PairCache::PairCache(float relative, float absolute) : relative_(relative), absolute_(absolute) {
  if (!(relative >= 0.0f && absolute >= 0.0f && std::isfinite(relative) && std::isfinite(absolute))) {
    throw fw::Error("PairCache: the margins must be finite and >= 0 (relative " + std::to_string(relative) +
                    ", absolute " + std::to_string(absolute) + ")");
  }
}

Aabb PairCache::grow(const Aabb& b) const {
  // Any box holding b would do (the walks and the containment test all compare these floats);
  // an overflow to infinity only keeps more pairs (and 0 * infinity, a NaN, is never formed).
  const glm::vec3 side = b.max - b.min;
  const float largest = std::max({side.x, side.y, side.z});
  const float g = (relative_ > 0.0f ? relative_ * largest : 0.0f) + absolute_;
  return {b.min - g, b.max + g};
}

void BroadPhase::fill(PairCache& cache) const {
  cache.tree_ = generation_;
  ++cache.fills_;
  cache.grown_.resize(orderedBounds_.size());
  for (std::size_t k = 0; k < orderedBounds_.size(); ++k) cache.grown_[k] = cache.grow(orderedBounds_[k]);
  cache.nodes_.assign(nodes_.begin(), nodes_.end());
  refitBounds(cache.nodes_, cache.grown_);
  GrowBuffer<LeafPair>& found = GrowBuffer<LeafPair>::get();
  descend(cache.nodes_, cache.nodes_, true, [&](const BvhNode& A, const BvhNode& B, bool same) {
    appendTouching(A, cache.grown_, B, cache.grown_, same, found);
  });
  cache.candidates_.assign(found.view().begin(), found.view().end());
}

void BroadPhase::update(PairCache& cache) const {
  std::vector<std::uint32_t>& escaped = cache.escaped_;
  escaped.clear();
  for (std::size_t k = 0; k < orderedBounds_.size(); ++k) {
    const Aabb& b = orderedBounds_[k];
    const Aabb& g = cache.grown_[k];
    const bool inside = (b.min.x >= g.min.x) & (b.min.y >= g.min.y) & (b.min.z >= g.min.z) & (b.max.x <= g.max.x) &
                        (b.max.y <= g.max.y) & (b.max.z <= g.max.z);
    if (!inside) escaped.push_back(static_cast<std::uint32_t>(k));
  }
  if (escaped.empty()) return;
  if (escaped.size() > orderedBounds_.size() / 8) {  // a walk of the whole tree costs less
    fill(cache);
    return;
  }
  // The escaped leaves get new grown bounds and lose their pairs; each then finds its pairs again
  // with one walk of the grown tree (a pair of two escaped leaves is kept by its lower slot only).
  cache.regrown_ += escaped.size();
  cache.escapedMark_.resize(orderedBounds_.size());
  for (const std::uint32_t e : escaped) {
    cache.grown_[e] = cache.grow(orderedBounds_[e]);
    cache.escapedMark_[e] = 1;
  }
  refitBounds(cache.nodes_, cache.grown_);
  const std::vector<std::uint8_t>& mark = cache.escapedMark_;
  std::erase_if(cache.candidates_, [&](const LeafPair& p) { return (mark[p.a] | mark[p.b]) != 0; });
  for (const std::uint32_t e : escaped) {
    const Aabb& ge = cache.grown_[e];
    walkSlots(
        cache.nodes_, [&](const Aabb& bounds) { return touch(bounds, ge); },
        [&](std::uint32_t j) {
          if (j != e && touch(ge, cache.grown_[j]) && (mark[j] == 0 || e < j)) cache.candidates_.push_back({e, j});
          return false;
        });
  }
  for (const std::uint32_t e : escaped) cache.escapedMark_[e] = 0;
}

std::vector<LeafPair> BroadPhase::selfPairs(PairCache& cache, Impl impl) const {
  // The cache holds every pair whose bounds can touch while each leaf is inside its grown bounds.
  if (cache.tree_ != generation_ || cache.grown_.size() != orderedBounds_.size()) fill(cache);
  else update(cache);
  GrowBuffer<LeafPair>& candidates = GrowBuffer<LeafPair>::get();
  candidates.reserve(cache.candidates_.size());
  for (const LeafPair& p : cache.candidates_) candidates.pushIf(p, touch(orderedBounds_[p.a], orderedBounds_[p.b]));
  return collidingSlots(candidates.view(), *this, impl, true);
}

std::vector<LeafPair> BroadPhase::pairs(const BroadPhase& other, Impl impl) const {
  GrowBuffer<LeafPair>& candidates = GrowBuffer<LeafPair>::get();
  descend(nodes_, other.nodes_, false, [&](const BvhNode& A, const BvhNode& B, bool) {
    appendTouching(A, orderedBounds_, B, other.orderedBounds_, false, candidates);
  });
  return collidingSlots(candidates.view(), other, impl, false);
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
  return walkSlots(
      nodes_, [&](const Aabb& bounds) { return rayBoxEntry(bounds, o, d, limit).has_value(); },
      [&](std::uint32_t slot) {
        const std::uint32_t id = leafOrder_[slot];
        const Leaf& leaf = leaves_[id];
        return rayBoxEntry(leaf.bounds, o, d, limit) && raycast(colliders_[id], leaf.world, ray);
      });
}

}  // namespace fw::collision
