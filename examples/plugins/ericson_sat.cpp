// ericson_sat.cpp - a textbook float SAT in the style of Ericson, "Real-Time Collision Detection"
// (2005), section 4.4.1 (TestOBBOBB) and 5.1.4 (ClosestPtPointOBB), as a testbed plug-in written
// against testbed/collider_plugin.h alone.
//
// The book's OBB is a centre c, three orthonormal axes u[3] and half extents e[3]. We build it from
// the world matrix the usual way: u[i] = the normalised column i, e[i] = half size * column length.
// TestOBBOBB then works in A's frame: R[i][j] = u_A[i] . u_B[j] (the rotation of B relative to A),
// t = the centre offset in A's frame, AbsR = |R| + EPSILON (the epsilon keeps the nine cross-product
// axes from being misjudged when two edges are parallel and their cross product is near zero), and
// the 15 axes are tested with projected radii, never with corners.
//   - sphere against obb: ClosestPtPointOBB, then the squared distance against r^2;
//   - point against obb: the offset from the centre projected on each axis against the half extent;
//   - a point is otherwise a sphere of radius 0; an aabb is the box of its world bounds with the world axes;
//   - bvh: every leaf of one against every leaf of the other.
// Capsules (and the hull and cylinder types of ABI 2) answer TESTBED_COLLIDE_UNSUPPORTED.
//
// What is wrong with it (the testbed's oracle finds it): the representation has no room for shear -
// a sheared obb (a non-uniform scale under a rotation) is not c + sum(e_i u_i) with orthonormal u,
// so the test answers for a different box; the epsilon in AbsR makes boxes a little larger than they
// are on every axis (false hits at small gaps); and the closest-point test of a sphere of radius 0
// inside a box compares a rounded reconstruction of the centre against r^2 = 0 (false misses).
//
// Build: c++ -std=c++17 -O2 -fPIC -shared -I<testbed>/include ericson_sat.cpp -o libericson_sat.so
#include "testbed/collider_plugin.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

TESTBED_COLLIDER_PLUGIN_VERSION

TESTBED_PLUGIN_EXPORT const char* testbed_collider_name() { return "ericson_sat"; }
TESTBED_PLUGIN_EXPORT const char* testbed_collider_version() { return "rtcd-4.4.1"; }

namespace {

constexpr float EPSILON = 1e-6f;  // the book's guard against near-parallel edges

struct Vec3 {
  float x = 0, y = 0, z = 0;
  float operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  float& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
};
Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 operator*(float s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }
float Dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
float Length(Vec3 a) { return std::sqrt(Dot(a, a)); }

using Mat4 = std::array<float, 16>;  // column-major, like the header's world
Vec3 Transform(const Mat4& m, Vec3 p) {
  return {m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12], m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
          m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]};
}
Vec3 Column(const Mat4& m, int c) { return {m[4 * c], m[4 * c + 1], m[4 * c + 2]}; }
Mat4 Multiply(const Mat4& a, const Mat4& b) {
  Mat4 out{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) out[4 * c + r] += a[4 * k + r] * b[4 * c + k];
  return out;
}

// Region R = { x | x = c + r*u[0] + s*u[1] + t*u[2] }, |r| <= e[0], |s| <= e[1], |t| <= e[2]
struct OBB {
  Vec3 c;     // OBB center point
  Vec3 u[3];  // Local x-, y-, and z-axes
  Vec3 e;     // Positive halfwidth extents of OBB along each axis
};

struct Sphere {
  Vec3 c;
  float r;
};

