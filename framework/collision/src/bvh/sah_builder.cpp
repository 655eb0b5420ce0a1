// The binned SAH builder: grow() splits nodes depth first with an explicit stack; each split bins
// the node's centroids on all three axes in one pass, sweeps the bins for the cheapest split, and
// partitions into the other item buffer without a branch on the side.
#include "sah_builder.hpp"

#include "../tree_walk.hpp"

#include <algorithm>
#include <limits>

namespace fw::collision::detail {
namespace {

constexpr int kMedianDepth = 48;  // beyond it: median splits, so depth stays logarithmic
// SAH: the cost of visiting a node, in units of one leaf pair's bounds test (measured on
// bench_broad: 2 halves the node count against 1 at no cost to selfPairs).
constexpr double kTraversalCost = 2.0;

/// The SAH's surface measure within one node: halfArea() of [lo, hi] times s^2, where s is
/// 1 / the node's largest extent, so every coordinate difference is at most 1 and nothing
/// overflows in float (scaling before subtracting: +-3e38 bounds stay finite); 0 when empty.
float scaledHalfArea(F4 lo, F4 hi, float s) {
  const F4 e = vmax(hi * s - lo * s, splat(0.0f));
  return e[0] * e[1] + e[1] * e[2] + e[2] * e[0];
}

/// scaledHalfArea's s for a node: 1 / its largest extent (1 when it has none).
float areaScale(const NodeStats& stats) {
  double maxExtent = 0.0;
  for (int a = 0; a < 3; ++a) maxExtent = std::max(maxExtent, static_cast<double>(stats.hi[a]) - stats.lo[a]);
  return maxExtent > 0.0 ? static_cast<float>(1.0 / maxExtent) : 1.0f;
}

/// One bin per axis: the union of its items' bounds. Trivial, so an array of bins costs nothing
/// until the bins in use are set.
struct Bin {
  F4 lo, hi;
};

}  // namespace

SahBuilder::SahBuilder(std::vector<BuildItem>& items, std::vector<BuildItem>& spare,
                       std::vector<std::uint32_t>& leafOrder, const BuildOptions& options)
    : buffers_{items.data(), spare.data()},
      leafOrder_(leafOrder.data()),
      bins_(std::clamp(options.binCount, 2, kMaxBins)),
      maxLeaf_(options.maxLeafSize) {}

void SahBuilder::grow(std::vector<BvhNode>& nodes, const Pending& root, std::vector<BuildTask>* tasks) const {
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

Pending SahBuilder::taskRoot(const BuildTask& t) {
  Pending p{0, t.begin, t.end, t.depth, {}, t.buffer};
  p.stats.lo = toF4(t.bounds.min);
  p.stats.hi = toF4(t.bounds.max);
  p.stats.clo = toF4(t.centroids.min);
  p.stats.chi = toF4(t.centroids.max);
  return p;
}

bool SahBuilder::split(const Pending& p, Pending& left, Pending& right) const {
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
  const Best best = bestSplit(p, binning, binCount, extent);
  // Every item fell in one bin on every axis (huge range, clustered centroids): split by count.
  if (best.axis < 0) return medianSplit(p, axis, left, right);
  // Leaf cost n (one test per leaf) against traversal + weighted children (areas relative).
  const float scale = areaScale(p.stats);
  const float parentArea = scaledHalfArea(p.stats.lo, p.stats.hi, scale);
  const double splitCost = kTraversalCost + (parentArea > 0.0f ? static_cast<double>(best.cost) / parentArea : 0.0);
  if (n <= static_cast<std::uint32_t>(maxLeaf_) && static_cast<double>(n) <= splitCost) return false;
  return partition(p, binning, best, left, right);
}

SahBuilder::Best SahBuilder::bestSplit(const Pending& p, const Binning& binning, int binCount,
                                       const glm::dvec3& extent) const {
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
  const float scale = areaScale(p.stats);
  Best best{std::numeric_limits<float>::infinity(), -1, 0};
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
      if (cost < best.cost) best = {cost, a, b};
    }
  }
  return best;
}

bool SahBuilder::partition(const Pending& p, const Binning& binning, const Best& best, Pending& left,
                           Pending& right) const {
  // Partition into the other buffer without a branch on the side (it is as good as random):
  // left items fill [begin, mid) upwards, right ones [mid, end) downwards; each side's stats
  // are gathered on the way.
  const BuildItem* src = buffers_[p.buf];
  BuildItem* dst = buffers_[1 - p.buf];
  std::uint32_t i = p.begin, j = p.end;
  for (std::uint32_t k = p.begin; k < p.end; ++k) {
    const BuildItem& it = src[k];
    const bool toLeft = binning.of(it)[best.axis] <= best.split;
    dst[toLeft ? i : j - 1] = it;
    i += toLeft ? 1 : 0;
    j -= toLeft ? 0 : 1;
    (toLeft ? left : right).stats.add(it);
  }
  if (i == p.begin || i == p.end) return false;  // cannot happen: both sides of the best split hold items
  left.end = right.begin = i;
  return true;
}

bool SahBuilder::medianSplit(const Pending& p, int axis, Pending& left, Pending& right) const {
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

}  // namespace fw::collision::detail
