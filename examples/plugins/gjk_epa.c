/* gjk_epa.c - a contact plug-in (ABI version 2): textbook GJK and EPA, as a testbed plug-in.
 *
 * Every leaf shape is a convex CORE (a point, a segment or the 8 corners of a box) swept by a ball:
 *   point: the point, radius 0;  sphere: the centre, radius r * largest column;  capsule: the
 *   segment, radius r * largest column;  obb: the 8 world corners;  aabb: the 8 corners of the world
 *   bounds of the 8 world corners;  hull: its world points (the support scans them all);  cylinder:
 *   the world segment plus the (elliptic) world disk {s u + t v : s^2 + t^2 <= 1}, u and v the images
 *   of r e1, r e2 (e1, e2 orthonormal across the local axis), radius 0: its support in direction d
 *   is the segment's plus (u (u.d) + v (v.d)) / |(u.d, v.d)|. GJK and EPA take any support function;
 *   on the curved side EPA stops at its vertex limit with the best face so far.
 * With D = core A - core B (the Minkowski difference, given by its support function) and R = rA + rB:
 *   1. GJK (Gilbert, Johnson and Keerthi; the closest-point-on-simplex steps of Ericson's Real-Time
 *      Collision Detection, 5.1.5 and 9.5) finds the point v of D nearest the origin and the closest
 *      core points a, b (v = a - b). |v| > R: separated by |v| - R along (b - a) / |b - a|;
 *      0 < |v| <= R: overlapping by R - |v| along the same direction.
 *   2. The origin in D (the cores meet): EPA (van den Bergen's expanding polytope) grows a polytope
 *      inside D from GJK's final simplex (blown up to a tetrahedron first) until its face nearest the
 *      origin is a face of D: that face's distance p and outward normal n give depth R + p, normal n.
 *      A flat D (no tetrahedron fits: two segments, a point and a box face, ...) has p = 0 and its
 *      plane's normal.
 * A bvh answers with its deepest colliding leaf pair, else its nearest pair. Everything in double; the
 * tolerances are relative to the pair's largest coordinate, so the answer scales with the pair.
 *
 * Built with -DGJK_EPA_FLAW=1 (the normal reversed) or 2 (the depth 10% too deep) it is wrong on
 * purpose: tests/plugin checks that the testbed catches both.
 *
 * Build: cc -std=c99 -O2 -fPIC -shared -I<testbed>/include gjk_epa.c -o libgjk_epa.so -lm
 */
#include "testbed/collider_plugin.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

TESTBED_COLLIDER_PLUGIN_VERSION

TESTBED_PLUGIN_EXPORT const char* testbed_collider_name(void) { return "gjk_epa"; }
TESTBED_PLUGIN_EXPORT const char* testbed_collider_version(void) { return "1"; }

/* ---- vectors ---- */
typedef struct {
  double x, y, z;
} vec3;