OBB MakeObb(const testbed_shape& s, const Mat4& world) {
  const float* p = s.params;
  OBB b;
  if (s.type == TESTBED_SHAPE_AABB) {
    // The aabb is the axis-aligned world bounds of the transformed box.
    Vec3 lo{1e38f, 1e38f, 1e38f}, hi{-1e38f, -1e38f, -1e38f};
    for (int k = 0; k < 8; ++k) {
      const Vec3 q = Transform(world, {(k & 1) ? p[3] : p[0], (k & 2) ? p[4] : p[1], (k & 4) ? p[5] : p[2]});
      for (int i = 0; i < 3; ++i) {
        lo[i] = std::min(lo[i], q[i]);
        hi[i] = std::max(hi[i], q[i]);
      }
    }
    b.c = 0.5f * (lo + hi);
    b.e = 0.5f * (hi - lo);
    b.u[0] = {1, 0, 0};
    b.u[1] = {0, 1, 0};
    b.u[2] = {0, 0, 1};
    return b;
  }
  b.c = Transform(world, {0.5f * (p[0] + p[3]), 0.5f * (p[1] + p[4]), 0.5f * (p[2] + p[5])});
  for (int i = 0; i < 3; ++i) {
    const Vec3 col = Column(world, i);
    const float len = Length(col);
    b.u[i] = len > 0 ? (1.0f / len) * col : Vec3{i == 0 ? 1.0f : 0, i == 1 ? 1.0f : 0, i == 2 ? 1.0f : 0};
    b.e[i] = 0.5f * (p[3 + i] - p[i]) * len;
  }
  return b;
}

// Ericson 4.4.1
int TestOBBOBB(const OBB& a, const OBB& b) {
  float ra, rb;
  float R[3][3], AbsR[3][3];
  // Compute rotation matrix expressing b in a's coordinate frame
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) R[i][j] = Dot(a.u[i], b.u[j]);
  // Compute translation vector t, bring it into a's coordinate frame
  Vec3 t = b.c - a.c;
  t = Vec3{Dot(t, a.u[0]), Dot(t, a.u[1]), Dot(t, a.u[2])};
  // Compute common subexpressions. Add in an epsilon term to counteract arithmetic errors when two
  // edges are parallel and their cross product is (near) null
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) AbsR[i][j] = std::fabs(R[i][j]) + EPSILON;
  // Test axes L = A0, L = A1, L = A2
  for (int i = 0; i < 3; i++) {
    ra = a.e[i];
    rb = b.e[0] * AbsR[i][0] + b.e[1] * AbsR[i][1] + b.e[2] * AbsR[i][2];
    if (std::fabs(t[i]) > ra + rb) return 0;
  }
  // Test axes L = B0, L = B1, L = B2
  for (int i = 0; i < 3; i++) {
    ra = a.e[0] * AbsR[0][i] + a.e[1] * AbsR[1][i] + a.e[2] * AbsR[2][i];
    rb = b.e[i];
    if (std::fabs(t[0] * R[0][i] + t[1] * R[1][i] + t[2] * R[2][i]) > ra + rb) return 0;
  }
  // Test axes L = Ai x Bj. Ericson writes the nine out; each is this, with i1, i2 and j1, j2 the
  // other two indices of i and of j in cyclic order (A0 x B0: ra = e1 AbsR20 + e2 AbsR10, ...).
  for (int i = 0; i < 3; i++) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; j++) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      ra = a.e[i1] * AbsR[i2][j] + a.e[i2] * AbsR[i1][j];
      rb = b.e[j1] * AbsR[i][j2] + b.e[j2] * AbsR[i][j1];
      if (std::fabs(t[i2] * R[i1][j] - t[i1] * R[i2][j]) > ra + rb) return 0;
    }
  }
  // Since no separating axis is found, the OBBs must be intersecting
  return 1;
}

// Ericson 5.1.4: given point p, return the point q on or in OBB b, closest to p
void ClosestPtPointOBB(Vec3 p, const OBB& b, Vec3& q) {
  const Vec3 d = p - b.c;
  // Start result at center of box; make steps from there
  q = b.c;
  // For each OBB axis...
  for (int i = 0; i < 3; i++) {
    // ...project d onto that axis to get the distance along the axis of d from the box center
    float dist = Dot(d, b.u[i]);
    // If distance farther than the box extents, clamp to the box
    if (dist > b.e[i]) dist = b.e[i];
    if (dist < -b.e[i]) dist = -b.e[i];
    // Step that distance along the axis to get world coordinate
    q = q + dist * b.u[i];
  }
}

// Ericson 5.2.5: returns true if sphere s intersects OBB b, false otherwise
int TestSphereOBB(const Sphere& s, const OBB& b) {
  Vec3 p;
  ClosestPtPointOBB(s.c, b, p);
  const Vec3 v = p - s.c;
  return Dot(v, v) <= s.r * s.r;
}

