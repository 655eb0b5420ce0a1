// Mesh loaders and the shipped generated meshes: OBJ and glTF give the same triangles, the shipped
// files are what the generator makes, faces wind CCW seen from outside, fitted boxes are tight,
// and broken mesh files fail with a message naming the file.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <vector>

#include "fw/base/mesh_data.hpp"
#include "fw/scene/primitives.hpp"
#include "fw/scene/scene.hpp"
#include "test_util.hpp"

namespace {

using fw::MeshData;
using fw::scene::MeshFormat;
using scene_test::scenesDir;

const std::filesystem::path kAssets = scenesDir() / "assets";

/// One corner: position, normal, uv.
using Corner = std::array<float, 8>;
/// Triangle as its corners, rotated so the smallest comes first (winding kept).
using Triangle = std::array<Corner, 3>;

Corner corner(const MeshData& m, std::uint32_t i) {
  return {m.positions[i].x, m.positions[i].y, m.positions[i].z, m.normals[i].x,
          m.normals[i].y,   m.normals[i].z,   m.uvs[i].x,       m.uvs[i].y};
}

/// Triangles keyed by their exact positions (the files carry floats that round-trip), with their corners.
std::multimap<std::array<float, 9>, Triangle> triangleSet(const MeshData& m) {
  std::multimap<std::array<float, 9>, Triangle> out;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    Triangle tri{corner(m, m.indices[t]), corner(m, m.indices[t + 1]), corner(m, m.indices[t + 2])};
    std::size_t first = 0;
    for (std::size_t k = 1; k < 3; ++k)
      if (tri[k] < tri[first]) first = k;
    std::rotate(tri.begin(), tri.begin() + static_cast<std::ptrdiff_t>(first), tri.end());
    std::array<float, 9> key{};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c)
        key[static_cast<std::size_t>(3 * k + c)] = tri[static_cast<std::size_t>(k)][static_cast<std::size_t>(c)];
    out.emplace(key, tri);
  }
  return out;
}

/// Same triangles (same winding), with normals and uvs equal within `tolerance`.
void expectSameTriangles(const MeshData& a, const MeshData& b, float tolerance, const std::string& what) {
  auto sa = triangleSet(a), sb = triangleSet(b);
  ASSERT_EQ(sa.size(), sb.size()) << what;
  std::size_t mismatches = 0;
  for (const auto& [key, tri] : sa) {
    auto range = sb.equal_range(key);
    bool found = false;
    for (auto it = range.first; it != range.second && !found; ++it) {
      bool same = true;
      for (std::size_t k = 0; k < 3; ++k)
        for (std::size_t c = 3; c < 8; ++c) same = same && std::abs(tri[k][c] - it->second[k][c]) <= tolerance;
      if (same) {
        found = true;
        sb.erase(it);
      }
    }
    mismatches += found ? 0 : 1;
  }
  EXPECT_EQ(mismatches, 0u) << what;
}

class Primitive : public ::testing::TestWithParam<std::string> {
 protected:
  [[nodiscard]] MeshData generated() const {
    for (const auto& m : fw::scene::standardPrimitives())
      if (m.name == GetParam()) return m.mesh;
    throw std::runtime_error("no primitive " + GetParam());
  }
};

TEST_P(Primitive, ObjAndGltfFilesGiveTheSameTriangles) {
  const auto obj = fw::scene::loadMesh(kAssets / (GetParam() + ".obj"), MeshFormat::Obj);
  const auto gltf = fw::scene::loadMesh(kAssets / (GetParam() + ".gltf"), MeshFormat::Gltf);
  expectSameTriangles(obj, gltf, 1e-6f, GetParam());
}

TEST_P(Primitive, ShippedFilesAreWhatTheGeneratorMakes) {
  const auto gltf = fw::scene::loadMesh(kAssets / (GetParam() + ".gltf"), MeshFormat::Gltf);
  expectSameTriangles(gltf, generated(), 0.0f, GetParam() + ".gltf");
  const auto node = fw::scene::loadMesh(kAssets / "primitives.gltf", MeshFormat::Gltf, GetParam());
  expectSameTriangles(node, generated(), 0.0f, "primitives.gltf node " + GetParam());
}

TEST_P(Primitive, FrontFacesAreCounterClockwiseFromOutside) {
  const MeshData m = fw::scene::loadMesh(kAssets / (GetParam() + ".obj"), MeshFormat::Obj);
  glm::vec3 centre{0.0f};
  for (const auto& p : m.positions) centre += p / static_cast<float>(m.positions.size());
  std::size_t disagree = 0, inward = 0;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const std::uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    const glm::vec3 n = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
    if (glm::dot(n, m.normals[a] + m.normals[b] + m.normals[c]) <= 0.0f) ++disagree;
    // Convex closed shapes: the face also points away from the centre.
    const bool convex = GetParam() == "cube" || GetParam() == "sphere" || GetParam() == "cylinder" ||
                        GetParam() == "cone" || GetParam() == "capsule" || GetParam() == "point";
    if (convex && glm::dot(n, (m.positions[a] + m.positions[b] + m.positions[c]) / 3.0f - centre) <= 0.0f) ++inward;
  }
  EXPECT_EQ(disagree, 0u);
  EXPECT_EQ(inward, 0u);
}

