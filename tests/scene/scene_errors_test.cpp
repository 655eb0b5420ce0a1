// Every class of scene error produces a message naming the file, the exact JSON path and what was
// expected; several problems are all reported; typos of known keys only warn.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <fstream>
#include <functional>

#include "fw/scene/scene.hpp"
#include "test_util.hpp"

namespace {

using Json = nlohmann::json;
using scene_test::scenesDir;

/// A small valid scene; each case breaks one thing in it.
Json baseScene() {
  return Json::parse(R"({
    "assets": [ { "id": "prims", "file": "assets/primitives.gltf", "format": "GLTF" } ],
    "models": [
      { "id": "cube", "VD": "VD", "model": "assets/cube.obj", "format": "OBJ",
        "collider": { "type": "AABB", "visible": true, "params": [-1, -1, -1, 1, 1, 1] } },
      { "id": "ball", "model": "prims", "format": "ASSET", "node": "sphere", "collider": "OBB" }
    ],
    "textures": [ { "id": "tex", "texture": "assets/palette.png", "format": "C" } ],
    "instances": [ { "technique": "Lit", "elements": [
      { "id": "a", "model": "cube", "texture": ["tex"], "translate": [0, 0, 0] },
      { "id": "b", "model": "ball", "texture": ["tex"], "translate": [2, 0, 0], "color": [1, 0.5, 0.5] }
    ] } ],
    "camera": { "position": [0, 2, 6], "target": [0, 0, 0], "up": [0, 1, 0], "fovY": 60, "near": 0.1, "far": 100 },
    "lights": { "ambient": [0.1, 0.1, 0.1], "point": [ { "position": [0, 3, 0], "color": [1, 1, 1], "intensity": 2, "radius": 8 } ] },
    "render": { "mode": "deferred", "view": "composite", "width": 640, "height": 480 }
  })");
}

const std::string kFile = (scenesDir() / "error_case.json").string();

struct ErrorCase {
  std::string name;
  std::function<void(Json&)> breakIt;
  std::string path;         ///< the JSON pointer the message must name
  std::string expectation;  ///< a substring of what was expected / what is wrong
};

std::vector<std::string> problemsOf(const Json& j) {
  try {
    (void)fw::scene::loadSceneFromText(j.dump(), kFile);
  } catch (const fw::scene::SceneError& e) {
    return e.problems;
  }
  return {};
}

class SceneErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST(SceneErrors, BaseSceneIsValid) { EXPECT_TRUE(problemsOf(baseScene()).empty()); }

TEST_P(SceneErrors, NamesFilePathAndExpectation) {
  const ErrorCase& c = GetParam();
  Json j = baseScene();
  c.breakIt(j);
  const auto problems = problemsOf(j);
  ASSERT_FALSE(problems.empty()) << "no error for " << c.name;
  const std::string prefix = kFile + ": " + c.path + ": ";
  bool found = false;
  for (const auto& p : problems)
    found = found || (p.rfind(prefix, 0) == 0 && p.find(c.expectation) != std::string::npos);
  std::string all;
  for (const auto& p : problems) all += p + "\n";
  EXPECT_TRUE(found) << "wanted \"" << prefix << "...'" << c.expectation << "'...\", got:\n" << all;
}

