// The Morton-order builder: quantised centroids, a radix sort, splits at the highest differing bit.
#include "morton_builder.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <limits>
#include <utility>

namespace fw::collision::detail {
namespace {

constexpr int kBits = 10;                   // per axis
constexpr float kCells = (1 << kBits) - 1;  // the largest quantised coordinate

/// The 10 low bits of v spread to every third bit (bit i to bit 3i).
std::uint32_t spread(std::uint32_t v) {
  v = (v | (v << 16)) & 0x030000FFu;
  v = (v | (v << 8)) & 0x0300F00Fu;
  v = (v | (v << 4)) & 0x030C30C3u;
  v = (v | (v << 2)) & 0x09249249u;
  return v;
}

/// Sorts `keys` (code in the high 32 bits, item index in the low) by code, stably, in three passes of
/// ten bits; the indices are unique, so the order is the order of the whole keys.
void radixSort(std::vector<std::uint64_t>& keys, std::vector<std::uint64_t>& spare) {
  constexpr int kDigit = 10;
  for (int pass = 0; pass < 3; ++pass) {
    const int shift = 32 + kDigit * pass;
    std::array<std::uint32_t, 1 << kDigit> count{};
    for (const std::uint64_t k : keys) ++count[(k >> shift) & ((1u << kDigit) - 1)];
    std::uint32_t sum = 0;
    for (std::uint32_t& c : count) sum += std::exchange(c, sum);
    for (const std::uint64_t k : keys) spare[count[(k >> shift) & ((1u << kDigit) - 1)]++] = k;
    keys.swap(spare);
  }
}

}  // namespace

void buildMorton(std::span<const BuildItem> items, const NodeStats& root, int maxLeaf, std::vector<BvhNode>& nodes,
                 std::vector<std::uint32_t>& leafOrder, std::vector<std::uint64_t>& keys,
                 std::vector<std::uint64_t>& spare) {
  const std::size_t n = items.size();
  keys.resize(n);
  spare.resize(n);
  // The scale per axis, in double then held in float (capped: finite), 0 on an axis of no extent.
  F4 scale = splat(0.0f);
  for (int a = 0; a < 3; ++a) {
    const double extent = static_cast<double>(root.chi[a]) - static_cast<double>(root.clo[a]);
    if (extent > 0.0)
      scale[a] = static_cast<float>(std::min(kCells / extent, static_cast<double>(std::numeric_limits<float>::max())));
  }
  for (std::size_t i = 0; i < n; ++i) {
    // c - min >= 0, so q >= 0 or +inf (clamped to the last cell); lane 3 is not used.
    const F4 q = (centroidOf(items[i]) - root.clo) * scale;
    std::uint32_t code = 0;
    for (int a = 0; a < 3; ++a) code |= spread(static_cast<std::uint32_t>(std::min(q[a], kCells))) << (2 - a);
    keys[i] = (static_cast<std::uint64_t>(code) << 32) | i;
  }
  radixSort(keys, spare);
  leafOrder.resize(n);
  for (std::size_t i = 0; i < n; ++i) leafOrder[i] = idOf(items[keys[i] & 0xffffffffu]);
  const auto codeAt = [&keys](std::uint32_t i) { return static_cast<std::uint32_t>(keys[i] >> 32); };
  const auto leafSize = static_cast<std::uint32_t>(std::max(maxLeaf, 1));
  nodes.clear();
  nodes.emplace_back();
  struct Range {
    std::uint32_t node, begin, end;
  };
  std::vector<Range> stack{{0, 0, static_cast<std::uint32_t>(n)}};
  while (!stack.empty()) {
    const Range r = stack.back();
    stack.pop_back();
    if (r.end - r.begin <= leafSize) {
      nodes[r.node] = BvhNode{Aabb::empty(), r.begin, r.end - r.begin, true};
      continue;
    }
    std::uint32_t mid = r.begin + (r.end - r.begin) / 2;
    const std::uint32_t first = codeAt(r.begin), last = codeAt(r.end - 1);
    if (first != last) {  // the first code with the highest differing bit set
      const std::uint32_t bit = 1u << (31 - std::countl_zero(first ^ last));
      std::uint32_t lo = r.begin, hi = r.end - 1;
      while (lo < hi) {
        const std::uint32_t m = lo + (hi - lo) / 2;
        if ((codeAt(m) & bit) != 0)
          hi = m;
        else
          lo = m + 1;
      }
      mid = lo;
    }
    const auto child = static_cast<std::uint32_t>(nodes.size());
    nodes[r.node] = BvhNode{Aabb::empty(), child, 2, false};
    nodes.emplace_back();
    nodes.emplace_back();
    stack.push_back({child + 1, mid, r.end});
    stack.push_back({child, r.begin, mid});
  }
}

}  // namespace fw::collision::detail