static vec3 v3(double x, double y, double z) {
  vec3 v = {x, y, z};
  return v;
}
static vec3 add(vec3 a, vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static vec3 sub(vec3 a, vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static vec3 mul(vec3 a, double s) { return v3(a.x * s, a.y * s, a.z * s); }
static double dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static vec3 cross(vec3 a, vec3 b) { return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
static double len(vec3 a) { return sqrt(dot(a, a)); }
static double maxAbs(vec3 a) {
  double m = fabs(a.x);
  if (fabs(a.y) > m) m = fabs(a.y);
  if (fabs(a.z) > m) m = fabs(a.z);
  return m;
}

/* ---- shapes: leaves with composed matrices, and their cores ---- */
typedef struct {
  const testbed_shape* shape;
  double world[16]; /* column-major, composed from the root */
} leaf;

static void multiply(const double* a, const double* b, double* out) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      double s = 0.0;
      for (int k = 0; k < 4; ++k) s += a[4 * k + r] * b[4 * c + k];
      out[4 * c + r] = s;
    }
}

static vec3 transform(const double* m, double x, double y, double z) {
  return v3(m[0] * x + m[4] * y + m[8] * z + m[12], m[1] * x + m[5] * y + m[9] * z + m[13],
            m[2] * x + m[6] * y + m[10] * z + m[14]);
}

/* The leaves of a tree, with a list of nodes to visit instead of recursion (free() the result). */
static leaf* collectLeaves(const testbed_shape* root, unsigned long* count) {
  unsigned long cap = 16, n = 0, todoCount = 1, todoCap = 16;
  leaf* out = malloc(cap * sizeof(leaf));
  leaf* todo = malloc(todoCap * sizeof(leaf));
  todo[0].shape = root;
  for (int i = 0; i < 16; ++i) todo[0].world[i] = root->world[i];
  while (todoCount > 0) {
    leaf node = todo[--todoCount];
    if (node.shape->type != TESTBED_SHAPE_BVH) {
      if (n == cap) out = realloc(out, (cap *= 2) * sizeof(leaf));
      out[n++] = node;
      continue;
    }
    for (unsigned long i = 0; i < node.shape->child_count; ++i) {
      double child[16];
      if (todoCount == todoCap) todo = realloc(todo, (todoCap *= 2) * sizeof(leaf));
      for (int k = 0; k < 16; ++k) child[k] = node.shape->children[i].world[k];
      todo[todoCount].shape = &node.shape->children[i];
      multiply(node.world, child, todo[todoCount].world);
      ++todoCount;
    }
  }
  free(todo);
  *count = n;
  return out;
}

/* A core: up to 8 world vertices (its convex hull), or a hull's local points and world matrix,
 * and the ball radius around it. */
typedef struct {
  vec3 v[8];
  int n;
  double radius;
  const float* points; /* hull: point_count local points (n = 0); else null */
  unsigned long pointCount;
  const double* world;
  int disk; /* cylinder: v[0], v[1] are the axis ends and u, w the disk's axes */
  vec3 u, w;
} core;

static int hasCore(int type) {
  return (type >= TESTBED_SHAPE_POINT && type <= TESTBED_SHAPE_CAPSULE) || type == TESTBED_SHAPE_HULL ||
         type == TESTBED_SHAPE_CYLINDER;
}

/* The world image of the local direction d (the linear part of m). */
static vec3 turn(const double* m, vec3 d) {
  return v3(m[0] * d.x + m[4] * d.y + m[8] * d.z, m[1] * d.x + m[5] * d.y + m[9] * d.z,
            m[2] * d.x + m[6] * d.y + m[10] * d.z);
}

/* A cylinder's core: its world axis ends and the world images of r e1, r e2. */
static void cylinderCore(const float* p, const double* m, core* c) {
  const vec3 axis = v3((double)p[3] - p[0], (double)p[4] - p[1], (double)p[5] - p[2]);
  const double ax = fabs(axis.x), ay = fabs(axis.y), az = fabs(axis.z);
  const vec3 k = ax <= ay && ax <= az ? v3(1, 0, 0) : (ay <= az ? v3(0, 1, 0) : v3(0, 0, 1));
  vec3 e1 = cross(axis, k), e2;
  e1 = mul(e1, 1.0 / len(e1));
  e2 = cross(axis, e1);
  e2 = mul(e2, 1.0 / len(e2));
  c->n = 2;
  c->v[0] = transform(m, p[0], p[1], p[2]);
  c->v[1] = transform(m, p[3], p[4], p[5]);
  c->disk = 1;
  c->u = turn(m, mul(e1, p[6]));
  c->w = turn(m, mul(e2, p[6]));
}

static void makeCore(const leaf* l, core* c) {
  const float* p = l->shape->params;
  const double* m = l->world;
  double col = 0.0;
  for (int k = 0; k < 3; ++k) {
    double s = len(v3(m[4 * k], m[4 * k + 1], m[4 * k + 2]));
    if (s > col) col = s;
  }
  c->radius = 0.0;
  c->points = NULL;
  c->pointCount = 0;
  c->world = m;
  c->disk = 0;
  switch (l->shape->type) {
    case TESTBED_SHAPE_CYLINDER: cylinderCore(p, m, c); break;
    case TESTBED_SHAPE_HULL:
      c->n = 0;
      c->points = l->shape->points;
      c->pointCount = l->shape->point_count;
      break;
    case TESTBED_SHAPE_POINT:
      c->n = 1;
      c->v[0] = transform(m, p[0], p[1], p[2]);
      break;
    case TESTBED_SHAPE_SPHERE:
      c->n = 1;
      c->v[0] = transform(m, p[0], p[1], p[2]);
      c->radius = p[3] * col;
      break;
    case TESTBED_SHAPE_CAPSULE:
      c->n = 2;
      c->v[0] = transform(m, p[0], p[1], p[2]);
      c->v[1] = transform(m, p[3], p[4], p[5]);
      c->radius = p[6] * col;
      break;
    default: { /* aabb, obb */
      vec3 lo, hi;
      c->n = 8;
      for (int k = 0; k < 8; ++k)
        c->v[k] = transform(m, (k & 1) ? p[3] : p[0], (k & 2) ? p[4] : p[1], (k & 4) ? p[5] : p[2]);
      if (l->shape->type != TESTBED_SHAPE_AABB) break;
      lo = hi = c->v[0];
      for (int k = 1; k < 8; ++k) {
        lo = v3(fmin(lo.x, c->v[k].x), fmin(lo.y, c->v[k].y), fmin(lo.z, c->v[k].z));
        hi = v3(fmax(hi.x, c->v[k].x), fmax(hi.y, c->v[k].y), fmax(hi.z, c->v[k].z));
      }
      for (int k = 0; k < 8; ++k) c->v[k] = v3((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z);
    }
  }
}

/* A vertex of D with the core points it came from: w = a - b. */
typedef struct {
  vec3 w, a, b;
} vertex;

/* The hull's point k in the world. */
static vec3 hullPoint(const core* c, unsigned long k) {
  return transform(c->world, c->points[3 * k], c->points[3 * k + 1], c->points[3 * k + 2]);
}

static vec3 supportOf(const core* c, vec3 d) {
  int best = 0;
  if (c->points != NULL) {
    vec3 top = hullPoint(c, 0);
    for (unsigned long k = 1; k < c->pointCount; ++k) {
      const vec3 q = hullPoint(c, k);
      if (dot(q, d) > dot(top, d)) top = q;
    }
    return top;
  }
  for (int k = 1; k < c->n; ++k)
    if (dot(c->v[k], d) > dot(c->v[best], d)) best = k;
  if (c->disk) {
    const double su = dot(c->u, d), sw = dot(c->w, d), h = sqrt(su * su + sw * sw);
    if (h > 0.0) return add(c->v[best], add(mul(c->u, su / h), mul(c->w, sw / h)));
  }
  return c->v[best];
}

/* The support point of D = A - B in direction d. */
static vertex support(const core* a, const core* b, vec3 d) {
  vertex s;
  s.a = supportOf(a, d);
  s.b = supportOf(b, mul(d, -1.0));
  s.w = sub(s.a, s.b);
  return s;
}

/* ---- GJK: the point of D nearest the origin ---- */
typedef struct {
  vertex p[4];
  double l[4]; /* barycentric weights of the nearest point */
  int n;
} simplex;

/* Keeps the vertices of weight > 0 (in order). */
static void reduce(simplex* s) {
  int k = 0;
  for (int i = 0; i < s->n; ++i)
    if (s->l[i] > 0.0) {
      s->p[k] = s->p[i];
      s->l[k++] = s->l[i];
    }
  s->n = k;
}

/* Weights of the point of segment (i, j) of s nearest the origin, into l (others 0). */
static void nearestOnSegment(const simplex* s, int i, int j, double* l) {
  vec3 a = s->p[i].w, ab = sub(s->p[j].w, a);
  double t = dot(ab, ab) > 0.0 ? -dot(a, ab) / dot(ab, ab) : 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  for (int k = 0; k < 4; ++k) l[k] = 0.0;
  l[i] = 1.0 - t;
  l[j] = t;
}

static vec3 pointOf(const simplex* s, const double* l) {
  vec3 p = v3(0, 0, 0);
  for (int k = 0; k < s->n; ++k) p = add(p, mul(s->p[k].w, l[k]));
  return p;
}

/* Weights of the point of triangle (i, j, k) nearest the origin (Ericson 5.1.5 with p = 0). */
static void nearestOnTriangle(const simplex* s, int i, int j, int k, double* l) {
  vec3 a = s->p[i].w, b = s->p[j].w, c = s->p[k].w, ab = sub(b, a), ac = sub(c, a);
  double d1 = -dot(ab, a), d2 = -dot(ac, a), d3 = -dot(ab, b), d4 = -dot(ac, b), d5 = -dot(ab, c), d6 = -dot(ac, c);
  double va = d3 * d6 - d5 * d4, vb = d5 * d2 - d1 * d6, vc = d1 * d4 - d3 * d2;
  for (int q = 0; q < 4; ++q) l[q] = 0.0;
  if (d1 <= 0 && d2 <= 0) {
    l[i] = 1;
  } else if (d3 >= 0 && d4 <= d3) {
    l[j] = 1;
  } else if (d6 >= 0 && d5 <= d6) {
    l[k] = 1;
  } else if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    nearestOnSegment(s, i, j, l);
  } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    nearestOnSegment(s, i, k, l);
  } else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    nearestOnSegment(s, j, k, l);
  } else if (va + vb + vc > 0) {
    l[i] = va / (va + vb + vc);
    l[j] = vb / (va + vb + vc);
    l[k] = vc / (va + vb + vc);
  } else { /* a flat triangle: its nearest edge */
    double e[3][4], best = INFINITY;
    const int pick[3][2] = {{i, j}, {i, k}, {j, k}};
    for (int q = 0; q < 3; ++q) {
      nearestOnSegment(s, pick[q][0], pick[q][1], e[q]);
      vec3 p = pointOf(s, e[q]);
      if (dot(p, p) < best) {
        best = dot(p, p);
        memcpy(l, e[q], sizeof e[q]);
      }
    }
  }
}

