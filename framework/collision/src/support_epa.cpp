// GJK with its simplex kept and EPA, on support functions only (contact_cylinder.hpp, epaNormal):
// the textbook expanding polytope of D = A - B (as examples/plugins/gjk_epa.c, on coreSupport, so
// that a cylinder's disk takes part). Every polytope vertex is a point of D, so the nearest facet's
// distance is a lower bound of the depth and the support value along its normal an upper bound; the
// expansion stops when they meet to within kEpaTolerance, or at kMaxVertices (a curved D is never
// met exactly: contact_cylinder.cpp polishes the direction afterwards).
#include "contact_cylinder.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace fw::collision::detail {
namespace {

constexpr double kEpaTolerance = 1e-10;  // at unit magnitude
constexpr std::size_t kMaxVertices = 400;

/// A point of D and the core points it came from: w = a - b.
struct Vertex {
  glm::dvec3 w{0.0}, a{0.0}, b{0.0};
};

Vertex supportD(const ConvexHull& a, const ConvexHull& b, const glm::dvec3& d) {
  Vertex v;
  v.a = coreSupport(a, d);
  v.b = coreSupport(b, -d);
  v.w = v.a - v.b;
  return v;
}

/// A GJK simplex with the barycentric weights of its point nearest the origin.
struct Simplex {
  std::array<Vertex, 4> p{};
  std::array<double, 4> l{};
  int n = 0;
};

void reduce(Simplex& s) {
  int k = 0;
  for (int i = 0; i < s.n; ++i) {
    if (s.l[i] > 0.0) {
      s.p[k] = s.p[i];
      s.l[k++] = s.l[i];
    }
  }
  s.n = k;
}

glm::dvec3 pointOf(const Simplex& s, const std::array<double, 4>& l) {
  glm::dvec3 p(0.0);
  for (int k = 0; k < s.n; ++k) p += s.p[k].w * l[k];
  return p;
}

std::array<double, 4> nearestOnSegment(const Simplex& s, int i, int j) {
  const glm::dvec3 a = s.p[i].w, ab = s.p[j].w - a;
  const double len2 = glm::dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(-glm::dot(a, ab) / len2, 0.0, 1.0) : 0.0;
  std::array<double, 4> l{};
  l[i] = 1.0 - t;
  l[j] = t;
  return l;
}

/// The weights of the point of triangle (i, j, k) nearest the origin (Ericson 5.1.5 with p = 0).
std::array<double, 4> nearestOnTriangle(const Simplex& s, int i, int j, int k) {
  const glm::dvec3 a = s.p[i].w, b = s.p[j].w, c = s.p[k].w, ab = b - a, ac = c - a;
  const double d1 = -glm::dot(ab, a), d2 = -glm::dot(ac, a), d3 = -glm::dot(ab, b), d4 = -glm::dot(ac, b);
  const double d5 = -glm::dot(ab, c), d6 = -glm::dot(ac, c);
  const double va = d3 * d6 - d5 * d4, vb = d5 * d2 - d1 * d6, vc = d1 * d4 - d3 * d2;
  std::array<double, 4> l{};
  if (d1 <= 0 && d2 <= 0) {
    l[i] = 1;
  } else if (d3 >= 0 && d4 <= d3) {
    l[j] = 1;
  } else if (d6 >= 0 && d5 <= d6) {
    l[k] = 1;
  } else if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    l = nearestOnSegment(s, i, j);
  } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    l = nearestOnSegment(s, i, k);
  } else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    l = nearestOnSegment(s, j, k);
  } else if (va + vb + vc > 0) {
    l[i] = va / (va + vb + vc);
    l[j] = vb / (va + vb + vc);
    l[k] = vc / (va + vb + vc);
  } else {  // a flat triangle: its nearest edge
    double best = std::numeric_limits<double>::infinity();
    for (const auto& e : {nearestOnSegment(s, i, j), nearestOnSegment(s, i, k), nearestOnSegment(s, j, k)}) {
      const glm::dvec3 p = pointOf(s, e);
      if (glm::dot(p, p) < best) {
        best = glm::dot(p, p);
        l = e;
      }
    }
  }
  return l;
}

/// The simplex's point nearest the origin, the simplex reduced to the vertices it needs; true when
/// the origin is inside a tetrahedron that is not flat.
bool nearest(Simplex& s) {
  std::array<double, 4> l{1, 0, 0, 0};
  if (s.n == 2) l = nearestOnSegment(s, 0, 1);
  if (s.n == 3) l = nearestOnTriangle(s, 0, 1, 2);
  if (s.n == 4) {
    constexpr int kFace[4][4] = {{0, 1, 2, 3}, {0, 1, 3, 2}, {0, 2, 3, 1}, {1, 2, 3, 0}};
    const glm::dvec3 o = s.p[0].w;
    const double volume = glm::dot(glm::cross(s.p[1].w - o, s.p[2].w - o), s.p[3].w - o);
    double best = std::numeric_limits<double>::infinity(), size = 0.0;
    bool inside = true;
    for (int k = 1; k < 4; ++k) size = std::max(size, glm::length(s.p[k].w - o));
    for (const auto& f : kFace) {
      const glm::dvec3 a = s.p[f[0]].w, n = glm::cross(s.p[f[1]].w - a, s.p[f[2]].w - a);
      if (glm::dot(n, s.p[f[3]].w - a) * -glm::dot(n, a) <= 0.0) inside = false;
      const std::array<double, 4> e = nearestOnTriangle(s, f[0], f[1], f[2]);
      const glm::dvec3 p = pointOf(s, e);
      if (glm::dot(p, p) < best) {
        best = glm::dot(p, p);
        l = e;
      }
    }
    if (inside && std::abs(volume) > 1e-12 * size * size * size) {
      s.l = {0.25, 0.25, 0.25, 0.25};
      return true;
    }
  }
  s.l = l;
  reduce(s);
  return false;
}

