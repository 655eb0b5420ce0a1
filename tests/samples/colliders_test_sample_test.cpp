// examples/colliders_test driven in this program (its main.cpp compiled without main()): a scripted
// walk (D, then W) takes the player into the sphere. At the end the step's contacts must be the pairs
// the exact oracle says collide, the sample's live check must have found no disagreement over the
// whole walk, and the last frame's wireframes (x-ray) must be red on the sphere's and the player's
// projected curves and green on every other collider's: the curves are tests/overlay's analytic
// reference (reference_lines.hpp), the line pixels those that differ from the same walk drawn
// without wireframes.
#define FW_SAMPLE_NO_MAIN
#include "colliders_test/main.cpp"  // the sample's class, without its main()

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>

#include "offscreen_run.hpp"
#include "overlay/reference_lines.hpp"

namespace {

constexpr std::uint32_t kWidth = 320, kHeight = 240;
// 4 units/s at 60 frames/s (frame 0's time step is 0): D in frames 1-52 (x = 3.47), then W in 53-135
// (z = -5.53): the sphere's
// centre is (3.5, 0, -6.062), radius 1; the player's capsule radius 0.5, so they overlap by ~1.
constexpr std::uint64_t kFrames = 140;

std::filesystem::path walkScript() {
  const std::filesystem::path file = std::filesystem::current_path() / "colliders_test_walk.jsonl";
  std::ofstream(file) << "{\"frame\": 0, \"key\": \"D\", \"action\": \"press\"}\n"
                         "{\"frame\": 53, \"key\": \"D\", \"action\": \"release\"}\n"
                         "{\"frame\": 53, \"key\": \"W\", \"action\": \"press\"}\n"
                         "{\"frame\": 136, \"key\": \"W\", \"action\": \"release\"}\n";
  return file;
}

/// The sample in x-ray (every line drawn, whatever hides it), wireframes on or off.
class Walk final : public colliders_test::CollidersTest {
 public:
  explicit Walk(bool wireframes) {
    setDepthMode(fw::debug::DepthMode::XRay);
    setWireframes(wireframes);
  }
};

struct Runs {
  Walk with{true}, without{false};
  Runs() {
    fw::core::RunOptions options = sample_tests::offscreenRun(kFrames, kWidth, kHeight);
    options.input = walkScript();
    with.run(options);
    without.run(options);
  }
};

const Runs& runs() {
  static const Runs r;
  return r;
}

const std::uint8_t* pixel(const std::vector<std::uint8_t>& rgba, int x, int y) {
  return &rgba[(std::size_t(y) * kWidth + std::size_t(x)) * 4];
}

TEST(CollidersTestSample, TheWalkEndsInTheSphereAndTheStepsContactsAreTheExactOraclesPairs) {
  const Walk& app = runs().with;
  ASSERT_EQ(app.frameCount(), kFrames);
  const fw::world::World& world = app.world();
  const fw::world::InstanceId sphere = *world.find("Sphere");
  int inBand = 0;
  const std::set<std::pair<std::uint32_t, std::uint32_t>> oracle = overlay_test::oraclePairs(world, inBand);
  std::set<std::pair<std::uint32_t, std::uint32_t>> step;
  for (const fw::world::Contact& c : world.contacts()) step.insert({c.a, c.b});
  EXPECT_EQ(step, oracle);
  EXPECT_EQ(inBand, 0);
  EXPECT_EQ(oracle.count({std::min(sphere, app.player()), std::max(sphere, app.player())}), 1u)
      << "the player ends overlapping the sphere";
  EXPECT_TRUE(app.disagreements().empty()) << app.disagreements().size() << " live disagreement(s)";
  EXPECT_GE(app.judged(), 10u) << "the live check judged the player's candidate pairs (the sphere's, at least)";
  EXPECT_EQ(runs().without.world().stateHash(), world.stateHash()) << "the two runs walked the same";
  EXPECT_EQ(app.context().validationMessageCount(), 0u);
  EXPECT_EQ(runs().without.context().validationMessageCount(), 0u);
}

// Each line pixel that only one collider's curves reach (others > 3 px away) is pure red for the
// sphere and the player (in contact), pure green for every other collider; every line pixel lies
// within 2 px of some reference curve; the sphere's curves have a red pixel within 1 px.
TEST(CollidersTestSample, RedExactlyWhereTheSpheresAndPlayersWireframesProjectGreenElsewhere) {
  const Runs& r = runs();
  const fw::world::World& world = r.with.world();
  const overlay_test::View view(r.with.scene().camera, kWidth, kHeight);
  const std::vector<overlay_test::Curve> curves = overlay_test::referenceCurves(world, view);
  std::vector<std::vector<glm::dvec2>> projected;
  for (const overlay_test::Curve& c : curves) {
    std::vector<glm::dvec2>& p = projected.emplace_back();
    for (const glm::dvec3& q : c.points) p.push_back(view.project(q));
  }
  const auto distance = [&](std::size_t k, const glm::dvec2& p) {
    double best = 1e30;
    for (std::size_t i = 0; i + 1 < projected[k].size(); ++i)
      best = std::min(best, overlay_test::distanceToSegment(p, projected[k][i], projected[k][i + 1]));
    return best;
  };
  const std::set<std::uint32_t> contact = {*world.find("Sphere"), r.with.player()};
  const std::vector<std::uint8_t>& with = r.with.lastFrame();
  const std::vector<std::uint8_t>& without = r.without.lastFrame();
  ASSERT_EQ(with.size(), std::size_t(kWidth) * kHeight * 4);
  ASSERT_EQ(without.size(), with.size());
  std::vector<char> mask(std::size_t(kWidth) * kHeight, 0);
  int wrong = 0, far = 0, lit = 0;
  std::map<std::uint32_t, int> checked;
  for (int y = 0; y < int(kHeight); ++y) {
    for (int x = 0; x < int(kWidth); ++x) {
      const std::uint8_t *a = pixel(with, x, y), *b = pixel(without, x, y);
      if (a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) continue;
      mask[std::size_t(y) * kWidth + std::size_t(x)] = 1;
      ++lit;
      std::vector<double> d(curves.size());
      std::size_t nearest = 0;
      for (std::size_t k = 0; k < curves.size(); ++k)
        if ((d[k] = distance(k, {x + 0.5, y + 0.5})) < d[nearest]) nearest = k;
      if (d[nearest] > 2.0) ++far;
      bool alone = true;
      for (std::size_t k = 0; k < curves.size(); ++k) alone &= curves[k].id == curves[nearest].id || d[k] > 3.0;
      if (!alone) continue;
      const bool red = contact.count(curves[nearest].id) != 0;
      if (a[0] != (red ? 255 : 0) || a[1] != (red ? 0 : 255) || a[2] != 0) ++wrong;
      ++checked[curves[nearest].id];
    }
  }
  EXPECT_GT(lit, 1000);
  EXPECT_EQ(far, 0) << "line pixels farther than 2 px from every reference curve";
  EXPECT_EQ(wrong, 0) << "pixels of one collider's wireframe in the wrong colour";
  EXPECT_GT(checked[*world.find("Sphere")], 20);
  EXPECT_GT(checked[r.with.player()], 5) << "the player, mostly inside the sphere's outline";
  int missing = 0;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    if (curves[k].id != *world.find("Sphere") || !curves[k].mustBeLit) continue;
    for (std::size_t i = 0; i < projected[k].size(); i += 4) {
      const glm::dvec2 q = projected[k][i];
      bool found = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int px = int(q.x) + dx, py = int(q.y) + dy;
          found |= px >= 0 && py >= 0 && px < int(kWidth) && py < int(kHeight) &&
                   mask[std::size_t(py) * kWidth + std::size_t(px)] != 0 && pixel(with, px, py)[0] == 255;
        }
      missing += !found;
    }
  }
  EXPECT_EQ(missing, 0) << "points of the sphere's wireframe without a red line pixel within 1 px";
}

