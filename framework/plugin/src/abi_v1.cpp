// Version 2 shape trees in the version 1 layout (see abi_v1.hpp).
#include "abi_v1.hpp"

#include <cstring>
#include <deque>

namespace fw::plugin::detail {

TreeV1::TreeV1(const testbed_shape* root) {
  // Breadth-first as CShapeTree: a node's children are appended together, so they stay consecutive.
  std::deque<const testbed_shape*> queue{root};
  std::vector<std::size_t> first;
  while (!queue.empty()) {
    const testbed_shape* s = queue.front();
    queue.pop_front();
    if (s->type < TESTBED_SHAPE_POINT || s->type > TESTBED_SHAPE_BVH) {
      nodes_.clear();
      return;
    }
    ShapeV1 v{};
    v.type = s->type;
    std::memcpy(v.params, s->params, sizeof v.params);
    std::memcpy(v.world, s->world, sizeof v.world);
    v.child_count = s->type == TESTBED_SHAPE_BVH ? s->child_count : 0;
    first.push_back(nodes_.size() + queue.size() + 1);
    nodes_.push_back(v);
    for (unsigned long k = 0; k < v.child_count; ++k) queue.push_back(s->children + k);
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    nodes_[i].children = nodes_[i].child_count ? nodes_.data() + first[i] : nullptr;
}

}  // namespace fw::plugin::detail
