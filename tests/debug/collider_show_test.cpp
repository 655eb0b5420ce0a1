// ColliderShow: boxes through the show are the module's world corners (after moves, sheared and
// mirrored too), an aabb follows its rotated box, a bvh collider's leaves are placed by the composed
// matrices; toggles remove exactly that collider's or kind's lines, contact recolours only that
// collider, and after any sequence of edits the buffer equals a show built from scratch, with every
// rewritten vertex inside the reported changed range.
#include "line_checks.hpp"

#include "fw/base/error.hpp"
#include "fw/cases/cases.hpp"
#include "fw/cases/random_scene.hpp"
#include "fw/collision/placed.hpp"
#include "fw/debug/collider_show.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <optional>
#include <vector>

namespace {

using namespace fw::collision;
using fw::debug::ColliderShow;
using fw::debug::LineRange;
using fw::debug::LineVertex;

bool same(const LineVertex& a, const LineVertex& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// The vertices of a span as a vector (to compare before and after).
std::vector<LineVertex> copyOf(std::span<const LineVertex> v) { return {v.begin(), v.end()}; }

/// Vertex sequences equal byte for byte.
bool sameLines(std::span<const LineVertex> a, std::span<const LineVertex> b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size_bytes()) == 0);
}

/// What a show should hold, kept by the test: it rebuilds the show from scratch.
struct Model {
  std::vector<std::optional<Collider>> colliders;
  std::vector<bool> contact, visible;
  std::array<bool, kShapeTypeCount> kinds{true, true, true, true, true, true};
  glm::vec3 eye{0.0f};

  [[nodiscard]] ColliderShow build() const {
    ColliderShow show;
    show.setThreads(1);
    show.setView(eye, 1000.0);
    for (int k = 0; k < kShapeTypeCount; ++k) show.setKindVisible(static_cast<ShapeType>(k), kinds[k]);
    for (std::uint32_t id = 0; id < colliders.size(); ++id) {
      if (!colliders[id]) continue;
      show.set(id, *colliders[id]);
      show.setContact(id, contact[id]);
      show.setVisible(id, visible[id]);
    }
    show.update();
    return show;
  }
};

/// A show and its model over a mixed random scene, the eye outside it.
struct Fixture {
  Model model;
  ColliderShow show;
  explicit Fixture(std::size_t count, std::uint64_t seed = 5) {
    const std::vector<Collider> scene = fw::cases::randomScene(count, seed);
    model.colliders.assign(scene.begin(), scene.end());
    model.contact.assign(count, false);
    model.visible.assign(count, true);
    model.eye = glm::vec3(40.0f, 25.0f, -30.0f);
    show = model.build();
  }
};

TEST(ColliderShow, BoxesAreTheModulesWorldCornersAfterEveryMove) {
  ColliderShow show;
  show.set(0, Collider::sphere({0, 0, 0}, 1.0f));
  show.set(1, Collider::obb({-1.0f, -0.5f, -2.0f}, {2.0f, 1.0f, 0.5f}));
  show.set(2, Collider::aabb({-1.0f, 0.25f, -2.0f}, {2.0f, 1.0f, 0.5f}));
  for (const auto& placing : debug_test::placings()) {
    SCOPED_TRACE(placing.name);
    show.setWorld(1, placing.world);
    show.setWorld(2, placing.world);
    show.update();
    const auto corners = std::get<PlacedObb>(PlacedCollider::place(show.collider(1)).form()).box.corners();
    const LineRange box = show.range(1);
    debug_test::expectBoxEdges(show.vertices().subspan(box.first, box.count), corners);
    const auto bounds = std::get<WorldAabb>(PlacedCollider::place(show.collider(2)).form());
    const LineRange aabb = show.range(2);
    debug_test::expectBoxEdges(show.vertices().subspan(aabb.first, aabb.count),
                               debug_test::boxCorners(bounds.min, bounds.max));
    for (const LineVertex& v : show.vertices().subspan(box.first, box.count)) EXPECT_EQ(v.tag, 1u);
  }
}

