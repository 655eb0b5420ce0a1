/* corner_sat.c - the course's collision module as a student would write it, as a testbed plug-in.
 *
 * This is the algorithm the course published (the "legacy" implementation of the testbed), written
 * against testbed/collider_plugin.h alone, in plain C89:
 *   - box against box (aabb or obb): the separating axis theorem by projecting the 8 world corners of
 *     each box on 15 axes - the 3 normalised columns of each world matrix and their 9 cross products
 *     - skipping axes shorter than 1e-6 (parallel edges);
 *   - sphere against obb: clamp the centre in the box frame (normalised columns, taken as orthonormal);
 *   - point against obb: the point moved into the box's local frame by the inverse matrix;
 *   - aabb: the world bounds of the transformed box; spheres: centre distance against the radius sum;
 *   - bvh: every leaf of one against every leaf of the other.
 * Capsules did not exist in the course: it answers TESTBED_COLLIDE_UNSUPPORTED for them (and for
 * the hull and cylinder types of ABI 2).
 *
 * What is wrong with it (the testbed's oracle finds it): under shear (a non-uniform scale under a
 * rotation) an obb is a parallelepiped whose face normals are NOT its edge directions, so the 15
 * axes miss the separating one; the sphere clamp assumes orthonormal axes; the 1e-6 skip and float
 * projections misjudge near-parallel edges far from the origin.
 *
 * Build: cc -std=c89 -O2 -fPIC -shared -I<testbed>/include corner_sat.c -o libcorner_sat.so -lm
 */
#include "testbed/collider_plugin.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

TESTBED_COLLIDER_PLUGIN_VERSION

TESTBED_PLUGIN_EXPORT const char* testbed_collider_name(void) { return "corner_sat"; }
TESTBED_PLUGIN_EXPORT const char* testbed_collider_version(void) { return "course-1"; }

typedef struct {
  float x, y, z;
} vec3;

