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
#include <optional>
#include <variant>

namespace fw::collision {
namespace {

constexpr double kFaceAlignment = 1e-9;  // 1 - cos: how close to a face normal n must be
/// The least signed squared cosine of a reference face's normal with n.
constexpr double kLeastScore = (1.0 - kFaceAlignment) * (1.0 - kFaceAlignment);

/// An aabb's box data (no default values: filled by boxOf() before any use).
struct BoxData {
  glm::dvec3 centre;
  std::array<glm::dvec3, 3> edges, normals;
  glm::dvec3 dets;
};

/// A box where its data are (a placed obb's own, its normals computed once when it was placed, or
/// an aabb's in a BoxData): no copy per call.
struct Box {
  const glm::dvec3* c = nullptr;
  const std::array<glm::dvec3, 3>* edges = nullptr;
  const std::array<glm::dvec3, 3>* normals = nullptr;  // normals[k] = e_{k+1} x e_{k+2}, unnormalised
  const glm::dvec3* dets = nullptr;                    // dets[k] = normals[k] . e_k

  [[nodiscard]] const glm::dvec3& centre() const { return *c; }                  ///< the centre
  [[nodiscard]] const glm::dvec3& edge(int k) const { return (*edges)[k]; }      ///< half edge e_k
  [[nodiscard]] const glm::dvec3& normal(int k) const { return (*normals)[k]; }  ///< e_{k+1} x e_{k+2}
  [[nodiscard]] double det(int k) const { return (*dets)[k]; }                   ///< normal(k) . e_k
};

/// The box of an obb or aabb collider (an aabb's data in `storage`); nullopt for other shapes.
std::optional<Box> boxOf(const PlacedCollider& c, BoxData& storage) {
  if (c.type() == ShapeType::Obb) {
    const PlacedObb& p = std::get<PlacedObb>(c.form());
    return Box{&p.box.centre, &p.box.halfEdges, &p.normals, &p.dets};
  }
  if (c.type() != ShapeType::Aabb) return std::nullopt;
  const WorldAabb& a = std::get<WorldAabb>(c.form());
  storage.centre = (a.min + a.max) * 0.5;  // as asBox()
  const glm::dvec3 h = (a.max - a.min) * 0.5;
  storage.edges = {glm::dvec3(h.x, 0, 0), glm::dvec3(0, h.y, 0), glm::dvec3(0, 0, h.z)};
  storage.normals = {glm::dvec3(h.y * h.z, 0, 0), glm::dvec3(0, h.z * h.x, 0), glm::dvec3(0, 0, h.x * h.y)};
  storage.dets = glm::dvec3(h.x * h.y * h.z);
  return Box{&storage.centre, &storage.edges, &storage.normals, &storage.dets};
}

/// +1 where x >= 0, else -1.
double signOf(double x) { return x < 0.0 ? -1.0 : 1.0; }

/// A box face: its axis k (-1: none), its side along +e_k (+1 or -1), and, from a search along a
/// direction, d = the direction's dot product with the face's outward (unnormalised) normal and
/// mm = that normal's squared length.
struct Face {
  int k = -1;
  double side = 1.0;
  double d = 0.0, mm = 1.0;

