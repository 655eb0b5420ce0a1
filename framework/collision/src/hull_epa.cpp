// GJK and a certified EPA on D = conv(a) - conv(b) (hull_epa.hpp).
//
// GJK keeps each simplex point with the two vertices it came from and runs to convergence (the
// criteria of closestCorePoints), so that a separated pair gets its closest points at once. Where
// the origin falls inside a tetrahedron, EPA grows a closed triangulated surface S of points of D
// from it: S encloses the origin and lies in D, so every facet plane's distance from the origin
// bounds p = min over unit n of h_D(n) from below, and h_D(n) bounds it from above. EPA stops only
// where the two meet within kEpaCertificate at its nearest facet; a sliver facet (its normal
// untrustworthy), the origin outside a new facet, or too many vertices answer Unsure instead, and
// the caller falls back to the separating-axis test.
#include "hull_epa.hpp"

#include "hull_support.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace fw::collision::detail {
namespace {

constexpr std::size_t kMaxVertices = 128;  // EPA's polytope: beyond it, Unsure
constexpr double kSliver = 1e-6;           // |cross| / (|e1| |e2|) below it: the facet's normal is not trusted

/// A point of D and the vertices it came from: w = a - b.
struct Vert {
  glm::dvec3 w{0.0}, a{0.0}, b{0.0};
};

/// The two hulls.
struct Pair {
  const WorldHull &a, &b;
};

Vert supportD(const Pair& p, const glm::dvec3& d) {
  const SupportPair at = supportPair(p.a.vertices, p.b.vertices, d);
  Vert q;
  q.a = p.a.vertices[at.a];
  q.b = p.b.vertices[at.b];
  q.w = q.a - q.b;
  return q;
}

/// A simplex and the barycentric weights of its point nearest the origin.
struct Simplex {
  std::array<Vert, 4> p{};
  std::array<double, 4> l{};
  int n = 0;
};

glm::dvec3 pointOf(const Simplex& s) {
  glm::dvec3 v(0.0);
  for (int i = 0; i < s.n; ++i) v += s.l[i] * s.p[i].w;
  return v;
}

/// Weights over simplex slots (the others zero).
using Weights = std::array<double, 4>;

Weights onSegment(const Simplex& s, int i, int j) {
  const glm::dvec3 p = s.p[i].w, e = s.p[j].w - p;
  const double ee = glm::dot(e, e);
  const double t = ee > 0.0 ? std::clamp(-glm::dot(p, e) / ee, 0.0, 1.0) : 0.0;
  Weights l{};
  l[i] = 1.0 - t;
  l[j] = t;
  return l;
}

double lengthSquared(const Simplex& s, const Weights& l) {
  glm::dvec3 v(0.0);
  for (int k = 0; k < 4; ++k) v += l[k] * s.p[k].w;
  return glm::dot(v, v);
}

/// The nearest point of triangle (i, j, k): the origin's projection on its plane where its
/// coordinates (from cross products) are all non-negative, else the nearest of its three edges.
Weights onTriangle(const Simplex& s, int i, int j, int k) {
  const glm::dvec3 a = s.p[i].w, b = s.p[j].w, c = s.p[k].w;
  const glm::dvec3 n = glm::cross(b - a, c - a);
  const double nn = glm::dot(n, n);
  if (nn > 1e-28 * glm::dot(b - a, b - a) * glm::dot(c - a, c - a)) {
    const glm::dvec3 q = (glm::dot(n, a) / nn) * n;
    const double la = glm::dot(n, glm::cross(b - q, c - q)) / nn, lb = glm::dot(n, glm::cross(c - q, a - q)) / nn;
    const double lc = 1.0 - la - lb;
    if (la >= 0.0 && lb >= 0.0 && lc >= 0.0) {
      Weights l{};
      l[i] = la;
      l[j] = lb;
      l[k] = lc;
      return l;
    }
  }
  Weights best = onSegment(s, i, j);
  for (const Weights& e : {onSegment(s, j, k), onSegment(s, i, k)}) {
    if (lengthSquared(s, e) < lengthSquared(s, best)) best = e;
  }
  return best;
}

/// The simplex's nearest point (its weights set, the simplex cut to the points it needs); true when
/// the origin is strictly inside a tetrahedron that is not flat (the simplex then kept whole).
bool nearest(Simplex& s) {
  Weights l{1.0, 0.0, 0.0, 0.0};
  if (s.n == 2) l = onSegment(s, 0, 1);
  if (s.n == 3) l = onTriangle(s, 0, 1, 2);
  if (s.n == 4) {
    constexpr int kFaces[4][4] = {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}};
    bool outside = false;
    double best = std::numeric_limits<double>::infinity();
    for (const auto& f : kFaces) {
      const glm::dvec3 o = s.p[f[0]].w, n = glm::cross(s.p[f[1]].w - o, s.p[f[2]].w - o);
      const double origin = -glm::dot(n, o), opposite = glm::dot(n, s.p[f[3]].w - o);
      if (origin * opposite > 0.0) continue;  // the origin on the tetrahedron's side of this face
      outside = true;
      const Weights e = onTriangle(s, f[0], f[1], f[2]);
      if (const double d = lengthSquared(s, e); d < best) {
        best = d;
        l = e;
      }
    }
    if (!outside) {
      const glm::dvec3 o = s.p[0].w;
      const double volume = std::abs(glm::dot(glm::cross(s.p[1].w - o, s.p[2].w - o), s.p[3].w - o));
      double size = 0.0;
      for (int k = 1; k < 4; ++k) size = std::max(size, glm::length(s.p[k].w - o));
      if (volume > 1e-12 * size * size * size) return true;
      l = onTriangle(s, 0, 1, 2);  // flat: a face stands for it (the iteration goes on)
    }
  }
  int k = 0;
  for (int i = 0; i < s.n; ++i) {
    if (l[i] > 0.0) {
      s.p[k] = s.p[i];
      s.l[k++] = l[i];
    }
  }
  s.n = k;
  return false;
}

