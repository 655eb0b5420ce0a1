// Primitive meshes built from two pieces: axis-aligned quads (boxes, plane) and surfaces of
// revolution around +Y (sphere, torus, cylinder, cone, capsule), each given as a profile polyline
// of (radius, height) points with their 2D outward normals. Winding is chosen per triangle so that
// the geometric normal agrees with the analytic outward normal: CCW seen from outside. The monkey
// head is a radial graph over a sphere's grid, the torus knot a tube swept along the knot.
#include "fw/scene/primitives.hpp"

#include <tiny_gltf.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <numbers>

#include <glm/gtc/matrix_transform.hpp>

#include "fw/base/error.hpp"

namespace fw::scene {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

/// Adds triangle (a, b, c), swapped if needed so that its geometric normal points along `outward`;
/// zero-area triangles (the poles of a revolved profile) are dropped.
void addTriangle(MeshData& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, glm::vec3 outward) {
  const glm::vec3 n = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
  if (glm::dot(n, n) < 1e-14f) return;
  if (glm::dot(n, outward) < 0.0f) std::swap(b, c);
  m.indices.insert(m.indices.end(), {a, b, c});
}

std::uint32_t addVertex(MeshData& m, glm::vec3 p, glm::vec3 n, glm::vec2 uv) {
  m.positions.push_back(p);
  m.normals.push_back(n);
  m.uvs.push_back(uv);
  return static_cast<std::uint32_t>(m.positions.size() - 1);
}

/// A flat quad p0 p1 p2 p3 (in order around its rim) facing `n`.
void addQuad(MeshData& m, const glm::vec3 (&p)[4], glm::vec3 n) {
  constexpr glm::vec2 kUv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::uint32_t i[4];
  for (int k = 0; k < 4; ++k) i[k] = addVertex(m, p[k], n, kUv[k]);
  addTriangle(m, i[0], i[1], i[2], n);
  addTriangle(m, i[0], i[2], i[3], n);
}

/// One point of a revolution profile: radius r at height y, 2D outward normal (nr, ny), texture v.
struct ProfilePoint {
  float r, y, nr, ny, v;
};

/// Revolves each polyline around +Y; a new polyline starts a crease (separate vertices).
MeshData revolve(const std::vector<std::vector<ProfilePoint>>& polylines, int segments) {
  MeshData m;
  for (const auto& line : polylines) {
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    const auto columns = static_cast<std::uint32_t>(segments + 1);
    for (const ProfilePoint& q : line) {
      for (int s = 0; s <= segments; ++s) {
        const float phi = 2.0f * kPi * static_cast<float>(s % segments) / static_cast<float>(segments);
        const float c = std::cos(phi), sn = std::sin(phi);
        addVertex(m, {q.r * c, q.y, -q.r * sn}, glm::normalize(glm::vec3{q.nr * c, q.ny, -q.nr * sn}),
                  {static_cast<float>(s) / static_cast<float>(segments), q.v});
      }
    }
    for (std::uint32_t k = 0; k + 1 < line.size(); ++k) {
      for (std::uint32_t s = 0; s < static_cast<std::uint32_t>(segments); ++s) {
        const std::uint32_t a = base + k * columns + s, b = base + (k + 1) * columns + s;
        const std::uint32_t c = b + 1, d = a + 1;
        const glm::vec3 outA = m.normals[a] + m.normals[b] + m.normals[c];
        const glm::vec3 outB = m.normals[a] + m.normals[c] + m.normals[d];
        addTriangle(m, a, b, c, outA);
        addTriangle(m, a, c, d, outB);
      }
    }
  }
  return m;
}

std::vector<std::uint8_t> bytesOf(const void* data, std::size_t size) {
  std::vector<std::uint8_t> out(size);
  if (size != 0) std::memcpy(out.data(), data, size);
  return out;
}

}  // namespace

void appendMesh(MeshData& a, const MeshData& b) {
  const auto offset = static_cast<std::uint32_t>(a.positions.size());
  a.positions.insert(a.positions.end(), b.positions.begin(), b.positions.end());
  a.normals.insert(a.normals.end(), b.normals.begin(), b.normals.end());
  a.uvs.insert(a.uvs.end(), b.uvs.begin(), b.uvs.end());
  for (std::uint32_t i : b.indices) a.indices.push_back(i + offset);
}

