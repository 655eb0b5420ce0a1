// fw::world move-and-slide: a mover moved by a desired translation without passing into anything
// that blocks it (the rule, the tolerance and what slides: docs/motion.md).
//
// Each iteration tries the whole remaining translation; when the exact narrow phase (the robust
// pair tests of fw::collision, the same ones World::step uses) finds the end blocked, the step is
// bisected down to `tolerance` between the last free and the first blocked position, the mover
// goes to the free one, and what remains of the translation loses its component into the blocking
// collider's contact normal (the direction from the nearest point of the blocker to the nearest
// point of the mover, both convex cores, at the free position), then the next iteration slides
// along it. Every position the mover is left at was tested free, so a move that starts free never
// ends inside an obstacle. Statics and other movers block; triggers never do (World::step reports
// their contacts). Deterministic: the same world and arguments give the same result.
#pragma once

#include "fw/world/world.hpp"

#include <glm/glm.hpp>

#include <vector>

namespace fw::world {

/// How a move is judged.
struct MoveOptions {
  double tolerance = 1e-4;  ///< world units: bisection stops when the free and blocked positions are this close
  int maxSlides = 4;        ///< slides at most per move (after the last block what remains is dropped)
};

/// One blocking contact met by a move.
struct MoveHit {
  InstanceId id = 0;         ///< the blocking instance (the smallest id among those blocking at once)
  glm::dvec3 normal{0.0};    ///< unit contact normal, pointing from the blocker toward the mover
  glm::dvec3 position{0.0};  ///< the mover's offset from its start at the last free position
};

/// What a move did.
struct MoveResult {
  glm::mat4 world{1.0f};                ///< the mover's instance world matrix now (given to World::setWorld)
  glm::dvec3 moved{0.0};                ///< the translation applied: end offset from the start
  std::vector<MoveHit> hits;            ///< the blocks met, in order (empty: moved the whole way)
  std::vector<InstanceId> startInside;  ///< blockers the mover already overlapped at the start (ignored)
};

/// Moves instance `mover`, whose instance world matrix is now `moverWorld`, by up to `translation`
/// (world units), sliding along what blocks it, and leaves it there with World::setWorld (its
/// rotation and scale kept). Obstacles it overlaps already at the start are ignored for this move
/// (so that a mover put inside a wall can walk out) and listed in MoveResult::startInside.
/// fw::Error when the instance has no collider, or `translation` or the options are not finite
/// and positive where they must be.
/// @param world        the world holding the mover (its trees follow at the next step())
/// @param mover        the instance to move (any role; usually Role::Mover)
/// @param moverWorld   its instance world matrix now (the one last given to setWorld or the scene's)
/// @param translation  the desired translation
/// @param options      the bisection tolerance and the slide bound
[[nodiscard]] MoveResult moveAndSlide(World& world, InstanceId mover, const glm::mat4& moverWorld,
                                      const glm::vec3& translation, const MoveOptions& options = {});

}  // namespace fw::world