std::vector<ErrorCase> cases() {
  const std::string inst = "/instances/0/elements/0";
  return {
      {"WrongTypeTranslate", [](Json& j) { j["instances"][0]["elements"][0]["translate"] = "x"; }, inst + "/translate",
       "expected an array of 3 finite numbers, got a string"},
      {"WrongLengthTranslate",
       [](Json& j) {
         j["instances"][0]["elements"][0]["translate"] = {1, 2};
       },
       inst + "/translate", "expected an array of 3 finite numbers, got an array of 2 elements"},
      {"HugeTranslate", [](Json& j) { j["instances"][0]["elements"][0]["translate"][0] = 1e7; }, inst + "/translate/0",
       "expected a finite number with |x| <= 1e6, got the number 10000000"},
      {"HugeMatrix",
       [](Json& j) {
         auto& e = j["instances"][0]["elements"][0];
         e.erase("translate");
         e["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 2e6, 0, 1};
       },
       inst + "/matrix/13", "expected a finite number with |x| <= 1e6"},
      {"NonAffineMatrix",
       [](Json& j) {
         auto& e = j["instances"][0]["elements"][0];
         e.erase("translate");
         e["matrix"] = {1, 0, 0, 0.5, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
       },
       inst + "/matrix", "expected an affine matrix"},
      {"MatrixAndTrs", [](Json& j) { j["instances"][0]["elements"][0]["matrix"] = Json::array(); }, inst,
       "expected either \"matrix\" or \"translate\""},
      {"UnknownModel", [](Json& j) { j["instances"][0]["elements"][0]["model"] = "cub"; }, inst + "/model",
       "unknown model id \"cub\" (known models: \"cube\", \"ball\")"},
      {"UnknownTexture", [](Json& j) { j["instances"][0]["elements"][0]["texture"] = {"texx"}; }, inst + "/texture/0",
       "unknown texture id \"texx\" (known textures: \"tex\")"},
      {"UnknownAsset", [](Json& j) { j["models"][1]["model"] = "primz"; }, "/models/1/model",
       "unknown asset id \"primz\" (known assets: \"prims\")"},
      {"UnknownGltfNode", [](Json& j) { j["models"][1]["node"] = "spehre"; }, "/models/1/model",
       "no mesh named \"spehre\""},
      {"DuplicateModelId", [](Json& j) { j["models"][1]["id"] = "cube"; }, "/models/1/id",
       "duplicate model id \"cube\" (first defined at /models/0/id)"},
      {"DuplicateTextureId", [](Json& j) { j["textures"].push_back(j["textures"][0]); }, "/textures/1/id",
       "duplicate texture id"},
      {"DuplicateInstanceId", [](Json& j) { j["instances"][0]["elements"][1]["id"] = "a"; },
       "/instances/0/elements/1/id", "duplicate instance id \"a\""},
      {"MissingMeshFile", [](Json& j) { j["models"][0]["model"] = "assets/nope.obj"; }, "/models/0/model",
       "file not found: " + (scenesDir() / "assets/nope.obj").lexically_normal().string()},
      {"MissingTextureFile", [](Json& j) { j["textures"][0]["texture"] = "assets/nope.png"; }, "/textures/0/texture",
       "file not found: " + (scenesDir() / "assets/nope.png").string()},
      {"MissingAssetFile", [](Json& j) { j["assets"][0]["file"] = "nope.gltf"; }, "/assets/0/file", "file not found"},
      {"MissingRequiredKey", [](Json& j) { j["models"][0].erase("model"); }, "/models/0/model",
       "expected a string, got nothing (the key is missing)"},
      {"BadFormat", [](Json& j) { j["models"][0]["format"] = "FBX"; }, "/models/0/format",
       "expected \"OBJ\", \"GLTF\" or \"ASSET\""},
      {"BadTextureFormat", [](Json& j) { j["textures"][0]["format"] = "X"; }, "/textures/0/format", "expected \"C\""},
      {"NegativeColor", [](Json& j) { j["instances"][0]["elements"][1]["color"][1] = -0.5; },
       "/instances/0/elements/1/color/1", "expected a finite number in [0, 1000000], got the number -0.5"},
      {"CameraPositionIsTarget", [](Json& j) { j["camera"]["target"] = j["camera"]["position"]; }, "/camera/target",
       "expected a target different from the camera position"},
      {"CameraUpParallel",
       [](Json& j) {
         j["camera"]["up"] = {0, -2, -6};
       },
       "/camera/up", "not parallel to the view direction"},
      {"CameraFovTooWide", [](Json& j) { j["camera"]["fovY"] = 180; }, "/camera/fovY",
       "expected a finite number in (0, 180)"},
      {"CameraFovZero", [](Json& j) { j["camera"]["fovY"] = 0; }, "/camera/fovY",
       "expected a finite number in (0, 180)"},
      {"CameraNearZero", [](Json& j) { j["camera"]["near"] = 0; }, "/camera/near", "expected a finite number in (0, "},
      {"CameraFarBeforeNear", [](Json& j) { j["camera"]["far"] = 0.05; }, "/camera/far", "expected far > near"},
      {"CameraHuge", [](Json& j) { j["camera"]["position"][2] = -5e6; }, "/camera/position/2", "|x| <= 1e6"},
      {"LightRadiusZero", [](Json& j) { j["lights"]["point"][0]["radius"] = 0; }, "/lights/point/0/radius",
       "expected a finite number in (0, "},
      {"LightNegativeIntensity", [](Json& j) { j["lights"]["point"][0]["intensity"] = -1; },
       "/lights/point/0/intensity", "expected a finite number in [0, "},
      {"LightNegativeColor",
       [](Json& j) {
         j["lights"]["point"][0]["color"] = {1, -1, 1};
       },
       "/lights/point/0/color/1", "expected a finite number in [0, "},
      {"LightNegativeAmbient",
       [](Json& j) {
         j["lights"]["ambient"] = {-0.1, 0, 0};
       },
       "/lights/ambient/0", "[0, "},
      {"RenderWidthZero", [](Json& j) { j["render"]["width"] = 0; }, "/render/width",
       "expected an integer in [1, 16384], got the number 0"},
      {"RenderHeightTooLarge", [](Json& j) { j["render"]["height"] = 20000; }, "/render/height",
       "expected an integer in [1, 16384]"},
      {"RenderWidthFractional", [](Json& j) { j["render"]["width"] = 640.5; }, "/render/width", "expected an integer"},
      {"RenderBadMode", [](Json& j) { j["render"]["mode"] = "raytraced"; }, "/render/mode",
       "expected one of forward|deferred"},
      {"RenderBadView", [](Json& j) { j["render"]["view"] = "uv"; }, "/render/view",
       "expected one of composite|albedo|normal|position|depth"},
      {"ColliderUnknownType", [](Json& j) { j["models"][0]["collider"]["type"] = "cone"; }, "/models/0/collider/type",
       "expected one of Point, Sphere, AABB, OBB, Capsule, BVH, Hull, Cylinder"},
      {"ColliderCylinderParams",
       [](Json& j) {
         j["models"][0]["collider"] = {{"type", "Cylinder"}, {"params", {0, 0, 0, 0, 0, 1}}};
       },
       "/models/0/collider/params", "expected 7 numbers [x1,y1,z1,x2,y2,z2,r] for a cylinder collider"},
      {"ColliderCylinderRadius",
       [](Json& j) {
         j["models"][0]["collider"] = {{"type", "Cylinder"}, {"params", {0, 0, 0, 0, 0, 1, 0}}};
       },
       "/models/0/collider/params/6", "expected a cylinder radius > 0, got 0"},
      {"ColliderBadShorthand", [](Json& j) { j["models"][0]["collider"] = "Sphere"; }, "/models/0/collider",
       "expected \"AABB\", \"OBB\""},
      {"ColliderPointCount",
       [](Json& j) {
         j["models"][0]["collider"] = {{"type", "Point"}, {"params", {1, 2}}};
       },
       "/models/0/collider/params", "expected 3 numbers"},
      {"ColliderSphereNegativeRadius",
       [](Json& j) {
         j["models"][0]["collider"] = {{"type", "sphere"}, {"params", {0, 0, 0, -1}}};
       },
       "/models/0/collider/params/3", "expected a radius >= 0"},
      {"ColliderBoxMinAboveMax", [](Json& j) { j["models"][0]["collider"]["params"] = {1, -1, -1, -1, 1, 1}; },
       "/models/0/collider/params", "expected min <= max on axis x"},
      {"ColliderBoxCount",
       [](Json& j) {
         j["models"][0]["collider"]["params"] = {1, 2, 3};
       },
       "/models/0/collider/params", "expected 6 numbers"},
      {"ColliderCapsuleNegativeRadius",
       [](Json& j) {
         j["models"][0]["collider"] = {{"type", "Capsule"}, {"params", {0, 0, 0, 0, 1, 0, -0.5}}};
       },
       "/models/0/collider/params/6", "expected a radius >= 0"},
      {"ColliderCapsuleCount",
       [](Json& j) {
         j["models"][0]["collider"] = {{"type", "Capsule"}, {"params", {0, 0, 0}}};
       },
       "/models/0/collider/params", "expected 7 numbers"},
      {"ColliderBvhWithoutChildren",
       [](Json& j) {
         j["models"][0]["collider"] = {{"type", "BVH"}};
       },
       "/models/0/collider/children", "expected an array of child colliders"},
      {"ColliderBvhWithParams",
       [](Json& j) {
         j["models"][0]["collider"] = {{"type", "BVH"}, {"params", {1}}, {"children", Json::array()}};
       },
       "/models/0/collider/params", "expected no params"},
      {"ColliderBadChild",
       [](Json& j) {
         j["models"][0]["collider"] = {
             {"type", "BVH"},
             {"children",
              {{{"type", "OBB"}, {"params", {0, 0, 0, 1, 1, 1}}}, {{"type", "Sphere"}, {"params", {0, 0}}}}}};
       },
       "/models/0/collider/children/1/params", "expected 4 numbers"},
      {"ColliderChildrenOnBox", [](Json& j) { j["models"][0]["collider"]["children"] = Json::array(); },
       "/models/0/collider/children", "expected children only on a BVH"},
      {"ColliderVisibleNotBool", [](Json& j) { j["models"][0]["collider"]["visible"] = "yes"; },
       "/models/0/collider/visible", "expected true or false, got a string"},
      {"TopLevelNotObject",
       [](Json& j) {
         j = Json::array({1, 2});
       },
       "/", "expected a JSON object"},
      {"InstancesNotArray", [](Json& j) { j["instances"] = Json::object(); }, "/instances",
       "expected an array, got an object"},
      {"ModelsMissing", [](Json& j) { j.erase("models"); }, "/models", "expected an array, got nothing"},
  };
}

INSTANTIATE_TEST_SUITE_P(EveryClass, SceneErrors, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<ErrorCase>& info) { return info.param.name; });

TEST(SceneErrors, EveryProblemIsReportedNotJustTheFirst) {
  Json j = baseScene();
  j["instances"][0]["elements"][0]["translate"] = "x";
  j["instances"][0]["elements"][1]["model"] = "nope";
  j["camera"]["fovY"] = -1;
  j["render"]["width"] = 0;
  const auto problems = problemsOf(j);
  EXPECT_EQ(problems.size(), 4u);
  try {
    (void)fw::scene::loadSceneFromText(j.dump(), kFile);
  } catch (const fw::scene::SceneError& e) {
    for (const auto& p : problems) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << p;
  }
}

TEST(SceneErrors, TopLevelUnknownKeysWarnButLoad) {
  Json j = baseScene();
  j["camrea"] = j["camera"];
  j["unrelatedCourseKey"] = 1;  // allowed, with a warning (commands with --strict refuse it)
  const auto scene = fw::scene::loadSceneFromText(j.dump(), kFile);
  const std::vector<std::string> expected = {kFile + ": /camrea: unknown key (ignored); did you mean \"camera\"?",
                                             kFile + ": /unrelatedCourseKey: unknown key (ignored)"};
  EXPECT_EQ(scene.warnings, expected);
}

TEST(SceneErrors, MisspeltRequiredKeyErrorCarriesTheHint) {
  Json j = baseScene();
  j["modles"] = j["models"];
  j.erase("models");
  const auto problems = problemsOf(j);
  bool hint = false;
  for (const auto& p : problems) hint = hint || p.find("did you mean \"models\"") != std::string::npos;
  EXPECT_TRUE(hint);
}

TEST(SceneErrors, CorruptTextureIsASceneErrorNamingTheFileAndPath) {
  const auto dir = std::filesystem::temp_directory_path() / "fw_scene_texture_errors";
  std::filesystem::create_directories(dir);
  const auto bad = dir / "corrupt.png";
  std::ofstream(bad, std::ios::binary) << "\x89PNG\r\n\x1a\n this is not a PNG stream";
  const auto text = dir / "notes.png";
  std::ofstream(text, std::ios::binary) << "just text";
  for (const auto& file : {bad, text}) {
    Json j = baseScene();
    j["textures"][0]["texture"] = file.string();  // absolute: resolves to itself
    const auto problems = problemsOf(j);
    ASSERT_EQ(problems.size(), 1u) << file;
    EXPECT_EQ(problems[0].rfind(kFile + ": /textures/0/texture: expected an image stb_image can read", 0), 0u)
        << problems[0];
    EXPECT_NE(problems[0].find(file.string()), std::string::npos) << problems[0];
  }
  // The shipped palette (a real PNG) passes the same check: BaseSceneIsValid.
}

TEST(SceneErrors, ColliderIsARealColliderReadyToPlace) {
  Json j = baseScene();
  j["models"][0]["collider"] = {{"type", "Sphere"}, {"visible", true}, {"params", {1, 2, 3, 0.5}}};
  const auto scene = fw::scene::loadSceneFromText(j.dump(), kFile);
  const auto& c = scene.model("cube").collider;
  ASSERT_TRUE(c.has_value());
  EXPECT_TRUE(c->visible);
  EXPECT_FALSE(c->fitted);
  ASSERT_EQ(c->shape.type, fw::collision::ShapeType::Sphere);
  const fw::collision::Sphere s = c->shape.asSphere();
  EXPECT_EQ(s.centre, glm::vec3(1, 2, 3));
  EXPECT_EQ(s.radius, 0.5f);
  // Placed at x = 10 it touches a point at x = 10 + 1 + 0.5 and misses one just beyond.
  const glm::mat4 at = glm::translate(glm::mat4(1.0f), glm::vec3(10, 0, 0));
  const fw::collision::Collider placed = c->placed(at);
  EXPECT_TRUE(fw::collision::collidesWith(placed, fw::collision::Collider::point({11.5f, 2, 3})));
  EXPECT_FALSE(fw::collision::collidesWith(placed, fw::collision::Collider::point({11.6f, 2, 3})));
}

TEST(SceneErrors, DeepColliderIsRejectedAtTheDepthLimit) {
  Json j = baseScene();
  // 20 nested BVHs (the JSON nesting stays under the 64-level file limit): the 17th may not have children.
  Json shape = {{"type", "point"}, {"params", {0, 0, 0}}};
  for (int i = 0; i < 20; ++i) shape = Json{{"type", "BVH"}, {"children", Json::array({shape})}};
  j["models"][0]["collider"] = shape;
  std::string path = "/models/0/collider";
  for (int i = 0; i < 16; ++i) path += "/children/0";
  const auto problems = problemsOf(j);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0], kFile + ": " + path + "/children: expected a BVH at most 16 levels deep");
}

