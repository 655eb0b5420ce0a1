#include "fw/render/camera_control.hpp"

#include <algorithm>
#include <cmath>

namespace fw::render {

OrbitCamera OrbitCamera::around(const scene::Camera& camera) {
  OrbitCamera o;
  o.target = camera.target;
  const glm::vec3 offset = camera.position - camera.target;
  o.radius = std::max(glm::length(offset), 1e-3f);
  // Inverse of position(): yaw from the horizontal components, pitch from the height.
  o.yawDegrees = glm::degrees(std::atan2(offset.x, offset.z));
  o.pitchDegrees =
      std::clamp(glm::degrees(std::asin(std::clamp(offset.y / o.radius, -1.0f, 1.0f))), -kMaxPitch, kMaxPitch);
  return o;
}

glm::vec3 OrbitCamera::position() const {
  const float yaw = glm::radians(yawDegrees), pitch = glm::radians(pitchDegrees);
  return target + radius * glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
}

void OrbitCamera::rotate(float yawDelta, float pitchDelta) {
  yawDegrees += yawDelta;
  pitchDegrees = std::clamp(pitchDegrees + pitchDelta, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::zoom(float factor) {
  radius = std::clamp(radius * factor, minRadius, std::max(minRadius, maxRadius));
}

scene::Camera OrbitCamera::camera(const scene::Camera& base) const {
  scene::Camera c = base;
  c.position = position();
  c.target = target;
  c.up = glm::vec3(0.0f, 1.0f, 0.0f);
  return c;
}

FlyCamera FlyCamera::from(const scene::Camera& camera) {
  FlyCamera f;
  f.position = camera.position;
  const glm::vec3 d = camera.target - camera.position;
  const float length = glm::length(d);
  if (length > 0.0f) {
    // Inverse of forward(): -sin(yaw) = d.x / cos(pitch), -cos(yaw) = d.z / cos(pitch).
    f.yawDegrees = glm::degrees(std::atan2(-d.x, -d.z));
    f.pitchDegrees = std::clamp(glm::degrees(std::asin(std::clamp(d.y / length, -1.0f, 1.0f))), -kMaxPitch, kMaxPitch);
  }
  return f;
}

glm::vec3 FlyCamera::forward() const {
  const float yaw = glm::radians(yawDegrees), pitch = glm::radians(pitchDegrees);
  return {-std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}

glm::vec3 FlyCamera::right() const {
  // forward x up for the horizontal heading: (cos(yaw), 0, -sin(yaw)).
  const float yaw = glm::radians(yawDegrees);
  return {std::cos(yaw), 0.0f, -std::sin(yaw)};
}

void FlyCamera::turn(float yawDelta, float pitchDelta) {
  yawDegrees += yawDelta;
  pitchDegrees = std::clamp(pitchDegrees + pitchDelta, -kMaxPitch, kMaxPitch);
}

void FlyCamera::move(float ahead, float sideways, float up) {
  position += ahead * forward() + sideways * right() + glm::vec3(0.0f, up, 0.0f);
}

scene::Camera FlyCamera::camera(const scene::Camera& base) const {
  scene::Camera c = base;
  c.position = position;
  c.target = position + forward();
  c.up = glm::vec3(0.0f, 1.0f, 0.0f);
  return c;
}

}  // namespace fw::render