MeshData makeBox(glm::vec3 lo, glm::vec3 hi) {
  MeshData m;
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3, w = (axis + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      glm::vec3 n{0.0f};
      n[axis] = side == 0 ? -1.0f : 1.0f;
      glm::vec3 p[4];
      const float uv[4][2] = {{lo[u], lo[w]}, {hi[u], lo[w]}, {hi[u], hi[w]}, {lo[u], hi[w]}};
      for (int k = 0; k < 4; ++k) {
        p[k][axis] = side == 0 ? lo[axis] : hi[axis];
        p[k][u] = uv[k][0];
        p[k][w] = uv[k][1];
      }
      addQuad(m, p, n);
    }
  }
  return m;
}

MeshData makeSphere(int segments, int rings) {
  std::vector<ProfilePoint> line;
  for (int i = 0; i <= rings; ++i) {
    const float t = kPi * static_cast<float>(i) / static_cast<float>(rings);
    line.push_back(
        {std::sin(t), std::cos(t), std::sin(t), std::cos(t), static_cast<float>(i) / static_cast<float>(rings)});
  }
  line.front().r = line.back().r = 0.0f;  // exact poles
  return revolve({line}, segments);
}

MeshData makeTorus(float major, float minor, int segments, int sides) {
  std::vector<ProfilePoint> line;
  for (int i = 0; i <= sides; ++i) {
    const float a = 2.0f * kPi * static_cast<float>(i % sides) / static_cast<float>(sides);
    line.push_back({major + minor * std::cos(a), minor * std::sin(a), std::cos(a), std::sin(a),
                    static_cast<float>(i) / static_cast<float>(sides)});
  }
  return revolve({line}, segments);
}

MeshData makeCylinder(int segments) {
  return revolve({{{0, 1, 0, 1, 0}, {1, 1, 0, 1, 0.25f}},
                  {{1, 1, 1, 0, 0.25f}, {1, -1, 1, 0, 0.75f}},
                  {{1, -1, 0, -1, 0.75f}, {0, -1, 0, -1, 1}}},
                 segments);
}

MeshData makeCone(int segments) {
  // Side from the apex (0, 1) to the rim (1, -1): direction (1, -2), outward normal (2, 1)/sqrt(5).
  const float nr = 2.0f / std::sqrt(5.0f), ny = 1.0f / std::sqrt(5.0f);
  return revolve({{{0, 1, nr, ny, 0}, {1, -1, nr, ny, 0.75f}}, {{1, -1, 0, -1, 0.75f}, {0, -1, 0, -1, 1}}}, segments);
}

MeshData makeCapsule(float radius, float halfLength, int segments, int rings) {
  std::vector<ProfilePoint> line;
  const float height = 2.0f * (radius + halfLength);
  auto push = [&](float t, float centre) {
    const float y = centre + radius * std::cos(t);
    line.push_back({radius * std::sin(t), y, std::sin(t), std::cos(t), (radius + halfLength - y) / height});
  };
  for (int i = 0; i <= rings; ++i) push(0.5f * kPi * static_cast<float>(i) / static_cast<float>(rings), halfLength);
  for (int i = 0; i <= rings; ++i)
    push(0.5f * kPi * (1.0f + static_cast<float>(i) / static_cast<float>(rings)), -halfLength);
  line.front().r = line.back().r = 0.0f;
  return revolve({line}, segments);
}

MeshData makePlane() {
  MeshData m;
  addQuad(m, {{-1, 0, -1}, {1, 0, -1}, {1, 0, 1}, {-1, 0, 1}}, {0, 1, 0});
  return m;
}

MeshData makePointMarker() {
  MeshData m;
  constexpr float r = 0.1f;
  for (int code = 0; code < 8; ++code) {
    const glm::vec3 s{(code & 1) ? 1.0f : -1.0f, (code & 2) ? 1.0f : -1.0f, (code & 4) ? 1.0f : -1.0f};
    const glm::vec3 n = glm::normalize(s);
    const auto a = addVertex(m, {s.x * r, 0, 0}, n, {0, 1});
    const auto b = addVertex(m, {0, s.y * r, 0}, n, {0.5f, 0});
    const auto c = addVertex(m, {0, 0, s.z * r}, n, {1, 1});
    addTriangle(m, a, b, c, n);
  }
  return m;
}

std::vector<std::pair<glm::vec3, glm::vec3>> compositeBoxes() {
  // The OBB params of the course framework's BVH model (its Scene Integration example); the second
  // is the large central block.
  return {{{-0.425f, 0.25f, -0.53f}, {0.275f, 0.68f, 0.53f}},
          {{-0.75f, -1.0f, -1.0f}, {0.6f, 0.25f, 1.0f}},
          {{0.6f, -0.725f, -0.725f}, {1.0f, -0.03f, 0.725f}},
          {{-1.17f, -0.775f, -0.675f}, {-0.75f, 0.025f, 0.3f}}};
}