/* The nearest point of the simplex to the origin; the simplex reduced to the vertices it needs.
 * Returns 1 when the origin is inside a tetrahedron. */
static int nearest(simplex* s) {
  double l[4] = {1, 0, 0, 0};
  if (s->n == 2) nearestOnSegment(s, 0, 1, l);
  if (s->n == 3) nearestOnTriangle(s, 0, 1, 2, l);
  if (s->n == 4) {
    /* Inside when on the inner side of every face (signed volumes) of a tetrahedron that is not
     * flat; else the nearest point of its four faces (all of them: near-flat signs are unsure). */
    const int face[4][4] = {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}};
    const vec3 o = s->p[0].w;
    const double volume = dot(cross(sub(s->p[1].w, o), sub(s->p[2].w, o)), sub(s->p[3].w, o));
    double best = INFINITY, size = 0.0;
    int inside = 1;
    for (int k = 1; k < 4; ++k) size = fmax(size, len(sub(s->p[k].w, o)));
    for (int f = 0; f < 4; ++f) {
      vec3 a = s->p[face[f][0]].w, n = cross(sub(s->p[face[f][1]].w, a), sub(s->p[face[f][2]].w, a));
      if (dot(n, sub(s->p[face[f][3]].w, a)) * -dot(n, a) <= 0.0) inside = 0;
      double e[4];
      nearestOnTriangle(s, face[f][0], face[f][1], face[f][2], e);
      vec3 p = pointOf(s, e);
      if (dot(p, p) < best) {
        best = dot(p, p);
        memcpy(l, e, sizeof e);
      }
    }
    if (inside && fabs(volume) > 1e-9 * size * size * size) {
      for (int k = 0; k < 4; ++k) s->l[k] = 0.25;
      return 1;
    }
  }
  memcpy(s->l, l, sizeof l);
  reduce(s);
  return 0;
}