/// A facet of EPA's surface: its vertices counter-clockwise from outside, its neighbours, its
/// outward normal unnormalised (the unit one is made only for the facets EPA expands), and its
/// squared lower bound of the plane's distance from the origin (the least of n . w over its
/// vertices, n unit, at least 0), which orders the facets as that bound does.
struct Facet {
  std::array<int, 3> v{};
  std::array<int, 3> adj{-1, -1, -1};  // the facet across edge (v[k], v[k + 1])
  glm::dvec3 c{0.0};                   // the cross product of its edges (outward)
  double offset = 0.0;                 // c . (its first vertex): a point w beyond it (c . w > offset) sees it
  double key = 0.0;                    // (the least of c . w over its vertices, at least 0)^2 / |c|^2
  bool alive = true;
};

/// A facet's unit normal and lower bound of its plane's distance from the origin.
struct Plane {
  glm::dvec3 n{0.0};
  double dist = 0.0;
};

Plane planeOf(const Facet& f) { return {f.c * (1.0 / std::sqrt(glm::dot(f.c, f.c))), std::sqrt(f.key)}; }

/// Per-thread scratch of EPA: storage reused by every call; no result is kept.
struct EpaScratch {
  std::vector<Vert> vert;
  std::vector<Facet> facets;                 // removed facets stay (alive false) until the call ends
  std::vector<double> keys;                  // each facet's key, infinite once removed (the nearest: their least)
  std::vector<std::array<int, 2>> horizon;   // the facets left beside the removed ones, and their edge
  std::vector<std::array<int, 2>> stack;     // the walk over the removed facets: (facet, edge it was entered by)
  std::array<int, kMaxVertices> starting{};  // the new facet whose first vertex is v (this round's)
  std::array<std::uint64_t, kMaxVertices> round{};  // the round that set starting[v]
  std::uint64_t rounds = 0;                         // rounds so far, over every call (never repeats)
};

/// Adds facet (i, j, k) without neighbours; false for a sliver or the origin outside it (beyond
/// 1e-13 unit: rounding).
bool addFacet(EpaScratch& e, int i, int j, int k, double unit) {
  const glm::dvec3& a = e.vert[static_cast<std::size_t>(i)].w;
  const glm::dvec3 ab = e.vert[static_cast<std::size_t>(j)].w - a, ac = e.vert[static_cast<std::size_t>(k)].w - a;
  const glm::dvec3 cross = glm::cross(ab, ac);
  const double len2 = glm::dot(cross, cross);
  if (!(len2 > kSliver * kSliver * glm::dot(ab, ab) * glm::dot(ac, ac))) return false;
  const double offset = glm::dot(cross, a);
  const double least = std::min({offset, glm::dot(cross, e.vert[static_cast<std::size_t>(j)].w),
                                 glm::dot(cross, e.vert[static_cast<std::size_t>(k)].w)});
  if (!(least >= 0.0) && !(least * least <= 1e-26 * unit * unit * len2)) return false;
  Facet& f = e.facets.emplace_back();
  f.v = {i, j, k};
  f.c = cross;
  f.offset = offset;
  f.key = least > 0.0 ? least * least / len2 : 0.0;
  e.keys.push_back(f.key);
  return true;
}

/// The edge of facet g that borders facet f.
int edgeTo(const Facet& g, int f) { return g.adj[0] == f ? 0 : g.adj[1] == f ? 1 : 2; }

