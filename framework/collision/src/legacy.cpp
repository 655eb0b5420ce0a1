// The course module's published algorithms (as the course framework's write-up describes them;
// docs/collision.md, "Legacy and robust"), reproduced from their description in float, so that
// their errors can be shown against the oracle:
//  - SAT: the 8 corners of each box projected on 15 normalised axes, near-zero axes skipped;
//  - OBB-OBB: the second box moved into the first box's local space (inverse world matrix), where
//    the first is axis-aligned, then the SAT with the second box's transformed axes as its normals
//    (wrong under shear: a parallelepiped's face normals are not its edge directions);
//  - point-OBB: the point moved into the box's local space, then min/max containment;
//  - sphere-OBB: clamping in the box's frame (normalised columns, assumed orthonormal);
//  - AABB: the world bounds of the transformed box; spheres: distance against the radius sum.
// Capsules did not exist in the course: the dispatcher answers them with the robust tests.
#include "legacy.hpp"

#include <algorithm>
#include <cmath>

namespace fw::collision::legacy {
namespace {

std::array<glm::vec3, 8> boxCorners(const glm::vec3& lo, const glm::vec3& hi, const glm::mat4& m) {
  std::array<glm::vec3, 8> out{};
  for (int k = 0; k < 8; ++k) {
    const glm::vec3 p((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z);
    out[k] = glm::vec3(m * glm::vec4(p, 1.0f));
  }
  return out;
}

const std::array<glm::vec3, 3> kIdentityAxes = {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)};

std::array<glm::vec3, 3> columns(const glm::mat4& m) { return {glm::vec3(m[0]), glm::vec3(m[1]), glm::vec3(m[2])}; }

}  // namespace

}  // namespace fw::collision::legacy

namespace fw::collision::legacy {

bool satCorners(const std::array<glm::vec3, 8>& a, const std::array<glm::vec3, 3>& axesA,
                const std::array<glm::vec3, 8>& b, const std::array<glm::vec3, 3>& axesB) {
  std::array<glm::vec3, 15> axes{};
  for (int i = 0; i < 3; ++i) {
    axes[i] = axesA[i];
    axes[3 + i] = axesB[i];
    for (int j = 0; j < 3; ++j) axes[6 + 3 * i + j] = glm::cross(axesA[i], axesB[j]);
  }
  for (glm::vec3 axis : axes) {
    const float len = glm::length(axis);
    if (len < 1e-6f) continue;  // parallel edges: skipped
    axis /= len;
    float minA = glm::dot(a[0], axis), maxA = minA, minB = glm::dot(b[0], axis), maxB = minB;
    for (int k = 1; k < 8; ++k) {
      const float pa = glm::dot(a[k], axis), pb = glm::dot(b[k], axis);
      minA = std::min(minA, pa);
      maxA = std::max(maxA, pa);
      minB = std::min(minB, pb);
      maxB = std::max(maxB, pb);
    }
    if (!(maxA >= minB && minA <= maxB)) return false;
  }
  return true;
}

LPoint place(const Point& s, const glm::mat4& w) { return {glm::vec3(w * glm::vec4(s.position, 1.0f))}; }

LSphere place(const Sphere& s, const glm::mat4& w) {
  const float scale =
      std::max({glm::length(glm::vec3(w[0])), glm::length(glm::vec3(w[1])), glm::length(glm::vec3(w[2]))});
  return {glm::vec3(w * glm::vec4(s.centre, 1.0f)), s.radius * scale};
}

LAabb place(const Aabb& s, const glm::mat4& w) {
  const std::array<glm::vec3, 8> c = boxCorners(s.min, s.max, w);
  LAabb out{c[0], c[0]};
  for (const glm::vec3& p : c) {
    out.min = glm::min(out.min, p);
    out.max = glm::max(out.max, p);
  }
  return out;
}

LObb place(const Obb& s, const glm::mat4& w) { return {s.min, s.max, w}; }

bool test(const LPoint& a, const LPoint& b) { return a.p == b.p; }

bool test(const LPoint& a, const LSphere& b) {
  const glm::vec3 d = a.p - b.c;
  return glm::dot(d, d) <= b.r * b.r;
}

bool test(const LPoint& a, const LAabb& b) {
  return glm::all(glm::lessThanEqual(b.min, a.p)) && glm::all(glm::lessThanEqual(a.p, b.max));
}

bool test(const LPoint& a, const LObb& b) {
  const glm::vec3 q = glm::vec3(glm::inverse(b.world) * glm::vec4(a.p, 1.0f));
  return glm::all(glm::lessThanEqual(b.min, q)) && glm::all(glm::lessThanEqual(q, b.max));
}

bool test(const LSphere& a, const LSphere& b) {
  const glm::vec3 d = a.c - b.c;
  const float r = a.r + b.r;
  return glm::dot(d, d) <= r * r;
}

bool test(const LSphere& a, const LAabb& b) {
  const glm::vec3 d = a.c - glm::clamp(a.c, b.min, b.max);
  return glm::dot(d, d) <= a.r * a.r;
}

// Project c - centre on the box's normalised axes, clamp to the half extents (column length times
// local half size), rebuild the closest point, compare squared distances.
bool test(const LSphere& a, const LObb& b) {
  const glm::vec3 centre = glm::vec3(b.world * glm::vec4((b.min + b.max) * 0.5f, 1.0f));
  const glm::vec3 d = a.c - centre;
  glm::vec3 closest = centre;
  for (int i = 0; i < 3; ++i) {
    const glm::vec3 col = glm::vec3(b.world[i]);
    const float len = glm::length(col);
    if (len == 0.0f) continue;
    const glm::vec3 axis = col / len;
    const float half = 0.5f * (b.max[i] - b.min[i]) * len;
    closest += glm::clamp(glm::dot(d, axis), -half, half) * axis;
  }
  const glm::vec3 e = a.c - closest;
  return glm::dot(e, e) <= a.r * a.r;
}

bool test(const LAabb& a, const LAabb& b) {
  return glm::all(glm::lessThanEqual(a.min, b.max)) && glm::all(glm::lessThanEqual(b.min, a.max));
}

bool test(const LAabb& a, const LObb& b) {
  return satCorners(boxCorners(a.min, a.max, glm::mat4(1.0f)), kIdentityAxes, boxCorners(b.min, b.max, b.world),
                    columns(b.world));
}

// The second box moved into the first box's local space, where the first is its own local box.
bool test(const LObb& a, const LObb& b) {
  const glm::mat4 toA = glm::inverse(a.world) * b.world;
  return satCorners(boxCorners(a.min, a.max, glm::mat4(1.0f)), kIdentityAxes, boxCorners(b.min, b.max, toA),
                    columns(toA));
}

}  // namespace fw::collision::legacy
