// Internal: the binned SAH builder of one (sub)tree over build items. docs/broad-phase.md, "Build".
#pragma once

#include "build_item.hpp"
#include "fw/collision/broad_phase.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace fw::collision::detail {

/// Largest BuildOptions::binCount honoured.
inline constexpr int kMaxBins = 64;
/// A subtree of at most this many items is one build task.
inline constexpr std::uint32_t kTaskItems = 4096;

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
/// the last bin too. Binning and partition use the same float expression (Binning::of), so an item
/// lands on the side its bin was counted on.
class SahBuilder {
 public:
  /// Items start in `items`; `spare` (as large) is where a split writes its children's items (each
  /// level moves them to the other buffer); a leaf writes its ids to leafOrder (as large).
  SahBuilder(std::vector<BuildItem>& items, std::vector<BuildItem>& spare, std::vector<std::uint32_t>& leafOrder,
             const BuildOptions& options);

  /// Builds the subtree of `root` into `nodes` (root.node already allocated there). With `tasks`,
  /// a node of at most kTaskItems items is not split but handed out as a task.
  void grow(std::vector<BvhNode>& nodes, const Pending& root, std::vector<BuildTask>* tasks) const;

  /// A task's root as a pending node (its stats from the task).
  [[nodiscard]] static Pending taskRoot(const BuildTask& t);

 private:
  std::array<BuildItem*, 2> buffers_;
  std::uint32_t* leafOrder_;
  int bins_;
  int maxLeaf_;

  /// The bin of an item on each axis (lanes 0..2).
  struct Binning {
    F4 cmin, k, last;
    [[nodiscard]] I4 of(const BuildItem& it) const {
      const F4 f = (centroidOf(it) - cmin) * k;
      return __builtin_convertvector(f < last ? f : last, I4);
    }
  };
  /// The cheapest split found: on `axis` (-1: none), bins 0 .. `split` go left.
  struct Best {
    float cost;
    int axis, split;
  };

  /// Splits p's items into left [begin, mid) and right [mid, end) (sets mid and both stats), or
  /// returns false when p stays a leaf.
  bool split(const Pending& p, Pending& left, Pending& right) const;
  /// The cheapest SAH split of p's items binned by `binning` into `binCount` bins per axis.
  [[nodiscard]] Best bestSplit(const Pending& p, const Binning& binning, int binCount, const glm::dvec3& extent) const;
  /// Moves p's items to the other buffer, left of the split first (stats gathered on the way).
  bool partition(const Pending& p, const Binning& binning, const Best& best, Pending& left, Pending& right) const;
  /// Split by count at the median centroid along `axis`.
  bool medianSplit(const Pending& p, int axis, Pending& left, Pending& right) const;
};

}  // namespace fw::collision::detail
