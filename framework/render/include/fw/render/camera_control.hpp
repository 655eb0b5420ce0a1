// fw::render::OrbitCamera and FlyCamera: the two interactive cameras a sample drives from input.
// Plain math over scene::Camera (no Vulkan, no window): each produces the scene::Camera to render
// with. Angles are in degrees, +Y is up, right-handed (docs/rendering.md).
//
//   OrbitCamera orbit = OrbitCamera::around(scene.camera);
//   orbit.rotate(-0.3 * input.cursorDelta().x, 0.3 * input.cursorDelta().y);   // drag
//   orbit.zoom(std::pow(0.9, input.scroll()));                               // wheel
//   renderer->update(frameIndex, orbit.camera(scene.camera));
#pragma once

#include <glm/glm.hpp>

#include "fw/scene/scene.hpp"

namespace fw::render {

/// A camera on a sphere around a target point, as in a model viewer. Its position is
/// target + radius * (cos(pitch) sin(yaw), sin(pitch), cos(pitch) cos(yaw)): yaw 0 puts it on the
/// target's +Z side, yaw 90 on +X; pitch 90 straight above.
struct OrbitCamera {
  static constexpr float kMaxPitch = 89.0f;  ///< |pitch| limit: keeps the view away from the up vector

  glm::vec3 target{0.0f};     ///< the point looked at and orbited
  float radius = 1.0f;        ///< distance to the target (> 0)
  float yawDegrees = 0.0f;    ///< about +Y
  float pitchDegrees = 0.0f;  ///< above the target's horizontal plane, within +-kMaxPitch
  float minRadius = 1e-3f;    ///< zoom() clamps the radius to [minRadius, maxRadius]
  float maxRadius = 1e6f;     ///< see minRadius

  /// The orbit through `camera`'s position around its target (radius at least 1e-3).
  [[nodiscard]] static OrbitCamera around(const scene::Camera& camera);
  /// The camera's position.
  [[nodiscard]] glm::vec3 position() const;
  /// Turns by the given angles (degrees); the pitch is clamped to +-kMaxPitch.
  void rotate(float yawDelta, float pitchDelta);
  /// Multiplies the radius by `factor` (> 0), clamped to [minRadius, maxRadius].
  void zoom(float factor);
  /// `base` (field of view, clip planes) placed on the orbit, looking at the target, up +Y.
  [[nodiscard]] scene::Camera camera(const scene::Camera& base) const;
};

/// A free-flying camera (first-person): a position and a heading. Its forward direction is
/// (-sin(yaw) cos(pitch), sin(pitch), -cos(yaw) cos(pitch)): yaw 0 looks along -Z, yaw 90 along -X
/// (turning left, counter-clockwise seen from above), pitch 90 straight up.
struct FlyCamera {
  static constexpr float kMaxPitch = 89.0f;  ///< |pitch| limit

  glm::vec3 position{0.0f};   ///< where the eye is
  float yawDegrees = 0.0f;    ///< heading about +Y
  float pitchDegrees = 0.0f;  ///< up/down, within +-kMaxPitch

  /// The fly camera at `camera`'s position looking at its target.
  [[nodiscard]] static FlyCamera from(const scene::Camera& camera);
  /// Unit view direction.
  [[nodiscard]] glm::vec3 forward() const;
  /// Unit direction to the right of forward, horizontal (forward x +Y, normalised).
  [[nodiscard]] glm::vec3 right() const;
  /// Turns by the given angles (degrees); the pitch is clamped to +-kMaxPitch.
  void turn(float yawDelta, float pitchDelta);
  /// Moves `ahead` along forward(), `sideways` along right() and `up` along +Y (metres).
  void move(float ahead, float sideways, float up);
  /// `base` (field of view, clip planes) at this position, looking along forward(), up +Y.
  [[nodiscard]] scene::Camera camera(const scene::Camera& base) const;
};

}  // namespace fw::render