TEST(ColliderShow, ABvhCollidersLeavesArePlacedByTheComposedMatrices) {
  const glm::mat4 parent = debug_test::placings()[4].world;  // sheared
  const glm::mat4 child =
      glm::translate(glm::mat4(1.0f), glm::vec3(0, 2, 0)) * glm::rotate(glm::mat4(1.0f), 0.4f, glm::vec3(0, 0, 1));
  const Collider a = Collider::obb({0, 0, 0}, {1, 2, 1}, child), b = Collider::aabb({-1, -1, -1}, {0, 0, 0});
  ColliderShow show;
  show.set(3, Collider::bvh({a, Collider::bvh({b})}, parent));
  show.update();
  const LineRange r = show.range(3);
  ASSERT_EQ(r.count, 48u);
  const auto boxA =
      std::get<PlacedObb>(PlacedCollider::place(Collider::obb({0, 0, 0}, {1, 2, 1}, parent * child)).form());
  debug_test::expectBoxEdges(show.vertices().subspan(r.first, 24), boxA.box.corners());
  const auto boxB = std::get<WorldAabb>(PlacedCollider::place(Collider::aabb({-1, -1, -1}, {0, 0, 0}, parent)).form());
  debug_test::expectBoxEdges(show.vertices().subspan(r.first + 24, 24), debug_test::boxCorners(boxB.min, boxB.max));
}

TEST(ColliderShow, HidingAColliderRemovesExactlyItsLines) {
  Fixture f(30);
  const std::vector<LineVertex> before = copyOf(f.show.vertices());
  const LineRange r = f.show.range(7);
  ASSERT_GT(r.count, 0u);
  f.show.setVisible(7, false);
  const LineRange changed = f.show.update();
  std::vector<LineVertex> expected(before.begin(), before.begin() + r.first);
  expected.insert(expected.end(), before.begin() + r.end(), before.end());
  EXPECT_TRUE(sameLines(f.show.vertices(), expected));
  EXPECT_EQ(changed.first, r.first);
  EXPECT_EQ(changed.end(), f.show.vertices().size());
  EXPECT_EQ(f.show.range(7).count, 0u);
}

TEST(ColliderShow, HidingAKindRemovesExactlyItsCollidersLines) {
  Fixture f(60);
  const std::vector<LineVertex> before = copyOf(f.show.vertices());
  std::vector<LineVertex> expected;
  int spheres = 0;
  for (std::uint32_t id = 0; id < 60; ++id) {
    const LineRange r = f.show.range(id);
    if (f.show.collider(id).type == ShapeType::Sphere) {
      ++spheres;
      continue;
    }
    expected.insert(expected.end(), before.begin() + r.first, before.begin() + r.end());
  }
  ASSERT_GT(spheres, 0);
  f.show.setKindVisible(ShapeType::Sphere, false);
  f.show.update();
  EXPECT_TRUE(sameLines(f.show.vertices(), expected));
  f.show.setKindVisible(ShapeType::Sphere, true);
  f.show.update();
  EXPECT_TRUE(sameLines(f.show.vertices(), before));
}

TEST(ColliderShow, ContactTurnsOnlyThatColliderRed) {
  Fixture f(20);
  const fw::debug::Palette palette;
  const std::vector<LineVertex> before = copyOf(f.show.vertices());
  for (const LineVertex& v : before) EXPECT_EQ(v.rgba8, palette.free);
  f.show.setContact(4, true);
  const LineRange changed = f.show.update();
  const LineRange r = f.show.range(4);
  EXPECT_EQ(changed.first, r.first);
  EXPECT_EQ(changed.count, r.count);
  const auto now = f.show.vertices();
  ASSERT_EQ(now.size(), before.size());
  for (std::uint32_t i = 0; i < now.size(); ++i) {
    const bool inside = i >= r.first && i < r.end();
    EXPECT_EQ(now[i].rgba8, inside ? palette.contact : palette.free) << "vertex " << i;
    EXPECT_EQ(now[i].position, before[i].position);
  }
  f.show.setContact(4, false);
  f.show.update();
  EXPECT_TRUE(sameLines(f.show.vertices(), before));
}