struct FileCase {
  std::string name;
  std::string content;  ///< written as the file (ignored for "directory" / "missing")
  std::string expectation;
};

class SceneFileErrors : public ::testing::TestWithParam<FileCase> {};

TEST_P(SceneFileErrors, AreSceneErrorsNamingTheFile) {
  const FileCase& c = GetParam();
  const auto dir = std::filesystem::temp_directory_path() / "fw_scene_file_errors";
  std::filesystem::create_directories(dir);
  const auto file = dir / (c.name + ".json");
  std::filesystem::remove_all(file);
  if (c.name == "Directory")
    std::filesystem::create_directories(file);
  else if (c.name != "Missing")
    std::ofstream(file, std::ios::binary) << c.content;
  try {
    (void)fw::scene::loadScene(file);
    FAIL() << "loaded";
  } catch (const fw::scene::SceneError& e) {
    ASSERT_FALSE(e.problems.empty());
    EXPECT_EQ(e.problems[0].rfind(file.string() + ": ", 0), 0u) << e.problems[0];
    EXPECT_NE(e.problems[0].find(c.expectation), std::string::npos) << e.problems[0];
  }
}

INSTANTIATE_TEST_SUITE_P(
    Files, SceneFileErrors,
    ::testing::Values(FileCase{"Missing", "", "file not found"}, FileCase{"Directory", "", "is a directory"},
                      FileCase{"Empty", "", "not valid JSON"},
                      FileCase{"Truncated", "{\"models\": [", "not valid JSON"},
                      FileCase{"Binary", std::string("\x00\xff\x10{", 4), "not valid JSON"},
                      FileCase{"InvalidUtf8", "{\"models\": \"\xff\xfe\"}", "not valid JSON"},
                      FileCase{"NanLiteral", "{\"camera\": {\"fovY\": NaN}}", "not valid JSON"},
                      FileCase{"NumberOverflow", "{\"camera\": {\"fovY\": 1e400}}", "not valid JSON"},
                      FileCase{"DeepNesting", std::string(10000, '[') + std::string(10000, ']'),
                               "nested at most 64 levels"}),
    [](const ::testing::TestParamInfo<FileCase>& info) { return info.param.name; });

}  // namespace
