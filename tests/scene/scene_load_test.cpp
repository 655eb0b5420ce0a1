// The shipped scenes load with the counts their JSON holds, and transforms compose as documented.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "fw/scene/image_file.hpp"
#include "fw/scene/png.hpp"
#include "fw/scene/scene.hpp"
#include "test_util.hpp"

namespace {

using scene_test::scenesDir;

class ShippedScene : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedScene, LoadsWithTheCountsItsJsonHolds) {
  const auto file = scenesDir() / (GetParam() + ".json");
  const auto json = nlohmann::json::parse(scene_test::readText(file));
  std::size_t instances = 0;
  for (const auto& group : json["instances"]) instances += group["elements"].size();
  const std::size_t lights =
      json.contains("lights") && json["lights"].contains("point") ? json["lights"]["point"].size() : 0;

  const fw::scene::Scene scene = fw::scene::loadScene(file);
  EXPECT_EQ(scene.models.size(), json["models"].size());
  EXPECT_EQ(scene.textures.size(), json.value("textures", nlohmann::json::array()).size());
  EXPECT_EQ(scene.instanceCount(), instances);
  EXPECT_EQ(scene.techniques.size(), json["instances"].size());
  EXPECT_EQ(scene.lights.points.size(), lights);
  EXPECT_TRUE(scene.warnings.empty());
  for (const auto& m : scene.models) {
    EXPECT_FALSE(m.mesh.indices.empty()) << m.id;
    EXPECT_EQ(m.mesh.normals.size(), m.mesh.positions.size()) << m.id;
    EXPECT_EQ(m.mesh.uvs.size(), m.mesh.positions.size()) << m.id;
  }
  for (const auto& t : scene.techniques) {
    for (const auto& inst : t.instances) EXPECT_NO_THROW((void)scene.model(inst.model)) << inst.id;
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, ShippedScene, ::testing::Values("shapes", "colliders", "many_lights"));

TEST(ShippedScene, UsesBothMeshLoaders) {
  bool obj = false, gltf = false;
  for (const char* name : {"shapes", "colliders", "many_lights"}) {
    for (const auto& m : fw::scene::loadScene(scenesDir() / (std::string(name) + ".json")).models) {
      (m.format == fw::scene::MeshFormat::Obj ? obj : gltf) = true;
    }
  }
  EXPECT_TRUE(obj);
  EXPECT_TRUE(gltf);
}

/// Rotation about a unit axis by `degrees`, written out (Rodrigues), independent of glm::rotate.
std::array<std::array<double, 4>, 4> rotation(int axis, double degrees) {
  const double a = degrees * 3.14159265358979323846 / 180.0, c = std::cos(a), s = std::sin(a);
  std::array<std::array<double, 4>, 4> r{};  // r[row][col]
  for (int i = 0; i < 4; ++i) r[i][i] = 1.0;
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  r[u][u] = c;
  r[u][v] = -s;
  r[v][u] = s;
  r[v][v] = c;
  return r;
}

std::array<std::array<double, 4>, 4> multiply(const std::array<std::array<double, 4>, 4>& a,
                                              const std::array<std::array<double, 4>, 4>& b) {
  std::array<std::array<double, 4>, 4> out{};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      for (int k = 0; k < 4; ++k) out[i][j] += a[i][k] * b[k][j];
  return out;
}

TEST(Transform, TrsAndMatrixMatchAnIndependentComposition) {
  // world = T * Ry * Rx * Rz * S, composed here in double with hand-written rotations.
  const double t[3] = {1.5, -2.0, 3.25}, e[3] = {20.0, -35.0, 70.0}, s[3] = {2.0, 0.5, 1.5};
  std::array<std::array<double, 4>, 4> T{}, S{};
  for (int i = 0; i < 4; ++i) T[i][i] = S[i][i] = 1.0;
  for (int i = 0; i < 3; ++i) T[i][3] = t[i], S[i][i] = s[i];
  const auto expected =
      multiply(multiply(multiply(multiply(T, rotation(1, e[1])), rotation(0, e[0])), rotation(2, e[2])), S);
  nlohmann::json matrix = nlohmann::json::array();
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) matrix.push_back(expected[row][col]);  // column-major
  const nlohmann::json scene = {
      {"models", {{{"id", "cube"}, {"model", "assets/cube.obj"}, {"format", "OBJ"}}}},
      {"instances",
       {{{"technique", "Lit"},
         {"elements",
          {{{"id", "trs"}, {"model", "cube"}, {"translate", t}, {"eulerAngles", {e[0], e[1], e[2]}}, {"scale", s}},
           {{"id", "matrix"}, {"model", "cube"}, {"matrix", matrix}},
           {{"id", "identity"}, {"model", "cube"}}}}}}}};
  const auto loaded = fw::scene::loadSceneFromText(scene.dump(), scenesDir() / "inline.json");
  const auto& inst = loaded.techniques.at(0).instances;
  ASSERT_EQ(inst.size(), 3u);
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) {
      EXPECT_NEAR(inst[0].world[col][row], expected[row][col], 1e-5) << "trs " << row << "," << col;
      EXPECT_NEAR(inst[1].world[col][row], expected[row][col], 1e-6) << "matrix " << row << "," << col;
      EXPECT_EQ(inst[2].world[col][row], row == col ? 1.0f : 0.0f);
    }
  }
}

TEST(Camera, ProjectionMapsNearAndFarToVulkanDepthWithYDown) {
  fw::scene::Camera c;
  c.position = {0, 0, 5};
  c.target = {0, 0, 0};
  const glm::mat4 vp = c.projection(1.0f) * c.view();
  auto ndc = [&](glm::vec3 p) {
    const glm::vec4 q = vp * glm::vec4(p, 1.0f);
    return glm::vec3(q) / q.w;
  };
  EXPECT_NEAR(ndc({0, 0, 5 - c.nearPlane}).z, 0.0f, 1e-4);
  EXPECT_NEAR(ndc({0, 0, 5 - c.farPlane}).z, 1.0f, 1e-4);
  EXPECT_LT(ndc({0, 1, 0}).y, 0.0f);  // world up is clip-space up (negative y) in Vulkan
}

// The one image decoder: a PNG written byte by byte decodes to the same bytes (odd size, every
// channel and alpha varied), and a missing file is a failure with a reason, not a throw.
TEST(DecodeImage, PngRoundTripGivesTheWrittenBytes) {
  constexpr std::uint32_t w = 7, h = 5;
  std::vector<std::uint8_t> rgba(std::size_t{w} * h * 4);
  for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<std::uint8_t>((i * 37 + 11) % 256);
  const auto file = std::filesystem::temp_directory_path() / "fw_scene_decode_image_test.png";
  fw::scene::writePng(file, static_cast<int>(w), static_cast<int>(h), rgba);
  const fw::scene::DecodedImage image = fw::scene::decodeImage(file);
  EXPECT_TRUE(image.failure.empty()) << image.failure;
  EXPECT_EQ(image.width, w);
  EXPECT_EQ(image.height, h);
  EXPECT_EQ(image.rgba, rgba);
}

TEST(DecodeImage, MissingFileIsAFailureWithAReason) {
  const fw::scene::DecodedImage image = fw::scene::decodeImage("no/such/texture.png");
  EXPECT_FALSE(image.failure.empty());
  EXPECT_TRUE(image.rgba.empty());
}

}  // namespace
