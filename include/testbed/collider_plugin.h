/* testbed/collider_plugin.h - bring your own collider.
 *
 * This one header is everything you need to let the testbed judge YOUR collision test against its
 * exact oracle, fuzz it and shrink its failures. Write a shared library (C, C++ or anything with a
 * C ABI) that includes only this header, export the functions below, build it, and run
 *
 *     testbed collide --generate 10000 --seed 1 --out cases.jsonl
 *     testbed collide --cases cases.jsonl --impl plugin:./libmine.so --oracle cgal --stats
 *     testbed collide --cases cases.jsonl --impl robust --impl plugin:./libmine.so --oracle cgal --stats
 *     testbed collide --cases cases.jsonl --impl plugin:./libmine.so --oracle cgal --shrink small.jsonl
 *     testbed pairs --shapes shapes.jsonl --impl plugin:./libmine.so
 *     testbed collide --cases cases.jsonl --contacts --impl plugin:./libmine.so --oracle cgal --stats
 *                                                      (testbed_contact, ABI 2: depth, normal, points)
 *     TESTBED_FUZZ_PLUGIN=./libmine.so fuzz_sat_replay fuzz/corpus/sat --random 20000 --keep-going
 *     scripts/fuzz.sh --target sat --plugin ./libmine.so --seconds 600   (libFuzzer; needs clang)
 *
 * Build it, for example:   cc -std=c89 -O2 -fPIC -shared -I<testbed>/include mine.c -o libmine.so
 * The header is C89 (no // comments, no stdint.h, no bool); it declares nothing you have to link.
 *
 * ---- The shapes (the SHAPE model of the testbed's docs/formats.md) ---------------------------------
 * A shape is a type, up to 7 float parameters in its local frame, and a 4x4 affine world matrix:
 *     point    params = x, y, z
 *     sphere   params = x, y, z, r                 centre, radius
 *     aabb     params = xmin, ymin, zmin, xmax, ymax, zmax
 *     obb      params = xmin, ymin, zmin, xmax, ymax, zmax
 *     capsule  params = x1, y1, z1, x2, y2, z2, r  segment ends and radius
 *     bvh      no params; children[0 .. child_count-1] are its subtrees
 *     hull     no params; points[0 .. 3*point_count-1] are x, y, z of its points (ABI 2)
 *     cylinder params = x1, y1, z1, x2, y2, z2, r  axis ends and radius (ABI 2)
 * world[16] is column-major (OpenGL / glm order): world[4*c + r] is row r of column c, so the
 * translation is world[12], world[13], world[14] and world[3] = world[7] = world[11] = 0,
 * world[15] = 1. A point p of the local frame is at  world * (p, 1)  in the world.
 * A child's world matrix is relative to its parent: the child's world placement is
 * parent_world * child_world (compose all the way down from the root).
 *
 * What "collides" means (all shapes are closed sets: touching counts as colliding):
 *   point    the point world * p.
 *   sphere   centre world * c, radius r * (the largest column length of the 3x3 part of world).
 *   aabb     the axis-aligned world bounds of world * box (it grows when the box rotates).
 *   obb      exactly the image world * box: a parallelepiped when world has shear (a non-uniform
 *            scale under a rotation, e.g. in a hierarchy). Its face normals are then NOT its edges.
 *   capsule  the segment world*p1 - world*p2 swept by a ball of radius r * (largest column length).
 *   bvh      collides with X iff one of its leaves does; a bvh without children collides with nothing.
 *   hull     the convex hull of world * points (ABI 2).
 *   cylinder exactly world * (the segment p1 - p2 + the disc of radius r across it): flat end discs; an
 *            elliptic cylinder when world has shear or a non-uniform scale (ABI 2; judged by the
 *            oracle's inscribed and circumscribed prisms, so a band about 1% of r wide surrounds it).
 * A plug-in that does not handle a type (say, an ABI 1 plug-in and hull) returns
 * TESTBED_COLLIDE_UNSUPPORTED for it; the testbed never sends hull or cylinder to an ABI 1 plug-in.
 * Degenerate shapes (zero extent, zero radius, singular world matrix) are the same sets and need the
 * right answer too. The testbed never sends NaN or infinite numbers.
 *
 * How you are judged: the testbed's exact oracle decides every pair exactly. A pair is "in band" when
 * its answer flips if both shapes grow or shrink by delta = 1e-5 * (largest |coordinate| + 1); any
 * answer is accepted in band. Outside the band, a different answer is WRONG.
 * The scale rule: a pair scaled by an exact power of two keeps its verdict, and the band is taken at
 * unit scale. The fuzzer (and a case line with "scale": k) sends you the pair with every world
 * coordinate times 2^k, k from -124 to 124, and expects the unit-scale answer wherever the unscaled
 * pair is outside the band: an absolute epsilon (say, skipping axes shorter than 1e-12) is wrong at
 * tiny scales. `testbed collide`, --shrink and --regress judge such a case line the same way.
 *
 * ---- What the plug-in exports --------------------------------------------------------------------
 * Required:
 *   unsigned long testbed_collider_abi_version(void);   return TESTBED_COLLIDER_ABI_VERSION
 *                                                        (write TESTBED_COLLIDER_PLUGIN_VERSION once)
 *   int testbed_collide(const testbed_shape *a, const testbed_shape *b);
 *       1 if a and b collide, 0 if they are separate, TESTBED_COLLIDE_UNSUPPORTED (-1) if your
 *       plug-in does not handle this pair of types (counted apart, never as wrong). Anything else is
 *       a garbage answer and is reported as a failure of that case.
 * Optional (found by name with dlsym; leave them out if you do not need them):
 *   int testbed_collide_batch(const testbed_pair *pairs, unsigned long count, int *answers);
 *       answers[i] = what testbed_collide(pairs[i].a, pairs[i].b) would return; return 0 on
 *       success (non-zero: the whole batch counts as failed). Use it to amortise set-up costs.
 *   const char *testbed_collider_name(void);      a short name for reports ("my-sat")
 *   const char *testbed_collider_version(void);   your own version string ("1.2")
 *   int testbed_contact(const testbed_shape *a, const testbed_shape *b, testbed_contact_result *out);
 *       (ABI 2) how a and b touch: 1 colliding, 0 separated, TESTBED_COLLIDE_UNSUPPORTED; anything
 *       else is garbage. Colliding: out->depth (>= 0) is how far b must move along out->normal (unit,
 *       from a to b) until the sets only touch; out->point_a is a's point deepest in b, point_b b's
 *       point deepest in a (point_a - point_b = depth * normal). Separated: out->distance (>= 0) is
 *       the gap, point_a and point_b the closest points, normal = (point_b - point_a) / distance (any
 *       unit vector when the distance is 0). Every number finite but for the distance to nothing
 *       (a bvh without leaves: HUGE_VAL); a NaN, an infinity elsewhere, a negative depth or
 *       distance, or a normal whose length is not 1 within 1e-6 is garbage. The testbed zeroes *out
 *       before the call. `testbed collide --contacts --impl plugin:./libmine.so --oracle cgal` judges
 *       it by the contact band of the testbed's docs/collision.md ("Contacts"): the verdict as
 *       above, |separation - exact| <= 2 delta, the normal within the band (any normal that moves b
 *       out within 2 delta of the exact depth), the separation being distance or -depth; --shrink
 *       and --regress shrink and keep the wrong ones.
 * The testbed owns every shape; the pointers are valid only during the call. Do not keep them.
 * Calls come from one thread, one at a time. Do not print to stdout (it is redirected to stderr).
 *
 * ---- Isolation: how the testbed survives your bugs -------------------------------------------------
 * The testbed loads the library in a forked WORKER PROCESS (fork + two pipes; no exec) that answers
 * many cases, each under a per-case watchdog timeout (testbed collide --plugin-timeout-ms, default
 * 2000). If the worker crashes (a signal, an exit), hangs past the timeout (it is killed) or returns
 * a garbage answer, the testbed reports that case's index and the case itself, starts a fresh worker
 * and continues with the next case. An ABI version mismatch or a missing required function is
 * reported before any case runs (testbed exit status 2). Cases the plug-in failed on count as wrong;
 * the exit status is then 1, as for any wrong answer.
 *
 * ---- Versioning ----------------------------------------------------------------------------------
 * TESTBED_COLLIDER_ABI_VERSION changes whenever a struct layout or a function signature here changes.
 * Version 2 added points / point_count to testbed_shape (hull), the hull and cylinder types and
 * testbed_contact. The testbed loads plug-ins of version 1 (it hands them the version 1 shape
 * layout, without the two new members, and no hull or cylinder) and 2, and refuses any other.
 */
