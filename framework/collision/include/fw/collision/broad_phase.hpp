// The broad phase: a bounding volume hierarchy over colliders, its queries (one collider against
// the tree, tree against tree, self-collision of one tree), the candidate pairs alone (bounds only,
// no narrow phase) and ray casts. How it builds, refits, walks and caches: docs/broad-phase.md.
//
// Note: the tree refers to its colliders by leaf id only and owns a copy of each (leafCollider(i)),
// so a caller's vector that grows, moves or dies cannot leave it dangling. Bounds are float:
// colliders whose world coordinates leave the float range are refused with fw::Error.
#pragma once

#include "fw/collision/aabb.hpp"
#include "fw/collision/batch.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/placed.hpp"
#include "fw/collision/ray.hpp"

#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <compare>
#include <cstdint>
#include <mutex>
#include <optional>
#include <span>
#include <vector>

namespace fw::collision {

namespace detail {
struct BvhLeaf;    // a leaf's world matrix and bounds (src/bvh/leaf.hpp)
struct BuildItem;  // what the SAH build sorts (src/bvh/build_item.hpp)
struct BuildTask;  // a subtree built as one task (src/bvh/build_item.hpp)
struct NodeStats;  // the bounds of a run of build items (src/bvh/build_item.hpp)
struct FloatRay;   // the float ray-box test (src/bvh/ray_box.hpp)
struct RayNode;    // a wide node of the ray walk (src/bvh/ray_nodes.hpp)

/// The lazy refresh of a tree's wide ray nodes: a build or a refit marks what is out of date, and the
/// first ray cast after it brings them up to date, under a lock (concurrent casts on one const tree
/// wait for that one refresh). A copy carries the mark, not the lock.
class RayRefresh {
 public:
  static constexpr std::uint8_t kFresh = 0;   ///< nothing to do
  static constexpr std::uint8_t kBounds = 1;  ///< the bounds (after a refit)
  static constexpr std::uint8_t kLayout = 2;  ///< the layout and the bounds (after a build)

  RayRefresh() = default;
  RayRefresh(const RayRefresh& other) noexcept : pending_(other.pending_.load()) {}
  RayRefresh& operator=(const RayRefresh& other) noexcept {
    pending_.store(other.pending_.load());
    return *this;
  }
  /// Marks `what` out of date (a layout mark stays until the refresh).
  void mark(std::uint8_t what) { pending_.store(std::max(pending_.load(), what)); }
  /// Runs refresh(what is out of date) once when anything is, then marks everything fresh.
  template <class Refresh>
  void ensure(Refresh&& refresh) {
    if (pending_.load(std::memory_order_acquire) == kFresh) return;
    const std::lock_guard<std::mutex> lock(mutex_);
    const std::uint8_t what = pending_.load(std::memory_order_relaxed);
    if (what == kFresh) return;
    refresh(what);
    pending_.store(kFresh, std::memory_order_release);
  }

 private:
  std::atomic<std::uint8_t> pending_{kFresh};
  std::mutex mutex_;
};
}  // namespace detail

/// One node of the flat array (node 0 is the root; an inner node's children are `count`
/// consecutive nodes from `first`, always after their parent).
struct BvhNode {
  Aabb bounds = Aabb::empty();  ///< union of the world bounds below (empty if nothing)
  std::uint32_t first = 0;      ///< inner: first child node; leaf: first slot of leafOrder()
  std::uint32_t count = 0;      ///< inner: number of child nodes; leaf: number of leaf ids
  bool isLeaf = true;           ///< leaf or inner node
};

/// Two leaves, by leaf id: for selfPairs() and candidatePairs() a < b, both of this tree; for
/// pairs(other) a is ours and b is other's.
struct LeafPair {
  std::uint32_t a = 0;  ///< first leaf id
  std::uint32_t b = 0;  ///< second leaf id
  friend auto operator<=>(const LeafPair&, const LeafPair&) = default;
};

/// The closest hit of a ray: which leaf and where (origin + t * dir).
struct RayHit {
  std::uint32_t id = 0;  ///< leaf id (the smallest one among leaves hit at the same t)
  double t = 0.0;        ///< hit parameter, 0 <= t <= tmax
};

class BroadPhase;

/// The candidate pairs selfPairs(cache) keeps between frames of small motion (docs/broad-phase.md,
/// "Pair cache"). It belongs to whichever tree last used it: a rebuilt tree, another tree, or a leaf
/// that left its grown bounds makes the next selfPairs(cache) walk the tree again and refill it.
class PairCache {
 public:
  /// Each leaf's bounds are grown on every side by relative * (their largest side) + absolute:
  /// the room it may move in before the cache is refilled (a larger margin keeps more pairs).
  explicit PairCache(float relative = 0.1f, float absolute = 0.0f);

