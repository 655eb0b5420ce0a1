// Collider and role problems of a scene, each named by its file, its JSON path and what was
// expected: an unknown or non-string role, a box shorthand on a model whose mesh has no vertices,
// a bvh node with a huge child count, non-finite radii and extents (1e400 is refused by the JSON
// parser: the problem names the line, the column and the path of the number), "NaN" strings, bvh
// chains past the depth and nesting limits. (Unknown types, params lengths, negative radii,
// min > max and the depth limit are in scene_errors_test.cpp; a bvh cannot form a cycle: children
// are inline JSON, a tree; collider_mutation_test.cpp feeds it copies of itself.)
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fw/scene/scene.hpp"
#include "mutations.hpp"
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

// "HULL" (and a hull without points) is the convex hull of the mesh: the cube's 8 corners (by hand,
// scenes/assets/cube.obj spans [-1, 1]^3), fitted; a mesh without vertices is a problem naming it.
TEST(ColliderErrors, HullShorthandIsTheMeshsConvexHull) {
  for (const Json& collider : {Json("HULL"), Json{{"type", "hull"}}}) {
    const auto scene = fw::scene::loadSceneFromText(oneInstance(collider).dump(), kFile);
    ASSERT_TRUE(scene.models[0].collider.has_value());
    const fw::collision::Collider& shape = scene.models[0].collider->shape;
    ASSERT_EQ(shape.type, fw::collision::ShapeType::Hull);
    EXPECT_TRUE(scene.models[0].collider->fitted);
    const auto& vertices = shape.asHull().vertices;
    ASSERT_EQ(vertices.size(), 8u);
    for (const glm::vec3& v : vertices) EXPECT_EQ(glm::abs(v), glm::vec3(1.0f));
  }
  const auto dir = std::filesystem::temp_directory_path() / "fw_collider_errors";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "empty.obj") << "# no vertices\n";
  const std::string file = (dir / "scene.json").string();
  Json j = oneInstance("HULL");
  j["models"][0]["model"] = "empty.obj";
  EXPECT_TRUE(hasProblem(problemsOf(j, file), "/models/0/collider",
                         "expected a mesh to fit the HULL to, got a model without vertices", file));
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

/// The problems of loading `text` as kFile (none when it loads).
std::vector<std::string> problemsOfText(const std::string& text) {
  try {
    (void)fw::scene::loadSceneFromText(text, kFile);
  } catch (const fw::scene::SceneError& e) {
    return e.problems;
  }
  return {};
}

/// "line L, column C" of byte `at` of `text`, counted here independently of the loader.
std::string lineColumn(const std::string& text, std::size_t at) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < at; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

TEST(ColliderErrors, NumberBeyondDoubleNamesLineColumnAndPath) {
  // A radius, a box extent and a transform entry written as 1e400 (or -1e400): nlohmann refuses the
  // number while parsing; the problem still names where it is, in the text and in the document.
  struct Case {
    Json collider;
    std::string path;
  };
  const std::vector<Case> cases = {
      {{{"type", "sphere"}, {"params", {0, 0, 0, "@"}}}, "/models/0/collider/params/3"},
      {{{"type", "OBB"}, {"params", {-1, -1, -1, 1, "@", 1}}}, "/models/0/collider/params/4"},
      {{{"type", "BVH"}, {"children", {{{"type", "capsule"}, {"params", {0, 0, 0, 0, 1, 0, "@"}}}}}},
       "/models/0/collider/children/0/params/6"},
      {{{"type", "sphere"}, {"params", {0, 0, 0, 1}}, {"world", {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, "@", 0, 0, 1}}},
       "/models/0/collider/world/12"}};
  for (const std::string literal : {"1e400", "-1e400"}) {
    for (const Case& c : cases) {
      std::string text = oneInstance(c.collider).dump(2);
      const std::size_t at = text.find("\"@\"");
      ASSERT_NE(at, std::string::npos);
      text.replace(at, 3, literal);
      EXPECT_TRUE(hasProblem(problemsOfText(text), c.path,
                             "not valid JSON at " + lineColumn(text, at) + ": number overflow parsing '" + literal +
                                 "' (expected a finite number)"))
          << literal;
    }
  }
}

