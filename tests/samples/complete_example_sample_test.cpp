// examples/complete_example driven in this program (its main.cpp compiled without main()): a
// scripted walk north (W) into the north wall, then north-west (W + A) along it into the corner
// with the west wall. At the end of every frame the exact oracle (oracle::cgal::judge) must find
// the player's capsule in no obstacle (a contact within the oracle's band is allowed), and the walk
// must end where the walls' planes put it: the north wall's inner face z = -12 (cube.obj's [-1, 1]
// scaled by 0.5 about z = -12.5), the west wall's x = -12, minus the capsule's radius 0.5, within
// moveAndSlide's tolerance (1e-4) and a float's rounding; and on the way, after the first phase,
// at x = 0 against the north wall alone.
#define FW_SAMPLE_NO_MAIN
#include "complete_example/main.cpp"  // the sample's class, without its main()

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>

#include "offscreen_run.hpp"
#include "oracle/cgal/oracle.hpp"

namespace {

// 6 units/s at 60 frames/s = 0.1 per frame (frame 0's time step is 0): 11.5 units to the north
// wall take 115 frames (129 given: pushing into it at the end); along it the west component is 0.1 / sqrt 2 per
// frame, 11.5 units in 163 frames (180 given: pushing into the corner at the end).
constexpr std::uint64_t kNorthUntil = 130, kFrames = 310;
constexpr double kWall = -12.0 + 0.5;   // the walls' inner faces, offset by the player's radius
constexpr double kSlack = 1e-4 + 1e-4;  // moveAndSlide's tolerance, plus float rounding of the positions
constexpr double kBand = 1e-5;          // a contact within the oracle's band may sit this far past the face

std::filesystem::path walkScript() {
  const std::filesystem::path file = std::filesystem::current_path() / "complete_example_walk.jsonl";
  std::ofstream(file) << "{\"frame\": 0, \"key\": \"W\", \"action\": \"press\"}\n"
                         "{\"frame\": "
                      << kNorthUntil << ", \"key\": \"A\", \"action\": \"press\"}\n";
  return file;
}

/// The sample, judged by the exact oracle at the end of every frame.
class JudgedWalk final : public complete_example::CompleteExample {
 public:
  std::uint64_t inside = 0;      ///< frames with the player inside an obstacle (outside the band)
  std::uint64_t inBand = 0;      ///< pairs judged within the band
  std::uint64_t hitFrames = 0;   ///< frames whose move ran into something
  glm::dvec3 atNorthEnd{0.0};    ///< the player's position after the last W-only frame
  std::vector<std::string> log;  ///< the frames and obstacles found inside

 protected:
  void onFrame() override {
    CompleteExample::onFrame();
    const fw::world::World& w = world();
    for (const fw::world::InstanceId id : w.colliders()) {
      if (id == player()) continue;
      const oracle::cgal::Verdict v = oracle::cgal::judge(w.collider(player()), w.collider(id));
      inBand += v.inBand;
      if (v.collides && !v.inBand) {
        ++inside;
        log.push_back("frame " + std::to_string(frameCount()) + ": " + w.name(id));
      }
    }
    hitFrames += !lastMove().hits.empty();
    if (frameCount() + 1 == kNorthUntil) atNorthEnd = glm::dvec3(playerWorld()[3]);
  }
};

TEST(CompleteExampleSample, AScriptedWalkIntoAndAlongTheWallsNeverEntersAnObstacleAndEndsInTheCorner) {
  fw::core::RunOptions options = sample_tests::offscreenRun(kFrames, 160, 90);
  options.input = walkScript();
  JudgedWalk app;
  app.run(options);
  ASSERT_EQ(app.frameCount(), kFrames);
  EXPECT_EQ(app.context().validationMessageCount(), 0u);
  EXPECT_EQ(app.inside, 0u) << (app.log.empty() ? "" : app.log.front());
  EXPECT_GT(app.hitFrames, 100u) << "the walk pushed into the walls";

  // After the first phase: straight north from the origin, stopped by the north wall.
  EXPECT_NEAR(app.atNorthEnd.x, 0.0, 1e-6);
  EXPECT_LE(app.atNorthEnd.z, kWall + kSlack);
  EXPECT_GE(app.atNorthEnd.z, kWall - kBand);
  // The end: the corner of the north and west walls.
  const glm::dvec3 end(app.playerWorld()[3]);
  EXPECT_LE(end.x, kWall + kSlack);
  EXPECT_GE(end.x, kWall - kBand);
  EXPECT_LE(end.z, kWall + kSlack);
  EXPECT_GE(end.z, kWall - kBand);
  EXPECT_FLOAT_EQ(float(end.y), -0.05f) << "the walk stays on the floor";
  std::set<std::string> blockers;
  for (const fw::world::MoveHit& hit : app.lastMove().hits) blockers.insert(app.world().name(hit.id));
  EXPECT_TRUE(blockers.count("wall_north") + blockers.count("wall_west") > 0) << "the last move pushed into the corner";
}

}  // namespace
