// The broad phase: a bounding volume hierarchy over colliders, its queries (one collider against
// the tree, tree against tree, self-collision of one tree) and ray casts.
//
// Layout: a flat node array. Node 0 is the root; an inner node's children are `count` consecutive
// nodes starting at `first` (always after their parent, so a reverse sweep refits bottom-up); a leaf
// holds `count` leaf ids starting at leafOrder()[first]. Every node bound is the union of what it
// holds (float world bounds, rounded outward by worldBounds(), so pruning never drops a pair or hit).
//
// Two ways to build:
//  - BroadPhase::build(objects): binned SAH (16 bins, 3 axes) over the objects' world bounds; leaf id
//    i is objects[i] (a bvh collider is one object, its own hierarchy is the narrow phase's business).
//    rebuild(objects) / rebuild() make the same tree in place, reusing every array of the previous
//    frame (no allocation once the arrays have grown). The split search is in float, four lanes
//    at a time: one bin scale per node and axis (no division per item), as many bins as the node
//    has items up to binCount, a branch-free partition into a second item buffer that gathers the
//    children's bounds on the way (no separate pass per node). The top levels are split on the
//    calling thread; every subtree of at most 4096 items is an independent task (on TBB when the
//    library has it and BuildOptions::threads != 1), stitched in task order: the tree (nodes(),
//    leafOrder()) is the same on any thread count.
//  - BroadPhase::fromHierarchy(root): the course's manual nodes (a bvh Collider tree from the scene
//    JSON) kept as they are; leaf ids number the non-bvh leaves in depth-first order.
// Ownership: the tree refers to its colliders by stable id only. It owns a copy of each leaf's
// collider (leaf id i is leafCollider(i)), so no pointer into the caller's vector is kept and a
// vector that grows, moves or dies cannot leave it dangling. Motion goes in by id (setWorld) or as a
// whole new span of the same objects (refit(objects)), or for manual trees as the moved hierarchy
// (refit(root)); then every bound is recomputed bottom-up.
//
// Every walk uses an explicit stack (never recursion), so a manual hierarchy nested 100,000 levels
// is walked too. The pair walks collect the leaf pairs whose bounds overlap into a reusable
// per-thread buffer, without a branch per tested pair (leaf bounds are kept in node order, so the
// walk reads them contiguously), then run the chosen narrow phase over that buffer in one pass:
// robust (the default) through the batch filter over the leaves' compact boxes, also kept in node
// order, with the leaves' PlacedColliders (each leaf placed once per build / refit, not per pair)
// for what the filter leaves undecided; legacy through collidesWithPlaced. Results are sorted, so
// they compare with brute force.
// Small motion: selfPairs(cache) keeps, in a PairCache, the leaf pairs whose bounds grown by a
// margin overlap; while every leaf stays inside its grown bounds, a frame re-tests only those
// pairs (their current bounds, then the narrow phase) instead of walking the tree. Any pair whose
// current bounds touch has touching grown bounds, so it is among them: the answer is selfPairs()'s.
// Bounds are float: colliders whose world coordinates leave the float range are refused with
// fw::Error (see worldBounds()).
#pragma once

#include "fw/collision/aabb.hpp"
#include "fw/collision/batch.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/placed.hpp"
#include "fw/collision/ray.hpp"

#include <glm/glm.hpp>

#include <compare>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace fw::collision {

/// One node of the flat array.
struct BvhNode {
  Aabb bounds = Aabb::empty();  ///< union of the world bounds below (empty if nothing)
  std::uint32_t first = 0;      ///< inner: first child node; leaf: first slot of leafOrder()
  std::uint32_t count = 0;      ///< inner: number of child nodes; leaf: number of leaf ids
  bool isLeaf = true;           ///< leaf or inner node
};

/// Two colliding leaves: for selfPairs() a < b; for pairs(other) a is ours and b is other's.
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

/// The candidate pairs selfPairs(cache) keeps between frames of small motion (see the file
/// comment). It belongs to whichever tree last used it: a rebuilt tree, another tree, or a leaf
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
  std::vector<LeafPair> candidates_;       // slot pairs whose grown bounds touch
  std::vector<std::uint32_t> escaped_;     // this frame's leaves outside their grown bounds
  std::vector<std::uint8_t> escapedMark_;  // by slot: 1 while escaped (all 0 between frames)
  std::size_t fills_ = 0, regrown_ = 0;

  /// `b` grown by the margins.
  [[nodiscard]] Aabb grow(const Aabb& b) const;
};

