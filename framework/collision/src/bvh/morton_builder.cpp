// The Morton-order builder: quantised centroids, a parallel radix sort, splits at the highest
// differing bit (the top levels on the caller, subtrees as tasks).
#include "morton_builder.hpp"

#include "fw/base/tasks.hpp"
#include "node_walk.hpp"
#include "radix_sort.hpp"
#include "sah_builder.hpp"

#include <algorithm>
#include <bit>
#include <limits>

namespace fw::collision::detail {
namespace {

constexpr int kBits = 10;                   // per axis
constexpr float kCells = (1 << kBits) - 1;  // the largest quantised coordinate
constexpr std::size_t kChunk = 1 << 14;     // items per task of the code pass

/// The 10 low bits of v spread to every third bit (bit i to bit 3i).
std::uint32_t spread(std::uint32_t v) {
  v = (v | (v << 16)) & 0x030000FFu;
  v = (v | (v << 8)) & 0x0300F00Fu;
  v = (v | (v << 4)) & 0x030C30C3u;
  v = (v | (v << 2)) & 0x09249249u;
  return v;
}

/// A run of slots [begin, end) waiting to be split, and the node it becomes.
struct Range {
  std::uint32_t node, begin, end;
};

/// Where the run of sorted keys [begin, end) splits: the first key with the highest bit in which
/// the first and last codes differ set, or the median when they are equal.
std::uint32_t splitOf(std::span<const std::uint64_t> keys, std::uint32_t begin, std::uint32_t end) {
  const auto codeAt = [&keys](std::uint32_t i) { return static_cast<std::uint32_t>(keys[i] >> 32); };
  const std::uint32_t first = codeAt(begin), last = codeAt(end - 1);
  if (first == last) return begin + (end - begin) / 2;
  const std::uint32_t bit = 1u << (31 - std::countl_zero(first ^ last));
  std::uint32_t lo = begin, hi = end - 1;
  while (lo < hi) {
    const std::uint32_t m = lo + (hi - lo) / 2;
    if ((codeAt(m) & bit) != 0)
      hi = m;
    else
      lo = m + 1;
  }
  return lo;
}

/// Splits `start` into `nodes` (its node already there) down to leaves of at most `leafSize`; a run
/// of at most `taskSize` items (but not the start itself when `tasks` is null) goes to `tasks`
/// instead. Children are two new nodes appended, the left run popped first.
void splitDown(std::span<const std::uint64_t> keys, Range start, std::uint32_t leafSize, std::uint32_t taskSize,
               std::vector<BvhNode>& nodes, std::vector<BuildTask>* tasks) {
  SmallStack<Range, kWalkStack> stack;
  stack.push(start);
  while (!stack.empty()) {
    const Range r = stack.pop();
    if (tasks != nullptr && r.end - r.begin <= taskSize) {
      BuildTask task;
      task.node = r.node;
      task.begin = r.begin;
      task.end = r.end;
      tasks->push_back(task);
      continue;
    }
    if (r.end - r.begin <= leafSize) {
      nodes[r.node] = BvhNode{Aabb::empty(), r.begin, r.end - r.begin, true};
      continue;
    }
    const std::uint32_t mid = splitOf(keys, r.begin, r.end);
    const auto child = static_cast<std::uint32_t>(nodes.size());
    nodes[r.node] = BvhNode{Aabb::empty(), child, 2, false};
    nodes.emplace_back();
    nodes.emplace_back();
    stack.push({child + 1, mid, r.end});
    stack.push({child, r.begin, mid});
  }
}

}  // namespace

void mortonOrder(std::span<const BuildItem> items, const NodeStats& root, int threads,
                 std::vector<std::uint32_t>& leafOrder, std::vector<std::uint64_t>& keys,
                 std::vector<std::uint64_t>& spare) {
  const std::size_t n = items.size();
  keys.resize(n);
  // The scale per axis, in double then held in float (capped: finite), 0 on an axis of no extent.
  F4 scale = splat(0.0f);
  for (int a = 0; a < 3; ++a) {
    const double extent = static_cast<double>(root.chi[a]) - static_cast<double>(root.clo[a]);
    if (extent > 0.0)
      scale[a] = static_cast<float>(std::min(kCells / extent, static_cast<double>(std::numeric_limits<float>::max())));
  }
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  forEachTask(chunks, threads, [&](std::size_t c) {
    for (std::size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
      // c - min >= 0, so q >= 0 or +inf (clamped to the last cell); lane 3 is not used.
      const F4 q = (centroidOf(items[i]) - root.clo) * scale;
      std::uint32_t code = 0;
      for (int a = 0; a < 3; ++a) code |= spread(static_cast<std::uint32_t>(std::min(q[a], kCells))) << (2 - a);
      keys[i] = (static_cast<std::uint64_t>(code) << 32) | i;
    }
  });
  radixSort(keys, spare, 32, 3 * kBits, threads);
  leafOrder.resize(n);
  forEachTask(chunks, threads, [&](std::size_t c) {
    for (std::size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i)
      leafOrder[i] = idOf(items[keys[i] & 0xffffffffu]);
  });
}

void mortonNodes(std::span<const std::uint64_t> keys, int maxLeaf, std::span<const Aabb> slotBounds, int threads,
                 std::vector<BvhNode>& nodes, std::vector<BuildTask>& tasks,
                 std::vector<std::vector<BvhNode>>& taskNodes) {
  const auto leafSize = static_cast<std::uint32_t>(std::max(maxLeaf, 1));
  nodes.clear();
  nodes.emplace_back();
  tasks.clear();
  splitDown(keys, {0, 0, static_cast<std::uint32_t>(keys.size())}, leafSize, kTaskItems, nodes, &tasks);
  const auto top = static_cast<std::uint32_t>(nodes.size());
  if (taskNodes.size() < tasks.size()) taskNodes.resize(tasks.size());
  forEachTask(tasks.size(), threads, [&](std::size_t t) {
    std::vector<BvhNode>& local = taskNodes[t];
    local.clear();
    local.emplace_back();
    splitDown(keys, {0, tasks[t].begin, tasks[t].end}, leafSize, 0, local, nullptr);
    refitBounds(local, slotBounds);  // leaf nodes index slots, inner nodes the local array
  });
  // Stitch in task order: the task's root goes to its slot, its local node j >= 1 to base + j - 1.
  std::vector<std::uint32_t> base(tasks.size());
  std::uint32_t size = top;
  for (std::size_t t = 0; t < tasks.size(); ++t) {
    base[t] = size;
    size += static_cast<std::uint32_t>(taskNodes[t].size() - 1);
  }
  nodes.resize(size);
  forEachTask(tasks.size(), threads, [&](std::size_t t) {
    const std::vector<BvhNode>& local = taskNodes[t];
    const auto place = [b = base[t]](BvhNode node) {
      if (!node.isLeaf) node.first = b + node.first - 1;
      return node;
    };
    nodes[tasks[t].node] = place(local[0]);
    for (std::size_t j = 1; j < local.size(); ++j) nodes[base[t] + j - 1] = place(local[j]);
  });
  refitBounds(nodes, slotBounds, top);  // the top levels, over the tasks' roots
}

}  // namespace fw::collision::detail
