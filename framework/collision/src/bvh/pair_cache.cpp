// PairCache: the slot pairs whose grown bounds touch, kept between frames of small motion; a frame
// re-tests only those while every leaf stays inside its grown bounds. Why that gives selfPairs()'s
// answer: docs/broad-phase.md, "Pair cache".
#include "fw/collision/broad_phase.hpp"

#include "fw/base/error.hpp"
#include "node_walk.hpp"
#include "pair_walk.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace fw::collision {

using detail::GrowBuffer;
using detail::touch;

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
  detail::refitBounds(cache.nodes_, cache.grown_);
  const std::span<const IndexPair> found =
      detail::touchingPairs(cache.nodes_, cache.grown_, cache.nodes_, cache.grown_, true, threads_);
  cache.candidates_.assign(found.begin(), found.end());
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
  detail::refitBounds(cache.nodes_, cache.grown_);
  const std::vector<std::uint8_t>& mark = cache.escapedMark_;
  std::erase_if(cache.candidates_, [&](const IndexPair& p) { return (mark[p.a] | mark[p.b]) != 0; });
  for (const std::uint32_t e : escaped) {
    const Aabb& ge = cache.grown_[e];
    detail::walkSlots(
        cache.nodes_, [&](const Aabb& bounds) { return touch(bounds, ge); },
        [&](std::uint32_t j) {
          if (j != e && touch(ge, cache.grown_[j]) && (mark[j] == 0 || e < j)) cache.candidates_.push_back({e, j});
          return false;
        });
  }
  for (const std::uint32_t e : escaped) cache.escapedMark_[e] = 0;
}

std::vector<LeafPair> BroadPhase::selfPairs(PairCache& cache, Algorithm algorithm) const {
  // The cache holds every pair whose bounds can touch while each leaf is inside its grown bounds.
  if (cache.tree_ != generation_ || cache.grown_.size() != orderedBounds_.size())
    fill(cache);
  else
    update(cache);
  GrowBuffer<IndexPair>& candidates = GrowBuffer<IndexPair>::get();
  candidates.reserve(cache.candidates_.size());
  for (const IndexPair& p : cache.candidates_) candidates.pushIf(p, touch(orderedBounds_[p.a], orderedBounds_[p.b]));
  return collidingSlots(candidates.view(), *this, algorithm, true);
}

}  // namespace fw::collision