MeshData makeComposite() {
  MeshData m;
  for (const auto& [lo, hi] : compositeBoxes()) appendMesh(m, makeBox(lo, hi));
  return m;
}

namespace {

/// One bump of the monkey head's radius: r(d) += amplitude * exp(-|d - centre|^2 / width^2) for a
/// unit direction d (a negative amplitude is a dent).
struct Bump {
  glm::vec3 centre;
  float amplitude, width;
};

/// The monkey head's bumps: a muzzle, a brow, two eye sockets of different sizes (so that the head
/// is not mirror-symmetric), a lump on the crown and a chin. Fixed numbers: the mesh is the same
/// on every run.
constexpr Bump kMonkeyBumps[] = {
    {{0.0f, -0.29f, 0.96f}, 0.34f, 0.45f},  {{0.0f, 0.36f, 0.93f}, 0.14f, 0.5f}, {{-0.36f, 0.16f, 0.92f}, -0.2f, 0.22f},
    {{0.39f, 0.12f, 0.91f}, -0.15f, 0.26f}, {{0.2f, 0.96f, -0.2f}, 0.1f, 0.6f},  {{0.05f, -0.8f, 0.6f}, 0.12f, 0.3f},
};

/// The head's surface point in unit direction d: a radial graph (star-shaped around the origin,
/// so the surface never folds over itself), stretched a little per axis.
glm::vec3 monkeySurface(glm::vec3 d) {
  float r = 1.0f;
  for (const Bump& b : kMonkeyBumps) {
    const glm::vec3 c = glm::normalize(b.centre);
    r += b.amplitude * std::exp(-glm::dot(d - c, d - c) / (b.width * b.width));
  }
  return d * r * glm::vec3(1.0f, 0.92f, 0.96f);
}

/// Two triangles per cell of a grid of (rows + 1) x (columns + 1) vertices stored row by row from
/// `base`, each wound to face outward(a, b, c) (a direction the triangle must agree with).
template <class Outward>
void addGrid(MeshData& m, std::uint32_t base, std::uint32_t rows, std::uint32_t columns, Outward outward) {
  for (std::uint32_t k = 0; k < rows; ++k) {
    for (std::uint32_t s = 0; s < columns; ++s) {
      const std::uint32_t a = base + k * (columns + 1) + s, b = a + columns + 1, c = b + 1, d = a + 1;
      addTriangle(m, a, b, c, outward(a, b, c));
      addTriangle(m, a, c, d, outward(a, c, d));
    }
  }
}

/// `m` placed by the affine `world` (normals by its inverse transpose).
MeshData transformed(MeshData m, const glm::mat4& world) {
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(world)));
  for (auto& p : m.positions) p = glm::vec3(world * glm::vec4(p, 1.0f));
  for (auto& n : m.normals) n = glm::normalize(normalMatrix * n);
  return m;
}

}  // namespace

