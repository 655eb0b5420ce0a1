// Contact manifolds of two boxes touching face to face (see contact.hpp and docs/collision.md,
// "Manifolds").
//
// With the contact normal n (a to b): the reference face is the box face whose outward normal is
// n (a face of a) or -n (a face of b), to within kFaceAlignment; the incident face is the other
// box's face whose outward normal is most opposed to it. Where the contact came from a face axis
// of the separating-axis test (contact_box.cpp), that face is the reference face and no search is
// made for it. The incident parallelogram is clipped (Sutherland-Hodgman) to the reference face's
// four side planes, |s_1|, |s_2| <= 1 in the face's oblique coordinates (so sheared boxes clip to
// their true parallelogram), the coordinates carried with each vertex; every clipped point below
// the reference plane is a contact point, its depth its distance below that plane, its partner its
// projection on the plane. More than four are reduced to the deepest and then, in turn, the one
// farthest from those kept.
#include "contact_box.hpp"
#include "fw/collision/contact.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <variant>

namespace fw::collision {
namespace {

constexpr double kFaceAlignment = 1e-9;  // 1 - cos: how close to a face normal n must be
/// The least signed squared cosine of a reference face's normal with n.
constexpr double kLeastScore = (1.0 - kFaceAlignment) * (1.0 - kFaceAlignment);

/// A box, its three face normals (unnormalised, normals[k] = e_{k+1} x e_{k+2}: a placed obb's
/// own, computed once when it was placed, or an aabb's) and dets[k] = normals[k] . e_k.
struct Box {
  WorldObb box;
  std::array<glm::dvec3, 3> normals{};
  glm::dvec3 dets{0.0};
};

std::optional<Box> boxOf(const PlacedCollider& c) {
  if (c.type() == ShapeType::Obb) {
    const PlacedObb& p = std::get<PlacedObb>(c.form());
    return Box{p.box, p.normals, p.dets};
  }
  if (c.type() != ShapeType::Aabb) return std::nullopt;
  Box b{asBox(std::get<WorldAabb>(c.form())), {}, {}};
  const glm::dvec3 h(b.box.halfEdges[0].x, b.box.halfEdges[1].y, b.box.halfEdges[2].z);
  b.normals = {glm::dvec3(h.y * h.z, 0, 0), glm::dvec3(0, h.z * h.x, 0), glm::dvec3(0, 0, h.x * h.y)};
  b.dets = glm::dvec3(h.x * h.y * h.z);
  return b;
}

/// +1 where x >= 0, else -1.
double signOf(double x) { return x < 0.0 ? -1.0 : 1.0; }

/// A box face: its axis k (-1: none), its side along +e_k (+1 or -1), and, from a search, the
/// signed squared cosine of its outward normal with the search direction.
struct Face {
  int k = -1;
  double side = 1.0;
  double score = -2.0;
};

/// The face of `b` whose outward normal is most along `direction`: the six faces compared by the
/// signed squares of their cosines (no root); the first axis wins a tie, the + side a zero.
Face faceAlong(const Box& b, const glm::dvec3& direction) {
  Face best;
  double bestAbs = -1.0;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3& m = b.normals[k];
    const double mm = glm::dot(m, m);
    if (!(mm > 0.0)) continue;
    const double d = signOf(b.dets[k]) * glm::dot(m, direction);  // along the +e_k face's outward normal
    const double score = d * std::abs(d) / mm;
    if (std::abs(score) > bestAbs) {
      bestAbs = std::abs(score);
      best = {k, signOf(score), std::abs(score)};
    }
  }
  return best;
}

/// The outward unit normal of the face.
glm::dvec3 unitNormal(const Box& b, const Face& f) {
  const glm::dvec3& m = b.normals[f.k];
  return (f.side * signOf(b.dets[f.k]) / std::sqrt(glm::dot(m, m))) * m;
}

/// The face's id: 2 k + (on the + side).
std::uint32_t faceId(const Face& f) { return static_cast<std::uint32_t>(2 * f.k + (f.side > 0.0)); }

/// A polygon vertex on the incident face: its oblique coordinates (s, t) on the reference face,
/// its height h above the reference plane, and its feature. No default values: the polygons'
/// unused slots are never read, and filling them would cost as much as the clipping.
struct Vertex {
  double s, t, h;
  std::uint32_t feature;
};

/// A polygon of up to 8 vertices.
struct Polygon {
  std::array<Vertex, 8> v;
  int n = 0;
};

/// `in` clipped (Sutherland-Hodgman) to side plane `plane` of the reference face into `out`:
/// 0: s <= 1, 1: s >= -1, 2: t <= 1, 3: t >= -1. A point cut from edge i gets feature
/// 16 + 4 plane + i.
void clip(const Polygon& in, std::uint32_t plane, Polygon& out) {
  std::array<double, 8> f;
  const double flip = (plane & 1u) != 0u ? -1.0 : 1.0;
  for (int i = 0; i < in.n; ++i) f[i] = flip * (plane < 2 ? in.v[i].s : in.v[i].t) - 1.0;
  out.n = 0;
  for (int i = 0; i < in.n; ++i) {
    const int j = i + 1 == in.n ? 0 : i + 1;
    const double fi = f[i], fj = f[j];
    if (fi <= 0.0 && out.n < 8) out.v[out.n++] = in.v[i];
    if (((fi < 0.0 && fj > 0.0) || (fi > 0.0 && fj < 0.0)) && out.n < 8) {
      const double t = fi / (fi - fj);
      const Vertex &a = in.v[i], &b = in.v[j];
      out.v[out.n++] = {a.s + t * (b.s - a.s), a.t + t * (b.t - a.t), a.h + t * (b.h - a.h),
                        16u + 4u * plane + static_cast<std::uint32_t>(i)};
    }
  }
}

/// Whether every vertex lies within the reference face's four side planes (nothing to clip).
bool inside(const Polygon& p) {
  bool in = true;
  for (int i = 0; i < p.n; ++i) in = in & (std::abs(p.v[i].s) <= 1.0) & (std::abs(p.v[i].t) <= 1.0);
  return in;
}

/// Up to four of the points: the deepest, then each time the one farthest (by pointB) from those kept.
void keepFour(std::array<ManifoldPoint, 8>& all, int n, Manifold& out) {
  std::array<bool, 8> taken{};
  for (int k = 0; k < std::min(n, 4); ++k) {
    int pick = -1;
    double score = -1.0;
    for (int i = 0; i < n; ++i) {
      if (taken[i]) continue;
      double s = all[i].depth;
      if (k > 0) {
        s = std::numeric_limits<double>::infinity();
        for (int j = 0; j < out.count; ++j) {
          const glm::dvec3 d = all[i].pointB - out.points[j].pointB;
          s = std::min(s, glm::dot(d, d));  // squared: the same order, no root
        }
      }
      if (s > score) {
        score = s;
        pick = i;
      }
    }
    taken[pick] = true;
    out.points[out.count++] = all[pick];
  }
}

/// The reference face of the contact of p and q (normal n, p to q; `axis` the contact's
/// separating axis, -1 unknown): on p or q, and its unit outward normal; false where no face of
/// either is within kFaceAlignment of n.
bool referenceFace(const Box& p, const Box& q, const glm::dvec3& n, int axis, bool& onP, Face& ref,
                   glm::dvec3& normal) {
  if (axis >= 0 && axis < 6) {
    // The normal is that face normal, normalised: the face along it (cosine 1) is the reference.
    onP = axis < 3;
    const Box& r = onP ? p : q;
    ref.k = onP ? axis : axis - 3;
    normal = onP ? n : -n;
    ref.side = signOf(glm::dot(r.normals[ref.k], normal)) * signOf(r.dets[ref.k]);
    return true;
  }
  const Face fp = faceAlong(p, n), fq = faceAlong(q, -n);
  onP = fp.score >= fq.score;
  ref = onP ? fp : fq;
  if (!(ref.score >= kLeastScore)) return false;  // an edge or vertex contact
  normal = unitNormal(onP ? p : q, ref);
  return true;
}

/// The face-to-face points of boxes p and q in contact c (p to q; `axis` as referenceFace), each
/// (on p, on q); 0 where they do not touch face to face.
int facePoints(const Box& p, const Box& q, const Contact& c, int axis, std::array<ManifoldPoint, 8>& out) {
  bool onP = true;
  Face ref;
  glm::dvec3 n{0.0};
  if (!referenceFace(p, q, c.normal, axis, onP, ref, n)) return 0;
  const Box &r = onP ? p : q, &incident = onP ? q : p;
  const Face inc = faceAlong(incident, -n);
  if (inc.k < 0) return 0;  // a box of rank 1 or 0 has no face: the contact's one point stands
  const int k = ref.k;
  const glm::dvec3 centre = r.box.centre + ref.side * r.box.halfEdges[k];
  const glm::dvec3 &u = r.box.halfEdges[(k + 1) % 3], &v = r.box.halfEdges[(k + 2) % 3];
  // Dual vectors in the face's plane: (x - centre) . du = the coordinate along u (and dv along v).
  const double uu = glm::dot(u, u), vv = glm::dot(v, v), uv = glm::dot(u, v), den = uu * vv - uv * uv;
  if (!(den > 0.0)) return 0;
  const double inverse = 1.0 / den;
  const glm::dvec3 du = (inverse * vv) * u - (inverse * uv) * v, dv = (inverse * uu) * v - (inverse * uv) * u;
  const glm::dvec3 ic = incident.box.centre + inc.side * incident.box.halfEdges[inc.k];
  const glm::dvec3 &iu = incident.box.halfEdges[(inc.k + 1) % 3], &iv = incident.box.halfEdges[(inc.k + 2) % 3];
  // The incident corners' coordinates, from those of its centre and half edges (all linear).
  const glm::dvec3 w = ic - centre;
  const glm::dvec3 cc(glm::dot(w, du), glm::dot(w, dv), glm::dot(w, n));
  const glm::dvec3 cu(glm::dot(iu, du), glm::dot(iu, dv), glm::dot(iu, n));
  const glm::dvec3 cv(glm::dot(iv, du), glm::dot(iv, dv), glm::dot(iv, n));
  std::array<Polygon, 2> buffers;
  Polygon* poly = &buffers[0];
  const double su[4] = {1, -1, -1, 1}, sv[4] = {1, 1, -1, -1};
  for (int i = 0; i < 4; ++i) {
    const glm::dvec3 x = cc + su[i] * cu + sv[i] * cv;
    poly->v[i] = {x.x, x.y, x.z, static_cast<std::uint32_t>(i)};
  }
  poly->n = 4;
  if (!inside(*poly)) {
    for (std::uint32_t plane = 0; plane < 4 && poly->n > 0; ++plane) {
      Polygon* next = poly == &buffers[0] ? &buffers[1] : &buffers[0];
      clip(*poly, plane, *next);
      poly = next;
    }
  }
  const std::uint32_t faces = faceId(ref) | (faceId(inc) << 3);
  int count = 0;
  for (int i = 0; i < poly->n; ++i) {
    const Vertex& x = poly->v[i];
    if (x.h > 0.0) continue;  // above the reference plane
    // A flat incident face (a zero half edge) repeats its corners: each point once.
    const glm::dvec3 onRef = centre + x.s * u + x.t * v, onInc = onRef + x.h * n;
    const auto repeated = [&](const ManifoldPoint& m) { return (onP ? m.pointB : m.pointA) == onInc; };
    if (std::any_of(out.begin(), out.begin() + count, repeated)) continue;
    out[count++] = {onP ? onRef : onInc, onP ? onInc : onRef, 0.0 - x.h, faces | (x.feature << 6)};
  }
  return count;
}

}  // namespace