/// Build parameters of the SAH tree.
struct BuildOptions {
  int binCount = 16;    ///< SAH bins per axis (2 .. 64)
  int maxLeafSize = 4;  ///< a node with more leaves is always split
  int threads = 1;      ///< subtree tasks on up to this many threads (0: TBB's default; 1: the caller only)
};

/// True when the library was built with TBB (BuildOptions::threads other than 1 runs in parallel).
[[nodiscard]] bool parallelBuildAvailable();

namespace detail {
/// What the SAH build sorts: a leaf's world bounds as two 16-byte rows (lo = min.xyz, hi =
/// max.xyz; the 4th float of lo holds the leaf id's bits, hi[3] is 0), so that the build works on
/// four lanes at a time.
struct alignas(16) BuildItem {
  float lo[4];  ///< min x, y, z; the leaf id (std::bit_cast)
  float hi[4];  ///< max x, y, z; 0
};
/// A subtree built as one task: its root node in the tree's node array, its items, its depth.
struct BuildTask {
  std::uint32_t node = 0;   ///< root slot in nodes_
  std::uint32_t begin = 0;  ///< first item
  std::uint32_t end = 0;    ///< one past the last item
  int depth = 0;            ///< depth of the root
  Aabb bounds;              ///< union of its items' bounds
  Aabb centroids;           ///< bounds of its items' centroids
  int buffer = 0;           ///< which of the two item buffers holds its items
};
}  // namespace detail

class BroadPhase {
 public:
  /// The empty tree: no leaves, every query answers nothing.
  BroadPhase() = default;

  /// Binned-SAH tree over `objects` (validated; fw::Error on NaN/Inf etc.). Leaf id = index.
  [[nodiscard]] static BroadPhase build(std::span<const Collider> objects, const BuildOptions& options = {});
  /// build() in place: the same tree as build(objects, options), reusing this tree's arrays (any
  /// previous tree, of any size, is replaced; a fromHierarchy tree becomes a build() tree). On
  /// fw::Error (an invalid object, named by index) the tree is left empty.
  void rebuild(std::span<const Collider> objects, const BuildOptions& options = {});
  /// Rebuilds a build() tree over its own colliders at their current world matrices (after
  /// setWorld): the same tree as build() of those colliders.
  void rebuild(const BuildOptions& options = {});
  /// The manual hierarchy of a bvh collider, node for node (a non-bvh root is a single leaf).
  [[nodiscard]] static BroadPhase fromHierarchy(const Collider& root);

  /// Moves leaf `id` of a build() tree: its collider's world matrix becomes `world` (validated);
  /// the bounds follow at the next refit().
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

  /// Ids of the leaves colliding with `collider` (its own world matrix), sorted.
  [[nodiscard]] std::vector<std::uint32_t> query(const Collider& collider, Impl impl = Impl::Robust) const;
  /// Every colliding pair of leaves of this tree, each once, a < b, sorted.
  [[nodiscard]] std::vector<LeafPair> selfPairs(Impl impl = Impl::Robust) const;
  /// selfPairs(impl), re-testing the pairs `cache` kept while every leaf stays inside its grown
  /// bounds (small motion), else walking the tree and refilling `cache` first. Same answer.
  [[nodiscard]] std::vector<LeafPair> selfPairs(PairCache& cache, Impl impl = Impl::Robust) const;
  /// Every colliding pair (leaf of this tree, leaf of `other`), sorted.
  [[nodiscard]] std::vector<LeafPair> pairs(const BroadPhase& other, Impl impl = Impl::Robust) const;

  /// The closest hit along the ray (ties: smallest id); nullopt on a miss. Validates the ray.
  [[nodiscard]] std::optional<RayHit> closestHit(const Ray& ray) const;
  /// True if the ray hits any leaf within [0, tmax] (stops at the first one found).
  [[nodiscard]] bool anyHit(const Ray& ray) const;