/* GJK on D. Returns 1 when the cores meet (s then holds a simplex containing the origin, up to the
 * tolerance), else 0 with v the nearest point and s its simplex. */
static int gjk(const core* a, const core* b, double scale, simplex* s, vec3* v) {
  s->n = 1;
  s->p[0] = support(a, b, v3(1, 0, 0));
  s->l[0] = 1;
  *v = s->p[0].w;
  for (int iter = 0; iter < 64; ++iter) {
    const double vv = dot(*v, *v);
    if (vv <= (1e-13 * scale) * (1e-13 * scale)) return 1;
    vertex w = support(a, b, mul(*v, -1.0));
    /* No support point nearer than |v| by more than rounding: v is the nearest point. */
    if (vv - dot(*v, w.w) <= fmax(1e-12 * vv, 1e-14 * scale * sqrt(vv))) return 0;
    const simplex before = *s;
    s->p[s->n++] = w;
    if (nearest(s)) return 1;
    const vec3 next = pointOf(s, s->l);
    if (dot(next, next) >= vv) { /* no progress (rounding): keep the better simplex */
      *s = before;
      return 0;
    }
    *v = next;
  }
  return 0;
}

/* ---- EPA: the face of D nearest the origin ---- */
#define EPA_VERTICES 1024
#define EPA_FACES 4096

