// The robust pair tests: exact shapes in double precision, correct outside the band.
#include "fw/collision/pair_tests.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>

namespace fw::collision {

ConvexHull toHull(const WorldPoint& s) {
  ConvexHull h;
  h.points[0] = s.position;
  h.count = 1;
  return h;
}

ConvexHull toHull(const WorldSphere& s) {
  ConvexHull h;
  h.points[0] = s.centre;
  h.count = 1;
  h.radius = s.radius;
  return h;
}

ConvexHull toHull(const WorldAabb& s) {
  ConvexHull h;
  for (int k = 0; k < 8; ++k) {
    h.points[k] = {(k & 1) ? s.max.x : s.min.x, (k & 2) ? s.max.y : s.min.y, (k & 4) ? s.max.z : s.min.z};
  }
  h.count = 8;
  return h;
}

ConvexHull toHull(const WorldObb& s) {
  ConvexHull h;
  h.points = s.corners();
  h.count = 8;
  return h;
}

ConvexHull toHull(const WorldCapsule& s) {
  ConvexHull h;
  h.points[0] = s.p1;
  h.points[1] = s.p2;
  h.count = 2;
  h.radius = s.radius;
  return h;
}

ConvexHull toHull(const PlacedHull& s) {
  ConvexHull h;
  h.many = s.hull->vertices;
  return h;
}

ConvexHull toHull(const WorldCylinder& s) {
  ConvexHull h;
  h.points[0] = s.p1;
  h.points[1] = s.p2;
  h.count = 2;
  h.diskU = s.u;
  h.diskV = s.v;
  return h;
}

// Closed intervals overlap on x, y and z.
bool intersects(const WorldAabb& a, const WorldAabb& b) {
  return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y && a.min.z <= b.max.z &&
         b.min.z <= a.max.z;
}

// min <= p <= max on each axis.
bool intersects(const WorldPoint& p, const WorldAabb& b) {
  return glm::all(glm::lessThanEqual(b.min, p.position)) && glm::all(glm::lessThanEqual(p.position, b.max));
}

// The closest point of an axis-aligned box to c is clamp(c, min, max); collide iff it lies within r.
bool intersects(const WorldSphere& s, const WorldAabb& b) {
  const glm::dvec3 q = glm::clamp(s.centre, b.min, b.max);
  const glm::dvec3 d = s.centre - q;
  return glm::dot(d, d) <= s.radius * s.radius;
}

// |c1 - c2| <= r1 + r2, squared.
bool intersects(const WorldSphere& a, const WorldSphere& b) {
  const glm::dvec3 d = a.centre - b.centre;
  const double r = a.radius + b.radius;
  return glm::dot(d, d) <= r * r;
}

namespace {

double norm1(const glm::dvec3& v) { return std::abs(v.x) + std::abs(v.y) + std::abs(v.z); }

/// sin^2 of the angle between u and v is at least 1e-6 (and neither is zero).
bool wellConditioned(const glm::dvec3& u, const glm::dvec3& v, const glm::dvec3& cross) {
  return glm::dot(cross, cross) >= 1e-6 * glm::dot(u, u) * glm::dot(v, v) && glm::dot(cross, cross) > 0.0;
}

constexpr double kSafeMax = 0x1p100;  // magnitudes for which every intermediate stays in range
constexpr double kSafeMin = 0x1p-100;
constexpr int kRescale = 2;

/// The SAT of intersects(WorldObb, WorldObb); nullopt-like -1 when it cannot decide an overlap.
/// Returns 0 (separated, certain), 1 (overlap, all axes well-conditioned), -1 (ask GJK), kRescale
/// (magnitudes outside the safe range: scale first).
int satParallelepipeds(const WorldObb& a, const WorldObb& b) {
  const glm::dvec3 t = b.centre - a.centre;
  const std::array<glm::dvec3, 3>& e = a.halfEdges;
  const std::array<glm::dvec3, 3>& f = b.halfEdges;
  // Magnitude of every projected quantity, for the rounding bound of a separation.
  const double size = norm1(t) + norm1(e[0]) + norm1(e[1]) + norm1(e[2]) + norm1(f[0]) + norm1(f[1]) + norm1(f[2]) +
                      norm1(a.centre) + norm1(b.centre);
  // Products below reach six lengths (sqrt(|n|^2 |e|^2)): safe for sizes in [2^-100, 2^100] only.
  if (!(size <= kSafeMax) || (size < kSafeMin && size > 0.0)) return kRescale;
  bool decisive = true;
  auto separates = [&](const glm::dvec3& axis) {
    const double ra = std::abs(glm::dot(e[0], axis)) + std::abs(glm::dot(e[1], axis)) + std::abs(glm::dot(e[2], axis));
    const double rb = std::abs(glm::dot(f[0], axis)) + std::abs(glm::dot(f[1], axis)) + std::abs(glm::dot(f[2], axis));
    return std::abs(glm::dot(t, axis)) - (ra + rb) > 1e-12 * size * norm1(axis);
  };
  // The face normals of a, then of b (the cross product of a face's two edges).
  for (const std::array<glm::dvec3, 3>* edges : {&e, &f}) {
    const std::array<glm::dvec3, 3>& g = *edges;
    for (int i = 0; i < 3; ++i) {
      const glm::dvec3& u = g[(i + 1) % 3];
      const glm::dvec3& v = g[(i + 2) % 3];
      const glm::dvec3 n = glm::cross(u, v);
      if (separates(n)) return 0;
      decisive = decisive && wellConditioned(u, v, n) &&
                 std::abs(glm::dot(n, g[i])) >= 1e-3 * std::sqrt(glm::dot(n, n) * glm::dot(g[i], g[i]));
    }
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const glm::dvec3 n = glm::cross(e[i], f[j]);
      if (separates(n)) return 0;
      decisive = decisive && wellConditioned(e[i], f[j], n);
    }
  }
  return decisive ? 1 : -1;
}

/// The box scaled by s (a power of two: exact, unless a coordinate falls below 2^-1022 * s).
WorldObb scaledBox(const WorldObb& box, double s) {
  WorldObb out{box.centre * s, {box.halfEdges[0] * s, box.halfEdges[1] * s, box.halfEdges[2] * s}};
  return out;
}

/// Largest |coordinate| of the two boxes' centres and half edges.
double maxMagnitude(const WorldObb& a, const WorldObb& b) {
  double m = 0.0;
  for (const WorldObb* box : {&a, &b}) {
    for (const glm::dvec3& v : {box->centre, box->halfEdges[0], box->halfEdges[1], box->halfEdges[2]}) {
      m = std::max({m, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    }
  }
  return m;
}

}  // namespace

namespace {

/// The general parallelepiped test (any boxes, any finite magnitudes): the SAT on explicit cross
/// products with an exact power-of-two rescale, GJK where it cannot decide. The fallback of the
/// fast paths below.
bool generalObbTest(const WorldObb& a, const WorldObb& b) {
  int sat = satParallelepipeds(a, b);
  if (sat == kRescale) {
    // World coordinates far outside [2^-100, 2^100] (finite floats reach ~1e77 and ~1e-76): the
    // verdict is invariant under an exact power-of-two scale that brings the largest to [1, 2).
    const double m = maxMagnitude(a, b);
    if (m > 0.0 && std::isfinite(m)) {
      const double s = std::ldexp(1.0, -std::ilogb(m));
      const WorldObb as = scaledBox(a, s), bs = scaledBox(b, s);
      sat = satParallelepipeds(as, bs);
      if (sat == 0 || sat == 1) return sat == 1;
      return hullsWithin(toHull(as), toHull(bs));
    }
    sat = -1;
  }
  if (sat >= 0) return sat == 1;
  return hullsWithin(toHull(a), toHull(b));
}

}  // namespace

// ---- the fast paths: placed boxes -------------------------------------------------------------
//
// Notation: box A has centre a, half edges e_i, face normals n_i = e_{i+1} x e_{i+2}; box B has b,
// f_j, m_j; t = b - a; det = n_i . e_i (the same for every i). Both boxes are zonotopes, so their
// Minkowski difference M = {t + sum s_i e_i - sum r_j f_j : |s_i|, |r_j| <= 1} is one too, and the
// boxes meet iff 0 is in M iff no facet normal of M separates: |t.L| > sum_i |e_i.L| + sum_j |f_j.L|
// for L among n_i, m_j and the nine e_i x f_j (Gottschalk's 15 axes, valid for any parallelepiped).
//
// Everything comes from 24 dot products instead of 15 x 7:
//   T_i = n_i . t,  R_ij = n_i . f_j,  U_j = m_j . t,  S_ij = e_i . m_j;
//   face n_i:  |T_i| > |det_i| + sum_j |R_ij|          (n_i . e_k = 0 for k != i)
//   face m_j:  |U_j| > |detB_j| + sum_i |S_ij|
//   e_i x f_j (i1 = i+1, i2 = i+2, j1 = j+1, j2 = j+2 mod 3), from t = sum_k (T_k / det) e_k:
//     det (L.t) = T_i2 R_i1j - T_i1 R_i2j,   L.e_i1 = -R_i2j,  L.e_i2 = R_i1j,
//     L.f_j1 = S_ij2,  L.f_j2 = -S_ij1;   so, multiplied by |det|:
//     |T_i2 R_i1j - T_i1 R_i2j| > |det| (|R_i1j| + |R_i2j| + |S_ij1| + |S_ij2|).
// No division, no normalisation (each test is homogeneous in its axis), and shear costs nothing.
//
// Rounding: with u = 2^-53, a = max |e_i|_1, b = max |f_j|_1, D = |t|_1, every computed T, R, S, U,
// det is within 7u of the same expression in absolute values (|n_i|_1 <= a^2, ...). Summing the
// worst cases (see the constants below, rounded up about 40%) bounds the error of each side's
// difference, so "difference > bound" proves that the exact axis separates and "difference <
// -bound" proves that it does not. Magnitudes are kept in [2^-150, 2^150] (else the general test,
// which rescales), so no product of six lengths overflows and underflow adds less than 2^-1070.
//
// Near-parallel edges: when e_i and f_j are (nearly) parallel, L = e_i x f_j is (nearly) zero and
// neither verdict can be proven on it. Then f_j (or e_i, the shorter one) is replaced by its
// projection on the other's line: M contains the merged zonotope M' shrunk by r = |e_i x f_j| /
// max(|e_i|, |f_j|) (support functions: h_M >= h_M' - r), and M''s facet normals are among the other
// axes. So 0 is in M when every other axis shows an overlap margin of at least 2 sum r in its own
// length units. Only if that fails (or a face axis is itself undecided) does GJK run.
namespace {

constexpr double kU = 0x1p-53;
constexpr double kFastMax = 0x1p150;
constexpr double kFastMin = 0x1p-150;

/// A verdict of the fast SAT: certain either way, undecided on some axis (the near-parallel stage
/// follows), or out of its magnitude range (the general test follows).
/// True when |d| > reach, proven despite the rounding of d.d and reach^2: bounding spheres apart.
bool fartherThan(const glm::dvec3& d, double reach) {
  return glm::dot(d, d) * (1.0 - 8.0 * kU) > reach * reach * (1.0 + 8.0 * kU);
}

enum class Sat : std::uint8_t { Separated, Overlap, Undecided, OutOfRange };

/// The 15 computed axis differences (|t.L| - radii, scaled as above) and their rounding bounds, kept
/// for the near-parallel stage: 0-2 faces of A, 3-5 faces of B, 6 + 3i + j the cross axis e_i x f_j.
struct AxisMargins {
  std::array<double, 15> value{};
  std::array<double, 15> bound{};
  std::array<glm::dvec3, 3> normalsA{}, normalsB{};  // n_i, m_j
  double det = 0.0;                                  // n_0 . e_0
  [[nodiscard]] bool overlaps(int k) const { return value[k] < -bound[k]; }
};

/// Upper bound on |x| where x is known to within `err` of the computed `v`.
double upper(double v, double err) { return std::abs(v) + err; }

double maxNorm1(const std::array<glm::dvec3, 3>& v) { return std::max({norm1(v[0]), norm1(v[1]), norm1(v[2])}); }

/// The near-parallel stage (see above): undecided cross axes merged away, every other axis must
/// clear twice the summed shrink radius. Only called when no axis separated and some is undecided.
Sat nearParallel(const WorldObb& A, const WorldObb& B, const AxisMargins& m) {
  const std::array<glm::dvec3, 3>& n = m.normalsA;
  const std::array<glm::dvec3, 3>& mB = m.normalsB;
  const double det = m.det;
  const auto& e = A.halfEdges;
  const auto& f = B.halfEdges;
  const double a = maxNorm1(e), b = maxNorm1(f);
  std::array<double, 9> crossLength{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      crossLength[3 * i + j] = upper(glm::length(glm::cross(e[i], f[j])) * (1.0 + 4.0 * kU), 3.0 * kU * a * b);
    }
  }
  // Undecided axes: faces cannot be merged away; cross axes must form a matching (each edge merged
  // at most once).
  double shrink = 0.0;
  int usedA = 0, usedB = 0;
  for (int k = 0; k < 15; ++k) {
    if (m.overlaps(k)) continue;
    if (k < 6) return Sat::Undecided;
    const int i = (k - 6) / 3, j = (k - 6) % 3;
    if ((usedA >> i) & 1 || (usedB >> j) & 1) return Sat::Undecided;
    usedA |= 1 << i;
    usedB |= 1 << j;
    const double longer = std::max(glm::length(e[i]), glm::length(f[j])) * (1.0 - 4.0 * kU);
    if (!(longer > 0.0)) return Sat::Undecided;
    shrink += crossLength[3 * i + j] / longer * (1.0 + 4.0 * kU);
  }
  const double need = 2.0 * shrink * (1.0 + 1e-9);
  const double absDet = upper(det, 8.0 * kU * a * a * a);
  for (int k = 0; k < 15; ++k) {
    if (!m.overlaps(k)) continue;  // merged away
    double axisLength = 0.0;
    if (k < 3)
      axisLength = upper(glm::length(n[k]) * (1.0 + 4.0 * kU), 3.0 * kU * a * a);
    else if (k < 6)
      axisLength = upper(glm::length(mB[k - 3]) * (1.0 + 4.0 * kU), 3.0 * kU * b * b);
    else
      axisLength = absDet * crossLength[k - 6];
    if (-m.value[k] - m.bound[k] < need * axisLength) return Sat::Undecided;
  }
  return Sat::Overlap;
}

/// The SAT of two boxes in A's face frame (see above). Quantities are computed as the tests need
/// them, so that the most frequent separations (on A's faces) cost one cross and five dot products.
/// With `record` (the second pass of an undecided pair) every axis's value and bound are kept.
Sat fastSat(const PlacedObb& PA, const PlacedObb& PB, AxisMargins* record) {
  const WorldObb& A = PA.box;
  const WorldObb& B = PB.box;
  const auto& e = A.halfEdges;
  const auto& f = B.halfEdges;
  const double a = PA.edgeScale, b = PB.edgeScale;
  const glm::dvec3 t = B.centre - A.centre;
  const double D = norm1(t);
  if (!(a >= kFastMin && a <= kFastMax && b >= kFastMin && b <= kFastMax && D <= kFastMax) ||
      (D < kFastMin && D != 0.0)) {
    return Sat::OutOfRange;
  }
  // The bounding spheres first: pairs that are far apart need no axis at all.
  if (fartherThan(t, PA.radius + PB.radius)) return Sat::Separated;
  bool sure = true;
  auto axis = [&](int k, double value, double bound) {
    if (record != nullptr) {
      record->value[k] = value;
      record->bound[k] = bound;
    }
    sure = sure && value < -bound;
    return value > bound;
  };
  // Faces of A (most separations of random pairs end here).
  const std::array<glm::dvec3, 3>& n = PA.normals;
  std::array<double, 3> T;  // uninitialised: every entry is written before it is read
  std::array<std::array<double, 3>, 3> R;
  const double boundA = 16.0 * kU * a * a * (D + a + 3.0 * b);
  for (int i = 0; i < 3; ++i) {
    T[i] = glm::dot(n[i], t);
    for (int j = 0; j < 3; ++j) R[i][j] = glm::dot(n[i], f[j]);
    const double radii = std::abs(PA.dets[i]) + std::abs(R[i][0]) + std::abs(R[i][1]) + std::abs(R[i][2]);
    if (axis(i, std::abs(T[i]) - radii, boundA)) return Sat::Separated;
  }
  // Faces of B.
  const std::array<glm::dvec3, 3>& m = PB.normals;
  std::array<std::array<double, 3>, 3> S;
  const double boundB = 16.0 * kU * b * b * (D + b + 3.0 * a);
  for (int j = 0; j < 3; ++j) {
    const double U = glm::dot(m[j], t);
    for (int i = 0; i < 3; ++i) S[i][j] = glm::dot(e[i], m[j]);
    const double radii = std::abs(PB.dets[j]) + std::abs(S[0][j]) + std::abs(S[1][j]) + std::abs(S[2][j]);
    if (axis(3 + j, std::abs(U) - radii, boundB)) return Sat::Separated;
  }
  // The nine cross axes, scaled by |det|.
  const double det = PA.dets[0];
  const double absDet = std::abs(det);
  const double boundX = 48.0 * kU * a * a * a * a * b * (D + a + b);
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double x = T[i2] * R[i1][j] - T[i1] * R[i2][j];
      const double y = absDet * (std::abs(R[i1][j]) + std::abs(R[i2][j]) + std::abs(S[i][j1]) + std::abs(S[i][j2]));
      if (axis(6 + 3 * i + j, std::abs(x) - y, boundX)) return Sat::Separated;
    }
  }
  if (sure) return Sat::Overlap;
  if (record != nullptr) {
    record->normalsA = n;
    record->normalsB = m;
    record->det = det;
  }
  return Sat::Undecided;
}

}  // namespace