// A point is inside the OBB iff its offset from the centre projects within the half extents.
int TestPointOBB(Vec3 p, const OBB& b) {
  const Vec3 d = p - b.c;
  for (int i = 0; i < 3; i++) {
    if (std::fabs(Dot(d, b.u[i])) > b.e[i]) return 0;
  }
  return 1;
}

int TestSphereSphere(const Sphere& a, const Sphere& b) {
  const Vec3 d = a.c - b.c;
  const float radiusSum = a.r + b.r;
  return Dot(d, d) <= radiusSum * radiusSum;
}

bool IsBox(int type) { return type == TESTBED_SHAPE_AABB || type == TESTBED_SHAPE_OBB; }

Sphere MakeSphere(const testbed_shape& s, const Mat4& world) {
  const float* p = s.params;
  const float scale = std::max({Length(Column(world, 0)), Length(Column(world, 1)), Length(Column(world, 2))});
  return {Transform(world, {p[0], p[1], p[2]}), s.type == TESTBED_SHAPE_SPHERE ? p[3] * scale : 0.0f};
}

struct Leaf {
  const testbed_shape* shape;
  Mat4 world;
};

Mat4 WorldOf(const testbed_shape& s) {
  Mat4 m;
  std::copy(s.world, s.world + 16, m.begin());
  return m;
}

std::vector<Leaf> Leaves(const testbed_shape& root) {
  std::vector<Leaf> out, todo{{&root, WorldOf(root)}};
  while (!todo.empty()) {
    const Leaf n = todo.back();
    todo.pop_back();
    if (n.shape->type != TESTBED_SHAPE_BVH) {
      out.push_back(n);
      continue;
    }
    for (unsigned long i = 0; i < n.shape->child_count; ++i) {
      todo.push_back({&n.shape->children[i], Multiply(n.world, WorldOf(n.shape->children[i]))});
    }
  }
  return out;
}

int LeafPair(const Leaf& a, const Leaf& b) {
  const int ta = a.shape->type, tb = b.shape->type;
  if (ta == TESTBED_SHAPE_CAPSULE || tb == TESTBED_SHAPE_CAPSULE) return TESTBED_COLLIDE_UNSUPPORTED;
  if (ta > TESTBED_SHAPE_BVH || tb > TESTBED_SHAPE_BVH) return TESTBED_COLLIDE_UNSUPPORTED;  // hull, cylinder
  if (IsBox(ta) && IsBox(tb)) return TestOBBOBB(MakeObb(*a.shape, a.world), MakeObb(*b.shape, b.world));
  if (IsBox(ta) && tb == TESTBED_SHAPE_POINT)
    return TestPointOBB(MakeSphere(*b.shape, b.world).c, MakeObb(*a.shape, a.world));
  if (IsBox(tb) && ta == TESTBED_SHAPE_POINT)
    return TestPointOBB(MakeSphere(*a.shape, a.world).c, MakeObb(*b.shape, b.world));
  if (IsBox(ta)) return TestSphereOBB(MakeSphere(*b.shape, b.world), MakeObb(*a.shape, a.world));
  if (IsBox(tb)) return TestSphereOBB(MakeSphere(*a.shape, a.world), MakeObb(*b.shape, b.world));
  return TestSphereSphere(MakeSphere(*a.shape, a.world), MakeSphere(*b.shape, b.world));
}

}  // namespace

TESTBED_PLUGIN_EXPORT int testbed_collide(const testbed_shape* a, const testbed_shape* b) {
  bool unsupported = false;
  for (const Leaf& la : Leaves(*a)) {
    for (const Leaf& lb : Leaves(*b)) {
      const int r = LeafPair(la, lb);
      if (r == 1) return 1;
      unsupported |= r == TESTBED_COLLIDE_UNSUPPORTED;
    }
  }
  return unsupported ? TESTBED_COLLIDE_UNSUPPORTED : 0;
}

// The batch entry point: the same answers, one call per batch of pairs.
TESTBED_PLUGIN_EXPORT int testbed_collide_batch(const testbed_pair* pairs, unsigned long count, int* answers) {
  for (unsigned long i = 0; i < count; ++i) answers[i] = testbed_collide(pairs[i].a, pairs[i].b);
  return 0;
}