Manifold contactManifold(const PlacedCollider& a, const PlacedCollider& b) {
  Manifold m;
  const std::optional<Box> boxA = boxOf(a), boxB = boxOf(b);
  BoxContact boxes;
  if (boxA && boxB) boxes = boxContactOf(a.form(), b.form());
  m.contact = boxes.contact ? *boxes.contact : contact(a, b);
  const Contact& c = m.contact;
  if (!c.overlap) return m;
  m.points[0] = {c.pointA, c.pointB, c.depth, 0};
  m.count = 1;
  if (!boxA || !boxB || !(c.depth > 0.0)) return m;
  // In the contact's canonical order (contact_box.cpp), so that contactManifold(b, a) is the mirror
  // of contactManifold(a, b) bit for bit and a tie between the two boxes' faces picks one face.
  std::array<ManifoldPoint, 8> all{};
  const int n = boxes.swapped ? facePoints(*boxB, *boxA, mirrored(c), boxes.axis, all)
                              : facePoints(*boxA, *boxB, c, boxes.axis, all);
  if (n == 0) return m;
  m.count = 0;
  keepFour(all, n, m);
  if (boxes.swapped) {
    for (int i = 0; i < m.count; ++i) std::swap(m.points[i].pointA, m.points[i].pointB);
  }
  return m;
}

}  // namespace fw::collision