  /// The signed squared cosine of the face's outward normal with the search direction.
  [[nodiscard]] double score() const { return k < 0 ? -2.0 : d * std::abs(d) / mm; }
};

/// The face of `b` whose outward normal is most along `direction`: the six faces compared by the
/// squares of their cosines, cross-multiplied (no root, no division); the first axis wins a tie,
/// the + side a zero.
Face faceAlong(const Box& b, const glm::dvec3& direction) {
  Face best;
  best.d = 0.0;
  best.mm = 0.0;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3& m = b.normal(k);
    const double mm = glm::dot(m, m);
    const double d = glm::dot(m, direction);  // along m, the +e_k face's normal up to sign(det)
    const bool better = (mm > 0.0) & ((d * d * best.mm > best.d * best.d * mm) | (best.k < 0));
    // Selected by conditional moves: random pairs make the comparison unpredictable.
    best.k = better ? k : best.k;
    best.side = better ? std::copysign(1.0, d) * std::copysign(1.0, b.det(k)) : best.side;
    best.d = better ? std::abs(d) : best.d;
    best.mm = better ? mm : best.mm;
  }
  return best;
}

/// The outward unit normal of the face.
glm::dvec3 unitNormal(const Box& b, const Face& f) {
  const glm::dvec3& m = b.normal(f.k);
  return (f.side * signOf(b.det(f.k)) / std::sqrt(glm::dot(m, m))) * m;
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

/// A polygon of up to 8 vertices (one slot more, written and not counted by clip()).
struct Polygon {
  std::array<Vertex, 9> v;
  int n = 0;
};

/// `poly` clipped (Sutherland-Hodgman) to side plane `plane` of the reference face, 0: s <= 1,
/// 1: s >= -1, 2: t <= 1, 3: t >= -1, through `spare`; a point cut from edge i gets feature
/// 16 + 4 plane + i. A plane that no vertex crosses leaves the polygon as it is; otherwise no
/// branch on the vertices' sides (random pairs make each one a coin toss): each candidate is
/// written and counted by its condition.
void clip(Polygon*& poly, Polygon*& spare, std::uint32_t plane) {
  const Polygon& in = *poly;
  std::array<double, 8> f;
  const double flip = (plane & 1u) != 0u ? -1.0 : 1.0;
  bool outside = false;
  for (int i = 0; i < in.n; ++i) {
    f[i] = flip * (plane < 2 ? in.v[i].s : in.v[i].t) - 1.0;
    outside = outside | (f[i] > 0.0);
  }
  if (!outside) return;
  Polygon& out = *spare;
  int n = 0;
  for (int i = 0; i < in.n; ++i) {
    const int j = i + 1 == in.n ? 0 : i + 1;
    const double fi = f[i], fj = f[j];
    out.v[n] = in.v[i];
    n = std::min(n + static_cast<int>(fi <= 0.0), 8);
    const bool cut = (fi < 0.0 && fj > 0.0) || (fi > 0.0 && fj < 0.0);
    const double den = fi - fj;
    const double t = fi / (den != 0.0 ? den : 1.0);  // used only where cut (then den != 0): no branch
    const Vertex &a = in.v[i], &b = in.v[j];
    out.v[n] = {a.s + t * (b.s - a.s), a.t + t * (b.t - a.t), a.h + t * (b.h - a.h),
                16u + 4u * plane + static_cast<std::uint32_t>(i)};
    n = std::min(n + static_cast<int>(cut), 8);
  }
  out.n = n;
  std::swap(poly, spare);
}

/// A candidate point of the manifold (no default values: written before it is read).
struct Candidate {
  glm::dvec3 pointA, pointB;
  double depth;
  std::uint32_t feature;
};

/// Up to four of the points: the deepest, then each time the one farthest (by pointB) from those
/// kept (the first of equals). Each point's squared distance to the kept ones is updated as each is
/// kept, and the choices are made by conditional moves.
void keepFour(const std::array<Candidate, 8>& all, int n, Manifold& out) {
  std::array<double, 8> score;  // the depth, then the squared distance to the nearest kept point; -1: kept
  for (int i = 0; i < n; ++i) score[i] = all[i].depth;
  for (int k = 0; k < std::min(n, 4); ++k) {
    int pick = 0;
    double best = -1.0;
    for (int i = 0; i < n; ++i) {
      const bool better = score[i] > best;
      pick = better ? i : pick;
      best = better ? score[i] : best;
    }
    const Candidate& q = all[pick];
    out.points[out.count++] = {q.pointA, q.pointB, q.depth, q.feature};
    for (int i = 0; i < n; ++i) {
      const glm::dvec3 d = all[i].pointB - q.pointB;
      const double d2 = glm::dot(d, d);  // squared: the same order, no root
      score[i] = k == 0 ? d2 : std::min(score[i], d2);
    }
    score[pick] = -1.0;  // kept: min() keeps it at -1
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
    ref.side = signOf(glm::dot(r.normal(ref.k), normal)) * signOf(r.det(ref.k));
    return true;
  }
  const Face fp = faceAlong(p, n), fq = faceAlong(q, -n);
  const double sp = fp.score(), sq = fq.score();
  onP = sp >= sq;
  ref = onP ? fp : fq;
  if (!(std::max(sp, sq) >= kLeastScore)) return false;  // an edge or vertex contact
  normal = unitNormal(onP ? p : q, ref);
  return true;
}

/// The face-to-face points of boxes p and q in contact c (p to q; `axis` as referenceFace), each
/// (on p, on q); 0 where they do not touch face to face.
int facePoints(const Box& p, const Box& q, const Contact& c, int axis, std::array<Candidate, 8>& out) {
  bool onP = true;
  Face ref;
  glm::dvec3 n{0.0};
  if (!referenceFace(p, q, c.normal, axis, onP, ref, n)) return 0;
  const Box &r = onP ? p : q, &incident = onP ? q : p;
  const Face inc = faceAlong(incident, -n);
  if (inc.k < 0) return 0;  // a box of rank 1 or 0 has no face: the contact's one point stands
  const int k = ref.k;
  const glm::dvec3 centre = r.centre() + ref.side * r.edge(k);
  const glm::dvec3 &u = r.edge((k + 1) % 3), &v = r.edge((k + 2) % 3);
  // Dual vectors in the face's plane: (x - centre) . du = the coordinate along u (and dv along v).
  const double uu = glm::dot(u, u), vv = glm::dot(v, v), uv = glm::dot(u, v), den = uu * vv - uv * uv;
  if (!(den > 0.0)) return 0;
  const double inverse = 1.0 / den;
  const glm::dvec3 du = (inverse * vv) * u - (inverse * uv) * v, dv = (inverse * uu) * v - (inverse * uv) * u;
  const glm::dvec3 ic = incident.centre() + inc.side * incident.edge(inc.k);
  const glm::dvec3 &iu = incident.edge((inc.k + 1) % 3), &iv = incident.edge((inc.k + 2) % 3);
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
  Polygon* spare = &buffers[1];
  for (std::uint32_t plane = 0; plane < 4; ++plane) clip(poly, spare, plane);
  const std::uint32_t faces = faceId(ref) | (faceId(inc) << 3);
  // A flat incident face (a zero half edge) repeats its corners: each point once.
  const bool flat = !(glm::dot(iu, iu) > 0.0) || !(glm::dot(iv, iv) > 0.0);
  int count = 0;
  for (int i = 0; i < poly->n; ++i) {
    const Vertex& x = poly->v[i];
    const glm::dvec3 onRef = centre + x.s * u + x.t * v, onInc = onRef + x.h * n;
    bool keep = !(x.h > 0.0);  // on or below the reference plane
    if (flat) {
      keep = keep && std::none_of(out.begin(), out.begin() + count,
                                  [&](const Candidate& m) { return (onP ? m.pointB : m.pointA) == onInc; });
    }
    out[count] = {onP ? onRef : onInc, onP ? onInc : onRef, 0.0 - x.h, faces | (x.feature << 6)};
    count += static_cast<int>(keep);
  }
  return count;
}

/// The manifold of a and b (boxA, boxB their boxes where both are boxes) given boxContactOf's
/// answer `boxes` (none: the contact comes from contact()).
Manifold manifoldOf(const PlacedCollider& a, const PlacedCollider& b, const std::optional<Box>& boxA,
                    const std::optional<Box>& boxB, const BoxContact& boxes) {
  Manifold m;
  m.contact = boxes.contact ? *boxes.contact : contact(a, b);
  const Contact& c = m.contact;
  if (!c.overlap) return m;
  m.points[0] = {c.pointA, c.pointB, c.depth, 0};
  m.count = 1;
  if (!boxA || !boxB || !(c.depth > 0.0)) return m;
  // In the contact's canonical order (contact_box.cpp), so that contactManifold(b, a) is the mirror
  // of contactManifold(a, b) bit for bit and a tie between the two boxes' faces picks one face.
  std::array<Candidate, 8> all;
  const int n = boxes.swapped ? facePoints(*boxB, *boxA, mirrored(c), boxes.axis, all)
                              : facePoints(*boxA, *boxB, c, boxes.axis, all);
  if (n == 0) return m;
  // The region's deepest point is the contact's: where it is not (a flat or rank-one box whose
  // face or side planes lose the contact's place), the contact's one point stands.
  double deepest = 0.0;
  for (int i = 0; i < n; ++i) deepest = std::max(deepest, all[i].depth);
  const double slack = 1e-9 * (c.depth + glm::length(c.pointA) + glm::length(c.pointB));
  if (!(deepest >= c.depth - slack)) return m;
  m.count = 0;
  if (n <= 4) {
    for (int i = 0; i < n; ++i) m.points[i] = {all[i].pointA, all[i].pointB, all[i].depth, all[i].feature};
    m.count = n;
  } else {
    keepFour(all, n, m);
  }
  if (boxes.swapped) {
    for (int i = 0; i < m.count; ++i) std::swap(m.points[i].pointA, m.points[i].pointB);
  }
  return m;
}

}  // namespace

Manifold contactManifold(const PlacedCollider& a, const PlacedCollider& b) {
  BoxData storageA, storageB;
  const std::optional<Box> boxA = boxOf(a, storageA), boxB = boxOf(b, storageB);
  return manifoldOf(a, b, boxA, boxB, boxA && boxB ? boxContactOf(a.form(), b.form()) : BoxContact{});
}

std::optional<Manifold> penetrationManifold(const PlacedCollider& a, const PlacedCollider& b) {
  BoxData storageA, storageB;
  const std::optional<Box> boxA = boxOf(a, storageA), boxB = boxOf(b, storageB);
  // Two boxes ask the verdict first (as penetration()): it stops at the first separating axis.
  if (boxA && boxB && !collides(a, b)) return std::nullopt;
  Manifold m = manifoldOf(a, b, boxA, boxB, boxA && boxB ? boxContactOf(a.form(), b.form()) : BoxContact{});
  if (!m.contact.overlap) return std::nullopt;
  return m;
}

}  // namespace fw::collision