/// Removes the facets that w sees, walking from facet `seen` (which it sees) over neighbours, and
/// leaves in e.horizon the facets beside them that stay, with their edge along the removed region.
void carve(EpaScratch& e, int seen, const glm::dvec3& w) {
  e.horizon.clear();
  e.stack.clear();
  e.facets[static_cast<std::size_t>(seen)].alive = false;
  e.keys[static_cast<std::size_t>(seen)] = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const int g = e.facets[static_cast<std::size_t>(seen)].adj[k];
    e.stack.push_back({g, edgeTo(e.facets[static_cast<std::size_t>(g)], seen)});
  }
  while (!e.stack.empty()) {
    const auto [g, entered] = e.stack.back();
    e.stack.pop_back();
    Facet& q = e.facets[static_cast<std::size_t>(g)];
    if (!q.alive) continue;
    if (!(glm::dot(q.c, w) > q.offset)) {
      e.horizon.push_back({g, entered});
      continue;
    }
    q.alive = false;
    e.keys[static_cast<std::size_t>(g)] = std::numeric_limits<double>::infinity();
    for (int k = 1; k < 3; ++k) {
      const int h = q.adj[(entered + k) % 3];
      e.stack.push_back({h, edgeTo(e.facets[static_cast<std::size_t>(h)], g)});
    }
  }
}

/// Closes the surface over the horizon with facets to vertex `added`, linked to their neighbours;
/// false for a sliver, the origin outside a new facet, or a horizon that is not one loop.
bool cap(EpaScratch& e, int added, double unit) {
  const std::uint64_t roundNo = ++e.rounds;
  const int first = static_cast<int>(e.facets.size());
  for (const auto& [g, k] : e.horizon) {
    const Facet& outside = e.facets[static_cast<std::size_t>(g)];
    const int p = outside.v[static_cast<std::size_t>(k)], q = outside.v[static_cast<std::size_t>((k + 1) % 3)];
    if (e.round[static_cast<std::size_t>(q)] == roundNo) return false;  // q starts two horizon edges
    e.round[static_cast<std::size_t>(q)] = roundNo;
    const int made = static_cast<int>(e.facets.size());
    e.starting[static_cast<std::size_t>(q)] = made;
    if (!addFacet(e, q, p, added, unit)) return false;
    e.facets.back().adj[0] = g;
    e.facets[static_cast<std::size_t>(g)].adj[static_cast<std::size_t>(k)] = made;
  }
  for (int f = first; f < static_cast<int>(e.facets.size()); ++f) {
    const int p = e.facets[static_cast<std::size_t>(f)].v[1];  // edge (p, added) borders the facet starting at p
    if (e.round[static_cast<std::size_t>(p)] != roundNo) return false;
    const int h = e.starting[static_cast<std::size_t>(p)];
    e.facets[static_cast<std::size_t>(f)].adj[1] = h;
    e.facets[static_cast<std::size_t>(h)].adj[2] = f;
  }
  for (int f = first; f < static_cast<int>(e.facets.size()); ++f) {
    if (e.facets[static_cast<std::size_t>(f)].adj[2] < 0) return false;  // the horizon is not one loop
  }
  return true;
}

/// The weights of the origin's projection on facet g's plane (its own: they sum to |e1 x e2|), and
/// the least of them over that sum.
double projectionWeights(const EpaScratch& e, const Facet& g, const Plane& plane, std::array<double, 3>& l) {
  const glm::dvec3 q = plane.dist * plane.n;
  double sum = 0.0;
  for (int k = 0; k < 3; ++k) {
    const glm::dvec3 u = e.vert[static_cast<std::size_t>(g.v[(k + 1) % 3])].w - q;
    const glm::dvec3 v = e.vert[static_cast<std::size_t>(g.v[(k + 2) % 3])].w - q;
    l[k] = glm::dot(plane.n, glm::cross(u, v));
    sum += l[k];
  }
  return sum > 0.0 ? std::min({l[0], l[1], l[2]}) / sum : -1.0;
}

/// The answer at certified facet f with upper bound `upper` = h_D(n). The witnesses are the weights
/// of the origin's projection applied to the vertices of A and B that made the facet; where D's
/// facet is a polygon that EPA has cut into coplanar triangles, the projection may fall in a
/// neighbour of f, so the facet of f's plane holding it is taken (Unsure if none does).
HullPenetration certified(const EpaScratch& e, const Facet& f, const Plane& plane, double upper, double unit) {
  constexpr double kInside = -1e-9;  // the least weight accepted (relative to their sum)
  std::array<double, 3> l{};
  const Facet* at = &f;
  if (projectionWeights(e, f, plane, l) < kInside) {
    at = nullptr;
    for (const Facet& g : e.facets) {
      if (!g.alive) continue;
      const Plane other = planeOf(g);
      if (glm::dot(other.n, plane.n) < 1.0 - 1e-12 || std::abs(other.dist - plane.dist) > kEpaCertificate * unit)
        continue;
      if (projectionWeights(e, g, other, l) >= kInside) {
        at = &g;
        break;
      }
    }
    if (at == nullptr) return {};
  }
  double sum = 0.0;
  for (double& x : l) sum += (x = std::max(x, 0.0));
  HullPenetration out;
  out.kind = HullPenetration::Kind::Deep;
  out.value = upper;
  out.normal = plane.n;
  for (int k = 0; k < 3; ++k) {
    const double w = sum > 0.0 ? l[k] / sum : 1.0 / 3.0;
    out.pointA += w * e.vert[static_cast<std::size_t>(at->v[k])].a;
    out.pointB += w * e.vert[static_cast<std::size_t>(at->v[k])].b;
  }
  return out;
}

