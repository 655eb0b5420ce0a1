// The world's colliders against hand-built ones: for translated, rotated, non-uniformly scaled,
// sheared and mirrored instances, each shape's world form (OBB corners, sphere and capsule radii,
// AABB bounds, BVH leaves) equals the analytic placement of the model's collider by
// instance world * local world, and fitted boxes hold every mesh vertex.
#include "world_scenes.hpp"

#include "fw/collision/fit.hpp"
#include "fw/collision/placed.hpp"
#include "fw/scene/scene.hpp"
#include "fw/world/world.hpp"

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>
#include <variant>

namespace {

using fw::collision::Collider;
using fw::collision::PlacedCollider;
using world_test::Item;

/// The instance matrices under test, by name.
std::vector<std::pair<std::string, glm::mat4>> transforms() {
  const glm::mat4 id(1.0f);
  glm::mat4 shear(1.0f);
  shear[1][0] = 0.7f;   // x += 0.7 y
  shear[2][1] = -0.4f;  // y -= 0.4 z
  return {
      {"translated", glm::translate(id, glm::vec3(3.0f, -2.0f, 5.5f))},
      {"rotated", glm::rotate(glm::translate(id, glm::vec3(1, 2, 3)), 0.9f, glm::normalize(glm::vec3(1, 2, -1)))},
      {"scaled", glm::scale(glm::rotate(id, 0.3f, glm::vec3(0, 1, 0)), glm::vec3(2.0f, 0.5f, 3.0f))},
      {"sheared", glm::translate(id, glm::vec3(-1, 0, 2)) * shear},
      {"mirrored", glm::scale(glm::translate(id, glm::vec3(0, 4, 0)), glm::vec3(-1.5f, 1.0f, 2.0f))},
  };
}

/// A local matrix inside the model (so that instance and local worlds compose).
glm::mat4 localWorld() {
  return glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.25f, -0.5f, 0.1f)), 0.4f, glm::vec3(0, 0, 1));
}

glm::dvec3 apply(const glm::dmat4& m, glm::dvec3 p) { return glm::dvec3(m * glm::dvec4(p, 1.0)); }

/// Largest column length of the linear part, computed here (the radius scale of docs/collision.md).
double columnScale(const glm::dmat4& m) {
  double s = 0.0;
  for (int c = 0; c < 3; ++c) s = std::max(s, glm::length(glm::dvec3(m[c])));
  return s;
}

void expectNear(glm::dvec3 got, glm::dvec3 want, const std::string& what) {
  const double tol = 1e-9 * (1.0 + glm::length(want));
  EXPECT_LE(glm::length(got - want), tol) << what;
}

/// The 8 corners of the local box [lo, hi] placed by m, bit i of k choosing hi on axis i.
std::array<glm::dvec3, 8> boxCorners(glm::vec3 lo, glm::vec3 hi, const glm::dmat4& m) {
  std::array<glm::dvec3, 8> out{};
  for (int k = 0; k < 8; ++k) {
    glm::dvec3 p;
    for (int i = 0; i < 3; ++i) p[i] = ((k >> i) & 1) ? hi[i] : lo[i];
    out[k] = apply(m, p);
  }
  return out;
}

/// Checks one placed leaf against the analytic placement of `local` by m.
void expectPlaced(const PlacedCollider& placed, const Collider& local, const glm::dmat4& m, const std::string& what) {
  using namespace fw::collision;
  const auto& form = placed.form();
  switch (local.type) {
    case ShapeType::Obb: {
      const auto corners = std::get<PlacedObb>(form).box.corners();
      const auto want = boxCorners(local.asObb().min, local.asObb().max, m);
      for (int k = 0; k < 8; ++k) expectNear(corners[k], want[k], what + " corner " + std::to_string(k));
      break;
    }
    case ShapeType::Aabb: {
      const auto want = boxCorners(local.asAabb().min, local.asAabb().max, m);
      glm::dvec3 lo(1e300), hi(-1e300);
      for (const auto& p : want) lo = glm::min(lo, p), hi = glm::max(hi, p);
      expectNear(std::get<WorldAabb>(form).min, lo, what + " min");
      expectNear(std::get<WorldAabb>(form).max, hi, what + " max");
      break;
    }
    case ShapeType::Sphere: {
      const auto& s = std::get<WorldSphere>(form);
      expectNear(s.centre, apply(m, glm::dvec3(local.asSphere().centre)), what + " centre");
      EXPECT_NEAR(s.radius, local.asSphere().radius * columnScale(m), 1e-12 * s.radius) << what;
      break;
    }
    case ShapeType::Capsule: {
      const auto& c = std::get<WorldCapsule>(form);
      expectNear(c.p1, apply(m, glm::dvec3(local.asCapsule().p1)), what + " p1");
      expectNear(c.p2, apply(m, glm::dvec3(local.asCapsule().p2)), what + " p2");
      EXPECT_NEAR(c.radius, local.asCapsule().radius * columnScale(m), 1e-12 * c.radius) << what;
      break;
    }
    case ShapeType::Point:
      expectNear(std::get<WorldPoint>(form).position, apply(m, glm::dvec3(local.asPoint().position)), what);
      break;
    case ShapeType::Hull: FAIL() << what << ": no hull among the scene's shapes";
    case ShapeType::Cylinder: FAIL() << what << ": no cylinder among the scene's shapes";
    case ShapeType::Bvh: FAIL() << what << ": a bvh leaf";
  }
}

