// The colliders test's generated models (fw::scene::colliderTestPrimitives) and the two sample
// scenes built on them: the meshes are closed and consistently wound (every edge of the welded mesh
// used once in each direction), the monkey head is neither convex nor mirror-symmetric, the shipped
// files are what the generator makes; the colliders test scene holds its twelve models with their
// colliders and a mover; the complete example's player walks a scripted path into and along its
// obstacles with moveAndSlide, and after every frame the exact oracle finds it inside none and the
// live check finds no disagreement.
#include "fw/scene/mesh.hpp"
#include "fw/scene/primitives.hpp"
#include "fw/scene/scene.hpp"
#include "fw/world/motion.hpp"
#include "fw/world/world.hpp"
#include "oracle/cgal/live_check.hpp"

#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <utility>

namespace {

using fw::MeshData;
using fw::world::InstanceId;
using fw::world::Role;

const std::filesystem::path kSource = TESTBED_SOURCE_DIR;

/// A position as a key (exact float values; -0 and 0 alike).
using Key = std::array<float, 3>;
Key keyOf(glm::vec3 p) { return {p.x + 0.0f, p.y + 0.0f, p.z + 0.0f}; }

/// How many directed edges of the position-welded mesh do not have exactly one twin running the
/// other way (0 for a closed, consistently wound mesh).
std::size_t openOrFlippedEdges(const MeshData& m) {
  std::map<Key, std::size_t> weld;
  std::vector<std::size_t> id(m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    id[i] = weld.emplace(keyOf(m.positions[i]), weld.size()).first->second;
  std::map<std::pair<std::size_t, std::size_t>, int> directed;
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      ++directed[{id[m.indices[t + k]], id[m.indices[t + (k + 1) % 3]]}];
    }
  }
  std::size_t bad = 0;
  for (const auto& [edge, count] : directed) {
    const auto twin = directed.find({edge.second, edge.first});
    if (count != 1 || twin == directed.end() || twin->second != 1) ++bad;
  }
  return bad;
}

TEST(ColliderTestModels, AreClosedConsistentlyWoundAndTheSameOnEveryCall) {
  const auto first = fw::scene::colliderTestPrimitives(), second = fw::scene::colliderTestPrimitives();
  ASSERT_EQ(first.size(), 3u);
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_GT(first[i].mesh.indices.size(), 0u) << first[i].name;
    EXPECT_EQ(openOrFlippedEdges(first[i].mesh), 0u) << first[i].name;
    EXPECT_EQ(first[i].mesh.positions, second[i].mesh.positions) << first[i].name;
    EXPECT_EQ(first[i].mesh.indices, second[i].mesh.indices) << first[i].name;
  }
}

TEST(ColliderTestModels, MonkeyHeadIsNeitherConvexNorMirrorSymmetric) {
  const MeshData m = fw::scene::makeMonkeyHead();
  // Not convex: some face's plane has vertices well outside it.
  bool concave = false;
  for (std::size_t t = 0; t + 2 < m.indices.size() && !concave; t += 3) {
    const glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    for (const glm::vec3& p : m.positions) concave = concave || glm::dot(p - a, n) > 0.02f;
  }
  EXPECT_TRUE(concave);
  // Not mirror-symmetric in x (the head's left-right plane): some vertex's mirror image is far from
  // every vertex.
  float worst = 0.0f;
  for (const glm::vec3& p : m.positions) {
    const glm::vec3 mirrored(-p.x, p.y, p.z);
    float nearest = 1e30f;
    for (const glm::vec3& q : m.positions) nearest = std::min(nearest, glm::length(q - mirrored));
    worst = std::max(worst, nearest);
  }
  EXPECT_GT(worst, 0.02f);
}

TEST(ColliderTestModels, ShippedFilesAreWhatTheGeneratorMakes) {
  for (const auto& [name, mesh] : fw::scene::colliderTestPrimitives()) {
    for (const auto& [ext, format] :
         {std::pair{".gltf", fw::scene::MeshFormat::Gltf}, {".obj", fw::scene::MeshFormat::Obj}}) {
      const MeshData shipped = fw::scene::loadMesh(kSource / "scenes/assets" / (name + ext), format);
      std::multiset<std::array<Key, 3>> want, got;
      for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        want.insert({keyOf(mesh.positions[mesh.indices[t]]), keyOf(mesh.positions[mesh.indices[t + 1]]),
                     keyOf(mesh.positions[mesh.indices[t + 2]])});
      }
      for (std::size_t t = 0; t + 2 < shipped.indices.size(); t += 3) {
        got.insert({keyOf(shipped.positions[shipped.indices[t]]), keyOf(shipped.positions[shipped.indices[t + 1]]),
                    keyOf(shipped.positions[shipped.indices[t + 2]])});
      }
      EXPECT_EQ(got, want) << name << ext;
    }
  }
}