/// The sample, keeping the debugger show's collider types after each frame.
class ShowTypes final : public colliders_test::CollidersTest {
 public:
  std::map<fw::world::InstanceId, fw::collision::ShapeType> shown;  ///< by id, after the last frame

 protected:
  void onFrame() override {
    CollidersTest::onFrame();
    for (const fw::world::InstanceId id : world().colliders()) shown[id] = debugger().show().collider(id).type;
  }
};

// Keys 1 and 2 fit every fitted collider again as an AABB or an OBB: the world and the debugger's
// show then hold that type for exactly the fitted models, and each box holds every vertex of its
// instance's mesh (placed by the instance's world matrix).
TEST(CollidersTestSample, KeysOneAndTwoRefitEveryFittedColliderAndTheDebuggerFollows) {
  for (const auto& [key, type] :
       {std::pair{"2", fw::collision::ShapeType::Obb}, {"1", fw::collision::ShapeType::Aabb}}) {
    const std::filesystem::path file = std::filesystem::current_path() / "colliders_test_fit.jsonl";
    std::ofstream(file) << "{\"frame\": 1, \"key\": \"" << key << "\", \"action\": \"tap\"}\n";
    fw::core::RunOptions options = sample_tests::offscreenRun(3, 64, 48);
    options.input = file;
    ShowTypes app;
    app.run(options);
    const fw::world::World& world = app.world();
    int fitted = 0;
    for (const fw::world::InstanceId id : world.colliders()) {
      const fw::scene::Instance* instance = nullptr;
      for (const fw::scene::Technique& t : app.scene().techniques)
        for (const fw::scene::Instance& i : t.instances)
          if (i.id == world.name(id)) instance = &i;
      ASSERT_NE(instance, nullptr);
      const fw::scene::Model& model = app.scene().model(instance->model);
      EXPECT_EQ(app.shown.at(id), world.collider(id).type) << world.name(id);
      if (!model.collider->fitted) continue;
      ++fitted;
      EXPECT_EQ(world.collider(id).type, type) << key << " " << world.name(id);
      const fw::collision::Collider probe = world.collider(id);
      for (const glm::vec3& v : model.mesh.positions) {
        const glm::vec3 p = glm::vec3(instance->world * glm::vec4(v, 1.0f));
        const oracle::cgal::Verdict inside =
            oracle::cgal::judge(probe, fw::collision::Collider::point(p, glm::mat4(1.0f)));
        EXPECT_TRUE(inside.collides || inside.inBand) << world.name(id) << " misses a vertex";
        if (!inside.collides && !inside.inBand) break;
      }
    }
    EXPECT_EQ(fitted, 8) << "Monkey, Torus, Cone, Cylinder, Cube, Pyramid, Knot, Panel";
  }
}

