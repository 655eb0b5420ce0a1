// The broad-phase scenes: `count` boxes (obb, random rotations, sizes log-uniform around 0.5,
// aspect 1:3 at most) spread uniformly in a cube of half side 0.5 cbrt(4 count), so that a box
// overlaps about two others at every size (the density of oracle::embree's random scenes), and
// their motion as precomputed frames of world matrices:
//  - replace: every box re-placed (new position and rotation) every frame;
//  - small:   every box moves a little each frame (0.01 along its own direction, turning 0.01 rad
//             about its own axis); frames are walked forward and back (0, 1, .., F-1, F-2, .., 1, 0,
//             ..) so that consecutive frames always differ by one small step.
// Rays: origins uniform in the cube (a tenth larger), a third aimed at a box centre, unit
// directions, tmax = the cube's diagonal.
#pragma once

#include "fw/collision/collider.hpp"
#include "fw/collision/ray.hpp"

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

namespace bench {

/// How the objects move between frames.
enum class Motion : std::uint8_t { Replace, Small };

/// "replace" / "small".
[[nodiscard]] std::string_view motionName(Motion motion);

/// The objects and their frames.
struct BroadScene {
  std::vector<fw::collision::Collider> objects;  ///< placed by the current frame
  std::vector<std::vector<glm::mat4>> frames;    ///< frames[f][i]: world matrix of object i
  std::size_t current = 0;                       ///< index into sequence
  std::vector<std::size_t> sequence;             ///< the frame order walked (ping-pong for small)

  /// Moves every object to the next frame of the sequence; returns that frame's index.
  std::size_t advance();
  /// Places every object by frame f (and makes it the current one).
  void place(std::size_t f);
};

/// `count` boxes with `frameCount` frames of `motion` from `seed`; placed by frame 0.
[[nodiscard]] BroadScene makeBroadScene(std::size_t count, Motion motion, std::size_t frameCount, std::uint64_t seed);

/// `count` rays through the scene's current placement, from `seed`.
[[nodiscard]] std::vector<fw::collision::Ray> makeRays(const BroadScene& scene, std::size_t count, std::uint64_t seed);
/// Coherent rays: a pinhole camera's, one per pixel of a `side` x `side` image in row order, from
/// outside the scene's cube on +z towards its centre (60 degree field of view).
[[nodiscard]] std::vector<fw::collision::Ray> makeCameraRays(const BroadScene& scene, int side);

}  // namespace bench