MeshData makeMonkeyHead(int segments, int rings) {
  if (segments < 3 || rings < 2) throw fw::Error("makeMonkeyHead: needs segments >= 3 and rings >= 2");
  MeshData m;
  const auto columns = static_cast<std::uint32_t>(segments + 1);
  for (int i = 0; i <= rings; ++i) {
    const float t = kPi * static_cast<float>(i) / static_cast<float>(rings);
    const bool pole = i == 0 || i == rings;
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2.0f * kPi * static_cast<float>(s % segments) / static_cast<float>(segments);
      const glm::vec3 d = pole ? glm::vec3(0.0f, i == 0 ? 1.0f : -1.0f, 0.0f)
                               : glm::vec3(std::sin(t) * std::cos(phi), std::cos(t), -std::sin(t) * std::sin(phi));
      addVertex(
          m, monkeySurface(d), glm::vec3(0.0f),
          {static_cast<float>(s) / static_cast<float>(segments), static_cast<float>(i) / static_cast<float>(rings)});
    }
  }
  // A radial graph: every face's outward normal has a positive part along the radius.
  addGrid(m, 0, static_cast<std::uint32_t>(rings), static_cast<std::uint32_t>(segments),
          [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
            return m.positions[a] + m.positions[b] + m.positions[c];
          });
  // Smooth normals: area-weighted face normals summed per surface point (the seam column and the
  // poles' vertices share one point each).
  const auto point = [&](std::uint32_t v) {
    const std::uint32_t ring = v / columns, s = v % columns;
    if (ring == 0) return 0u;
    if (ring == static_cast<std::uint32_t>(rings)) return 1u;
    return 2u + (ring - 1) * static_cast<std::uint32_t>(segments) + s % static_cast<std::uint32_t>(segments);
  };
  std::vector<glm::vec3> sum(2u + static_cast<std::size_t>(rings - 1) * static_cast<std::size_t>(segments),
                             glm::vec3(0.0f));
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const std::uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    const glm::vec3 n = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
    for (std::uint32_t v : {a, b, c}) sum[point(v)] += n;
  }
  for (std::size_t v = 0; v < m.positions.size(); ++v)
    m.normals[v] = glm::normalize(sum[point(static_cast<std::uint32_t>(v))]);
  // Two ears: flattened spheres on either side, each a closed mesh of its own.
  for (const float side : {-1.0f, 1.0f}) {
    glm::mat4 ear = glm::translate(glm::mat4(1.0f), {1.02f * side, 0.2f, -0.1f});
    ear = glm::rotate(ear, side * 0.35f, glm::vec3(0.0f, 1.0f, 0.0f));
    ear = glm::scale(ear, {0.14f, 0.34f, 0.3f});
    appendMesh(m, transformed(makeSphere(16, 8), ear));
  }
  return m;
}

MeshData makePyramid() {
  MeshData m;
  const glm::vec3 apex{0.0f, 1.0f, 0.0f};
  const glm::vec3 base[4] = {{-1, -1, -1}, {1, -1, -1}, {1, -1, 1}, {-1, -1, 1}};
  addQuad(m, {base[0], base[1], base[2], base[3]}, {0.0f, -1.0f, 0.0f});
  for (int k = 0; k < 4; ++k) {
    const glm::vec3 p = base[k], q = base[(k + 1) % 4];
    glm::vec3 n = glm::normalize(glm::cross(q - p, apex - p));
    if (glm::dot(n, (p + q + apex) / 3.0f) < 0.0f) n = -n;
    const auto a = addVertex(m, p, n, {0, 1});
    const auto b = addVertex(m, q, n, {1, 1});
    const auto c = addVertex(m, apex, n, {0.5f, 0});
    addTriangle(m, a, b, c, n);
  }
  return m;
}

MeshData makeTorusKnot(int p, int q, int segments, int sides, float tube) {
  if (segments < 3 || sides < 3 || tube <= 0.0f) throw fw::Error("makeTorusKnot: needs segments, sides >= 3, tube > 0");
  // The (p, q) knot on a torus of radii 0.75 and 0.25 (around Y): c(t) for t in [0, 2 pi].
  const auto curve = [&](float t) {
    const float r = 0.75f + 0.25f * std::cos(static_cast<float>(q) * t);
    return glm::vec3(r * std::cos(static_cast<float>(p) * t), 0.25f * std::sin(static_cast<float>(q) * t),
                     -r * std::sin(static_cast<float>(p) * t));
  };
  MeshData m;
  const float h = 1e-3f;
  for (int i = 0; i <= segments; ++i) {
    // Index i % segments: the last ring repeats the first exactly, so the tube closes.
    const float t = 2.0f * kPi * static_cast<float>(i % segments) / static_cast<float>(segments);
    const glm::vec3 c = curve(t), ahead = curve(t + h), behind = curve(t - h);
    const glm::vec3 tangent = glm::normalize(ahead - behind);
    // Frenet frame from the curve's second difference (its curvature never vanishes).
    const glm::vec3 bend = ahead - 2.0f * c + behind;
    const glm::vec3 normal = glm::normalize(bend - glm::dot(bend, tangent) * tangent);
    const glm::vec3 binormal = glm::cross(tangent, normal);
    for (int k = 0; k <= sides; ++k) {
      const float a = 2.0f * kPi * static_cast<float>(k % sides) / static_cast<float>(sides);
      const glm::vec3 n = std::cos(a) * normal + std::sin(a) * binormal;
      addVertex(
          m, c + tube * n, n,
          {static_cast<float>(i) / static_cast<float>(segments), static_cast<float>(k) / static_cast<float>(sides)});
    }
  }
  addGrid(
      m, 0, static_cast<std::uint32_t>(segments), static_cast<std::uint32_t>(sides),
      [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) { return m.normals[a] + m.normals[b] + m.normals[c]; });
  return m;
}