/// The model colliders under test: one of each shape, and a bvh of two children with their own matrices.
std::vector<std::pair<std::string, Collider>> shapes() {
  const glm::mat4 l = localWorld();
  const glm::mat4 child = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0)), 0.7f, glm::vec3(0, 1, 0));
  return {
      {"obb", Collider::obb({-1.0f, -0.5f, -0.25f}, {1.0f, 0.75f, 0.5f}, l)},
      {"aabb", Collider::aabb({-0.5f, -1.0f, -0.5f}, {0.5f, 1.0f, 1.5f}, l)},
      {"sphere", Collider::sphere({0.5f, 0.0f, -0.25f}, 0.75f, l)},
      {"capsule", Collider::capsule({0.0f, -1.0f, 0.0f}, {0.0f, 1.0f, 0.5f}, 0.3f, l)},
      {"point", Collider::point({0.5f, 0.25f, -1.0f}, l)},
      {"bvh", Collider::bvh({Collider::obb({-0.5f, -0.5f, -0.5f}, {0.5f, 0.5f, 0.5f}, child),
                             Collider::sphere({0.0f, 2.0f, 0.0f}, 0.5f)},
                            l)},
  };
}

TEST(WorldColliders, EqualHandBuiltPlacementsUnderEveryTransform) {
  for (const auto& [tname, world] : transforms()) {
    std::vector<Item> items;
    for (const auto& [sname, local] : shapes()) items.push_back({local, world});
    const fw::world::World w(world_test::makeScene(items));
    ASSERT_EQ(w.colliderCount(), items.size());
    for (std::size_t k = 0; k < items.size(); ++k) {
      const std::string what = shapes()[k].first + " " + tname;
      const auto id = static_cast<fw::world::InstanceId>(k);
      const Collider& local = items[k].local;
      // The world collider is the model's with world = instance world * local world.
      const Collider& got = w.collider(id);
      EXPECT_EQ(got.type, local.type) << what;
      EXPECT_EQ(got.params, local.params) << what;
      EXPECT_EQ(got.world, world * local.world) << what;
      ASSERT_EQ(got.children.size(), local.children.size()) << what;
      const glm::dmat4 m = glm::dmat4(world * local.world);
      if (local.type == fw::collision::ShapeType::Bvh) {
        const PlacedCollider placed = w.placed(id);  // placed() makes a value: keep it while its leaves are read
        const auto leaves = placed.leaves();
        ASSERT_EQ(leaves.size(), local.children.size()) << what;
        for (std::size_t c = 0; c < leaves.size(); ++c) {
          expectPlaced(leaves[c], local.children[c], m * glm::dmat4(local.children[c].world),
                       what + " child " + std::to_string(c));
        }
      } else {
        expectPlaced(w.placed(id), local, m, what);
      }
      // Its bounds are the collision module's world bounds of the hand-built collider.
      const auto want = fw::collision::worldBounds(
          Collider{local.type, local.params, world * local.world, local.hull, local.children});
      EXPECT_EQ(w.bounds(id).min, want.min) << what;
      EXPECT_EQ(w.bounds(id).max, want.max) << what;
    }
  }
}

