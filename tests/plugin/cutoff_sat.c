/* cutoff_sat.c - a test-only collider plug-in with a bug planted that shows only at tiny scales.
 *
 * A separating-axis test of boxes (aabb and obb leaves; every other pair is unsupported) in double
 * precision that is right at unit scale: it projects the 8 world corners of both boxes on the 15
 * candidate axes (the face normals of each box, cross products of its edge directions, and the
 * cross products of an edge of one with an edge of the other). The planted bug is the common
 * "near-zero axis" guard with an ABSOLUTE cut-off: an axis shorter than 1e-12 is skipped as if two
 * edges were parallel. Axis lengths go as the square of the scale, so below about 2^-20 every axis
 * is skipped and separated boxes are answered "collides". At unit scale the guard only skips the
 * exactly parallel cross products, which is harmless. tests/plugin/fuzz_to_regression.cmake finds
 * the bug through the fuzz replay and follows it to a regression file; built with CUTOFF_SAT_FIXED
 * (cutoff_sat_fixed) it is the fixed "after" build that the regression check must tell apart.
 * Built like a user's plug-in: this file and include/testbed/collider_plugin.h alone. */
#include "testbed/collider_plugin.h"

#include <math.h>

TESTBED_COLLIDER_PLUGIN_VERSION

TESTBED_PLUGIN_EXPORT const char* testbed_collider_name(void) { return "cutoff_sat"; }

/* A box as its 8 world corners and its 3 edge directions. */
typedef struct Box {
  double corner[8][3];
  double edge[3][3];
} Box;

static void cross(const double* u, const double* v, double* out) {
  out[0] = u[1] * v[2] - u[2] * v[1];
  out[1] = u[2] * v[0] - u[0] * v[2];
  out[2] = u[0] * v[1] - u[1] * v[0];
}

static double dot(const double* u, const double* v) { return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]; }

/* The world corners of an obb (world * corner) or of an aabb (the axis-aligned bounds of those). */
static void makeBox(const testbed_shape* s, Box* box) {
  const float* p = s->params;
  const float* w = s->world;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  int k, i, j;
  for (k = 0; k < 8; ++k) {
    const double local[3] = {(k & 1) ? p[3] : p[0], (k & 2) ? p[4] : p[1], (k & 4) ? p[5] : p[2]};
    for (i = 0; i < 3; ++i) {
      double x = w[12 + i];
      for (j = 0; j < 3; ++j) x += (double)w[4 * j + i] * local[j];
      box->corner[k][i] = x;
      if (x < lo[i]) lo[i] = x;
      if (x > hi[i]) hi[i] = x;
    }
  }
  for (i = 0; i < 3; ++i)
    for (j = 0; j < 3; ++j)
      box->edge[i][j] = s->type == TESTBED_SHAPE_OBB ? (double)w[4 * i + j] : (i == j ? 1.0 : 0.0);
  if (s->type == TESTBED_SHAPE_AABB) {
    for (k = 0; k < 8; ++k) {
      box->corner[k][0] = (k & 1) ? hi[0] : lo[0];
      box->corner[k][1] = (k & 2) ? hi[1] : lo[1];
      box->corner[k][2] = (k & 4) ? hi[2] : lo[2];
    }
  }
}

/* True when the axis separates the boxes' corner projections (touching does not separate). */
static int separates(const Box* a, const Box* b, const double* axis) {
  double aLo = 1e300, aHi = -1e300, bLo = 1e300, bHi = -1e300;
  int k;
#ifdef CUTOFF_SAT_FIXED
  /* The fix (the "after" build of the before/after tests): only an exactly zero axis is skipped. */
  if (dot(axis, axis) == 0.0) return 0;
#else
  /* THE PLANTED BUG: an absolute cut-off, where the axis length scales with the shapes. */
  if (sqrt(dot(axis, axis)) < 1e-12) return 0;
#endif
  for (k = 0; k < 8; ++k) {
    const double pa = dot(a->corner[k], axis), pb = dot(b->corner[k], axis);
    if (pa < aLo) aLo = pa;
    if (pa > aHi) aHi = pa;
    if (pb < bLo) bLo = pb;
    if (pb > bHi) bHi = pb;
  }
  return aHi < bLo || bHi < aLo;
}

TESTBED_PLUGIN_EXPORT int testbed_collide(const testbed_shape* a, const testbed_shape* b) {
  Box ba, bb;
  double axis[3];
  int i, j;
  if ((a->type != TESTBED_SHAPE_AABB && a->type != TESTBED_SHAPE_OBB) ||
      (b->type != TESTBED_SHAPE_AABB && b->type != TESTBED_SHAPE_OBB))
    return TESTBED_COLLIDE_UNSUPPORTED;
  makeBox(a, &ba);
  makeBox(b, &bb);
  for (i = 0; i < 3; ++i) {
    cross(ba.edge[(i + 1) % 3], ba.edge[(i + 2) % 3], axis); /* face normals of a */
    if (separates(&ba, &bb, axis)) return 0;
    cross(bb.edge[(i + 1) % 3], bb.edge[(i + 2) % 3], axis); /* face normals of b */
    if (separates(&ba, &bb, axis)) return 0;
    for (j = 0; j < 3; ++j) {
      cross(ba.edge[i], bb.edge[j], axis); /* edge against edge */
      if (separates(&ba, &bb, axis)) return 0;
    }
  }
  return 1;
}