static vec3 make3(float x, float y, float z) {
  vec3 v;
  v.x = x;
  v.y = y;
  v.z = z;
  return v;
}
static vec3 sub(vec3 a, vec3 b) { return make3(a.x - b.x, a.y - b.y, a.z - b.z); }
static vec3 add(vec3 a, vec3 b) { return make3(a.x + b.x, a.y + b.y, a.z + b.z); }
static vec3 scale(vec3 a, float s) { return make3(a.x * s, a.y * s, a.z * s); }
static float dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static vec3 cross(vec3 a, vec3 b) { return make3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
static float length(vec3 a) { return (float)sqrt(dot(a, a)); }
static float clampf(float v, float lo, float hi) { return v < lo ? lo : (v > hi ? hi : v); }

/* world * (p, 1), column-major */
static vec3 transform(const float* m, vec3 p) {
  return make3(m[0] * p.x + m[4] * p.y + m[8] * p.z + m[12], m[1] * p.x + m[5] * p.y + m[9] * p.z + m[13],
               m[2] * p.x + m[6] * p.y + m[10] * p.z + m[14]);
}
static vec3 column(const float* m, int c) { return make3(m[4 * c], m[4 * c + 1], m[4 * c + 2]); }

/* out = a * b (4x4, column-major) */
static void multiply(const float* a, const float* b, float* out) {
  int r, c, k;
  for (c = 0; c < 4; ++c) {
    for (r = 0; r < 4; ++r) {
      float s = 0.0f;
      for (k = 0; k < 4; ++k) s += a[4 * k + r] * b[4 * c + k];
      out[4 * c + r] = s;
    }
  }
}

static float maxColumnLength(const float* m) {
  float a = length(column(m, 0)), b = length(column(m, 1)), c = length(column(m, 2));
  return a > b ? (a > c ? a : c) : (b > c ? b : c);
}

/* A leaf shape with its composed world matrix. */
typedef struct {
  const testbed_shape* shape;
  float world[16];
} leaf;

/* The leaves of a tree: a list of (node, matrix) to visit instead of recursion. */
static leaf* collectLeaves(const testbed_shape* root, unsigned long* count) {
  unsigned long cap = 16, n = 0, todoCount = 1, todoCap = 16, i;
  leaf* out = (leaf*)malloc(cap * sizeof(leaf));
  leaf* todo = (leaf*)malloc(todoCap * sizeof(leaf));
  todo[0].shape = root;
  memcpy(todo[0].world, root->world, sizeof todo[0].world);
  while (todoCount > 0) {
    leaf node = todo[--todoCount];
    if (node.shape->type != TESTBED_SHAPE_BVH) {
      if (n == cap) {
        cap *= 2;
        out = (leaf*)realloc(out, cap * sizeof(leaf));
      }
      out[n++] = node;
      continue;
    }
    for (i = 0; i < node.shape->child_count; ++i) {
      if (todoCount == todoCap) {
        todoCap *= 2;
        todo = (leaf*)realloc(todo, todoCap * sizeof(leaf));
      }
      todo[todoCount].shape = &node.shape->children[i];
      multiply(node.world, node.shape->children[i].world, todo[todoCount].world);
      ++todoCount;
    }
  }
  free(todo);
  *count = n;
  return out;
}

/* A box as the course saw it: 8 world corners and 3 face axes. */
typedef struct {
  vec3 corner[8];
  vec3 axis[3];
  vec3 min, max;
} box;

static void makeBox(const leaf* l, box* b) {
  const float* p = l->shape->params;
  int k;
  for (k = 0; k < 8; ++k) {
    vec3 q = make3((k & 1) ? p[3] : p[0], (k & 2) ? p[4] : p[1], (k & 4) ? p[5] : p[2]);
    b->corner[k] = transform(l->world, q);
  }
  b->min = b->max = b->corner[0];
  for (k = 1; k < 8; ++k) {
    vec3 c = b->corner[k];
    if (c.x < b->min.x) b->min.x = c.x;
    if (c.y < b->min.y) b->min.y = c.y;
    if (c.z < b->min.z) b->min.z = c.z;
    if (c.x > b->max.x) b->max.x = c.x;
    if (c.y > b->max.y) b->max.y = c.y;
    if (c.z > b->max.z) b->max.z = c.z;
  }
  if (l->shape->type == TESTBED_SHAPE_AABB) {
    /* The world bounds, axis-aligned. */
    for (k = 0; k < 8; ++k) {
      b->corner[k] = make3((k & 1) ? b->max.x : b->min.x, (k & 2) ? b->max.y : b->min.y, (k & 4) ? b->max.z : b->min.z);
    }
    b->axis[0] = make3(1, 0, 0);
    b->axis[1] = make3(0, 1, 0);
    b->axis[2] = make3(0, 0, 1);
  } else {
    for (k = 0; k < 3; ++k) b->axis[k] = column(l->world, k);
  }
}

/* The SAT: project the corners on each normalised axis and look for a gap. */
static int satCorners(const box* a, const box* b) {
  vec3 axes[15];
  int i, j, k;
  for (i = 0; i < 3; ++i) {
    axes[i] = a->axis[i];
    axes[3 + i] = b->axis[i];
    for (j = 0; j < 3; ++j) axes[6 + 3 * i + j] = cross(a->axis[i], b->axis[j]);
  }
  for (i = 0; i < 15; ++i) {
    float len = length(axes[i]), minA, maxA, minB, maxB;
    vec3 axis;
    if (len < 1e-6f) continue; /* parallel edges: no axis */
    axis = scale(axes[i], 1.0f / len);
    minA = maxA = dot(a->corner[0], axis);
    minB = maxB = dot(b->corner[0], axis);
    for (k = 1; k < 8; ++k) {
      float pa = dot(a->corner[k], axis), pb = dot(b->corner[k], axis);
      if (pa < minA) minA = pa;
      if (pa > maxA) maxA = pa;
      if (pb < minB) minB = pb;
      if (pb > maxB) maxB = pb;
    }
    if (maxA < minB || maxB < minA) return 0;
  }
  return 1;
}

static int isBox(int type) { return type == TESTBED_SHAPE_AABB || type == TESTBED_SHAPE_OBB; }

/* The point moved into the box's frame by the inverse of the 3x3 part (cofactors / determinant). */
static int pointInObb(vec3 p, const leaf* l) {
  const float* m = l->world;
  vec3 c0 = column(m, 0), c1 = column(m, 1), c2 = column(m, 2);
  vec3 r0 = cross(c1, c2), r1 = cross(c2, c0), r2 = cross(c0, c1);
  float det = dot(c0, r0);
  vec3 d = sub(p, column(m, 3)), q;
  const float* b = l->shape->params;
  q = make3(dot(r0, d) / det, dot(r1, d) / det, dot(r2, d) / det);
  return q.x >= b[0] && q.x <= b[3] && q.y >= b[1] && q.y <= b[4] && q.z >= b[2] && q.z <= b[5];
}

/* Clamp the sphere centre into the box along its normalised axes. */
static int sphereObb(vec3 c, float r, const leaf* l) {
  const float* b = l->shape->params;
  vec3 centre = transform(l->world, make3(0.5f * (b[0] + b[3]), 0.5f * (b[1] + b[4]), 0.5f * (b[2] + b[5])));
  vec3 d = sub(c, centre), closest = centre, e;
  int i;
  for (i = 0; i < 3; ++i) {
    vec3 col = column(l->world, i);
    float len = length(col), half;
    if (len == 0.0f) continue;
    col = scale(col, 1.0f / len);
    half = 0.5f * (b[3 + i] - b[i]) * len;
    closest = add(closest, scale(col, clampf(dot(d, col), -half, half)));
  }
  e = sub(c, closest);
  return dot(e, e) <= r * r;
}

/* One leaf pair; a's type <= b's type. */
static int leafPair(const leaf* a, const leaf* b) {
  int ta = a->shape->type, tb = b->shape->type;
  const float *pa = a->shape->params, *pb = b->shape->params;
  if (ta == TESTBED_SHAPE_CAPSULE || tb == TESTBED_SHAPE_CAPSULE) return TESTBED_COLLIDE_UNSUPPORTED;
  if (ta > TESTBED_SHAPE_BVH || tb > TESTBED_SHAPE_BVH) return TESTBED_COLLIDE_UNSUPPORTED; /* hull, cylinder */
  if (isBox(ta) && isBox(tb)) {
    box ba, bb;
    makeBox(a, &ba);
    makeBox(b, &bb);
    return satCorners(&ba, &bb);
  }
  if (ta == TESTBED_SHAPE_POINT || ta == TESTBED_SHAPE_SPHERE) {
    vec3 c = transform(a->world, make3(pa[0], pa[1], pa[2]));
    float r = ta == TESTBED_SHAPE_SPHERE ? pa[3] * maxColumnLength(a->world) : 0.0f;
    if (tb == TESTBED_SHAPE_POINT) {
      vec3 d = sub(c, transform(b->world, make3(pb[0], pb[1], pb[2])));
      return ta == TESTBED_SHAPE_POINT ? (d.x == 0 && d.y == 0 && d.z == 0) : dot(d, d) <= r * r;
    }
    if (tb == TESTBED_SHAPE_SPHERE) {
      vec3 d = sub(c, transform(b->world, make3(pb[0], pb[1], pb[2])));
      float rs = r + pb[3] * maxColumnLength(b->world);
      return dot(d, d) <= rs * rs;
    }
    if (tb == TESTBED_SHAPE_AABB) {
      box bb;
      vec3 q, d;
      makeBox(b, &bb);
      q = make3(clampf(c.x, bb.min.x, bb.max.x), clampf(c.y, bb.min.y, bb.max.y), clampf(c.z, bb.min.z, bb.max.z));
      d = sub(c, q);
      return dot(d, d) <= r * r;
    }
    if (tb == TESTBED_SHAPE_OBB) return ta == TESTBED_SHAPE_POINT ? pointInObb(c, b) : sphereObb(c, r, b);
  }
  return TESTBED_COLLIDE_UNSUPPORTED;
}

TESTBED_PLUGIN_EXPORT int testbed_collide(const testbed_shape* a, const testbed_shape* b) {
  unsigned long na, nb, i, j;
  leaf *la = collectLeaves(a, &na), *lb = collectLeaves(b, &nb);
  int answer = 0, unsupported = 0;
  for (i = 0; i < na && answer != 1; ++i) {
    for (j = 0; j < nb && answer != 1; ++j) {
      int r = la[i].shape->type <= lb[j].shape->type ? leafPair(&la[i], &lb[j]) : leafPair(&lb[j], &la[i]);
      if (r == TESTBED_COLLIDE_UNSUPPORTED)
        unsupported = 1;
      else if (r == 1)
        answer = 1;
    }
  }
  free(la);
  free(lb);
  return answer == 1 ? 1 : (unsupported ? TESTBED_COLLIDE_UNSUPPORTED : 0);
}