  /// How many times the cache was filled (the whole tree walked) so far.
  [[nodiscard]] std::size_t fills() const { return fills_; }
  /// How many leaves left their grown bounds and were given new ones one by one (their pairs
  /// found again with one walk each; when more than an eighth of the leaves leave, it is a fill).
  [[nodiscard]] std::size_t regrown() const { return regrown_; }
  /// Candidate pairs kept (grown bounds overlap).
  [[nodiscard]] std::size_t size() const { return candidates_.size(); }

 private:
  friend class BroadPhase;
  float relative_, absolute_;
  std::uint64_t tree_ = 0;                 // generation of the tree it was filled for (0: none)
  std::vector<Aabb> grown_;                // by leaf slot (position in leafOrder())
  std::vector<BvhNode> nodes_;             // the tree's nodes over the grown bounds (the walks' input)
  std::vector<IndexPair> candidates_;      // slot pairs whose grown bounds touch
  std::vector<std::uint32_t> escaped_;     // this frame's leaves outside their grown bounds
  std::vector<std::uint8_t> escapedMark_;  // by slot: 1 while escaped (all 0 between frames)
  std::size_t fills_ = 0, regrown_ = 0;

  /// `b` grown by the margins.
  [[nodiscard]] Aabb grow(const Aabb& b) const;
};

/// How build() splits the objects into a tree.
enum class BuildMethod : std::uint8_t {
  Sah,     ///< binned surface-area heuristic: the best tree for queries and rays
  Morton,  ///< the Morton order of the centroids: a build several times faster, a looser tree (re-placed scenes)
};

/// Build parameters of the tree.
struct BuildOptions {
  int binCount = 16;    ///< SAH bins per axis (2 .. 64)
  int maxLeafSize = 4;  ///< a node with more leaves is always split
  /// Placement, the build, and (kept by the tree: setThreads) every later refit, pair walk and narrow
  /// phase on up to this many threads (0: TBB's default; 1: the caller only). Answers and trees are
  /// the same on any count.
  int threads = 1;
  BuildMethod method = BuildMethod::Sah;  ///< how the objects are split (Morton: binCount unused)
  /// Lays the ray walk's wide nodes (about 50 bytes a leaf, laid out and refreshed by the first ray
  /// cast after each build or refit); without them rays walk the binary nodes, with the same answers
  /// (a tree that is never cast at can skip them).
  bool rayNodes = true;
};

/// True when the library was built with TBB (BuildOptions::threads other than 1 runs in parallel).
[[nodiscard]] bool parallelBuildAvailable();

class BroadPhase {
 public:
  /// The empty tree: no leaves, every query answers nothing.
  BroadPhase();
  /// Copies the tree (not its build scratch).
  BroadPhase(const BroadPhase& other);
  BroadPhase(BroadPhase&& other) noexcept;
  /// Copies the tree (not its build scratch).
  BroadPhase& operator=(const BroadPhase& other);
  BroadPhase& operator=(BroadPhase&& other) noexcept;
  ~BroadPhase();

  /// Binned-SAH tree over `objects` (validated; fw::Error on NaN/Inf etc.). Leaf id = index.
  [[nodiscard]] static BroadPhase build(std::span<const Collider> objects, const BuildOptions& options = {});
  /// build() in place: the same tree as build(objects, options), reusing this tree's arrays (any
  /// previous tree, of any size, is replaced; a fromHierarchy tree becomes a build() tree). On
  /// fw::Error (an invalid object, named by index) the tree is left empty.
  void rebuild(std::span<const Collider> objects, const BuildOptions& options = {});
  /// rebuild(objects, options) taking the colliders over instead of copying them (the caller's
  /// vector is left empty).
  void rebuild(std::vector<Collider>&& objects, const BuildOptions& options = {});
  /// Rebuilds a build() tree over its own colliders at their current world matrices (after
  /// setWorld): the same tree as build() of those colliders.
  void rebuild(const BuildOptions& options = {});
  /// The manual hierarchy of a bvh collider, node for node (a non-bvh root is a single leaf); leaf
  /// ids number the non-bvh leaves in depth-first order.
  [[nodiscard]] static BroadPhase fromHierarchy(const Collider& root);