PlacedObb prepare(const WorldObb& box) {
  PlacedObb p;
  p.box = box;
  const auto& e = box.halfEdges;
  for (int i = 0; i < 3; ++i) {
    p.normals[i] = glm::cross(e[(i + 1) % 3], e[(i + 2) % 3]);
    p.dets[i] = glm::dot(p.normals[i], e[i]);
  }
  p.edgeScale = maxNorm1(e);
  // The corners are centre +- e0 +- e1 +- e2: four distances up to sign; padded for rounding.
  double corner2 = 0.0;
  for (const double s1 : {-1.0, 1.0}) {
    for (const double s2 : {-1.0, 1.0}) {
      const glm::dvec3 c = e[0] + s1 * e[1] + s2 * e[2];
      corner2 = std::max(corner2, glm::dot(c, c));
    }
  }
  p.radius = std::sqrt(corner2) * (1.0 + 8.0 * kU) + 8.0 * kU * p.edgeScale;
  return p;
}

ConvexHull toHull(const PlacedObb& s) { return toHull(s.box); }

bool intersects(const WorldObb& a, const WorldObb& b) { return intersects(prepare(a), prepare(b)); }

bool intersects(const PlacedObb& pa, const PlacedObb& pb) {
  const WorldObb& a = pa.box;
  const WorldObb& b = pb.box;
  Sat sat = fastSat(pa, pb, nullptr);
  if (sat == Sat::Undecided) {
    // Rare: the same pass again, keeping every axis, for the near-parallel stage.
    AxisMargins margins;
    (void)fastSat(pa, pb, &margins);
    sat = nearParallel(a, b, margins);
  }
  switch (sat) {
    case Sat::Separated: return false;
    case Sat::Overlap: return true;
    case Sat::Undecided:
    case Sat::OutOfRange: break;
  }
  return generalObbTest(a, b);
}

