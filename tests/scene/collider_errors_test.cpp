// Collider and role problems of a scene, each named by its file, its JSON path and what was
// expected: an unknown or non-string role, a box shorthand on a model whose mesh has no vertices,
// a bvh node with a huge child count. (Unknown types, params lengths, negative radii, min > max and
// the depth limit are in scene_errors_test.cpp; a bvh cannot form a cycle: children are inline.)
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

#include "fw/scene/scene.hpp"
#include "test_util.hpp"

namespace {

using Json = nlohmann::json;

/// One model "m" (a cube mesh) and one instance "a" of it.
Json oneInstance(const Json& collider) {
  return Json{{"models", {{{"id", "m"}, {"model", "assets/cube.obj"}, {"format", "OBJ"}, {"collider", collider}}}},
              {"instances", {{{"technique", "L"}, {"elements", {{{"id", "a"}, {"model", "m"}}}}}}}};
}

const std::string kFile = (scene_test::scenesDir() / "collider_case.json").string();

/// The problems of loading `j` as kFile (none when it loads).
std::vector<std::string> problemsOf(const Json& j, const std::string& file = kFile) {
  try {
    (void)fw::scene::loadSceneFromText(j.dump(), file);
  } catch (const fw::scene::SceneError& e) {
    return e.problems;
  }
  return {};
}

/// True when one problem is exactly "kFile: path: what".
::testing::AssertionResult hasProblem(const std::vector<std::string>& problems, const std::string& path,
                                      const std::string& what, const std::string& file = kFile) {
  std::string all;
  for (const auto& p : problems) {
    if (p == file + ": " + path + ": " + what) return ::testing::AssertionSuccess();
    all += p + "\n";
  }
  return ::testing::AssertionFailure() << "wanted \"" << file << ": " << path << ": " << what << "\", got:\n" << all;
}

TEST(ColliderErrors, RolesLoad) {
  Json j = oneInstance("AABB");
  j["instances"][0]["elements"].push_back({{"id", "b"}, {"model", "m"}, {"role", "mover"}});
  j["instances"][0]["elements"].push_back({{"id", "c"}, {"model", "m"}, {"role", "trigger"}});
  j["instances"][0]["elements"].push_back({{"id", "d"}, {"model", "m"}, {"role", "static"}});
  const auto scene = fw::scene::loadSceneFromText(j.dump(), kFile);
  const auto& is = scene.techniques[0].instances;
  ASSERT_EQ(is.size(), 4u);
  EXPECT_EQ(is[0].role, fw::scene::InstanceRole::Static);  // the default
  EXPECT_EQ(is[1].role, fw::scene::InstanceRole::Mover);
  EXPECT_EQ(is[2].role, fw::scene::InstanceRole::Trigger);
  EXPECT_EQ(is[3].role, fw::scene::InstanceRole::Static);
}

TEST(ColliderErrors, UnknownRoleNamesPathAndAcceptedValues) {
  Json j = oneInstance("AABB");
  j["instances"][0]["elements"][0]["role"] = "player";
  EXPECT_TRUE(hasProblem(problemsOf(j), "/instances/0/elements/0/role",
                         "expected \"static\", \"mover\" or \"trigger\", got \"player\""));
  j["instances"][0]["elements"][0]["role"] = "Mover";  // names are exact
  EXPECT_TRUE(hasProblem(problemsOf(j), "/instances/0/elements/0/role",
                         "expected \"static\", \"mover\" or \"trigger\", got \"Mover\""));
}

TEST(ColliderErrors, RoleThatIsNotAStringNamesItsPath) {
  Json j = oneInstance("AABB");
  j["instances"][0]["elements"][0]["role"] = 3;
  EXPECT_TRUE(hasProblem(problemsOf(j), "/instances/0/elements/0/role", "expected a string, got the number 3"));
}

TEST(ColliderErrors, ShorthandOnAModelWithoutVerticesNamesTheCollider) {
  const auto dir = std::filesystem::temp_directory_path() / "fw_collider_errors";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "empty.obj") << "# no vertices\n";
  const std::string file = (dir / "scene.json").string();
  for (const Json& collider : {Json("OBB"), Json("AABB"), Json{{"type", "OBB"}}}) {
    Json j = oneInstance(collider);
    j["models"][0]["model"] = "empty.obj";
    const auto problems = problemsOf(j, file);
    const std::string box = collider.is_string() ? collider.get<std::string>() : "OBB";
    EXPECT_TRUE(hasProblem(problems, "/models/0/collider",
                           "expected a mesh to fit the " + box + " to, got a model without vertices", file));
  }
}

TEST(ColliderErrors, HugeChildCountIsRefusedWithItsPath) {
  const Json leaf = {{"type", "point"}, {"params", {0, 0, 0}}};
  Json inner = {{"type", "BVH"}, {"children", Json::array()}};
  for (int i = 0; i < 65537; ++i) inner["children"].push_back(leaf);
  const Json root = {{"type", "BVH"}, {"children", {leaf, inner}}};
  EXPECT_TRUE(hasProblem(problemsOf(oneInstance(root)), "/models/0/collider/children/1/children",
                         "expected at most 65536 children in one BVH node, got 65537"));
  inner["children"].erase(inner["children"].begin());  // 65,536: allowed
  EXPECT_TRUE(problemsOf(oneInstance(Json{{"type", "BVH"}, {"children", {leaf, inner}}})).empty());
}

}  // namespace
