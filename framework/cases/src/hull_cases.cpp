// The hull families of the case generator (fw/cases/cases.hpp, hullFamilyNames).
//
// Every draw is its own statement, as in cases.cpp (the evaluation order of a call's arguments is
// left open by C++, and GCC and clang differ).
#include "draws.hpp"

#include "fw/base/error.hpp"
#include "fw/collision/placed.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <variant>
#include <vector>

namespace fw::cases {

using fw::collision::Collider;
using fw::collision::ShapeType;

const std::vector<std::string>& hullFamilyNames() {
  static const std::vector<std::string> kNames = {"hull_random", "hull_faces",   "hull_edges",
                                                  "hull_deep",   "hull_grazing", "hull_degenerate"};
  return kNames;
}

namespace detail {
namespace {

enum HullFamily { kHullRandom, kHullFaces, kHullEdges, kHullDeep, kHullGrazing, kHullDegenerate };

/// `n` points: some in the ball of radius `size`, some on its sphere.
std::vector<glm::vec3> blobPoints(RandomSource& d, int n, float size) {
  std::vector<glm::vec3> p;
  for (int i = 0; i < n; ++i) {
    const glm::vec3 u = randomUnit(d);
    const double r = d.chance(0.5) ? 1.0 : d.uniform(0.3, 1.0);
    p.push_back(u * static_cast<float>(r * size));
  }
  return p;
}

/// The hull of the points, or (for a degenerate draw, which the builder rejects) a tetrahedron.
Collider hullOf(const std::vector<glm::vec3>& points, float size) {
  try {
    return Collider::convexHull(points);
  } catch (const fw::Error&) {
    const std::vector<glm::vec3> tetra = {{0, 0, 0}, {size, 0, 0}, {0, size, 0}, {0, 0, size}};
    return Collider::convexHull(tetra);
  }
}

/// A random hull of 4 to 24 points and size ~ `size`, under a random (sheared) linear part.
Collider randomHullUnderLinear(RandomSource& d, float size);

/// A random hull of 4 to 24 points and size ~ `size`.
Collider randomHull(RandomSource& d, float size) {
  const int n = 4 + d.index(21);
  return hullOf(blobPoints(d, n, size), size);
}

Collider randomHullUnderLinear(RandomSource& d, float size) {
  Collider c = randomHull(d, size);
  return withWorld(std::move(c), randomLinear(d, true));
}

/// A random leaf of any type but bvh (hulls included), under a random linear part.
Collider anyShape(RandomSource& d, float size) {
  const bool hull = d.chance(0.35);
  Collider c = hull ? randomHull(d, size) : randomLeaf(d, randomLeafType(d), size);
  return withWorld(std::move(c), randomLinear(d, true));
}

/// A slab-like hull with its base face on z = 0 (z >= 0 above it), `n` base corners.
Collider baseHull(RandomSource& d, float size) {
  std::vector<glm::vec3> p;
  const int n = 3 + d.index(4);
  for (int i = 0; i < n; ++i) {
    const double angle = 6.2831853 * (i + d.uniform(0.0, 0.5)) / n;
    p.emplace_back(static_cast<float>(std::cos(angle) * size), static_cast<float>(std::sin(angle) * size), 0.0f);
  }
  const int top = 1 + d.index(4);
  for (int i = 0; i < top; ++i) {
    const glm::vec3 q = uniform3(d, -0.6, 0.6, size);
    const auto h = static_cast<float>(d.uniform(0.3, 1.0) * size);
    p.emplace_back(q.x, q.y, h);
  }
  return hullOf(p, size);
}

/// hull_faces: a base hull A (base on z = 0, above), B a base hull or a box below it, its base face
/// on z = -gap turned by a tiny angle; then both moved by one random rigid motion.
void facesPair(RandomSource& d, Case& out) {
  const float size = static_cast<float>(d.uniform(0.5, 2.0));
  Collider a = baseHull(d, size);
  const double gaps[] = {-1e-2, -1e-3, 0.0, 1e-3, 1e-2};
  const double gap = gaps[d.index(5)] * size;
  const double tilt = std::pow(10.0, d.uniform(-6, -2));
  const glm::vec3 r = uniform3(d, -1, 1);
  const glm::vec3 axis = glm::normalize(glm::vec3(r.x, r.y, 0.0f) + glm::vec3(1e-3f, 2e-3f, 0.0f));
  const glm::vec3 shift = uniform3(d, -0.3, 0.3, size);
  const glm::mat4 flip = glm::rotate(glm::mat4(1.0f), 3.14159265f, glm::vec3(1, 0, 0));  // base up, body below
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), static_cast<float>(tilt), axis);
  const glm::mat4 at = glm::translate(glm::mat4(1.0f), glm::vec3(shift.x, shift.y, static_cast<float>(-gap)));
  Collider b;
  if (d.chance(0.5)) {
    b = withWorld(baseHull(d, size), at * turn * flip);
  } else {
    const glm::vec3 h = uniform3(d, 0.3, 1.0, size);
    b = Collider::obb(glm::vec3(-h.x, -h.y, -2.0f * h.z), glm::vec3(h.x, h.y, 0.0f), at * turn);
  }
  const glm::mat4 motion = glm::translate(glm::mat4(1.0f), uniform3(d, -10, 10)) * randomRotation(d);
  out.a = withWorld(std::move(a), motion);
  out.b = withWorld(std::move(b), motion);
}

/// A wedge: a ridge along x at height h over a base rectangle (the ridge slightly shorter).
Collider wedge(float size, float h) {
  const std::vector<glm::vec3> p = {{-size, -size, 0}, {size, -size, 0},     {-size, size, 0},
                                    {size, size, 0},   {-0.8f * size, 0, h}, {0.8f * size, 0, h}};
  return Collider::convexHull(p);
}

/// hull_edges: wedge A's ridge (along x, on top) against wedge B's ridge (along a direction turned
/// by a random angle about z, below B), at a gap; then one random rigid motion.
void edgesPair(RandomSource& d, Case& out) {
  const float size = static_cast<float>(d.uniform(0.5, 2.0));
  const float h = static_cast<float>(d.uniform(0.3, 1.0)) * size;
  const double gaps[] = {-1e-2, -1e-3, 0.0, 1e-3, 1e-2};
  const double gap = gaps[d.index(5)] * size;
  const double angle = d.uniform(0.05, 3.1);
  const glm::mat4 flip = glm::rotate(glm::mat4(1.0f), 3.14159265f, glm::vec3(1, 0, 0));
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), static_cast<float>(angle), glm::vec3(0, 0, 1));
  const glm::mat4 up = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, 2.0f * h + static_cast<float>(gap)));
  const glm::mat4 motion = glm::translate(glm::mat4(1.0f), uniform3(d, -10, 10)) * randomRotation(d);
  out.a = withWorld(wedge(size, h), motion);
  out.b = withWorld(wedge(size, h), motion * up * turn * flip);
}