// The panel offscreen: F1 opens it at frame 0, a scripted tap of P (the panel's pause key, passed
// on by fw::ui::feedOffscreen) at frame 2 pauses the step. W is held throughout, so the player moves
// in frames 1 and 2 only (frame 0's time step is 0): 2 * 4 / 60 units north; three steps taken.
TEST(CollidersTestSample, ThePanelsPauseKeyFromAScriptStopsThePlayer) {
  const std::filesystem::path file = std::filesystem::current_path() / "colliders_test_pause.jsonl";
  std::ofstream(file) << "{\"frame\": 0, \"key\": \"W\", \"action\": \"press\"}\n"
                         "{\"frame\": 0, \"key\": \"F1\", \"action\": \"tap\"}\n"
                         "{\"frame\": 2, \"key\": \"P\", \"action\": \"tap\"}\n";
  fw::core::RunOptions options = sample_tests::offscreenRun(10, 160, 120);
  options.input = file;
  colliders_test::CollidersTest app;
  app.run(options);
  EXPECT_EQ(app.world().frame(), 3u);
  EXPECT_NEAR(app.offset().z, -2.0 * colliders_test::kSpeed / 60.0, 1e-6);
  EXPECT_EQ(app.offset().x, 0.0f);
  EXPECT_EQ(app.context().validationMessageCount(), 0u);
}

}  // namespace
