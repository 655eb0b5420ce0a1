// Contact manifolds of two boxes touching face to face (see contact.hpp and docs/collision.md,
// "Manifolds").
//
// With the contact normal n (a to b): the reference face is the box face whose outward normal is
// n (a face of a) or -n (a face of b), to within kFaceAlignment; the incident face is the other
// box's face whose outward normal is most opposed to it. The incident parallelogram is clipped
// (Sutherland-Hodgman) to the reference face's four side planes, |s_1|, |s_2| <= 1 in the face's
// oblique coordinates (so sheared boxes clip to their true parallelogram); every clipped point
// below the reference plane is a contact point, its depth its distance below that plane, its
// partner its projection on the plane. More than four are reduced to the deepest and then, in
// turn, the one farthest from those kept.
#include "fw/collision/contact.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <variant>

namespace fw::collision {
namespace {

constexpr double kFaceAlignment = 1e-9;  // 1 - cos: how close to a face normal n must be

/// A box face: its centre, its two half-edge vectors, its unit outward normal, and its id
/// (2 * axis + (outward sign > 0)).
struct Face {
  glm::dvec3 centre{0.0};
  glm::dvec3 u{0.0}, v{0.0};
  glm::dvec3 normal{0.0};
  std::uint32_t id = 0;
};

/// A box and its three face normals (unnormalised, normals[k] = e_{k+1} x e_{k+2}): a placed obb's
/// own, computed once when it was placed, or an aabb's.
struct Box {
  WorldObb box;
  std::array<glm::dvec3, 3> normals{};
};

std::optional<Box> boxOf(const PlacedCollider& c) {
  if (c.type() == ShapeType::Obb) {
    const PlacedObb& p = std::get<PlacedObb>(c.form());
    return Box{p.box, p.normals};
  }
  if (c.type() != ShapeType::Aabb) return std::nullopt;
  Box b{asBox(std::get<WorldAabb>(c.form())), {}};
  for (int k = 0; k < 3; ++k) b.normals[k] = glm::cross(b.box.halfEdges[(k + 1) % 3], b.box.halfEdges[(k + 2) % 3]);
  return b;
}

/// The face of `box` whose outward normal is most along `direction` (unit), and that alignment.
/// The six faces are compared by the signed squares of their cosines (no root but the winner's).
std::pair<Face, double> faceAlong(const Box& b, const glm::dvec3& direction) {
  const WorldObb& box = b.box;
  int bestK = -1;
  double bestSign = 1.0, bestScore = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3& m = b.normals[k];
    const double mm = glm::dot(m, m);
    if (!(mm > 0.0)) continue;
    const double outward = glm::dot(m, box.halfEdges[k]) < 0.0 ? -1.0 : 1.0;  // m's sign on the +e_k side
    const double d = outward * glm::dot(m, direction);
    const double score = d * std::abs(d) / mm;  // sign(cos) cos^2 of the +e_k face; the -e_k face has -score
    for (const double sign : {1.0, -1.0}) {
      if (sign * score > bestScore) {
        bestScore = sign * score;
        bestK = k;
        bestSign = sign * outward;
      }
    }
  }
  if (bestK < 0) return {Face{}, -2.0};
  const int k = bestK;
  const glm::dvec3 normal = bestSign * b.normals[k] / std::sqrt(glm::dot(b.normals[k], b.normals[k]));
  const double side = bestSign * (glm::dot(b.normals[k], box.halfEdges[k]) < 0.0 ? -1.0 : 1.0);
  const Face face{box.centre + side * box.halfEdges[k], box.halfEdges[(k + 1) % 3], box.halfEdges[(k + 2) % 3], normal,
                  static_cast<std::uint32_t>(2 * k + (side > 0.0))};
  return {face, glm::dot(normal, direction)};
}

/// The polygon clipped to f(x) <= 1, f linear (Sutherland-Hodgman), each point with its feature.
struct Polygon {
  std::array<glm::dvec3, 8> p{};
  std::array<std::uint32_t, 8> feature{};
  int n = 0;
};

Polygon clip(const Polygon& in, const glm::dvec3& dual, const glm::dvec3& centre, std::uint32_t plane) {
  Polygon out;
  for (int i = 0; i < in.n; ++i) {
    const int j = (i + 1) % in.n;
    const double fi = glm::dot(in.p[i] - centre, dual) - 1.0, fj = glm::dot(in.p[j] - centre, dual) - 1.0;
    if (fi <= 0.0 && out.n < 8) {
      out.p[out.n] = in.p[i];
      out.feature[out.n++] = in.feature[i];
    }
    if (((fi < 0.0 && fj > 0.0) || (fi > 0.0 && fj < 0.0)) && out.n < 8) {
      const double t = fi / (fi - fj);
      out.p[out.n] = in.p[i] + t * (in.p[j] - in.p[i]);
      out.feature[out.n++] = 16u + 4u * plane + static_cast<std::uint32_t>(i);  // edge i cut by side plane
    }
  }
  return out;
}

/// Up to four of the points: the deepest, then each time the one farthest from those kept.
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

/// The face-to-face manifold of boxes ra (reference) and ib (incident); `n` the unit normal out of
/// the reference box. Points come back as (on the reference box, on the incident box).
int faceManifold(const Face& ref, const Box& incident, const glm::dvec3& n, std::array<ManifoldPoint, 8>& out) {
  const auto [inc, alignment] = faceAlong(incident, -n);
  if (alignment < -1.5) return 0;  // a box of rank 1 or 0 has no face: the contact's one point stands
  Polygon poly;
  const double su[4] = {1, -1, -1, 1}, sv[4] = {1, 1, -1, -1};
  for (int i = 0; i < 4; ++i) {
    poly.p[i] = inc.centre + su[i] * inc.u + sv[i] * inc.v;
    poly.feature[i] = static_cast<std::uint32_t>(i);
  }
  poly.n = 4;
  // Dual vectors: (x - centre) . du = the coordinate along ref.u (and dv along ref.v).
  const glm::dvec3 cu = glm::cross(ref.v, n), cv = glm::cross(ref.u, n);
  const glm::dvec3 du = cu / glm::dot(cu, ref.u), dv = cv / glm::dot(cv, ref.v);
  const glm::dvec3 duals[4] = {du, -du, dv, -dv};
  for (std::uint32_t k = 0; k < 4 && poly.n > 0; ++k) poly = clip(poly, duals[k], ref.centre, k);
  int count = 0;
  for (int i = 0; i < poly.n; ++i) {
    const double depth = glm::dot(ref.centre - poly.p[i], n);
    if (depth < 0.0) continue;
    // A flat incident face (a zero half edge) repeats its corners: each point once.
    if (std::any_of(out.begin(), out.begin() + count, [&](const ManifoldPoint& q) { return q.pointB == poly.p[i]; }))
      continue;
    const std::uint32_t feature = ref.id | (inc.id << 3) | (poly.feature[i] << 6);
    out[count++] = {poly.p[i] + depth * n, poly.p[i], depth, feature};
  }
  return count;
}

/// Whether y comes before x in the manifold's canonical order: the lower type first, two boxes of
/// one type by their world boxes' bytes (so that the reference face of a tie is chosen once).
bool manifoldBefore(const PlacedCollider& y, const PlacedCollider& x) {
  if (y.type() != x.type()) return y.type() < x.type();
  if (y.type() != ShapeType::Obb && y.type() != ShapeType::Aabb) return false;  // no manifold: any order
  if (const auto* oy = std::get_if<PlacedObb>(&y.form())) {
    return std::memcmp(&oy->box, &std::get<PlacedObb>(x.form()).box, sizeof(WorldObb)) < 0;
  }
  if (const auto* ay = std::get_if<WorldAabb>(&y.form())) {
    return std::memcmp(ay, &std::get<WorldAabb>(x.form()), sizeof(WorldAabb)) < 0;
  }
  return false;
}

/// The manifold of (a, b) in the canonical order.
Manifold orderedManifold(const PlacedCollider& a, const PlacedCollider& b) {
  Manifold m;
  m.contact = contact(a, b);
  const Contact& c = m.contact;
  if (!c.overlap) return m;
  m.points[0] = {c.pointA, c.pointB, c.depth, 0};
  m.count = 1;
  const std::optional<Box> boxA = boxOf(a), boxB = boxOf(b);
  if (!boxA || !boxB || !(c.depth > 0.0)) return m;
  const auto [faceA, alignA] = faceAlong(*boxA, c.normal);
  const auto [faceB, alignB] = faceAlong(*boxB, -c.normal);
  const bool onA = alignA >= alignB;
  if (!(std::max(alignA, alignB) >= 1.0 - kFaceAlignment)) return m;  // an edge or vertex contact
  std::array<ManifoldPoint, 8> all{};
  const int n = onA ? faceManifold(faceA, *boxB, faceA.normal, all) : faceManifold(faceB, *boxA, faceB.normal, all);
  if (n == 0) return m;
  if (!onA) {
    // The reference face is b's: its points are b's, the incident ones a's.
    for (int i = 0; i < n; ++i) std::swap(all[i].pointA, all[i].pointB);
  }
  m.count = 0;
  keepFour(all, n, m);
  return m;
}

}  // namespace

Manifold contactManifold(const PlacedCollider& a, const PlacedCollider& b) {
  if (!manifoldBefore(b, a)) return orderedManifold(a, b);
  // The mirror: the contact mirrored (as contact(a, b) is), each point's pair swapped, the depths
  // and feature ids kept.
  Manifold m = orderedManifold(b, a);
  m.contact = mirrored(m.contact);
  for (int i = 0; i < m.count; ++i) std::swap(m.points[i].pointA, m.points[i].pointB);
  return m;
}

}  // namespace fw::collision
