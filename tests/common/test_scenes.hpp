// Small scenes built in code for the image tests (tests/oracle, tests/render): meshes made here,
// not by fw::scene's generators, so that a test does not trust the code it checks.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "fw/scene/scene.hpp"

namespace test_scenes {

/// The quad corner + s u + t v for s, t in [0, 1], uv = (s, t), as two triangles that are
/// counter-clockwise seen from the side u x v points to; flat normal normalize(u x v).
inline fw::MeshData quad(glm::vec3 corner, glm::vec3 u, glm::vec3 v) {
  fw::MeshData m;
  const glm::vec3 n = glm::normalize(glm::cross(u, v));
  const glm::vec2 st[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const glm::vec2& c : st) {
    m.positions.push_back(corner + c.x * u + c.y * v);
    m.normals.push_back(n);
    m.uvs.push_back(c);
  }
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

/// A unit cube [-0.5, 0.5]^3: 24 vertices, flat outward normals, counter-clockwise seen from outside.
inline fw::MeshData unitCube() {
  fw::MeshData m;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign = -1; sign <= 1; sign += 2) {
      glm::vec3 n(0.0f), u(0.0f), v(0.0f);
      n[axis] = float(sign);
      u[(axis + 1) % 3] = 1.0f;
      v[(axis + 2) % 3] = 1.0f;
      if (sign < 0) std::swap(u, v);  // keeps u x v = n
      const fw::MeshData face = quad(0.5f * n - 0.5f * u - 0.5f * v, u, v);
      const auto base = static_cast<std::uint32_t>(m.positions.size());
      m.positions.insert(m.positions.end(), face.positions.begin(), face.positions.end());
      m.normals.insert(m.normals.end(), face.normals.begin(), face.normals.end());
      m.uvs.insert(m.uvs.end(), face.uvs.begin(), face.uvs.end());
      for (std::uint32_t i : face.indices) m.indices.push_back(base + i);
    }
  }
  return m;
}

/// An instance of model `model` with world matrix `world` (white, specular 0.5, shininess 32).
inline fw::scene::Instance instance(const std::string& model, const glm::mat4& world = glm::mat4(1.0f)) {
  fw::scene::Instance inst;
  inst.id = model;
  inst.model = model;
  inst.world = world;
  return inst;
}

/// A scene with the given models (id, mesh) and instances, clear colour (0.2, 0.4, 0.6) (bytes 51,
/// 102, 153: no rounding ties), ambient 0.05 and no lights.
inline fw::scene::Scene scene(std::vector<std::pair<std::string, fw::MeshData>> models,
                              std::vector<fw::scene::Instance> instances) {
  fw::scene::Scene s;
  for (auto& [id, mesh] : models) {
    fw::scene::Model m;
    m.id = id;
    m.mesh = std::move(mesh);
    s.models.push_back(std::move(m));
  }
  s.techniques.push_back({"test", std::move(instances)});
  s.render.clearColor = {0.2f, 0.4f, 0.6f};
  s.lights.ambient = glm::vec3(0.05f);
  return s;
}

/// A point light.
inline fw::scene::PointLight light(glm::vec3 position, glm::vec3 color, float intensity, float radius) {
  fw::scene::PointLight l;
  l.position = position;
  l.color = color;
  l.intensity = intensity;
  l.radius = radius;
  return l;
}

/// A camera at `position` looking at `target`, up +Y.
inline fw::scene::Camera camera(glm::vec3 position, glm::vec3 target, float fovYDegrees = 60.0f, float nearPlane = 0.1f,
                                float farPlane = 50.0f) {
  fw::scene::Camera c;
  c.position = position;
  c.target = target;
  c.up = {0.0f, 1.0f, 0.0f};
  c.fovYDegrees = fovYDegrees;
  c.nearPlane = nearPlane;
  c.farPlane = farPlane;
  return c;
}

/// The lit test scene: a floor and a cube under four in-range point lights of clearly different
/// colours and places (the first one dim), ambient 0, so every light changes many pixels.
inline fw::scene::Scene colouredLightsScene() {
  glm::mat4 cubeWorld(1.0f);
  cubeWorld[3] = glm::vec4(0.3f, 0.5f, -0.2f, 1.0f);
  fw::scene::Instance floor = instance("floor");
  floor.color = {0.8f, 0.8f, 0.8f};
  floor.specular = 0.3f;
  floor.shininess = 16.0f;
  fw::scene::Instance cube = instance("cube", cubeWorld);
  cube.color = {0.9f, 0.85f, 0.7f};
  cube.specular = 0.6f;
  cube.shininess = 40.0f;
  fw::scene::Scene s =
      scene({{"floor", quad({-3.0f, 0.0f, 3.0f}, {6.0f, 0.0f, 0.0f}, {0.0f, 0.0f, -6.0f})}, {"cube", unitCube()}},
            {floor, cube});
  s.lights.ambient = glm::vec3(0.0f);
  s.lights.points = {light({-1.5f, 1.2f, 1.0f}, {1.0f, 0.15f, 0.1f}, 2.0f, 4.0f),
                     light({1.8f, 1.0f, 1.2f}, {0.1f, 1.0f, 0.2f}, 3.0f, 4.5f),
                     light({0.0f, 2.0f, -1.8f}, {0.2f, 0.3f, 1.0f}, 4.0f, 5.0f),
                     light({0.5f, 0.6f, 2.0f}, {1.0f, 0.9f, 0.6f}, 1.5f, 3.0f)};
  s.camera = camera({0.5f, 3.0f, 4.5f}, {0.0f, 0.2f, 0.0f}, 50.0f);
  return s;
}

}  // namespace test_scenes