/// GJK on D: true when the origin is inside (s then a tetrahedron around it), else false with v the
/// nearest point found.
bool gjk(const ConvexHull& a, const ConvexHull& b, Simplex& s, glm::dvec3& v) {
  s.n = 1;
  // A direction in no symmetry plane of axis-aligned inputs (ties there leave the origin on a face).
  s.p[0] = supportD(a, b, {0.5773502691896258, 0.6172133998483676, 0.5345224838248488});
  s.l[0] = 1;
  v = s.p[0].w;
  for (int iter = 0; iter < 256; ++iter) {
    const double vv = glm::dot(v, v);
    if (vv <= 1e-26) return false;  // touching at unit magnitude: no interior to expand
    const Vertex w = supportD(a, b, -v);
    if (vv - glm::dot(v, w.w) <= std::max(1e-12 * vv, 1e-14 * std::sqrt(vv))) return false;
    const Simplex before = s;
    s.p[s.n++] = w;
    if (nearest(s)) return true;
    const glm::dvec3 next = pointOf(s, s.l);
    if (glm::dot(next, next) >= vv) {
      s = before;
      return false;
    }
    v = next;
  }
  return false;
}

struct Face {
  std::array<int, 3> v{};
  glm::dvec3 n{0.0};  // outward unit normal
  double dist = 0.0;  // n . vertex
};

struct Polytope {
  std::vector<Vertex> vert;
  std::vector<Face> faces;
  glm::dvec3 inside{0.0};  // the first tetrahedron's centroid
};

void addFace(Polytope& p, int i, int j, int k) {
  const glm::dvec3 a = p.vert[static_cast<std::size_t>(i)].w;
  glm::dvec3 n = glm::cross(p.vert[static_cast<std::size_t>(j)].w - a, p.vert[static_cast<std::size_t>(k)].w - a);
  const double len = glm::length(n);
  if (!(len > 0.0)) return;
  n /= len;
  if (glm::dot(n, a - p.inside) < 0.0) {
    std::swap(j, k);
    n = -n;
  }
  p.faces.push_back({{i, j, k}, n, glm::dot(n, a)});
}

/// The horizon: an edge seen from two removed faces is dropped.
void toggleEdge(std::vector<std::array<int, 2>>& edges, int i, int j) {
  for (std::size_t e = 0; e < edges.size(); ++e) {
    if (edges[e][0] == j && edges[e][1] == i) {
      edges[e] = edges.back();
      edges.pop_back();
      return;
    }
  }
  edges.push_back({i, j});
}

std::size_t nearestFace(const Polytope& p) {
  std::size_t best = 0;
  for (std::size_t f = 1; f < p.faces.size(); ++f) {
    if (p.faces[f].dist < p.faces[best].dist) best = f;
  }
  return best;
}

/// EPA from a tetrahedron around the origin: the unit normal of the facet nearest the origin.
glm::dvec3 expand(const ConvexHull& a, const ConvexHull& b, const Simplex& s) {
  Polytope p;
  for (int k = 0; k < 4; ++k) {
    p.vert.push_back(s.p[k]);
    p.inside += s.p[k].w * 0.25;
  }
  addFace(p, 0, 1, 2);
  addFace(p, 0, 1, 3);
  addFace(p, 0, 2, 3);
  addFace(p, 1, 2, 3);
  std::vector<std::array<int, 2>> edges;
  while (!p.faces.empty()) {
    const Face best = p.faces[nearestFace(p)];
    const Vertex w = supportD(a, b, best.n);
    if (glm::dot(w.w, best.n) - best.dist <= kEpaTolerance || p.vert.size() >= kMaxVertices) return best.n;
    const int added = static_cast<int>(p.vert.size());
    p.vert.push_back(w);
    edges.clear();
    for (std::size_t f = 0; f < p.faces.size();) {
      const Face& q = p.faces[f];
      if (glm::dot(q.n, w.w - p.vert[static_cast<std::size_t>(q.v[0])].w) > 1e-14) {
        for (int e = 0; e < 3; ++e) toggleEdge(edges, q.v[e], q.v[(e + 1) % 3]);
        p.faces[f] = p.faces.back();
        p.faces.pop_back();
      } else {
        ++f;
      }
    }
    for (const auto& e : edges) addFace(p, e[0], e[1], added);
    if (p.faces.empty()) return best.n;  // rounding removed everything: keep the face found
  }
  return {0, 0, 1};
}

}  // namespace

EpaResult epaNormal(const ConvexHull& a, const ConvexHull& b) {
  Simplex s;
  glm::dvec3 v(0.0);
  if (!gjk(a, b, s, v)) {
    const double len = glm::length(v);
    return {false, len > 0.0 ? -v / len : glm::dvec3(0, 0, 1)};
  }
  return {true, expand(a, b, s)};
}

}  // namespace fw::collision::detail
