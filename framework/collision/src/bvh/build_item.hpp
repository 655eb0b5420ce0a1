// Internal: what the SAH build sorts (a leaf's bounds in four-float rows), the bounds of a run of
// them, and a subtree handed out as one build task. docs/broad-phase.md, "Build".
#pragma once

#include "fw/collision/aabb.hpp"

#include <glm/glm.hpp>

#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>

namespace fw::collision::detail {

/// Four floats in one register (GCC/Clang vector extensions): the build's bounds and centroids.
/// Lane 3 carries no coordinate (an item's id bits, or whatever min/max made of them); every
/// result drops it.
using F4 = float __attribute__((vector_size(16)));
using I4 = std::int32_t __attribute__((vector_size(16)));

inline F4 splat(float v) { return F4{v, v, v, v}; }
/// Lane-wise min and max; a lane where either is NaN gives b's (the ray walks rely on it).
inline F4 vmin(F4 a, F4 b) { return a < b ? a : b; }
inline F4 vmax(F4 a, F4 b) { return a > b ? a : b; }
inline F4 load(const float* p) {
  F4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline Aabb toAabb(F4 lo, F4 hi) { return {{lo[0], lo[1], lo[2]}, {hi[0], hi[1], hi[2]}}; }
inline F4 toF4(const glm::vec3& v) { return F4{v.x, v.y, v.z, 0.0f}; }

/// A leaf's world bounds as two 16-byte rows (lo = min.xyz, hi = max.xyz; the 4th float of lo
/// holds the leaf id's bits, hi[3] is 0), so that the build works on four lanes at a time.
struct alignas(16) BuildItem {
  float lo[4];  ///< min x, y, z; the leaf id (std::bit_cast)
  float hi[4];  ///< max x, y, z; 0
};

/// A leaf's build item (its bounds are finite: worldBounds refuses anything else).
inline BuildItem makeItem(const Aabb& b, std::uint32_t id) {
  return {{b.min.x, b.min.y, b.min.z, std::bit_cast<float>(id)}, {b.max.x, b.max.y, b.max.z, 0.0f}};
}
inline std::uint32_t idOf(const BuildItem& it) { return std::bit_cast<std::uint32_t>(it.lo[3]); }
/// The centre of an item's bounds, halves first (the sum of two +-3e38 coordinates would overflow).
inline F4 centroidOf(const BuildItem& it) { return load(it.lo) * 0.5f + load(it.hi) * 0.5f; }

/// The bounds of a run of items and of their centroids.
struct NodeStats {
  F4 lo = splat(std::numeric_limits<float>::infinity()), hi = -lo;  ///< bounds
  F4 clo = lo, chi = hi;                                            ///< centroids
  void add(const BuildItem& it) {
    lo = vmin(lo, load(it.lo));
    hi = vmax(hi, load(it.hi));
    const F4 c = centroidOf(it);
    clo = vmin(clo, c);
    chi = vmax(chi, c);
  }
  /// The union with another run's stats (min and max: the same in any order).
  void add(const NodeStats& o) {
    lo = vmin(lo, o.lo);
    hi = vmax(hi, o.hi);
    clo = vmin(clo, o.clo);
    chi = vmax(chi, o.chi);
  }
};

inline NodeStats statsOf(const BuildItem* first, const BuildItem* last) {
  NodeStats s;
  for (; first != last; ++first) s.add(*first);
  return s;
}

/// A subtree built as one task: its root node in the tree's node array, its items, its depth.
struct BuildTask {
  std::uint32_t node = 0;   ///< root slot in the node array
  std::uint32_t begin = 0;  ///< first item
  std::uint32_t end = 0;    ///< one past the last item
  int depth = 0;            ///< depth of the root
  Aabb bounds;              ///< union of its items' bounds
  Aabb centroids;           ///< bounds of its items' centroids
  int buffer = 0;           ///< which of the two item buffers holds its items
};

}  // namespace fw::collision::detail