#ifndef TESTBED_COLLIDER_PLUGIN_H
#define TESTBED_COLLIDER_PLUGIN_H

/* The ABI version of this header. */
#define TESTBED_COLLIDER_ABI_VERSION 2UL

/* What testbed_collide returns for a pair of types the plug-in does not handle. */
#define TESTBED_COLLIDE_UNSUPPORTED (-1)

/* Shape types (the values of testbed_shape.type). */
#define TESTBED_SHAPE_POINT 0
#define TESTBED_SHAPE_SPHERE 1
#define TESTBED_SHAPE_AABB 2
#define TESTBED_SHAPE_OBB 3
#define TESTBED_SHAPE_CAPSULE 4
#define TESTBED_SHAPE_BVH 5
#define TESTBED_SHAPE_HULL 6     /* ABI 2 */
#define TESTBED_SHAPE_CYLINDER 7 /* ABI 2 */

/* Exported symbols need default visibility (also under -fvisibility=hidden) and C linkage. */
#if defined(_WIN32)
#define TESTBED_PLUGIN_VISIBLE __declspec(dllexport)
#elif defined(__GNUC__)
#define TESTBED_PLUGIN_VISIBLE __attribute__((visibility("default")))
#else
#define TESTBED_PLUGIN_VISIBLE
#endif
#ifdef __cplusplus
#define TESTBED_PLUGIN_EXPORT extern "C" TESTBED_PLUGIN_VISIBLE
#else
#define TESTBED_PLUGIN_EXPORT TESTBED_PLUGIN_VISIBLE
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* One shape. For a bvh, children points to child_count shapes stored one after another. */
typedef struct testbed_shape {
  int type;                             /* TESTBED_SHAPE_POINT ... TESTBED_SHAPE_CYLINDER */
  float params[7];                      /* the first 3/4/6/6/7/0/0/7 are used (see above); rest 0 */
  float world[16];                      /* affine, column-major; a child's is relative to its parent */
  const struct testbed_shape* children; /* bvh: its children; otherwise a null pointer */
  unsigned long child_count;            /* bvh: how many children (may be 0); otherwise 0 */
  const float* points;                  /* hull: 3 * point_count floats (local frame); else null */
  unsigned long point_count;            /* hull: how many points (at least 1); otherwise 0 */
} testbed_shape;