  /// Number of leaves (ids are 0 .. leafCount() - 1).
  [[nodiscard]] std::size_t leafCount() const { return leaves_.size(); }
  /// The collider of a leaf (the tree's own copy; for manual trees a leaf without its parents'
  /// matrices: leafWorld() places it).
  [[nodiscard]] const Collider& leafCollider(std::uint32_t id) const { return colliders_[id]; }
  /// The world matrix a leaf is placed by (composed in double for manual hierarchies).
  [[nodiscard]] const glm::dmat4& leafWorld(std::uint32_t id) const { return leaves_[id].world; }
  /// The world bounds of a leaf, as used for pruning.
  [[nodiscard]] const Aabb& leafBounds(std::uint32_t id) const { return leaves_[id].bounds; }
  /// The node array (node 0 is the root when not empty).
  [[nodiscard]] std::span<const BvhNode> nodes() const { return nodes_; }
  /// Leaf ids in node order (BvhNode::first of a leaf indexes it).
  [[nodiscard]] std::span<const std::uint32_t> leafOrder() const { return leafOrder_; }
  /// Longest root-to-leaf path in nodes (0 for the empty tree, 1 for a single leaf node).
  [[nodiscard]] int depth() const;

 private:
  struct Leaf {
    glm::dmat4 world{1.0};  // build trees: colliders_[id].world; manual trees: composed in double
    Aabb bounds = Aabb::empty();
    BoxBatch::Box box;      // the compact form of `placed` (the leaf stage's filter reads it, in node order)
    PlacedCollider placed;  // the collider placed by `world`, once per build / refit (robust pair tests)

    /// Places `collider` by `world` (validates it; fw::Error otherwise): placed, bounds and box.
    void place(const Collider& collider);
  };
  std::vector<BvhNode> nodes_;
  std::vector<std::uint32_t> leafOrder_;
  std::vector<Aabb> orderedBounds_;  // leafBounds(leafOrder_[k]) at k: what the pair walks read, in node order
  std::vector<BoxBatch::Box> orderedBoxes_;  // the compact box of leaf leafOrder_[k] at k: the leaf stage's filter input
  std::vector<Leaf> leaves_;         // by leaf id
  std::vector<Collider> colliders_;  // by leaf id: owned copies
  bool manual_ = false;              // built by fromHierarchy
  std::uint64_t generation_ = 0;     // a number no other topology has had (new at every build)
  // Build scratch, kept between rebuilds so that a frame allocates nothing.
  std::vector<detail::BuildItem> items_, spare_;  // a split moves items from one to the other
  std::vector<detail::BuildTask> tasks_;
  std::vector<std::vector<BvhNode>> taskNodes_;  // by task: its subtree, local root at 0

  /// Recomputes every leaf's world matrix (build trees) and world bounds, first copying `from[i]`
  /// (validated, as many as leaves) over collider i when given; `who` names the caller in errors.
  void placeLeaves(const char* who, std::span<const Collider> from = {});
  /// The SAH tree over the placed leaves (items_ .. taskNodes_ reused).
  void buildNodes(const BuildOptions& options);
  /// Every node bound bottom-up from the leaves' (orderLeafBounds first).
  void refitNodes();
  /// orderedBounds_ and orderedBoxes_ from leaves_ and leafOrder_.
  void orderLeafBounds();
  /// Walks the tree over `cache`'s grown leaf bounds and keeps the slot pairs whose grown bounds touch.
  void fill(PairCache& cache) const;
  /// Gives the leaves that left their grown bounds new ones and their pairs again (or fills).
  void update(PairCache& cache) const;
  /// The narrow phase over candidate pairs of leaf slots (positions in leafOrder(): a ours, b
  /// other's; their bounds overlap): the colliding ones as leaf ids, sorted (a < b when `self`).
  [[nodiscard]] std::vector<LeafPair> collidingSlots(std::span<const LeafPair> candidates, const BroadPhase& other,
                                                     Impl impl, bool self) const;
  /// The non-bvh leaves of `root` in depth-first order, as shallow copies and composed matrices.
  static void placeHierarchy(const Collider& root, std::vector<Collider>& colliders, std::vector<Leaf>& leaves);
};

}  // namespace fw::collision
