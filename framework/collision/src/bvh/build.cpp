// BroadPhase life cycle, build and refit: construction and copy, the leaves placed (copy, validate, place, bounds in
// one pass), the SAH tree over them (top levels here, subtrees as tasks, stitched in task order), the manual
// hierarchies node for node, and the bottom-up refit. docs/broad-phase.md, "Build" and "Refit".
#include "fw/collision/broad_phase.hpp"

#include "build_item.hpp"
#include "fw/base/error.hpp"
#include "fw/base/tasks.hpp"
#include "leaf.hpp"
#include "morton_builder.hpp"
#include "node_walk.hpp"
#include "ray_nodes.hpp"
#include "sah_builder.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <string>
#include <utility>

namespace fw::collision {
namespace {

using detail::BuildTask;
using detail::SahBuilder;

/// A number no tree has had: every build takes one, so a PairCache knows its tree's topology.
std::uint64_t newGeneration() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

glm::dmat4 worldOf(const Collider& c) { return glm::dmat4(c.world); }

/// How many leaves ahead the gathers into node order fetch what they will read.
constexpr std::size_t kGatherAhead = 16;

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

}  // namespace

bool parallelBuildAvailable() { return parallelTasksAvailable(); }

BroadPhase::BroadPhase() = default;
BroadPhase::BroadPhase(BroadPhase&&) noexcept = default;
BroadPhase& BroadPhase::operator=(BroadPhase&&) noexcept = default;
BroadPhase::~BroadPhase() = default;

BroadPhase::BroadPhase(const BroadPhase& other)
    : nodes_(other.nodes_),
      leafOrder_(other.leafOrder_),
      orderedBounds_(other.orderedBounds_),
      placed_(other.placed_),
      leaves_(other.leaves_),
      colliders_(other.colliders_),
      rayNodes_(other.rayNodes_),
      raySources_(other.raySources_),
      rayRefresh_(other.rayRefresh_),
      layRays_(other.layRays_),
      manual_(other.manual_),
      threads_(other.threads_),
      generation_(other.generation_) {
  orderLeaves();  // the batch over this tree's own placed leaves
}

BroadPhase& BroadPhase::operator=(const BroadPhase& other) {
  if (this != &other) *this = BroadPhase(other);
  return *this;
}

const glm::dmat4& BroadPhase::leafWorld(std::uint32_t id) const { return leaves_[id].world; }
const Aabb& BroadPhase::leafBounds(std::uint32_t id) const { return leaves_[id].bounds; }

BroadPhase BroadPhase::build(std::span<const Collider> objects, const BuildOptions& options) {
  BroadPhase tree;
  tree.rebuild(objects, options);
  return tree;
}

void BroadPhase::rebuild(std::span<const Collider> objects, const BuildOptions& options) {
  if (objects.size() >= std::numeric_limits<std::uint32_t>::max()) throw fw::Error("BroadPhase: too many objects");
  manual_ = false;
  colliders_.resize(objects.size());
  buildOver(objects, options);
}

void BroadPhase::rebuild(std::vector<Collider>&& objects, const BuildOptions& options) {
  if (objects.size() >= std::numeric_limits<std::uint32_t>::max()) throw fw::Error("BroadPhase: too many objects");
  manual_ = false;
  colliders_ = std::move(objects);
  buildOver({}, options);
}

void BroadPhase::buildOver(std::span<const Collider> from, const BuildOptions& options) {
  leaves_.resize(colliders_.size());
  placed_.resize(colliders_.size());
  // One pass per object (copy, validate and place, bounds): the arrays are streamed once.
  try {
    placeLeaves("BroadPhase: object ", from, options.threads);
  } catch (const fw::Error&) {
    *this = BroadPhase();  // documented: a failed rebuild leaves the empty tree
    throw;
  }
  buildNodes(options);
}

void BroadPhase::rebuild(const BuildOptions& options) {
  if (manual_) throw fw::Error("BroadPhase::rebuild: this tree mirrors a hierarchy; use fromHierarchy or refit(root)");
  placeLeaves("BroadPhase::rebuild: leaf ", {}, options.threads);  // validated by build / setWorld
  buildNodes(options);
}

void BroadPhase::placeLeaves(const char* who, std::span<const Collider> from, int threads) {
  // Leaves in chunks (on TBB with `threads`): each leaf is independent. The error reported is the
  // one of the smallest bad index, as a serial pass would find first.
  constexpr std::size_t kChunk = 4096;
  const std::size_t chunks = (leaves_.size() + kChunk - 1) / kChunk;
  std::vector<std::pair<std::size_t, std::string>> errors(chunks, {leaves_.size(), {}});
  forEachTask(chunks, leaves_.size() > kChunk ? threads : 1, [&](std::size_t c) {
    for (std::size_t i = c * kChunk; i < std::min(leaves_.size(), (c + 1) * kChunk); ++i) {
      if (!from.empty()) assignCollider(colliders_[i], from[i]);
      // Manual trees keep their composed matrices (refit(root) replaces them).
      if (!manual_) leaves_[i].world = worldOf(colliders_[i]);
      try {
        placed_[i] = leaves_[i].place(colliders_[i]);
      } catch (const fw::Error& e) {
        errors[c] = {i, e.what()};
        return;
      }
    }
  });
  for (const auto& [i, what] : errors) {
    if (i < leaves_.size()) throw fw::Error(who + std::to_string(i) + ": " + what);
  }
}

detail::NodeStats BroadPhase::collectItems() {
  // In chunks (on the tree's threads): each chunk counts its items, then writes them from its offset,
  // so items_ is in id order on any thread count; min and max merge in any order.
  constexpr std::size_t kChunk = 1 << 14;
  const std::size_t n = leaves_.size(), chunks = (n + kChunk - 1) / kChunk;
  const int workers = chunks > 1 ? threads_ : 1;
  std::vector<std::size_t> offset(chunks + 1, 0);
  std::vector<detail::NodeStats> stats(chunks);
  forEachTask(chunks, workers, [&](std::size_t c) {
    std::size_t k = 0;
    for (std::size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) k += leaves_[i].bounds.isEmpty() ? 0 : 1;
    offset[c + 1] = k;
  });
  for (std::size_t c = 0; c < chunks; ++c) offset[c + 1] += offset[c];
  items_.resize(offset.back());
  forEachTask(chunks, workers, [&](std::size_t c) {
    std::size_t k = offset[c];
    for (std::size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
      // Leaves with empty bounds (empty bvh colliders) collide with nothing: they stay out of the tree.
      const Aabb& b = leaves_[i].bounds;
      if (b.isEmpty()) continue;
      items_[k] = detail::makeItem(b, static_cast<std::uint32_t>(i));
      stats[c].add(items_[k++]);
    }
  });
  detail::NodeStats root;
  for (const detail::NodeStats& s : stats) root.add(s);
  return root;
}

void BroadPhase::buildNodes(const BuildOptions& options) {
  generation_ = newGeneration();
  layRays_ = options.rayNodes;
  threads_ = options.threads;
  nodes_.clear();
  leafOrder_.clear();
  tasks_.clear();
  const detail::NodeStats root = collectItems();
  if (items_.empty()) {
    orderLeaves();
    markRayNodes(detail::RayRefresh::kLayout);
    return;
  }
  if (options.method == BuildMethod::Morton) {
    detail::mortonOrder(items_, root, threads_, leafOrder_, mortonKeys_, mortonSpare_);
    orderLeaves();
    detail::mortonNodes(mortonKeys_, options.maxLeafSize, orderedBounds_, threads_, nodes_, tasks_, taskNodes_);
    markRayNodes(detail::RayRefresh::kLayout);
    return;
  }
  spare_.resize(items_.size());
  leafOrder_.resize(items_.size());
  const SahBuilder builder(items_, spare_, leafOrder_, options);
  // The top levels on this thread; every subtree of at most kTaskItems items becomes a task.
  nodes_.emplace_back();
  builder.grow(nodes_, {0, 0, static_cast<std::uint32_t>(items_.size()), 0, root}, &tasks_);
  if (taskNodes_.size() < tasks_.size()) taskNodes_.resize(tasks_.size());
  forEachTask(tasks_.size(), options.threads, [&](std::size_t t) {
    std::vector<BvhNode>& local = taskNodes_[t];
    local.clear();
    local.emplace_back();
    builder.grow(local, SahBuilder::taskRoot(tasks_[t]), nullptr);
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
  orderLeaves();
  markRayNodes(detail::RayRefresh::kLayout);
}

void BroadPhase::markRayNodes(std::uint8_t what) {
  if (!layRays_) {
    rayNodes_.clear();
    raySources_.clear();
    return;
  }
  rayRefresh_.mark(what);
}

void BroadPhase::refreshRayNodes() const {
  rayRefresh_.ensure([this](std::uint8_t what) {
    if (what == detail::RayRefresh::kLayout) {
      rayNodes_.clear();
      raySources_.clear();
      if (nodes_.empty()) return;
      detail::collapseRayNodes(nodes_, rayNodes_, raySources_);
    }
    detail::fillRayNodes(nodes_, orderedBounds_, rayNodes_, raySources_);
  });
}

void BroadPhase::placeHierarchy(const Collider& root, std::vector<Collider>& colliders,
                                std::vector<detail::BvhLeaf>& leaves, std::vector<PlacedCollider>& placed) {
  colliders.clear();
  leaves.clear();
  placed.clear();
  detail::forEachLeaf(root, worldOf(root), [&](const Collider& c, const glm::dmat4& w) {
    detail::BvhLeaf leaf;
    leaf.world = w;
    try {
      placed.push_back(leaf.place(c));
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
  placeHierarchy(root, tree.colliders_, tree.leaves_, tree.placed_);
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
  tree.markRayNodes(detail::RayRefresh::kLayout);
  return tree;
}

void BroadPhase::orderLeaves() {
  constexpr std::size_t kChunk = 1 << 14;
  const std::size_t n = leafOrder_.size(), chunks = (n + kChunk - 1) / kChunk;
  orderedBounds_.resize(n);
  forEachTask(chunks, chunks > 1 ? threads_ : 1, [&](std::size_t c) {
    const std::size_t end = std::min(n, (c + 1) * kChunk);
    for (std::size_t k = c * kChunk; k < end; ++k) {
      // A gather in node order from id order: each read is a cache miss, so it is fetched ahead.
      if (k + kGatherAhead < end) __builtin_prefetch(&leaves_[leafOrder_[k + kGatherAhead]].bounds);
      orderedBounds_[k] = leaves_[leafOrder_[k]].bounds;
    }
  });
  // An empty order would mean every collider: no leaf in the tree, no collider in the batch.
  batch_.assign(leafOrder_.empty() ? std::span<const PlacedCollider>() : placed_, leafOrder_);
}

void BroadPhase::refitNodes() {
  orderLeaves();
  detail::refitBounds(nodes_, orderedBounds_);
  markRayNodes(detail::RayRefresh::kBounds);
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
  (void)worldBounds(moved);  // refuses bounds beyond the float range, as refit() would
  colliders_[id].world = world;
}

void BroadPhase::refit() {
  // A leaf left out of the tree at build (empty bounds) stays out; it still collides with nothing.
  placeLeaves("BroadPhase::refit: leaf ", {}, threads_);
  refitNodes();
}

void BroadPhase::refit(std::span<const Collider> objects) {
  if (manual_) throw fw::Error("BroadPhase::refit(objects): this tree mirrors a hierarchy; use refit(root)");
  if (objects.size() != leaves_.size()) {
    throw fw::Error("BroadPhase::refit: " + std::to_string(objects.size()) +
                    " objects given, the tree was built over " + std::to_string(leaves_.size()) + "; build a new tree");
  }
  // Copied, validated and placed in one pass (PlacedCollider::place validates), then the nodes
  // bottom-up.
  try {
    placeLeaves("BroadPhase::refit: object ", objects, threads_);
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
  std::vector<detail::BvhLeaf> leaves;
  std::vector<PlacedCollider> placed;
  colliders.reserve(colliders_.size());
  leaves.reserve(leaves_.size());
  placed.reserve(placed_.size());
  placeHierarchy(root, colliders, leaves, placed);
  if (leaves.size() != leaves_.size()) {
    throw fw::Error("BroadPhase::refit: the hierarchy changed shape (" + std::to_string(leaves.size()) +
                    " leaves, the tree has " + std::to_string(leaves_.size()) + "); build a new tree");
  }
  colliders_ = std::move(colliders);
  leaves_ = std::move(leaves);
  placed_ = std::move(placed);
  refitNodes();
}

void BroadPhase::setThreads(int threads) {
  if (threads < 0)
    throw fw::Error("BroadPhase::setThreads: expected 0 (every core) or more, got " + std::to_string(threads));
  threads_ = threads;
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

}  // namespace fw::collision