TEST(WorldColliders, SetWorldPlacesAgainLikeConstruction) {
  const auto all = transforms();
  std::vector<Item> items;
  for (const auto& [sname, local] : shapes()) items.push_back({local, all[0].second});
  fw::world::World moved(world_test::makeScene(items));
  for (auto& item : items) item.world = all[3].second;
  const fw::world::World built(world_test::makeScene(items));
  for (std::size_t k = 0; k < items.size(); ++k) {
    const auto id = static_cast<fw::world::InstanceId>(k);
    moved.setWorld(id, all[3].second);
    EXPECT_EQ(moved.collider(id).world, built.collider(id).world);
    EXPECT_EQ(moved.bounds(id).min, built.bounds(id).min);
    EXPECT_EQ(moved.bounds(id).max, built.bounds(id).max);
  }
}

TEST(WorldColliders, SetWorldComposesEachModelsOwnLocalWorld) {
  // Models whose colliders share a local world and models with local worlds of their own, mixed:
  // every move composes the instance's new world with its own model's local world.
  const auto all = transforms();
  const glm::mat4 other = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(-2, 1, 3)), glm::vec3(1, 2, 0.5f));
  std::vector<Item> items;
  for (const glm::mat4& local : {localWorld(), glm::mat4(1.0f), other, localWorld(), glm::mat4(1.0f), other}) {
    items.push_back({Collider::obb({-1.0f, -0.5f, -0.25f}, {1.0f, 0.75f, 0.5f}, local), all[0].second});
  }
  fw::world::World w(world_test::makeScene(items));
  for (std::size_t k = 0; k < items.size(); ++k) {
    const auto id = static_cast<fw::world::InstanceId>(k);
    const glm::mat4& to = all[(k % (all.size() - 1)) + 1].second;
    w.setWorld(id, to);
    EXPECT_EQ(w.collider(id).world, to * items[k].local.world) << "instance " << k;
  }
}

TEST(WorldColliders, FittedBoxesHoldEveryMeshVertex) {
  const fw::scene::Scene scene =
      fw::scene::loadScene(std::filesystem::path(TESTBED_SOURCE_DIR) / "scenes/colliders.json");
  const fw::world::World w(scene);
  int fitted = 0;
  fw::world::InstanceId id = 0;
  for (const auto& technique : scene.techniques) {
    for (const auto& instance : technique.instances) {
      const fw::scene::Model& model = scene.model(instance.model);
      const fw::world::InstanceId at = id++;
      if (!model.collider || !model.collider->fitted) continue;
      ++fitted;
      const Collider& local = model.collider->shape;
      // The hand-built box: the collision module's fit of the mesh, placed by the instance.
      const auto box = local.type == fw::collision::ShapeType::Aabb ? fw::collision::fitAABB(model.mesh.positions)
                                                                    : fw::collision::fitOBB(model.mesh.positions);
      EXPECT_EQ(local.params,
                (local.type == fw::collision::ShapeType::Aabb ? Collider::aabb(box.min, box.max, box.frame)
                                                              : Collider::obb(box.min, box.max, box.frame))
                    .params);
      EXPECT_EQ(w.collider(at).world, instance.world * box.frame) << instance.id;
      // Every vertex, placed by the instance in double, lies in the placed box (box coordinates in [-1, 1]).
      const glm::dmat4 m(instance.world);
      const PlacedCollider placed = w.placed(at);
      for (const glm::vec3& v : model.mesh.positions) {
        const glm::dvec3 p = apply(m, glm::dvec3(v));
        if (local.type == fw::collision::ShapeType::Obb) {
          const auto& obb = std::get<fw::collision::PlacedObb>(placed.form()).box;
          const glm::dmat3 edges(obb.halfEdges[0], obb.halfEdges[1], obb.halfEdges[2]);
          const glm::dvec3 q = glm::inverse(edges) * (p - obb.centre);
          for (int i = 0; i < 3; ++i) EXPECT_LE(std::abs(q[i]), 1.0 + 1e-6) << instance.id;
        } else {
          const auto& aabb = std::get<fw::collision::WorldAabb>(placed.form());
          for (int i = 0; i < 3; ++i) {
            EXPECT_GE(p[i], aabb.min[i] - 1e-6) << instance.id;
            EXPECT_LE(p[i], aabb.max[i] + 1e-6) << instance.id;
          }
        }
      }
    }
  }
  EXPECT_GE(fitted, 4);
}

}  // namespace