typedef struct {
  int v[3];
  vec3 n;      /* outward unit normal */
  double dist; /* n . vertex */
} face;

typedef struct {
  vertex vert[EPA_VERTICES];
  face faces[EPA_FACES];
  int nv, nf;
  vec3 inside; /* a point inside the polytope: the first tetrahedron's centroid */
} polytope;

/* Adds face (i, j, k), turned to face away from `inside`; 0 when it is too thin to have a normal. */
static int addFace(polytope* p, int i, int j, int k) {
  vec3 a = p->vert[i].w, n = cross(sub(p->vert[j].w, a), sub(p->vert[k].w, a));
  double l = len(n);
  if (p->nf == EPA_FACES || !(l > 0.0)) return 0;
  n = mul(n, 1.0 / l);
  if (dot(n, sub(a, p->inside)) < 0.0) {
    int t = j;
    j = k;
    k = t;
    n = mul(n, -1.0);
  }
  face* f = &p->faces[p->nf++];
  f->v[0] = i;
  f->v[1] = j;
  f->v[2] = k;
  f->n = n;
  f->dist = dot(n, a);
  return 1;
}

/* Grows GJK's simplex to a tetrahedron of D (adding support points off its span). Returns 0 when D
 * is flat: then *flat is a unit normal of the plane (or line, or point) D lies in. */
static int blowUp(const core* a, const core* b, double scale, simplex* s, vec3* flat) {
  const vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const double eps = 1e-10 * scale;
  while (s->n < 4) {
    vec3 dirs[6];
    int nd = 0, grown = 0;
    if (s->n == 1) {
      for (int k = 0; k < 3; ++k) {
        dirs[nd++] = axes[k];
        dirs[nd++] = mul(axes[k], -1.0);
      }
    } else if (s->n == 2) {
      vec3 u = sub(s->p[1].w, s->p[0].w);
      for (int k = 0; k < 3; ++k) {
        vec3 d = cross(u, axes[k]);
        if (len(d) > 0.0) {
          dirs[nd++] = d;
          dirs[nd++] = mul(d, -1.0);
        }
      }
    } else {
      vec3 n = cross(sub(s->p[1].w, s->p[0].w), sub(s->p[2].w, s->p[0].w));
      dirs[nd++] = n;
      dirs[nd++] = mul(n, -1.0);
    }
    for (int k = 0; k < nd && !grown; ++k) {
      vertex w = support(a, b, dirs[k]);
      vec3 off = sub(w.w, s->p[0].w);
      /* How far w is off the span of the simplex, measured along the direction. */
      double d = dot(off, dirs[k]) / len(dirs[k]);
      if (d > eps) {
        s->p[s->n++] = w;
        grown = 1;
      }
    }
    if (!grown) {
      /* A normal of the flat: the triangle's, a perpendicular of the segment, any for a point. */
      vec3 n = s->n > 1 && nd > 0 && len(dirs[0]) > 0.0 ? dirs[0] : axes[0];
      *flat = mul(n, 1.0 / len(n));
      return 0;
    }
  }
  return 1;
}

/* The horizon edge list: an edge seen twice (from two removed faces) is dropped. */
static void toggleEdge(int (*edges)[2], int* ne, int i, int j) {
  for (int e = 0; e < *ne; ++e)
    if (edges[e][0] == j && edges[e][1] == i) {
      edges[e][0] = edges[*ne - 1][0];
      edges[e][1] = edges[*ne - 1][1];
      --*ne;
      return;
    }
  edges[*ne][0] = i;
  edges[*ne][1] = j;
  ++*ne;
}