  /// Moves leaf `id` of a build() tree: its collider's world matrix becomes `world`; the bounds
  /// follow at the next refit(). fw::Error, and nothing changes, when the moved collider is invalid
  /// or its bounds leave the float range (which refit() could not hold).
  void setWorld(std::uint32_t id, const glm::mat4& world);
  /// Recomputes every leaf's world bounds from the owned colliders' current world matrices, and every
  /// node bound bottom-up; the topology stays.
  void refit();
  /// Copies `objects` (the same objects, moved: same count, same order; build() trees only) in place
  /// of the owned colliders, then refit(). On fw::Error (an invalid object, named by index) the
  /// tree is left empty.
  void refit(std::span<const Collider> objects);
  /// For fromHierarchy trees: re-reads the moved hierarchy `root` (same tree shape), then refit().
  void refit(const Collider& root);

  /// The threads of this tree's refits, pair walks and narrow phase from now on (as
  /// BuildOptions::threads: 0 TBB's default, 1 the caller only; every build sets it from its options).
  /// fw::Error when negative.
  void setThreads(int threads);
  /// The thread count of setThreads() or of the last build's options.
  [[nodiscard]] int threads() const { return threads_; }

  /// Ids of the leaves colliding with `collider` (placed by its own world matrix), sorted.
  /// @param collider   the query (validated)
  /// @param algorithm  whose pair tests answer
  [[nodiscard]] std::vector<std::uint32_t> query(const Collider& collider,
                                                 Algorithm algorithm = Algorithm::Robust) const;
  /// Every pair of leaves whose world bounds (leafBounds()) overlap, each once, a < b, sorted: the
  /// pairs selfPairs() gives to the narrow phase, without running it (only the bounding boxes).
  [[nodiscard]] std::vector<LeafPair> candidatePairs() const;
  /// Every colliding pair of leaves of this tree, each once, a < b, sorted: the candidate pairs
  /// through the batched narrow phase (collideBatch) for Algorithm::Robust.
  /// @param algorithm  whose pair tests answer
  [[nodiscard]] std::vector<LeafPair> selfPairs(Algorithm algorithm = Algorithm::Robust) const;
  /// selfPairs(algorithm), re-testing the pairs `cache` kept while every leaf stays inside its
  /// grown bounds (small motion), else walking the tree and refilling `cache` first. Same answer.
  /// @param cache      the kept pairs (refilled when it belongs to another tree or topology)
  /// @param algorithm  whose pair tests answer
  [[nodiscard]] std::vector<LeafPair> selfPairs(PairCache& cache, Algorithm algorithm = Algorithm::Robust) const;
  /// Every colliding pair (leaf of this tree, leaf of `other`), sorted.
  /// @param other      the second tree
  /// @param algorithm  whose pair tests answer
  [[nodiscard]] std::vector<LeafPair> pairs(const BroadPhase& other, Algorithm algorithm = Algorithm::Robust) const;

  /// The closest hit along the ray (ties: smallest id); nullopt on a miss. Validates the ray.
  [[nodiscard]] std::optional<RayHit> closestHit(const Ray& ray) const;
  /// closestHit of every ray, into `hits` (as many as rays; fw::Error naming the ray on a bad one,
  /// before any is cast): the same answers bit for bit. Up to eight consecutive rays whose
  /// directions lie in one octant go down the tree together (a packet in SIMD lanes: coherent rays,
  /// e.g. a camera's, share their node tests); the others are cast one by one.
  void closestHits(std::span<const Ray> rays, std::span<std::optional<RayHit>> hits) const;
  /// True if the ray hits any leaf within [0, tmax] (stops at the first one found).
  [[nodiscard]] bool anyHit(const Ray& ray) const;

  /// Number of leaves (ids are 0 .. leafCount() - 1).
  [[nodiscard]] std::size_t leafCount() const { return colliders_.size(); }
  /// The collider of a leaf (the tree's own copy; for manual trees a leaf without its parents'
  /// matrices: leafWorld() places it).
  [[nodiscard]] const Collider& leafCollider(std::uint32_t id) const { return colliders_[id]; }
  /// The world matrix a leaf is placed by (composed in double for manual hierarchies).
  [[nodiscard]] const glm::dmat4& leafWorld(std::uint32_t id) const;
  /// The world bounds of a leaf, as used for pruning.
  [[nodiscard]] const Aabb& leafBounds(std::uint32_t id) const;
  /// The node array (node 0 is the root when not empty).
  [[nodiscard]] std::span<const BvhNode> nodes() const { return nodes_; }
  /// Leaf ids in node order (BvhNode::first of a leaf indexes it).
  [[nodiscard]] std::span<const std::uint32_t> leafOrder() const { return leafOrder_; }
  /// Longest root-to-leaf path in nodes (0 for the empty tree, 1 for a single leaf node).
  [[nodiscard]] int depth() const;

