// Building a hull with qhull (the reentrant C library libqhull_r) and placing it (hull.hpp).
//
// The points are checked (finite), merged where equal and sorted, and their dimension is checked
// first, so that the common degenerate inputs get a message of their own; qhull ("qhull Qt":
// triangulated facets) then builds the hull and reports what it still finds flat within its
// precision. Its vertices are input points (qhull never makes new ones without joggling, which we
// do not ask for), kept in sorted order, so that the hull of a hull's vertices is the same hull.
#include "fw/collision/hull.hpp"

#include "fw/base/error.hpp"

#include <libqhull_r/qhull_ra.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>
#include <string>
#include <utility>

namespace fw::collision {
namespace {

bool lexLess(const glm::vec3& a, const glm::vec3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

/// The distinct points, sorted; fw::Error on a NaN or infinite one.
std::vector<glm::vec3> distinctPoints(std::span<const glm::vec3> points) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y) || !std::isfinite(points[i].z))
      throw fw::Error("hull collider: point " + std::to_string(i) + " is NaN or infinite");
  }
  std::vector<glm::vec3> out(points.begin(), points.end());
  std::sort(out.begin(), out.end(), lexLess);
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

/// Throws fw::Error unless the distinct points span space (checked in double: qhull checks again).
void checkDimension(const std::vector<glm::vec3>& p, std::size_t given) {
  const std::string counts = std::to_string(p.size()) + " distinct of " + std::to_string(given) + " points";
  if (p.size() < 4) throw fw::Error("hull collider: a hull needs at least 4 distinct points, got " + counts);
  const glm::dvec3 p0(p[0]);
  glm::dvec3 e1(0.0);
  for (const glm::vec3& q : p) {
    if (glm::dot(glm::dvec3(q) - p0, glm::dvec3(q) - p0) > glm::dot(e1, e1)) e1 = glm::dvec3(q) - p0;
  }
  glm::dvec3 n(0.0);
  for (const glm::vec3& q : p) {
    const glm::dvec3 c = glm::cross(e1, glm::dvec3(q) - p0);
    if (glm::dot(c, c) > glm::dot(n, n)) n = c;
  }
  if (glm::dot(n, n) == 0.0) throw fw::Error("hull collider: the points are collinear (" + counts + " on one line)");
  for (const glm::vec3& q : p) {
    if (glm::dot(n, glm::dvec3(q) - p0) != 0.0) return;
  }
  throw fw::Error("hull collider: the points are flat (" + counts + " in one plane)");
}

/// One qhull run, freed on every path.
class Qhull {
 public:
  Qhull() { qh_zero(&qh_, nullptr); }
  Qhull(const Qhull&) = delete;
  Qhull& operator=(const Qhull&) = delete;
  ~Qhull() {
    qh_freeqhull(&qh_, !qh_ALL);
    int curlong = 0, totlong = 0;
    qh_memfreeshort(&qh_, &curlong, &totlong);
  }
  /// Runs "qhull Qt" on the points; returns qhull's error text ("" on success).
  std::string run(std::vector<coordT>& coordinates) {
    char* text = nullptr;
    std::size_t length = 0;
    FILE* err = open_memstream(&text, &length);
    char command[] = "qhull Qt";
    const int code = qh_new_qhull(&qh_, 3, static_cast<int>(coordinates.size() / 3), coordinates.data(), False, command,
                                  nullptr, err != nullptr ? err : stderr);
    if (err != nullptr) std::fclose(err);
    std::string message = text != nullptr ? std::string(text, length) : std::string();
    std::free(text);
    if (code == 0) return {};
    message = message.substr(0, message.find('\n'));
    return message.empty() ? "qhull failed with code " + std::to_string(code) : message;
  }
  qhT* get() { return &qh_; }

 private:
  qhT qh_{};
};

}  // namespace

HullShape buildHull(std::span<const glm::vec3> points) {
  const std::vector<glm::vec3> p = distinctPoints(points);
  checkDimension(p, points.size());
  std::vector<coordT> coordinates;
  coordinates.reserve(3 * p.size());
  for (const glm::vec3& q : p) coordinates.insert(coordinates.end(), {q.x, q.y, q.z});
  Qhull run;
  if (const std::string problem = run.run(coordinates); !problem.empty())
    throw fw::Error("hull collider: qhull finds the points flat within its precision (" + problem + ")");
  qhT* qh = run.get();
  // Vertices by input index: the input is sorted, so increasing indices keep the sorted order.
  std::set<int> ids;
  vertexT* vertex = nullptr;
  FORALLvertices { ids.insert(qh_pointid(qh, vertex->point)); }
  HullShape out;
  std::map<int, std::uint32_t> index;
  for (const int id : ids) {
    index[id] = static_cast<std::uint32_t>(out.vertices.size());
    out.vertices.push_back(p[static_cast<std::size_t>(id)]);
  }
  glm::dvec3 centroid(0.0);
  for (const glm::vec3& v : out.vertices) centroid += glm::dvec3(v);
  centroid /= static_cast<double>(out.vertices.size());
  std::map<std::array<std::uint32_t, 2>, std::array<std::uint32_t, 2>> edges;  // edge -> its two faces
  constexpr std::uint32_t kNone = ~0u;
  facetT* facet = nullptr;
  FORALLfacets {
    std::array<std::uint32_t, 3> f{};
    int k = 0;
    vertexT** vertexp = nullptr;
    FOREACHvertex_(facet->vertices) {
      if (k < 3) f[static_cast<std::size_t>(k)] = index.at(qh_pointid(qh, vertex->point));
      ++k;
    }
    if (k != 3) continue;  // "Qt" makes every facet a triangle
    const glm::dvec3 a(out.vertices[f[0]]), b(out.vertices[f[1]]), c(out.vertices[f[2]]);
    if (glm::dot(glm::cross(b - a, c - a), a - centroid) < 0.0) std::swap(f[1], f[2]);
    const auto face = static_cast<std::uint32_t>(out.faces.size());
    out.faces.push_back(f);
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t u = f[static_cast<std::size_t>(e)], v = f[static_cast<std::size_t>((e + 1) % 3)];
      auto [it, added] = edges.try_emplace({std::min(u, v), std::max(u, v)}, std::array{face, kNone});
      if (!added) it->second[1] = face;
    }
  }
  for (const auto& [edge, faces] : edges) {  // an edge with one face keeps kNone (contacts check)
    out.edges.push_back(edge);
    out.edgeFaces.push_back(faces);
  }
  return out;
}

PlacedHull toWorld(const std::shared_ptr<const HullShape>& shape, const glm::dmat4& world) {
  auto placed = std::make_shared<WorldHull>();
  placed->shape = shape;
  placed->vertices.reserve(shape->vertices.size());
  for (const glm::vec3& v : shape->vertices) {
    const glm::dvec3& w = placed->vertices.emplace_back(world * glm::dvec4(glm::dvec3(v), 1.0));
    placed->centroid += w;
    placed->magnitude = std::max({placed->magnitude, std::abs(w.x), std::abs(w.y), std::abs(w.z)});
  }
  placed->centroid /= static_cast<double>(placed->vertices.size());
  return {std::move(placed)};
}

}  // namespace fw::collision
