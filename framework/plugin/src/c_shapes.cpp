// Collider trees as the plug-in ABI's C structs (see fw/plugin/plugin.hpp).
#include "fw/plugin/plugin.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cstring>
#include <deque>

namespace fw::plugin {

using fw::collision::Collider;
using fw::differential::Answer;
using fw::differential::Outcome;

CShapeTree::CShapeTree(const Collider& root) {
  // Breadth-first: a node's children are appended together when the node is visited, so they are
  // consecutive. The queue holds the colliders not yet converted, in node order.
  std::deque<const Collider*> queue{&root};
  nodes_.reserve(1);
  while (!queue.empty()) {
    const Collider* c = queue.front();
    queue.pop_front();
    testbed_shape s{};
    s.type = static_cast<int>(c->type);
    for (std::size_t i = 0; i < c->params.size(); ++i) s.params[i] = c->params[i];
    std::memcpy(s.world, glm::value_ptr(c->world), sizeof s.world);
    s.child_count = c->type == fw::collision::ShapeType::Bvh ? c->children.size() : 0;
    // Children are placed after every node already queued.
    first_.push_back(s.child_count ? static_cast<std::uint32_t>(nodes_.size() + queue.size() + 1) : 0);
    nodes_.push_back(s);
    if (s.child_count) {
      for (const Collider& child : c->children) queue.push_back(&child);
    }
  }
  relink();
}

CShapeTree::CShapeTree(const CShapeTree& other) : nodes_(other.nodes_), first_(other.first_) { relink(); }

CShapeTree& CShapeTree::operator=(const CShapeTree& other) {
  if (this != &other) {
    nodes_ = other.nodes_;
    first_ = other.first_;
    relink();
  }
  return *this;
}

CShapeTree CShapeTree::fromWire(std::vector<testbed_shape> nodes, std::vector<std::uint32_t> first) {
  CShapeTree t;
  t.nodes_ = std::move(nodes);
  t.first_ = std::move(first);
  for (std::size_t i = 0; i < t.nodes_.size(); ++i) {
    // A corrupt message must not make the worker read out of bounds.
    if (t.nodes_[i].child_count &&
        (t.first_[i] > t.nodes_.size() || t.nodes_[i].child_count > t.nodes_.size() - t.first_[i])) {
      t.nodes_[i].child_count = 0;
    }
  }
  t.relink();
  return t;
}

void CShapeTree::relink() {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    nodes_[i].children = nodes_[i].child_count ? nodes_.data() + first_[i] : nullptr;
  }
}

Answer fromReturnValue(int value) {
  switch (value) {
    case 0: return {Outcome::Separate, {}};
    case 1: return {Outcome::Collides, {}};
    case TESTBED_COLLIDE_UNSUPPORTED: return {Outcome::Unsupported, {}};
    default:
      return {Outcome::Garbage, "returned " + std::to_string(value) + " (not 0, 1 or TESTBED_COLLIDE_UNSUPPORTED)"};
  }
}

}  // namespace fw::plugin