// An aabb against a box: first the box's world bounds against the aabb (the aabb's own face axes):
// on axis k the box spans c_k +- ext_k, ext_k = sum_i |e_ik|, so c_k - ext_k > max_k (or c_k +
// ext_k < min_k) proves a separation; the computed difference is within 4u (|c_k| + ext_k +
// |max_k|) of the exact one (two roundings of ext_k, two subtractions). Then the SAT of the aabb
// as a box.
bool intersects(const WorldAabb& a, const PlacedObb& b) {
  const WorldObb& box = b.box;
  for (int k = 0; k < 3; ++k) {
    const double ext = std::abs(box.halfEdges[0][k]) + std::abs(box.halfEdges[1][k]) + std::abs(box.halfEdges[2][k]);
    const double c = box.centre[k];
    const double above = (c - ext) - a.max[k], below = a.min[k] - (c + ext);
    if (std::max(above, below) > 8.0 * kU * (std::abs(c) + ext + std::max(std::abs(a.max[k]), std::abs(a.min[k]))))
      return false;
  }
  return intersects(prepare(asBox(a)), b);
}

bool intersects(const WorldAabb& a, const WorldObb& b) { return intersects(a, prepare(b)); }

// Sphere (centre c, radius r) against box A. With p = c - a and T_i = n_i . p (= det * the edge
// coordinate of c): the box lies in the slab |n_i . x| <= |det_i|, so (|T_i| - |det_i|) / |n_i| > r
// proves a separation; the point q = a + sum_i clamp(T_i / det_i, -1, 1) e_i lies in the box, so
// |c - q| <= r proves an overlap, and with v = c - q, v . p - sum_i |v . e_i| > r |v| (c beyond the
// box's support plane normal to v) a separation (for orthogonal edges q is the closest point and
// these bounds meet up to rounding); GJK decides what falls between.
bool intersects(const WorldSphere& s, const WorldObb& box) { return intersects(s, prepare(box)); }

