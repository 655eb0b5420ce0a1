// Validation, world bounds and the flattened trees of the legacy walk. The children's copy and
// destruction are in collider_children.cpp, the dispatcher (collidesWith) in dispatch.cpp.
#include "fw/collision/collider.hpp"

#include "fw/base/error.hpp"
#include "fw/collision/pair_tests.hpp"
#include "tree_walk.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>

namespace fw::collision {

// shapeTypeName, parseShapeType, paramCount, the factories and the typed views (asSphere, ...)
// live with the params layout table in shape_layout.cpp.

void detail::checkNode(const Collider& c) {
  auto fail = [&](const std::string& problem) {
    throw fw::Error(std::string(shapeTypeName(c.type)) + " collider: " + problem);
  };
  for (int i = 0; i < paramCount(c.type); ++i) {
    if (!std::isfinite(c.params[i])) fail("params[" + std::to_string(i) + "] is NaN or infinite");
  }
  if (std::string problem = detail::worldMatrixProblem(c.world); !problem.empty()) fail(problem);
  if ((c.type == ShapeType::Sphere && c.params[3] < 0.0f) || (c.type == ShapeType::Capsule && c.params[6] < 0.0f)) {
    fail("negative radius");
  }
  if (c.type == ShapeType::Cylinder) {
    if (!(c.params[6] > 0.0f)) fail("radius " + std::to_string(c.params[6]) + " (a cylinder's must be > 0)");
    if (c.params[0] == c.params[3] && c.params[1] == c.params[4] && c.params[2] == c.params[5])
      fail("its ends p1 and p2 are the same point (a cylinder needs an axis)");
  }
  if (c.type == ShapeType::Aabb || c.type == ShapeType::Obb) {
    for (int i = 0; i < 3; ++i) {
      if (c.params[i] > c.params[i + 3]) {
        fail("min > max on axis " + std::to_string(i) + " (params are [xmin, ymin, zmin, xmax, ymax, zmax])");
      }
    }
  }
  if (c.type != ShapeType::Bvh && !c.children.empty()) fail("only a bvh has children");
  if (c.type == ShapeType::Hull && (!c.hull || c.hull->vertices.empty()))
    fail("it has no hull (make it with Collider::convexHull or a \"points\" list)");
  if (c.type != ShapeType::Hull && c.hull) fail("only a hull has points");
}

void detail::checkFloatRange(const Collider& c, const Aabb& bounds) {
  for (int i = 0; i < 3 && !bounds.isEmpty(); ++i) {
    if (!std::isfinite(bounds.min[i]) || !std::isfinite(bounds.max[i])) {
      throw fw::Error(std::string(shapeTypeName(c.type)) +
                      " collider: its world bounds leave the float range (|coordinate| > 3.4e38 on axis " +
                      std::to_string(i) + "); float bounds (the broad phase, ray pruning) cannot hold them");
    }
  }
}

void validate(const Collider& root) {
  // Explicit stack (a tree may nest 100,000 levels), inline for shallow trees: this runs on every
  // collidesWith call.
  detail::SmallStack<const Collider*, 32> stack;
  stack.push(&root);
  while (!stack.empty()) {
    const Collider& c = *stack.pop();
    detail::checkNode(c);
    for (auto it = c.children.rbegin(); it != c.children.rend(); ++it) stack.push(&*it);
  }
}

namespace {

/// Outward rounding of double bounds to float (infinite where the bounds leave the float range).
Aabb toFloatOutward(const glm::dvec3& lo, const glm::dvec3& hi) {
  Aabb out;
  for (int i = 0; i < 3; ++i) {
    float l = static_cast<float>(lo[i]), h = static_cast<float>(hi[i]);
    if (static_cast<double>(l) > lo[i]) l = std::nextafter(l, -std::numeric_limits<float>::infinity());
    if (static_cast<double>(h) < hi[i]) h = std::nextafter(h, std::numeric_limits<float>::infinity());
    out.min[i] = l;
    out.max[i] = h;
  }
  return out;
}

}  // namespace

namespace detail {

Aabb leafBoundsUnchecked(const Collider& c, const glm::dmat4& w) {
  switch (c.type) {
    case ShapeType::Bvh: break;
    case ShapeType::Point: {
      const WorldPoint p = toWorld(c.asPoint(), w);
      return toFloatOutward(p.position, p.position);
    }
    case ShapeType::Sphere: {
      const WorldSphere s = toWorld(c.asSphere(), w);
      return toFloatOutward(s.centre - s.radius, s.centre + s.radius);
    }
    case ShapeType::Capsule: {
      const WorldCapsule s = toWorld(c.asCapsule(), w);
      return toFloatOutward(glm::min(s.p1, s.p2) - s.radius, glm::max(s.p1, s.p2) + s.radius);
    }
    case ShapeType::Cylinder: {
      // Per axis the disk reaches sqrt(u_k^2 + v_k^2) beyond the segment.
      const WorldCylinder s = toWorld(c.asCylinder(), w);
      const glm::dvec3 reach = glm::sqrt(s.u * s.u + s.v * s.v);
      const glm::dvec3 lo = glm::min(s.p1, s.p2) - reach, hi = glm::max(s.p1, s.p2) + reach;
      const glm::dvec3 pad = (glm::abs(lo) + glm::abs(hi)) * 1e-15;
      return toFloatOutward(lo - pad, hi + pad);
    }
    case ShapeType::Hull: {
      const PlacedHull h = toWorld(c.hull, w);
      glm::dvec3 lo = h.hull->vertices[0], hi = lo;
      for (const glm::dvec3& v : h.hull->vertices) {
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
      }
      const glm::dvec3 pad = (glm::abs(lo) + glm::abs(hi)) * 1e-15;  // the rounding of the placement
      return toFloatOutward(lo - pad, hi + pad);
    }
    case ShapeType::Aabb:
    case ShapeType::Obb: {
      const Aabb local{{c.params[0], c.params[1], c.params[2]}, {c.params[3], c.params[4], c.params[5]}};
      const WorldAabb b = toWorld(local, w);
      // Rounding in toWorld is ~1e-16 relative: widen by a few ulps of double before rounding out.
      const glm::dvec3 pad = (glm::abs(b.min) + glm::abs(b.max)) * 1e-15;
      return toFloatOutward(b.min - pad, b.max + pad);
    }
  }
  return Aabb::empty();
}

std::vector<FlatNode> flatten(const Collider& root, const glm::dmat4& world) {
  std::vector<FlatNode> out;
  // Pre-order with an explicit stack of (flat index, next child); `end` is set when a node's last
  // child is done.
  struct StackEntry {
    std::uint32_t index;
    std::size_t next;
  };
  std::vector<StackEntry> stack;
  out.push_back({&root, world, 0, Aabb::empty()});
  if (root.type == ShapeType::Bvh) stack.push_back({0, 0});
  while (!stack.empty()) {
    StackEntry& top = stack.back();
    const Collider& node = *out[top.index].collider;
    if (top.next == node.children.size()) {
      out[top.index].end = static_cast<std::uint32_t>(out.size());
      stack.pop_back();
      continue;
    }
    const Collider& child = node.children[top.next++];
    const auto index = static_cast<std::uint32_t>(out.size());
    out.push_back({&child, out[top.index].world * glm::dmat4(child.world), index + 1, Aabb::empty()});
    if (child.type == ShapeType::Bvh) stack.push_back({index, 0});
  }
  if (root.type != ShapeType::Bvh) out[0].end = 1;
  // Bounds bottom-up: a reverse sweep sees every descendant before its ancestor.
  for (std::size_t i = out.size(); i-- > 0;) {
    FlatNode& n = out[i];
    if (n.collider->type != ShapeType::Bvh) {
      n.bounds = leafBoundsUnchecked(*n.collider, n.world);
      continue;
    }
    for (std::size_t j = i + 1; j < n.end; j = out[j].end) n.bounds = n.bounds.unite(out[j].bounds);
  }
  return out;
}

}  // namespace detail

Aabb worldBounds(const Collider& c, const glm::dmat4& w) {
  Aabb out = Aabb::empty();
  detail::forEachLeaf(c, w, [&](const Collider& leaf, const glm::dmat4& wl) {
    out = out.unite(detail::leafBoundsUnchecked(leaf, wl));
  });
  detail::checkFloatRange(c, out);
  return out;
}

Aabb worldBounds(const Collider& c) { return worldBounds(c, glm::dmat4(c.world)); }

void forEachLeaf(const Collider& collider, const glm::dmat4& world,
                 const std::function<void(const Collider& leaf, const glm::dmat4& leafWorld)>& visit) {
  detail::forEachLeaf(collider, world, visit);
}

}  // namespace fw::collision