TEST(SampleScenes, CollidersTestHoldsTwelveModelsWithCollidersAndAMover) {
  const fw::scene::Scene scene = fw::scene::loadScene(kSource / "examples/colliders_test/scene.json");
  std::map<std::string, fw::collision::ShapeType> types;
  for (const fw::scene::Model& m : scene.models) {
    if (m.collider && m.id != "Player") types[m.id] = m.collider->shape.type;
  }
  EXPECT_EQ(types.size(), 12u);
  EXPECT_EQ(types["Point"], fw::collision::ShapeType::Point);
  EXPECT_EQ(types["Sphere"], fw::collision::ShapeType::Sphere);
  EXPECT_EQ(types["Capsule"], fw::collision::ShapeType::Capsule);
  EXPECT_EQ(types["Monkey"], fw::collision::ShapeType::Aabb);
  // The composite's manual hierarchy: one obb per box of the mesh.
  const auto& bvh = scene.model("BVH").collider->shape;
  ASSERT_EQ(bvh.type, fw::collision::ShapeType::Bvh);
  const auto boxes = fw::scene::compositeBoxes();
  ASSERT_EQ(bvh.children.size(), boxes.size());
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_EQ(bvh.children[i].type, fw::collision::ShapeType::Obb);
    EXPECT_EQ(bvh.children[i].asObb().min, boxes[i].first);
    EXPECT_EQ(bvh.children[i].asObb().max, boxes[i].second);
  }
  fw::world::World w(scene);
  const auto player = w.find("Player");
  ASSERT_TRUE(player.has_value());
  EXPECT_EQ(w.role(*player), Role::Mover);
  EXPECT_EQ(w.colliderCount(), 13u);
  (void)w.step();
  EXPECT_TRUE(w.contacts().empty()) << "the player starts touching something";
}

/// Where the complete example's player may be: inside no obstacle by the oracle.
void expectOutsideEveryObstacle(const fw::world::World& w, InstanceId player, int frame) {
  for (InstanceId id : w.colliders()) {
    if (id == player) continue;
    const oracle::cgal::Verdict v = oracle::cgal::judge(w.collider(player), w.collider(id));
    EXPECT_FALSE(v.collides && !v.inBand) << "frame " << frame << ": the player is inside " << w.name(id);
  }
}

TEST(SampleScenes, CompleteExamplePlayerWalksIntoAndAlongObstaclesNeverInside) {
  const fw::scene::Scene scene = fw::scene::loadScene(kSource / "examples/complete_example/scene.json");
  EXPECT_EQ(scene.render.mode, "deferred");
  EXPECT_GE(scene.lights.points.size(), 64u);
  fw::world::World w(scene);
  const InstanceId player = *w.find("player");
  ASSERT_EQ(w.role(player), Role::Mover);
  EXPECT_EQ(w.collider(player).type, fw::collision::ShapeType::Capsule);
  for (InstanceId id : w.colliders()) {
    if (id != player) {
      EXPECT_EQ(w.collider(id).type, fw::collision::ShapeType::Obb) << w.name(id);
    }
  }
  glm::mat4 world(1.0f);
  for (const auto& t : scene.techniques) {
    for (const auto& i : t.instances) {
      if (i.id == "player") world = i.world;
    }
  }
  // The script: +x, then -z past block_a, diagonally to the north wall, then along it (-x).
  const std::vector<std::pair<glm::vec3, int>> script = {
      {{0.1f, 0, 0}, 30}, {{0, 0, -0.1f}, 40}, {{0.05f, 0, -0.1f}, 120}, {{-0.1f, 0, -0.02f}, 60}};
  int frame = 0;
  std::size_t blocked = 0;
  for (const auto& [step, frames] : script) {
    for (int k = 0; k < frames; ++k, ++frame) {
      const fw::world::MoveResult r = fw::world::moveAndSlide(w, player, world, step);
      world = r.world;
      blocked += r.hits.empty() ? 0 : 1;
      (void)w.step();
      expectOutsideEveryObstacle(w, player, frame);
      const oracle::cgal::LiveCheck check = oracle::cgal::checkStep(w);
      EXPECT_TRUE(check.disagreements.empty()) << "frame " << frame;
    }
  }
  // The walk reached the north wall (its inner face is at z = -12, the capsule's radius 0.5) and
  // was blocked on the way.
  EXPECT_GT(blocked, 50u);
  EXPECT_LT(world[3].z, -11.0f);
  EXPECT_GT(world[3].z, -11.5f - 1e-3f);
}

}  // namespace