TEST(ColliderErrors, NonFiniteOrNonNumericValuesNameTheirPath) {
  for (const Json& bad : {Json("NaN"), Json("Infinity"), Json("-inf"), Json(nullptr), Json(1e39), Json(-1e39)}) {
    const auto problems = problemsOf(oneInstance({{"type", "sphere"}, {"params", {0, 0, 0, bad}}}));
    ASSERT_FALSE(problems.empty()) << bad.dump();
    EXPECT_EQ(problems[0].rfind(kFile + ": /models/0/collider/params/3: expected a finite number", 0), 0u)
        << problems[0];
  }
  // Bare NaN and Infinity are not JSON: the parser's problem names the number's place.
  for (const std::string literal : {"NaN", "Infinity"}) {
    std::string text = oneInstance({{"type", "OBB"}, {"params", {0, 0, 0, 1, 1, "@"}}}).dump();
    const std::size_t at = text.find("\"@\"");
    text.replace(at, 3, literal);
    const auto problems = problemsOfText(text);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].rfind(kFile + ": /models/0/collider/params/5: not valid JSON at line 1, column ", 0), 0u)
        << problems[0];
  }
}

/// The problems of a scene whose model's collider is a bvh chain `levels` deep.
std::vector<std::string> problemsOfChain(std::size_t levels) {
  std::string text = oneInstance("@@").dump();
  return problemsOfText(text.replace(text.find("\"@@\""), 4, scene_test::bvhChain(levels)));
}

/// "/models/0/collider" followed by `levels` times "/children/0".
std::string chainPath(int levels) {
  std::string path = "/models/0/collider";
  for (int i = 0; i < levels; ++i) path += "/children/0";
  return path;
}

TEST(ColliderErrors, ExtremeDepthNamesThePathWhereTheLimitIsPassed) {
  // 64 levels of JSON nesting: the document is 1 level, the models array 2, the model 3, its
  // collider 4, then 2 per bvh level; the first object past 64 is refused at its path.
  const auto problems = problemsOfChain(20000);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_TRUE(hasProblem(problems, chainPath(30) + "/children",
                         "expected JSON nested at most 64 levels deep, got deeper nesting"));
  // Within the nesting limit the collider's own depth limit applies (scene_errors_test.cpp): 16 loads.
  EXPECT_TRUE(problemsOfChain(16).empty());
}

TEST(ColliderErrors, EveryRenderModeAndViewNameIsAcceptedInTheScene) {
  for (const std::string& mode : fw::scene::renderModeNames()) {
    Json j = oneInstance("AABB");
    j["render"] = {{"mode", mode}};
    EXPECT_EQ(fw::scene::loadSceneFromText(j.dump(), kFile).render.mode, mode);
  }
  for (const std::string& view : fw::scene::viewNames()) {
    Json j = oneInstance("AABB");
    j["render"] = {{"view", view}};
    EXPECT_EQ(fw::scene::loadSceneFromText(j.dump(), kFile).render.view, view);
  }
}

TEST(ColliderErrors, EveryUnknownKeyIsWarnedAboutWithItsPath) {
  Json j = oneInstance({{"type", "BVH"}, {"children", {{{"type", "point"}, {"params", {0, 0, 0}}, {"zz", 1}}}}});
  j["instances"][0]["elements"][0]["eulerAngle"] = {0, 90, 0};
  j["camera"] = {{"zoom", 30}};
  const auto scene = fw::scene::loadSceneFromText(j.dump(), kFile);
  const std::vector<std::string> expected = {
      kFile + ": /models/0/collider/children/0/zz: unknown key (ignored)",
      kFile + ": /instances/0/elements/0/eulerAngle: unknown key (ignored); did you mean \"eulerAngles\"?",
      kFile + ": /camera/zoom: unknown key (ignored)"};
  EXPECT_EQ(scene.warnings, expected);
}

TEST(ColliderErrors, ColliderPlacedBeyondTheFloatRangeNamesTheInstance) {
  // Every number is within the scene's |x| <= 1e6, but six bvh levels each scaling by 1e6 under an
  // instance scale of 1e6 put the leaf near 1e42, past the float range the world keeps bounds in.
  const Json scaled = {1e6, 0, 0, 0, 0, 1e6, 0, 0, 0, 0, 1e6, 0, 0, 0, 0, 1};
  Json node = {{"type", "sphere"}, {"params", {0, 0, 0, 1}}};
  for (int i = 0; i < 6; ++i) node = Json{{"type", "BVH"}, {"world", scaled}, {"children", Json::array({node})}};
  Json j = oneInstance(node);
  j["instances"][0]["elements"][0]["scale"] = 1e6;
  const auto problems = problemsOf(j);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].rfind(kFile + ": /instances/0/elements/0: expected a transform that keeps the model's "
                                      "collider within the float range",
                              0),
            0u)
      << problems[0];
  j["instances"][0]["elements"][0]["scale"] = 1;  // 1e36: within the range
  EXPECT_TRUE(problemsOf(j).empty());
}

}  // namespace