std::vector<NamedMesh> colliderTestPrimitives() {
  return {{"monkey", makeMonkeyHead()}, {"pyramid", makePyramid()}, {"knot", makeTorusKnot()}};
}

std::vector<NamedMesh> standardPrimitives() {
  return {{"cube", makeBox(glm::vec3{-1.0f}, glm::vec3{1.0f})},
          {"sphere", makeSphere()},
          {"torus", makeTorus()},
          {"cylinder", makeCylinder()},
          {"cone", makeCone()},
          {"capsule", makeCapsule()},
          {"plane", makePlane()},
          {"composite", makeComposite()},
          {"point", makePointMarker()}};
}

void writeObj(const std::filesystem::path& file, const MeshData& mesh, const std::string& name) {
  std::FILE* f = std::fopen(file.string().c_str(), "wb");
  if (f == nullptr) throw fw::Error(file.string() + ": cannot open for writing");
  std::fprintf(f, "# %s, written by testbed make-assets (CCW front faces, +Y up)\no %s\n", name.c_str(), name.c_str());
  for (const auto& p : mesh.positions) std::fprintf(f, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
  // OBJ's v axis points up; MeshData keeps glTF's top-left origin.
  for (const auto& t : mesh.uvs) std::fprintf(f, "vt %.9g %.9g\n", t.x, 1.0f - t.y);
  for (const auto& n : mesh.normals) std::fprintf(f, "vn %.9g %.9g %.9g\n", n.x, n.y, n.z);
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    std::fprintf(f, "f");
    for (int k = 0; k < 3; ++k) {
      const unsigned v = mesh.indices[i + static_cast<std::size_t>(k)] + 1u;
      std::fprintf(f, " %u/%u/%u", v, v, v);
    }
    std::fprintf(f, "\n");
  }
  const bool ok = std::ferror(f) == 0;
  if (std::fclose(f) != 0 || !ok) throw fw::Error(file.string() + ": write failed");
}

void writeGltf(const std::filesystem::path& file, const std::vector<NamedMesh>& meshes) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "testbed make-assets";
  tinygltf::Buffer buffer;
  tinygltf::Scene scene;
  auto addView = [&](const void* data, std::size_t size, int target) {
    const auto bytes = bytesOf(data, size);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.data.size();
    view.byteLength = size;
    view.target = target;
    buffer.data.insert(buffer.data.end(), bytes.begin(), bytes.end());
    model.bufferViews.push_back(view);
    return static_cast<int>(model.bufferViews.size() - 1);
  };
  auto addAccessor = [&](int view, int componentType, int type, std::size_t count) {
    tinygltf::Accessor a;
    a.bufferView = view;
    a.componentType = componentType;
    a.type = type;
    a.count = count;
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size() - 1);
  };
  for (const auto& [name, mesh] : meshes) {
    const std::size_t n = mesh.positions.size();
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    const int pos = addAccessor(addView(mesh.positions.data(), n * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER),
                                TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
    glm::vec3 lo{0.0f}, hi{0.0f};
    if (n != 0) lo = hi = mesh.positions[0];
    for (const auto& p : mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    model.accessors[static_cast<std::size_t>(pos)].minValues = {lo.x, lo.y, lo.z};
    model.accessors[static_cast<std::size_t>(pos)].maxValues = {hi.x, hi.y, hi.z};
    prim.attributes["POSITION"] = pos;
    prim.attributes["NORMAL"] =
        addAccessor(addView(mesh.normals.data(), n * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER),
                    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
    prim.attributes["TEXCOORD_0"] =
        addAccessor(addView(mesh.uvs.data(), n * sizeof(glm::vec2), TINYGLTF_TARGET_ARRAY_BUFFER),
                    TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, n);
    prim.indices = addAccessor(
        addView(mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
        TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, mesh.indices.size());
    tinygltf::Mesh gm;
    gm.name = name;
    gm.primitives.push_back(prim);
    model.meshes.push_back(gm);
    tinygltf::Node node;
    node.name = name;
    node.mesh = static_cast<int>(model.meshes.size() - 1);
    model.nodes.push_back(node);
    scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
  }
  model.buffers.push_back(buffer);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  const bool binary = file.extension() == ".glb";
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&model, file.string(), false, true, true, binary)) {
    throw fw::Error(file.string() + ": cannot write the glTF file");
  }
}

}  // namespace fw::scene