/* EPA from a tetrahedron containing the origin: the nearest face of D (index into p->faces). */
static int epa(const core* a, const core* b, double scale, polytope* p) {
  static int edges[3 * EPA_FACES][2];
  for (int iter = 0; iter < 200; ++iter) {
    int best = 0, ne = 0;
    for (int f = 1; f < p->nf; ++f)
      if (p->faces[f].dist < p->faces[best].dist) best = f;
    face nearestFace = p->faces[best];
    vertex w = support(a, b, nearestFace.n);
    if (dot(w.w, nearestFace.n) - nearestFace.dist <= 1e-12 * scale || p->nv == EPA_VERTICES) return best;
    int added = p->nv++;
    p->vert[added] = w;
    /* Remove every face w sees; the edges left alone form the horizon. */
    for (int f = 0; f < p->nf;) {
      face* q = &p->faces[f];
      if (dot(q->n, sub(w.w, p->vert[q->v[0]].w)) > 1e-14 * scale) {
        for (int e = 0; e < 3; ++e) toggleEdge(edges, &ne, q->v[e], q->v[(e + 1) % 3]);
        *q = p->faces[--p->nf];
      } else {
        ++f;
      }
    }
    for (int e = 0; e < ne; ++e) (void)addFace(p, edges[e][0], edges[e][1], added);
    if (p->nf == 0) { /* cannot happen with exact arithmetic; keep the face found */
      p->faces[0] = nearestFace;
      p->nf = 1;
      return 0;
    }
  }
  int best = 0;
  for (int f = 1; f < p->nf; ++f)
    if (p->faces[f].dist < p->faces[best].dist) best = f;
  return best;
}

/* ---- one leaf pair ---- */
typedef struct {
  int collides;
  double separation; /* distance, or minus the depth */
  vec3 normal, pa, pb;
} result;

/* Weights of the projection of the origin on triangle (a, b, c). */
static void barycentric(vec3 p, vec3 a, vec3 b, vec3 c, double* l) {
  vec3 v0 = sub(b, a), v1 = sub(c, a), v2 = sub(p, a);
  double d00 = dot(v0, v0), d01 = dot(v0, v1), d11 = dot(v1, v1), d20 = dot(v2, v0), d21 = dot(v2, v1);
  double den = d00 * d11 - d01 * d01;
  l[1] = den != 0.0 ? (d11 * d20 - d01 * d21) / den : 0.0;
  l[2] = den != 0.0 ? (d00 * d21 - d01 * d20) / den : 0.0;
  l[0] = 1.0 - l[1] - l[2];
}

/* A leaf pair's answer from the core points sum(l[k] * (a_k, b_k)) of n vertices, the unit normal
 * and the signed separation: the points moved out to the surfaces by the radii. */
static result answer(const vertex* p, const double* l, int n, vec3 normal, double separation, const core* a,
                     const core* b) {
  result r;
  vec3 ca = v3(0, 0, 0), cb = v3(0, 0, 0);
  for (int k = 0; k < n; ++k) {
    ca = add(ca, mul(p[k].a, l[k]));
    cb = add(cb, mul(p[k].b, l[k]));
  }
  r.collides = separation <= 0.0;
  r.separation = separation;
  r.normal = normal;
  r.pa = add(ca, mul(normal, a->radius));
  r.pb = sub(cb, mul(normal, b->radius));
  return r;
}

/* The cores meet: the depth of the cores by EPA (0 for a flat D), plus the radii. */
static result penetration(const core* a, const core* b, double scale, simplex* s) {
  static polytope p;
  vec3 flat;
  const double R = a->radius + b->radius;
  const simplex found = *s; /* GJK's simplex and its weights of the point nearest the origin */
  /* D flat, holding the origin: the core points GJK met at (a - b = 0), depth R along the flat's normal. */
  if (!blowUp(a, b, scale, s, &flat)) return answer(found.p, found.l, found.n, flat, -R, a, b);
  p.nv = 4;
  p.nf = 0;
  p.inside = v3(0, 0, 0);
  for (int k = 0; k < 4; ++k) {
    p.vert[k] = s->p[k];
    p.inside = add(p.inside, mul(s->p[k].w, 0.25));
  }
  (void)addFace(&p, 0, 1, 2);
  (void)addFace(&p, 0, 1, 3);
  (void)addFace(&p, 0, 2, 3);
  (void)addFace(&p, 1, 2, 3);
  const face f = p.faces[epa(a, b, scale, &p)];
  const vertex v[3] = {p.vert[f.v[0]], p.vert[f.v[1]], p.vert[f.v[2]]};
  double l[3];
  const double depth = f.dist > 0.0 ? f.dist : 0.0;
  barycentric(mul(f.n, depth), v[0].w, v[1].w, v[2].w, l);
  return answer(v, l, 3, f.n, -(depth + R), a, b);
}