 private:
  std::vector<BvhNode> nodes_;
  std::vector<std::uint32_t> leafOrder_;
  std::vector<Aabb> orderedBounds_;      // by slot: leafBounds(leafOrder_[k]) at k (what the walks read)
  BoxBatch batch_;                       // by slot: placed_ in node order (slot pairs index it)
  std::vector<PlacedCollider> placed_;   // by leaf id: the leaf placed by leafWorld()
  std::vector<detail::BvhLeaf> leaves_;  // by leaf id
  std::vector<Collider> colliders_;      // by leaf id: owned copies
  // The ray walk's wide nodes over nodes_ (empty: walk nodes_) and, by wide node, its lanes' nodes in
  // nodes_: laid out and refreshed by the first ray cast after a build or refit (rayRefresh_).
  mutable std::vector<detail::RayNode> rayNodes_;
  mutable std::vector<std::array<std::uint32_t, 4>> raySources_;
  mutable detail::RayRefresh rayRefresh_;
  bool layRays_ = true;           // the last build's BuildOptions::rayNodes
  bool manual_ = false;           // built by fromHierarchy
  int threads_ = 1;               // setThreads or the last build's BuildOptions::threads
  std::uint64_t generation_ = 0;  // a number no other topology has had (new at every build)
  // Build scratch, kept between rebuilds so that a frame allocates nothing.
  std::vector<detail::BuildItem> items_, spare_;  // a split moves items from one to the other
  std::vector<detail::BuildTask> tasks_;
  std::vector<std::vector<BvhNode>> taskNodes_;          // by task: its subtree, local root at 0
  std::vector<std::uint64_t> mortonKeys_, mortonSpare_;  // BuildMethod::Morton's sort

  /// Recomputes every leaf's world matrix (build trees) and world bounds, first copying `from[i]`
  /// (validated, as many as leaves) over collider i when given; `who` names the caller in errors;
  /// on up to `threads` threads (BuildOptions::threads).
  void placeLeaves(const char* who, std::span<const Collider> from = {}, int threads = 1);
  /// The SAH tree over the placed leaves (items_ .. taskNodes_ reused).
  void buildNodes(const BuildOptions& options);
  /// The build over colliders_ (first copied from `from` when given, validated, placed), then its
  /// nodes; the empty tree and fw::Error naming the object on a bad one.
  void buildOver(std::span<const Collider> from, const BuildOptions& options);
  /// Every node bound bottom-up from the leaves' (orderLeaves first).
  void refitNodes();
  /// orderedBounds_ and batch_ from leaves_, placed_ and leafOrder_.
  void orderLeaves();
  /// items_ (the leaves with bounds, in id order) and their bounds' stats.
  [[nodiscard]] detail::NodeStats collectItems();
  /// Walks the tree over `cache`'s grown leaf bounds and keeps the slot pairs whose grown bounds touch.
  void fill(PairCache& cache) const;
  /// Gives the leaves that left their grown bounds new ones and their pairs again (or fills).
  void update(PairCache& cache) const;
  /// The slot pairs of this tree whose leaf bounds overlap (in walk order), in a per-thread buffer.
  [[nodiscard]] std::span<const IndexPair> candidateSlots() const;
  /// The narrow phase over candidate slot pairs (a ours, b other's; their bounds overlap): the
  /// colliding ones as leaf ids, sorted (a < b when `self`).
  [[nodiscard]] std::vector<LeafPair> collidingSlots(std::span<const IndexPair> candidates, const BroadPhase& other,
                                                     Algorithm algorithm, bool self) const;
  /// Marks the wide nodes out of date after a build (their layout) or a refit (their bounds); without
  /// BuildOptions::rayNodes there are none.
  void markRayNodes(std::uint8_t what);
  /// Lays out or refreshes the wide nodes when a build or refit left them out of date (every closest-hit
  /// cast calls it first).
  void refreshRayNodes() const;
  /// closestHit over the wide nodes (rayNodes_ not empty) with the float test.
  [[nodiscard]] std::optional<RayHit> closestHitWide(const Ray& ray, const detail::FloatRay& test) const;
  /// closestHit over `test`'s ray-box test (detail::FloatRay or DoubleRay: src/bvh/ray_box.hpp).
  template <class BoxTest>
  [[nodiscard]] std::optional<RayHit> closestHitWith(const Ray& ray, const BoxTest& test) const;
  /// anyHit over `test`'s ray-box test.
  template <class BoxTest>
  [[nodiscard]] bool anyHitWith(const Ray& ray, const BoxTest& test) const;
  /// The non-bvh leaves of `root` in depth-first order, as shallow copies, composed matrices with
  /// bounds, and placed.
  static void placeHierarchy(const Collider& root, std::vector<Collider>& colliders,
                             std::vector<detail::BvhLeaf>& leaves, std::vector<PlacedCollider>& placed);
};

}  // namespace fw::collision