/// The surface of the tetrahedron: four facets and their neighbours; false for a sliver.
bool tetrahedron(EpaScratch& e, double unit) {
  constexpr int kFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  for (const auto& f : kFaces) {
    if (!addFacet(e, f[0], f[1], f[2], unit)) return false;
  }
  for (int f = 0; f < 4; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int i = kFaces[f][k], j = kFaces[f][(k + 1) % 3];
      for (int g = 0; g < 4; ++g) {
        for (int m = 0; m < 3; ++m) {
          if (kFaces[g][m] == j && kFaces[g][(m + 1) % 3] == i) e.facets[static_cast<std::size_t>(f)].adj[k] = g;
        }
      }
    }
  }
  return true;
}

/// EPA from a tetrahedron around the origin (docs/collision.md, "Contacts of hulls").
HullPenetration expand(const Pair& pair, const Simplex& s, double unit) {
  thread_local EpaScratch e;
  e.vert.assign(s.p.begin(), s.p.end());
  e.facets.clear();
  e.keys.clear();
  const glm::dvec3 o = s.p[0].w;
  if (glm::dot(glm::cross(s.p[1].w - o, s.p[2].w - o), s.p[3].w - o) < 0.0) std::swap(e.vert[1], e.vert[2]);
  if (!tetrahedron(e, unit)) return {};
  while (true) {
    std::size_t best = 0;
    double least = e.keys[0];
    for (std::size_t f = 1; f < e.keys.size(); ++f) {  // without a branch: the removed are infinite
      const double k = e.keys[f];
      best = k < least ? f : best;
      least = k < least ? k : least;
    }
    const Facet f = e.facets[best];
    const Plane plane = planeOf(f);
    const Vert w = supportD(pair, plane.n);
    const double upper = glm::dot(plane.n, w.w);
    if (upper - plane.dist <= kEpaCertificate * unit) return certified(e, f, plane, upper, unit);
    if (e.vert.size() >= kMaxVertices || !(glm::dot(f.c, w.w) > f.offset)) return {};  // too many, or rounding
    const int added = static_cast<int>(e.vert.size());
    e.vert.push_back(w);
    carve(e, static_cast<int>(best), w.w);
    if (!cap(e, added, unit)) return {};
  }
}

}  // namespace

HullPenetration hullPenetration(const WorldHull& a, const WorldHull& b, const glm::dvec3& start, double magnitude,
                                double unit) {
  const double tolerance = 1e-13 * (magnitude / unit + 1.0) * unit;  // as closestCorePoints at unit magnitude
  const Pair pair{a, b};
  Simplex s;
  s.p[0] = supportD(pair, start);
  s.l[0] = 1.0;
  s.n = 1;
  HullPenetration out;  // its points: those of the nearest simplex so far
  double bestVV = std::numeric_limits<double>::infinity();
  for (int iter = 0; iter < 128; ++iter) {
    const glm::dvec3 v = pointOf(s);
    const double vv = glm::dot(v, v);
    if (!(vv < bestVV)) break;  // no progress: rounding has reached the nearest point
    bestVV = vv;
    out.pointA = glm::dvec3(0.0);
    out.pointB = glm::dvec3(0.0);
    for (int i = 0; i < s.n; ++i) {
      out.pointA += s.l[i] * s.p[i].a;
      out.pointB += s.l[i] * s.p[i].b;
    }
    const double length = std::sqrt(vv);
    if (length <= tolerance) return {};  // touching
    const Vert w = supportD(pair, -v);
    if (vv - glm::dot(v, w.w) <= std::max(1e-12 * vv, tolerance * length)) break;
    bool repeat = false;
    for (int i = 0; i < s.n; ++i) repeat = repeat || s.p[i].w == w.w;
    if (repeat) break;
    s.p[s.n++] = w;
    if (nearest(s)) return expand(pair, s, unit);
  }
  out.value = glm::length(out.pointB - out.pointA);
  if (!(out.value > 0.0)) return {};
  out.kind = HullPenetration::Kind::Apart;
  out.normal = (out.pointB - out.pointA) / out.value;
  return out;
}

}  // namespace fw::collision::detail