INSTANTIATE_TEST_SUITE_P(Shipped, Primitive,
                         ::testing::Values("cube", "sphere", "torus", "cylinder", "cone", "capsule", "plane",
                                           "composite", "point"));

TEST(Primitive, GlbAndGltfTorusAgree) {
  expectSameTriangles(fw::scene::loadMesh(kAssets / "torus.glb", MeshFormat::Gltf),
                      fw::scene::loadMesh(kAssets / "torus.gltf", MeshFormat::Gltf), 0.0f, "torus.glb");
}

TEST(Primitive, UnitSphereNormalsArePositions) {
  const MeshData m = fw::scene::loadMesh(kAssets / "sphere.gltf", MeshFormat::Gltf);
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_NEAR(glm::length(m.positions[i]), 1.0f, 1e-5f);
    EXPECT_NEAR(glm::length(m.normals[i] - m.positions[i]), 0.0f, 1e-5f);
  }
}

TEST(Primitive, CompositeBoxesMatchTheBvhColliderInTheScene) {
  const auto scene = fw::scene::loadScene(scenesDir() / "colliders.json");
  const auto& collider = scene.model("BVH").collider;
  ASSERT_TRUE(collider.has_value());
  const auto boxes = fw::scene::compositeBoxes();
  ASSERT_EQ(collider->shape.children.size(), boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const auto& child = collider->shape.children[i];
    const auto& p = child.params;
    ASSERT_EQ(fw::collision::paramCount(child.type), 6);  // a box: [min xyz, max xyz]
    for (int a = 0; a < 3; ++a) {
      EXPECT_EQ(p[static_cast<std::size_t>(a)], boxes[i].first[a]);
      EXPECT_EQ(p[static_cast<std::size_t>(a + 3)], boxes[i].second[a]);
    }
  }
}

// ---- fitted colliders ("collider": "AABB"/"OBB" or empty params) ----

/// A model whose collider was fitted as a box, and the box's params (min x, y, z, max x, y, z).
struct FittedBox {
  const fw::scene::Model& model;
  const std::array<float, 7>& params;
};

/// The models of `scene` whose collider was fitted as a box of `type` (aabb or obb: 6 params).
std::vector<FittedBox> fittedBoxes(const fw::scene::Scene& scene, fw::collision::ShapeType type) {
  EXPECT_EQ(fw::collision::paramCount(type), 6);
  std::vector<FittedBox> out;
  for (const auto& m : scene.models) {
    if (m.collider && m.collider->fitted && m.collider->shape.type == type)
      out.push_back({m, m.collider->shape.params});
  }
  return out;
}

TEST(FittedCollider, AabbContainsEveryVertexAndTouchesEachFace) {
  const auto scene = fw::scene::loadScene(scenesDir() / "colliders.json");
  const auto fitted = fittedBoxes(scene, fw::collision::ShapeType::Aabb);
  for (const auto& [m, p] : fitted) {
    EXPECT_EQ(m.collider->shape.world, glm::mat4(1.0f)) << m.id << ": a fitted aabb sits in the model's own axes";
    std::array<bool, 6> touched{};
    for (const auto& v : m.mesh.positions) {
      for (int a = 0; a < 3; ++a) {
        EXPECT_GE(v[a], p[static_cast<std::size_t>(a)]) << m.id;
        EXPECT_LE(v[a], p[static_cast<std::size_t>(a + 3)]) << m.id;
        touched[static_cast<std::size_t>(a)] =
            touched[static_cast<std::size_t>(a)] || v[a] == p[static_cast<std::size_t>(a)];
        touched[static_cast<std::size_t>(a + 3)] =
            touched[static_cast<std::size_t>(a + 3)] || v[a] == p[static_cast<std::size_t>(a + 3)];
      }
    }
    for (std::size_t f = 0; f < 6; ++f) EXPECT_TRUE(touched[f]) << m.id << " face " << f << " is not tight";
  }
  EXPECT_GE(fitted.size(), 2u);  // Torus (empty params) and Cube (shorthand)
}

