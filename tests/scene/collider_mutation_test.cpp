// Robustness of the collider part of scenes: each shipped scene with colliders, mutated many times
// by a seeded generator aimed at its colliders and roles (wrong types, missing fields, unknown types
// and roles, wrong params lengths, negative, huge and non-finite radii and extents, 1e400 and NaN
// literals, "NaN" strings, a bvh holding copies of itself, chains past the depth limits, huge child
// counts), runs through what `testbed scene-check` runs (the loader) and the world colliders: each
// mutant either loads (and then its fw::world::World builds) or is rejected
// with problems that name the file and a JSON path, one of them inside the mutated model or instance.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "fw/scene/scene.hpp"
#include "fw/world/world.hpp"
#include "mutations.hpp"
#include "test_util.hpp"

namespace {

using Json = nlohmann::json;
using Pointer = Json::json_pointer;

/// One mutant: its text and the pointer of the model or instance element it changed.
struct ColliderMutant {
  std::string kind;
  std::string text;
  std::string owner;  ///< "/models/3" or "/instances/0/elements/5"
};

/// Every pointer under `root` (itself included), for picking a node to break.
std::vector<Pointer> nodesUnder(const Json& doc, const Pointer& root) {
  std::vector<Pointer> out;
  scene_test::collectPointers(doc.at(root), root, out);
  return out;
}

/// `text` with the string value "@@" (exactly one) replaced by the raw `literal`.
std::string withLiteral(const Json& doc, const std::string& literal) {
  std::string text = doc.dump(1);
  const auto at = text.find("\"@@\"");
  return text.replace(at, 4, literal);
}

/// The breakage of one collider node (the value at `at`, inside a model's collider).
std::string breakNode(scene_test::Rng& rng, Json& doc, const Pointer& at, std::string& kind) {
  const std::vector<Json> wrong = {Json("x"),     Json(7),        Json(nullptr),       Json(true),
                                   Json::array(), Json::object(), Json::array({1, 2}), Json(-1)};
  Json& node = doc.at(at);
  switch (rng.below(12)) {
    case 0:
      kind = "wrong type";
      node = wrong[rng.below(wrong.size())];
      break;
    case 1:
      kind = "missing field";
      if (node.is_object() && !node.empty()) {
        auto it = node.begin();
        for (std::size_t k = rng.below(node.size()); k > 0; --k) ++it;  // object iterators take no offsets
        node.erase(it);
      }
      break;
    case 2:
      kind = "unknown type";
      if (node.is_object()) node["type"] = std::vector<std::string>{"cube", "Sphere ", "obbb", ""}[rng.below(4)];
      break;
    case 3: {
      kind = "params length";
      Json params = Json::array();
      for (std::size_t i = rng.below(10); i > 0; --i) params.push_back(0.5);
      if (node.is_object()) node["params"] = params;
      break;
    }
    case 4:
      kind = "negative radius";
      if (node.is_object())
        node = {{"type", rng.below(2) ? "sphere" : "capsule"},
                {"params", rng.below(2) ? Json{0, 0, 0, -0.5} : Json{0, 0, 0, 0, 1, 0, -2}}};
      break;
    case 5:
      kind = "min > max";
      if (node.is_object()) node = {{"type", rng.below(2) ? "AABB" : "OBB"}, {"params", {1, 0, 0, -1, 1, 1}}};
      break;
    case 6:
      kind = "huge extent";
      if (node.is_object()) node = {{"type", "OBB"}, {"params", {-1, -1, -1, 1, 1, rng.below(2) ? 1e7 : 3e38}}};
      break;
    case 7: {
      kind = "non-finite literal";
      if (node.is_object())
        node = {{"type", "sphere"}, {"params", {0, 0, 0, "@@"}}};
      else
        node = "@@";
      return withLiteral(doc, std::vector<std::string>{"1e400", "-1e400", "NaN", "Infinity", "1e39"}[rng.below(5)]);
    }
    case 8:
      kind = "NaN string";
      if (node.is_object())
        node = {{"type", "capsule"},
                {"params", {0, 0, 0, 0, 1, 0, std::vector<std::string>{"NaN", "inf", "-Infinity"}[rng.below(3)]}}};
      break;
    case 9: {
      kind = "copies of itself";  // the nearest a JSON tree comes to a cycle
      const Json self = node;
      node = {{"type", "BVH"}, {"children", {self, {{"type", "BVH"}, {"children", {self, self}}}}}};
      break;
    }
    case 10:
      kind = "deep chain";
      node = "@@";
      return withLiteral(doc, scene_test::bvhChain(std::vector<std::size_t>{17, 25, 40, 1000}[rng.below(4)]));
    default: {
      kind = "huge child count";
      Json children = Json::array();
      const std::size_t n = rng.below(4) == 0 ? 65537 : 300;
      for (std::size_t i = 0; i < n; ++i) children.push_back({{"type", "point"}, {"params", {0, 0, 0}}});
      node = {{"type", "BVH"}, {"children", children}};
      break;
    }
  }
  return doc.dump(1);
}

/// `count` mutants of `text` aimed at its colliders (3 in 4) and its instances' roles (1 in 4).
std::vector<ColliderMutant> mutateColliders(const std::string& text, std::uint64_t seed, std::size_t count) {
  scene_test::Rng rng{seed};
  const Json original = Json::parse(text);
  std::vector<std::size_t> withCollider;
  for (std::size_t m = 0; m < original["models"].size(); ++m) {
    if (original["models"][m].contains("collider")) withCollider.push_back(m);
  }
  std::vector<ColliderMutant> out;
  const Json& elements = original["instances"][0]["elements"];
  for (std::size_t i = 0; i < count; ++i) {
    Json doc = original;
    ColliderMutant m;
    if (i % 4 == 3) {
      const std::size_t e = rng.below(elements.size());
      m.owner = "/instances/0/elements/" + std::to_string(e);
      m.kind = "role";
      const std::vector<Json> roles = {Json("player"), Json("Mover"),          Json(""),
                                       Json(3),        Json::array({"mover"}), Json(nullptr)};
      doc["instances"][0]["elements"][e]["role"] = roles[rng.below(roles.size())];
      m.text = doc.dump(1);
    } else {
      const std::size_t model = withCollider[rng.below(withCollider.size())];
      m.owner = "/models/" + std::to_string(model);
      const std::vector<Pointer> nodes = nodesUnder(doc, Pointer(m.owner + "/collider"));
      m.text = breakNode(rng, doc, nodes[rng.below(nodes.size())], m.kind);
    }
    out.push_back(std::move(m));
  }
  return out;
}

/// The scenes/ files with a collider somewhere (read here, so that a new one is covered too).
std::vector<std::filesystem::path> scenesWithColliders() {
  std::vector<std::filesystem::path> out;
  for (const auto& dir : {scene_test::scenesDir(), scene_test::scenesDir() / "checks"}) {
    for (const auto& e : std::filesystem::directory_iterator(dir)) {
      if (e.path().extension() == ".json" && scene_test::readText(e.path()).find("\"collider\"") != std::string::npos) {
        out.push_back(e.path());
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ColliderMutations, LoadOrAreRejectedWithTheirJsonPath) {
  const auto files = scenesWithColliders();
  ASSERT_FALSE(files.empty());
  for (const auto& file : files) {
    const auto mutants = mutateColliders(scene_test::readText(file), 0xC011D3u, 400);
    std::size_t loaded = 0, rejected = 0;
    for (const ColliderMutant& m : mutants) {
      const std::string what = file.filename().string() + " " + m.kind + " at " + m.owner;
      try {
        const fw::scene::Scene scene = fw::scene::loadSceneFromText(m.text, file);
        ++loaded;
        try {
          const fw::world::World world(scene);  // the loader refuses what the world cannot place
          (void)world.colliderCount();
        } catch (const fw::Error& e) {
          ADD_FAILURE() << what << ": loads, but its world cannot be built: " << e.what();
        }
      } catch (const fw::scene::SceneError& e) {
        ++rejected;
        bool inOwner = false;
        for (const std::string& line : e.problems) {
          const std::string p = line.rfind("warning: ", 0) == 0 ? line.substr(9) : line;
          const std::string prefix = file.string() + ": /";
          EXPECT_EQ(p.rfind(prefix, 0), 0u) << what << ": " << p;
          inOwner = inOwner || p.rfind(file.string() + ": " + m.owner + "/", 0) == 0;
        }
        EXPECT_TRUE(inOwner) << what << ": no problem under " << m.owner << ":\n" << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << what << ": not a SceneError: " << e.what();
      }
    }
    // The mutations reach the validator (most are refused) and do not all break the scene.
    EXPECT_GT(rejected, mutants.size() / 2) << file;
    EXPECT_GT(loaded, 0u) << file;
  }
}

}  // namespace