bool intersects(const WorldSphere& s, const PlacedObb& placed) {
  const WorldObb& box = placed.box;
  const auto& e = box.halfEdges;
  const double a = placed.edgeScale;
  const glm::dvec3 p = s.centre - box.centre;
  const double P = norm1(p);
  const double r = s.radius;
  if (a >= kFastMin && a <= kFastMax && P <= kFastMax && r <= kFastMax && (P >= kFastMin || P == 0.0)) {
    if (fartherThan(p, placed.radius + r)) return false;  // bounding spheres first
    const double boundT = 10.0 * kU * a * a * (P + a);    // |T_i| - |det_i|, both rounded
    bool inside = true;
    bool clampSafe = true;
    std::array<double, 3> T{};
    for (int i = 0; i < 3; ++i) {
      const glm::dvec3& n = placed.normals[i];
      T[i] = glm::dot(n, p);
      const double det = placed.dets[i];
      const double slack = std::abs(T[i]) - std::abs(det) - boundT;
      // slack > r |n|, compared squared (both sides positive); |n| padded for its rounding.
      const double nLength2 = glm::dot(n, n) * (1.0 + 8.0 * kU) + 8.0 * kU * a * a * a * a;
      if (slack > 0.0 && slack * slack * (1.0 - 4.0 * kU) > r * r * nLength2) return false;
      inside = inside && slack < -2.0 * boundT;
      clampSafe = clampSafe && std::abs(det) > boundT;
    }
    if (inside) return true;
    if (clampSafe) {
      // The divisions only now, past every slab: q is within 4u (|a|_1 + 3a) of the box point
      // a + sum coefficient_i e_i (exact coefficients).
      glm::dvec3 q = box.centre;
      for (int i = 0; i < 3; ++i) q += std::clamp(T[i] / placed.dets[i], -1.0, 1.0) * e[i];
      const double slop = 8.0 * kU * (norm1(box.centre) + norm1(s.centre) + 3.0 * a);
      const glm::dvec3 v = s.centre - q;
      const double length = glm::length(v);
      if (length * (1.0 + 4.0 * kU) + slop <= r * (1.0 - 4.0 * kU)) return true;
      // The box's support plane normal to v (through q when q is the closest point): separated when
      // c lies beyond it by more than r |v|. Valid for any v; the bound covers the rounding of p and
      // of every product (within 8u |v|_1 (P + 3a + r)), and |v|_1 >= 2^-300 keeps it above underflow.
      const double reach = std::abs(glm::dot(v, e[0])) + std::abs(glm::dot(v, e[1])) + std::abs(glm::dot(v, e[2]));
      const double v1 = norm1(v);
      if (v1 >= 0x1p-300 && glm::dot(v, p) - reach - r * length > 16.0 * kU * v1 * (P + 3.0 * a + r)) return false;
    }
  }
  return hullsWithin(toHull(s), toHull(box));
}

