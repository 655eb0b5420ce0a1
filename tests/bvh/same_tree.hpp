// tests/bvh: the check that two trees are the same node for node (shared by the BVH test files).
#pragma once

#include "fw/collision/broad_phase.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>

namespace bvh_test {

/// The two trees are the same node for node (bounds bit for bit) with the same leaf order.
inline void expectSameTree(const fw::collision::BroadPhase& a, const fw::collision::BroadPhase& b) {
  ASSERT_EQ(a.nodes().size(), b.nodes().size());
  for (std::size_t k = 0; k < a.nodes().size(); ++k) {
    const fw::collision::BvhNode& x = a.nodes()[k];
    const fw::collision::BvhNode& y = b.nodes()[k];
    ASSERT_TRUE(x.isLeaf == y.isLeaf && x.first == y.first && x.count == y.count && x.bounds.min == y.bounds.min &&
                x.bounds.max == y.bounds.max)
        << "node " << k;
  }
  ASSERT_TRUE(std::equal(a.leafOrder().begin(), a.leafOrder().end(), b.leafOrder().begin(), b.leafOrder().end()));
}

}  // namespace bvh_test