TEST(ColliderShow, MovingOneColliderRewritesOnlyItsRange) {
  Fixture f(40);
  const std::vector<LineVertex> before = copyOf(f.show.vertices());
  const glm::mat4 moved = debug_test::placings()[5].world * f.model.colliders[11]->world;
  f.show.setWorld(11, moved);
  f.model.colliders[11]->world = moved;
  const LineRange changed = f.show.update();
  const LineRange r = f.show.range(11);
  EXPECT_EQ(changed.first, r.first);
  EXPECT_EQ(changed.count, r.count);
  const auto now = f.show.vertices();
  for (std::uint32_t i = 0; i < now.size(); ++i) {
    if (i < r.first || i >= r.end()) {
      EXPECT_TRUE(same(now[i], before[i])) << "vertex " << i << " outside changed";
    }
  }
  EXPECT_TRUE(sameLines(now, f.model.build().vertices()));
  EXPECT_TRUE(f.show.update().empty()) << "nothing changed, yet something was rewritten";
}

TEST(ColliderShow, MovingTheEyeRedrawsOnlyViewDependentShapes) {
  Fixture f(60);
  const std::vector<LineVertex> before = copyOf(f.show.vertices());
  f.model.eye = glm::vec3(-20.0f, 35.0f, 12.0f);
  f.show.setView(f.model.eye, 1000.0);
  f.show.update();
  EXPECT_TRUE(sameLines(f.show.vertices(), f.model.build().vertices()));
  for (std::uint32_t id = 0; id < 60; ++id) {
    const ShapeType t = f.show.collider(id).type;
    if (t != ShapeType::Aabb && t != ShapeType::Obb) continue;
    const LineRange r = f.show.range(id);
    // Boxes keep their lines (their ranges may move when a silhouette appears or goes).
    const auto now = f.show.vertices().subspan(r.first, r.count);
    bool found = false;
    for (std::size_t at = 0; at + r.count <= before.size() && !found; ++at) {
      found = std::memcmp(before.data() + at, now.data(), now.size_bytes()) == 0;
    }
    EXPECT_TRUE(found) << "box " << id << " changed with the eye";
  }
}

/// Every vertex that differs between `before` and `after` lies inside `changed`, which runs to the
/// new end when the size changed.
void expectChangesInside(std::span<const LineVertex> before, std::span<const LineVertex> after, LineRange changed) {
  if (before.size() != after.size()) {
    EXPECT_EQ(changed.end(), after.size());
  }
  for (std::uint32_t i = 0; i < std::min(before.size(), after.size()); ++i) {
    if (!same(before[i], after[i])) {
      ASSERT_TRUE(i >= changed.first && i < changed.end()) << "vertex " << i << " rewritten outside the range";
    }
  }
}

/// One random edit of collider `id`, applied to the show and the model.
void randomEdit(fw::cases::RandomSource& random, Fixture& f, std::uint32_t id, std::span<const Collider> pool) {
  Model& m = f.model;
  switch (random.index(6)) {
    case 0: {  // move
      if (!m.colliders[id]) break;
      const glm::vec3 step(static_cast<float>(random.uniform(-1, 1)), static_cast<float>(random.uniform(-1, 1)), 0.0f);
      const glm::mat4 world = glm::translate(glm::mat4(1.0f), step) * m.colliders[id]->world;
      f.show.setWorld(id, world);
      m.colliders[id]->world = world;
      break;
    }
    case 1:
      if (m.colliders[id]) f.show.setContact(id, m.contact[id] = !m.contact[id]);
      break;
    case 2:
      if (m.colliders[id]) f.show.setVisible(id, m.visible[id] = !m.visible[id]);
      break;
    case 3: {  // remove or add
      if (m.colliders[id]) {
        f.show.remove(id);
        m.colliders[id].reset();
        m.contact[id] = false;
      } else {
        m.colliders[id] = pool[random.index(static_cast<int>(pool.size()))];
        f.show.set(id, *m.colliders[id]);
      }
      break;
    }
    case 4: {
      const auto kind = static_cast<ShapeType>(random.index(kShapeTypeCount));
      f.show.setKindVisible(kind, m.kinds[static_cast<int>(kind)] = !m.kinds[static_cast<int>(kind)]);
      break;
    }
    default:
      m.eye += glm::vec3(random.uniform(-3, 3), random.uniform(-3, 3), random.uniform(-3, 3));
      f.show.setView(m.eye, 1000.0);
  }
}