TEST(FittedCollider, ObbContainsEveryVertexInItsFrame) {
  const auto scene = fw::scene::loadScene(scenesDir() / "colliders.json");
  const auto fitted = fittedBoxes(scene, fw::collision::ShapeType::Obb);
  for (const auto& [m, p] : fitted) {
    const glm::mat4 toBox = glm::inverse(m.collider->shape.world);
    for (const auto& v : m.mesh.positions) {
      const glm::vec3 q = glm::vec3(toBox * glm::vec4(v, 1.0f));
      for (int a = 0; a < 3; ++a) {
        EXPECT_GE(q[a], p[static_cast<std::size_t>(a)] - 1e-4f) << m.id;
        EXPECT_LE(q[a], p[static_cast<std::size_t>(a + 3)] + 1e-4f) << m.id;
      }
    }
    EXPECT_FALSE(m.collider->visible && m.id == "Cylinder") << "the shorthand is invisible";
  }
  EXPECT_GE(fitted.size(), 2u);  // Cone (no params) and Cylinder (shorthand)
}

// ---- loader errors and generated normals ----

std::filesystem::path writeTemp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "fw_scene_mesh_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary) << text;
  return dir / name;
}

std::string errorOf(const std::filesystem::path& file, MeshFormat format, const std::string& node = {}) {
  try {
    (void)fw::scene::loadMesh(file, format, node);
  } catch (const fw::Error& e) {
    return e.what();
  }
  return {};
}

TEST(MeshErrors, NameTheFileAndTheProblem) {
  struct Case {
    std::string name, text;
    MeshFormat format;
    std::string expectation;
  };
  const std::vector<Case> cases = {
      {"index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n", MeshFormat::Obj, "out of range"},
      {"empty.obj", "# nothing\nv 0 0 0\n", MeshFormat::Obj, "no triangles"},
      {"inf.obj", "v 1e999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", MeshFormat::Obj, "NaN or infinite"},
      {"broken.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"meshes\": [", MeshFormat::Gltf, "glTF parse error"},
      {"nomesh.gltf", "{\"asset\": {\"version\": \"2.0\"}}", MeshFormat::Gltf, "no triangles"},
      {"garbage.glb", "glTF\x02\x00\x00\x00garbage", MeshFormat::Gltf, "glTF parse error"},
  };
  for (const auto& c : cases) {
    const auto file = writeTemp(c.name, c.text);
    const std::string e = errorOf(file, c.format);
    EXPECT_EQ(e.rfind(file.string() + ": ", 0), 0u) << c.name << ": " << e;
    EXPECT_NE(e.find(c.expectation), std::string::npos) << c.name << ": " << e;
  }
  const std::string missing = errorOf(kAssets / "nope.obj", MeshFormat::Obj);
  EXPECT_NE(missing.find("nope.obj: file not found"), std::string::npos) << missing;
  const std::string node = errorOf(kAssets / "primitives.gltf", MeshFormat::Gltf, "teapot");
  EXPECT_NE(node.find("no mesh named \"teapot\" (meshes: \"cube\""), std::string::npos) << node;
}

TEST(MeshLoader, GltfIndexOutOfRangeIsAnError) {
  MeshData bad = fw::scene::makePlane();
  bad.indices[1] = 99;
  const auto file = std::filesystem::temp_directory_path() / "fw_scene_mesh_test" / "badindex.gltf";
  std::filesystem::create_directories(file.parent_path());
  fw::scene::writeGltf(file, {{"plane", bad}});
  const std::string e = errorOf(file, MeshFormat::Gltf);
  EXPECT_NE(e.find("is 99, out of range (4 vertices)"), std::string::npos) << e;
}

TEST(MeshLoader, MissingNormalsBecomeFlatFaceNormals) {
  const auto file = writeTemp("nonormals.obj", "v 0 0 0\nv 1 0 0\nv 0 0 -1\nv 0 1 0\nf 1 2 3\nf 1 2 4\n");
  const MeshData m = fw::scene::loadMesh(file, MeshFormat::Obj);
  ASSERT_EQ(m.indices.size(), 6u);
  for (std::size_t t = 0; t < 6; t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(glm::length(m.normals[m.indices[t + k]] - n), 0.0f, 1e-6f);
  }
  // Shared corners of faces with different normals are separate vertices.
  EXPECT_EQ(m.positions.size(), 6u);
}

TEST(MeshLoader, ObjDeIndexesIntoUniqueTriples) {
  // Two triangles sharing an edge with the same normals and uvs share those two vertices.
  const auto file = writeTemp("shared.obj",
                              "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvn 0 0 1\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                              "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n");
  const MeshData m = fw::scene::loadMesh(file, MeshFormat::Obj);
  EXPECT_EQ(m.positions.size(), 4u);
  EXPECT_EQ(m.indices.size(), 6u);
  EXPECT_EQ(m.uvs[m.indices[0]], glm::vec2(0.0f, 1.0f));  // OBJ v up -> top-left origin
}

}  // namespace