bool intersects(const WorldPoint& p, const WorldObb& box) { return intersects(WorldSphere{p.position, 0.0}, box); }

bool intersects(const WorldPoint& p, const PlacedObb& box) { return intersects(WorldSphere{p.position, 0.0}, box); }

namespace {

/// A point of the box: a + sum_i c_i e_i with c_i = clamp(n_i . (y - a) / det_i, -1, 1) (0 where
/// det_i is zero). Any such coefficients give a point of the box; for orthogonal edges these give
/// the closest point to y.
glm::dvec3 clampedBoxPoint(const PlacedObb& box, const glm::dvec3& y) {
  glm::dvec3 x = box.box.centre;
  for (int i = 0; i < 3; ++i) {
    const double c = glm::dot(box.normals[i], y - box.box.centre) / box.dets[i];
    if (std::isfinite(c)) x += std::clamp(c, -1.0, 1.0) * box.box.halfEdges[i];
  }
  return x;
}

/// The closest point of the segment p1-p2 to x.
glm::dvec3 closestOnSegment(const WorldCapsule& s, const glm::dvec3& x) {
  const glm::dvec3 d = s.p2 - s.p1;
  const double dd = glm::dot(d, d);
  const double t = dd > 0.0 ? std::clamp(glm::dot(x - s.p1, d) / dd, 0.0, 1.0) : 0.0;
  return s.p1 + t * d;
}

}  // namespace