/* What testbed_contact writes (ABI 2; see above). */
typedef struct testbed_contact_result {
  double depth;      /* colliding: the penetration depth (>= 0); separated: 0 */
  double distance;   /* separated: the gap (>= 0; HUGE_VAL to an empty bvh); colliding: 0 */
  double normal[3];  /* unit, from a to b */
  double point_a[3]; /* on a's surface (world) */
  double point_b[3]; /* on b's surface (world) */
} testbed_contact_result;

/* One pair for the batch entry point. */
typedef struct testbed_pair {
  const testbed_shape* a;
  const testbed_shape* b;
} testbed_pair;

/* The functions, as pointer types (the testbed looks them up by these names). */
typedef unsigned long (*testbed_collider_abi_version_fn)(void);
typedef int (*testbed_collide_fn)(const testbed_shape* a, const testbed_shape* b);
typedef int (*testbed_collide_batch_fn)(const testbed_pair* pairs, unsigned long count, int* answers);
typedef const char* (*testbed_collider_name_fn)(void);
typedef int (*testbed_contact_fn)(const testbed_shape* a, const testbed_shape* b, testbed_contact_result* out);

#ifdef __cplusplus
}
#endif

/* Write this once in your plug-in's source: it defines testbed_collider_abi_version(). */
#define TESTBED_COLLIDER_PLUGIN_VERSION \
  TESTBED_PLUGIN_EXPORT unsigned long testbed_collider_abi_version(void) { return TESTBED_COLLIDER_ABI_VERSION; }

#endif /* TESTBED_COLLIDER_PLUGIN_H */