static result leafContact(const leaf* la, const leaf* lb) {
  core a, b;
  simplex s;
  vec3 v;
  double scale = 1e-300;
  makeCore(la, &a);
  makeCore(lb, &b);
  for (int k = 0; k < a.n; ++k) scale = fmax(scale, maxAbs(a.v[k]));
  for (int k = 0; k < b.n; ++k) scale = fmax(scale, maxAbs(b.v[k]));
  for (unsigned long k = 0; k < a.pointCount; ++k) scale = fmax(scale, maxAbs(hullPoint(&a, k)));
  for (unsigned long k = 0; k < b.pointCount; ++k) scale = fmax(scale, maxAbs(hullPoint(&b, k)));
  scale = fmax(scale, fmax(a.radius, b.radius));
  if (a.disk) scale = fmax(scale, maxAbs(a.v[0]) + len(a.u) + len(a.w));
  if (b.disk) scale = fmax(scale, maxAbs(b.v[0]) + len(b.u) + len(b.w));
  if (gjk(&a, &b, scale, &s, &v)) return penetration(&a, &b, scale, &s);
  const double d = len(v); /* v = a - b: the normal a -> b is -v / |v| */
  return answer(s.p, s.l, s.n, mul(v, -1.0 / d), d - (a.radius + b.radius), &a, &b);
}

static int allSupported(const leaf* l, unsigned long n) {
  for (unsigned long i = 0; i < n; ++i)
    if (!hasCore(l[i].shape->type) || (l[i].shape->type == TESTBED_SHAPE_HULL && l[i].shape->point_count == 0))
      return 0;
  return 1;
}

static void put(double* out, vec3 v) {
  out[0] = v.x;
  out[1] = v.y;
  out[2] = v.z;
}

/* A fixed order of two shapes (type, then params, then matrix; the bytes of the numbers), so that
 * (a, b) and (b, a) are computed the same way: float GJK and EPA are not symmetric near touching. */
static int before(const testbed_shape* x, const testbed_shape* y) {
  int k;
  if (x->type != y->type) return x->type < y->type;
  if ((k = memcmp(x->params, y->params, sizeof x->params)) != 0) return k < 0;
  if ((k = memcmp(x->world, y->world, sizeof x->world)) != 0) return k < 0;
  if (x->point_count != y->point_count) return x->point_count < y->point_count;
  if (x->point_count > 0 && (k = memcmp(x->points, y->points, 3 * x->point_count * sizeof(float))) != 0) return k < 0;
  return x->child_count < y->child_count;
}

static int contactInOrder(const testbed_shape* a, const testbed_shape* b, testbed_contact_result* out) {
  unsigned long na, nb;
  leaf* la = collectLeaves(a, &na);
  leaf* lb = collectLeaves(b, &nb);
  int answer = TESTBED_COLLIDE_UNSUPPORTED;
  if (allSupported(la, na) && allSupported(lb, nb)) {
    /* The deepest colliding leaf pair, else the nearest one. */
    result best;
    best.collides = 0;
    best.separation = INFINITY;
    best.normal = v3(1, 0, 0);
    best.pa = best.pb = v3(0, 0, 0);
    for (unsigned long i = 0; i < na; ++i)
      for (unsigned long j = 0; j < nb; ++j) {
        result r = leafContact(&la[i], &lb[j]);
        if (r.separation < best.separation) best = r;
      }
#if GJK_EPA_FLAW == 1
    if (best.collides) best.normal = mul(best.normal, -1.0);
#elif GJK_EPA_FLAW == 2
    if (best.collides) best.separation *= 1.1;
#endif
    answer = best.collides;
    out->depth = best.collides ? -best.separation : 0.0;
    out->distance = best.collides ? 0.0 : best.separation;
    put(out->normal, best.normal);
    put(out->point_a, best.pa);
    put(out->point_b, best.pb);
  }
  free(la);
  free(lb);
  return answer;
}

TESTBED_PLUGIN_EXPORT int testbed_contact(const testbed_shape* a, const testbed_shape* b, testbed_contact_result* out) {
  if (!before(b, a)) return contactInOrder(a, b, out);
  /* The mirror of (b, a): the normal reversed, the points swapped. */
  const int answer = contactInOrder(b, a, out);
  for (int k = 0; k < 3; ++k) {
    const double t = out->point_a[k];
    out->point_a[k] = out->point_b[k];
    out->point_b[k] = t;
    out->normal[k] = -out->normal[k];
  }
  return answer;
}

TESTBED_PLUGIN_EXPORT int testbed_collide(const testbed_shape* a, const testbed_shape* b) {
  testbed_contact_result r;
  return testbed_contact(a, b, &r);
}