TEST(ColliderShow, AfterRandomEditsTheBufferEqualsAShowBuiltFromScratch) {
  Fixture f(40, 9);
  const std::vector<Collider> pool = fw::cases::randomScene(20, 10);
  fw::cases::RandomSource random(33);
  for (int step = 0; step < 300; ++step) {
    const std::vector<LineVertex> before = copyOf(f.show.vertices());
    const int edits = 1 + random.index(4);
    for (int e = 0; e < edits; ++e) randomEdit(random, f, static_cast<std::uint32_t>(random.index(40)), pool);
    const LineRange changed = f.show.update();
    ASSERT_TRUE(sameLines(f.show.vertices(), f.model.build().vertices())) << "step " << step;
    expectChangesInside(before, f.show.vertices(), changed);
    for (std::uint32_t id = 0; id < 40; ++id) {
      const LineRange r = f.show.range(id);
      for (const LineVertex& v : f.show.vertices().subspan(r.first, r.count)) ASSERT_EQ(v.tag, id);
    }
  }
}

TEST(ColliderShow, ManyChangesDrawnOnSeveralThreadsEqualAShowBuiltOnOne) {
  // Enough colliders change per update that it splits them into chunks drawn at the same time;
  // moves, removals and silhouettes changing their counts make the chunks' relayouts meet.
  constexpr std::uint32_t kCount = 3000;
  Fixture f(kCount, 12);
  f.show.setThreads(4);
  const std::vector<Collider> pool = fw::cases::randomScene(50, 13);
  fw::cases::RandomSource random(34);
  for (int step = 0; step < 12; ++step) {
    const std::vector<LineVertex> before = copyOf(f.show.vertices());
    for (std::uint32_t id = 0; id < kCount; ++id) {
      if (random.index(3) != 0) randomEdit(random, f, id, pool);
    }
    const LineRange changed = f.show.update();
    ASSERT_TRUE(sameLines(f.show.vertices(), f.model.build().vertices())) << "step " << step;
    expectChangesInside(before, f.show.vertices(), changed);
  }
  EXPECT_THROW(f.show.setThreads(-1), fw::Error);
}

TEST(ColliderShow, TheTreeSitsInFrontAndIsReplacedInPlace) {
  Fixture f(50);
  const BroadPhase tree = BroadPhase::build(fw::cases::randomScene(50, 5));
  const std::vector<LineVertex> colliders = copyOf(f.show.vertices());
  f.show.setTree(tree.nodes(), fw::debug::DepthRange{});
  f.show.update();
  const LineRange t = f.show.treeRange();
  EXPECT_EQ(t.first, 0u);
  EXPECT_EQ(t.count, 24 * tree.nodes().size());
  EXPECT_TRUE(sameLines(f.show.vertices().subspan(t.end()), colliders));
  const std::vector<std::uint32_t> visited{0};
  f.show.setTree(tree.nodes(), fw::debug::DepthRange{}, visited);
  const LineRange changed = f.show.update();
  EXPECT_EQ(changed.first, 0u);
  EXPECT_EQ(changed.count, t.count);
  fw::debug::Palette palette;
  palette.visited = fw::debug::packRgba8(9, 9, 9);
  f.show.setPalette(palette);
  f.show.update();
  EXPECT_EQ(f.show.vertices()[0].rgba8, palette.visited) << "the tree was not recoloured";
  f.show.setTree({}, fw::debug::DepthRange{});
  f.show.update();
  EXPECT_TRUE(sameLines(f.show.vertices(), colliders));
}

TEST(ColliderShow, BadInputThrowsAndChangesNothing) {
  ColliderShow show;
  show.set(0, Collider::obb({0, 0, 0}, {1, 1, 1}));
  show.update();
  const std::vector<LineVertex> before = copyOf(show.vertices());
  glm::mat4 bad(1.0f);
  bad[3][0] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THROW(show.setWorld(0, bad), fw::Error);
  glm::mat4 projective(1.0f);
  projective[0][3] = 0.5f;
  EXPECT_THROW(show.setWorld(0, projective), fw::Error);
  EXPECT_THROW(show.setWorld(5, glm::mat4(1.0f)), fw::Error);
  EXPECT_THROW(show.set(1, Collider::sphere({0, 0, 0}, -1.0f)), fw::Error);
  EXPECT_TRUE(show.update().empty());
  EXPECT_TRUE(sameLines(show.vertices(), before));
}

}  // namespace