// Capsule (segment p1-p2, radius r) against box A: a few alternating projections give a box point
// x and a segment point y (the closest pair when they converge, exactly so for orthogonal edges).
// |y - x| <= r proves an overlap (x is in the box, y on the segment, up to rounding bounded below);
// with v = y - x, the planes v.z = max over the box and v.z = min over the segment (support
// functions: v.a + sum |v.e_i| and min(v.p1, v.p2), exact for any parallelepiped) are apart by
// gap / |v|, so gap > r |v| proves a separation. GJK decides what falls between.
bool intersects(const PlacedObb& box, const WorldCapsule& s) {
  const double a = box.edgeScale;
  const double M = std::max({norm1(box.box.centre) + 3.0 * a, norm1(s.p1), norm1(s.p2)});
  if (a >= kFastMin && a <= kFastMax && M <= kFastMax && s.radius <= kFastMax) {
    glm::dvec3 y = (s.p1 + s.p2) * 0.5;
    glm::dvec3 x = clampedBoxPoint(box, y);
    for (int k = 0; k < 4; ++k) {
      y = closestOnSegment(s, x);
      x = clampedBoxPoint(box, y);
    }
    const glm::dvec3 v = y - x;
    // x and y are within 8u M of exact box and segment points (a few products and sums each).
    const double slop = 16.0 * kU * M;
    if (glm::length(v) * (1.0 + 4.0 * kU) + slop <= s.radius * (1.0 - 4.0 * kU)) return true;
    const double boxSupport = glm::dot(v, box.box.centre) + std::abs(glm::dot(v, box.box.halfEdges[0])) +
                              std::abs(glm::dot(v, box.box.halfEdges[1])) + std::abs(glm::dot(v, box.box.halfEdges[2]));
    const double segmentLow = std::min(glm::dot(v, s.p1), glm::dot(v, s.p2));
    const double gap = segmentLow - boxSupport - 16.0 * kU * norm1(v) * M;
    if (gap > 0.0 && gap * gap * (1.0 - 8.0 * kU) > s.radius * s.radius * glm::dot(v, v) * (1.0 + 8.0 * kU))
      return false;
  }
  return hullsWithin(toHull(box), toHull(s));
}

bool intersects(const WorldAabb& a, const WorldCapsule& s) { return intersects(prepare(asBox(a)), s); }

}  // namespace fw::collision
