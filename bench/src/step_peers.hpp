// The collision step's scene and its two peers, shared by bench_broad (the timed `step` rows) and
// bench_world (the pair-for-pair check and the resident-set measure):
//  - StepScene: N statics (fw::cases::randomScene, an object overlapping about two others) and M
//    movers (small objects spread over the same cube, each on a smooth periodic path);
//  - OursStep:  fw::world::World, the movers' setWorld calls then step();
//  - BulletStep: a btCollisionWorld of btBoxShapes of the (slightly padded) world bounds, statics in
//    the static filter group, its forced update of every AABB off, and as near callback the same
//    exact filter as ours (fw::collision::collides on the placed colliders), so that both report
//    the same pairs; performDiscreteCollisionDetection per frame.
#pragma once

#include "fw/collision/aabb.hpp"
#include "fw/collision/collider.hpp"
#include "fw/collision/placed.hpp"
#include "fw/scene/scene.hpp"
#include "fw/world/world.hpp"

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace bench {

/// The contact pairs of one frame, (smaller id, larger id), sorted.
using StepPairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

/// The step's scene: statics first (ids 0 .. statics - 1), then the movers with their paths.
struct StepScene {
  std::vector<fw::collision::Collider> objects;  ///< every object at its place in frame 0 (movers: path start)
  std::size_t statics = 0;                       ///< how many of the objects are static
  std::vector<glm::vec3> phase;                  ///< by mover: the phases of its path
  std::vector<glm::mat4> base;                   ///< by mover: its world matrix before the path's offset

  /// Mover k's world matrix in frame f: a smooth closed path of amplitude 0.5 (small motion).
  [[nodiscard]] glm::mat4 moverWorld(std::size_t k, std::size_t f) const;
};

/// `statics` random statics and `movers` movers from `seed`.
[[nodiscard]] StepScene makeStepScene(std::size_t statics, std::size_t movers, std::uint64_t seed);
/// The scene as a fw::scene::Scene: one model per object (its collider at identity), one instance each.
[[nodiscard]] fw::scene::Scene asScene(const StepScene& s);

/// Ours: fw::world::World over the scene.
class OursStep {
 public:
  /// The world of `s` (which must outlive this).
  explicit OursStep(const StepScene& s);
  /// Frame f: the movers' setWorld, then step(); returns the contact pairs.
  StepPairs frame(std::size_t f);
  /// The world.
  [[nodiscard]] fw::world::World& world() { return world_; }

 private:
  const StepScene* scene_;
  fw::world::World world_;
};

/// Bullet's collision world over the scene, with our exact filter as its near callback.
class BulletStep {
 public:
  /// The collision world of `s` (which must outlive this).
  explicit BulletStep(const StepScene& s);
  ~BulletStep();
  BulletStep(const BulletStep&) = delete;
  BulletStep& operator=(const BulletStep&) = delete;
  /// Frame f: the movers re-placed, then performDiscreteCollisionDetection; returns the pairs.
  StepPairs frame(std::size_t f);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Runs both peers over frames 0 .. frames - 1 and compares their pairs frame by frame (a
/// difference is a bench::fail naming the frame and the pairs); returns ours' pair count per frame.
std::vector<std::size_t> checkStepPeers(const StepScene& s, std::size_t frames);

}  // namespace bench
