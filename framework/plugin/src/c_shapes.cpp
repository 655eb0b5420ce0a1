// Collider trees as the plug-in ABI's C structs (see fw/plugin/plugin.hpp).
#include "fw/plugin/plugin.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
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
    if (c->type == fw::collision::ShapeType::Hull && c->hull != nullptr) {  // its local vertices (ABI 2)
      s.point_count = c->hull->vertices.size();
      for (const glm::vec3& v : c->hull->vertices) points_.insert(points_.end(), {v.x, v.y, v.z});
    }
    // Children are placed after every node already queued.
    first_.push_back(s.child_count ? static_cast<std::uint32_t>(nodes_.size() + queue.size() + 1) : 0);
    nodes_.push_back(s);
    if (s.child_count) {
      for (const Collider& child : c->children) queue.push_back(&child);
    }
  }
  relink();
}

CShapeTree::CShapeTree(const CShapeTree& other) : nodes_(other.nodes_), first_(other.first_), points_(other.points_) {
  relink();
}

CShapeTree& CShapeTree::operator=(const CShapeTree& other) {
  if (this != &other) {
    nodes_ = other.nodes_;
    first_ = other.first_;
    points_ = other.points_;
    relink();
  }
  return *this;
}

CShapeTree CShapeTree::fromWire(std::vector<testbed_shape> nodes, std::vector<std::uint32_t> first,
                                std::vector<float> points) {
  CShapeTree t;
  t.nodes_ = std::move(nodes);
  t.first_ = std::move(first);
  t.points_ = std::move(points);
  std::size_t pointsLeft = t.points_.size() / 3;
  for (std::size_t i = 0; i < t.nodes_.size(); ++i) {
    // A corrupt message must not make the worker read out of bounds.
    testbed_shape& s = t.nodes_[i];
    if (s.child_count && (t.first_[i] > t.nodes_.size() || s.child_count > t.nodes_.size() - t.first_[i])) {
      s.child_count = 0;
    }
    if (s.point_count > pointsLeft) s.point_count = 0;
    pointsLeft -= s.point_count;
  }
  t.relink();
  return t;
}

void CShapeTree::relink() {
  std::size_t point = 0;
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    nodes_[i].children = nodes_[i].child_count ? nodes_.data() + first_[i] : nullptr;
    nodes_[i].points = nodes_[i].point_count ? points_.data() + 3 * point : nullptr;
    point += nodes_[i].point_count;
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

fw::differential::ContactAnswer fromContactValue(int value, const testbed_contact_result& r) {
  fw::differential::ContactAnswer out{fromReturnValue(value), {}};
  if (out.answer.outcome != Outcome::Collides && out.answer.outcome != Outcome::Separate) return out;
  const auto garbage = [&](const std::string& why) {
    return fw::differential::ContactAnswer{{Outcome::Garbage, "testbed_contact: " + why}, {}};
  };
  // Every number finite, but for the distance to nothing (an empty bvh): +infinity.
  const double numbers[] = {r.depth,      r.normal[0],  r.normal[1],  r.normal[2],  r.point_a[0],
                            r.point_a[1], r.point_a[2], r.point_b[0], r.point_b[1], r.point_b[2]};
  for (double x : numbers) {
    if (!std::isfinite(x)) return garbage("a number that is not finite");
  }
  if (std::isnan(r.distance) || r.distance == -HUGE_VAL) return garbage("a distance that is not a number");
  fw::collision::Contact& c = out.contact;
  c.overlap = out.answer.outcome == Outcome::Collides;
  c.depth = c.overlap ? r.depth : 0.0;
  c.distance = c.overlap ? 0.0 : r.distance;
  if (c.depth < 0.0 || c.distance < 0.0) return garbage("a negative depth or distance");
  c.normal = {r.normal[0], r.normal[1], r.normal[2]};
  if (!(std::abs(glm::length(c.normal) - 1.0) <= 1e-6)) return garbage("a normal that is not unit");
  c.pointA = {r.point_a[0], r.point_a[1], r.point_a[2]};
  c.pointB = {r.point_b[0], r.point_b[1], r.point_b[2]};
  return out;
}

}  // namespace fw::plugin