/// hull_grazing: b moved so that its point lowest along a random direction u lands on a's point
/// highest along u, plus a tiny gap along u either way: the pair grazes at one point (graze).
void grazingPair(RandomSource& d, Case& out) {
  out.a = randomHullUnderLinear(d, 1.0f);
  out.b = anyShape(d, static_cast<float>(d.uniform(0.3, 1.5)));
  graze(d, out);
}

/// hull_degenerate: a hull of duplicated, nearly flat or needle-like points, or under a rank-2 or
/// rank-1 matrix, against any shape.
void degeneratePair(RandomSource& d, Case& out) {
  std::vector<glm::vec3> p = blobPoints(d, 4 + d.index(12), 1.0f);
  glm::mat4 m = randomLinear(d, true);
  switch (d.index(4)) {
    case 0: {  // every point several times
      const std::size_t n = p.size();
      for (std::size_t i = 0; i < n; ++i) p.push_back(p[i]);
      p.push_back(p[0]);
      break;
    }
    case 1:  // nearly flat (a thin slab)
      for (glm::vec3& q : p) q.z *= 1e-3f;
      break;
    case 2:  // a needle
      for (glm::vec3& q : p) q *= glm::vec3(1.0f, 1e-3f, 1e-3f);
      break;
    default: {  // flat (rank 2) or collinear (rank 1) in the world
      glm::mat4 s(1.0f);
      s[2] = glm::vec4(0.0f);
      if (d.chance(0.4)) s[1] = glm::vec4(0.0f);
      m = randomRotation(d) * s;
      break;
    }
  }
  out.a = withWorld(hullOf(p, 1.0f), m);
  out.b = anyShape(d, static_cast<float>(d.uniform(0.3, 1.5)));
  place(d, out.a, out.b, 0.0, 0.7);
}

}  // namespace

Case generateHull(RandomSource& d, int k) {
  Case out;
  out.family = hullFamilyNames().at(static_cast<std::size_t>(k));
  switch (k) {
    case kHullFaces: facesPair(d, out); break;
    case kHullEdges: edgesPair(d, out); break;
    case kHullDeep: {
      out.a = randomHullUnderLinear(d, 3.0f);
      out.b = anyShape(d, static_cast<float>(d.uniform(0.1, 2.5)));
      place(d, out.a, out.b, 0.0, 0.3);
      break;
    }
    case kHullGrazing: grazingPair(d, out); break;
    case kHullDegenerate: degeneratePair(d, out); break;
    case kHullRandom:
    default: {
      out.a = randomHullUnderLinear(d, 1.0f);
      out.b = anyShape(d, static_cast<float>(d.uniform(0.3, 2.0)));
      place(d, out.a, out.b, 0.0, 0.9);
      break;
    }
  }
  if (d.chance(0.5)) std::swap(out.a, out.b);
  return out;
}

}  // namespace detail
}  // namespace fw::cases
