// Scene's small members: SceneError, camera matrices, look-ups.
#include <glm/gtc/matrix_transform.hpp>

#include <limits>

#include "fw/scene/scene.hpp"

namespace fw::scene {
namespace {
std::string joinProblems(const std::string& message, const std::vector<std::string>& problems) {
  std::string out = message;
  for (const auto& p : problems) out += "\n" + p;
  return out;
}
}  // namespace

const std::vector<std::string>& renderModeNames() {
  static const std::vector<std::string> names = {"forward",          "deferred",       "deferred-subpass",
                                                 "deferred-volumes", "deferred-tiled", "deferred-clustered"};
  return names;
}

const std::vector<std::string>& viewNames() {
  static const std::vector<std::string> names = {"composite", "albedo", "normal", "position", "depth", "specular"};
  return names;
}

std::size_t viewIndex(std::string_view name) {
  const auto& names = viewNames();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return i;
  }
  throw Error("unknown view '" + std::string(name) + "': expected composite|albedo|normal|position|depth|specular");
}

std::string_view instanceRoleName(InstanceRole role) {
  switch (role) {
    case InstanceRole::Static: return "static";
    case InstanceRole::Mover: return "mover";
    case InstanceRole::Trigger: return "trigger";
  }
  return "static";
}

std::optional<InstanceRole> parseInstanceRole(std::string_view name) {
  for (InstanceRole r : {InstanceRole::Static, InstanceRole::Mover, InstanceRole::Trigger}) {
    if (instanceRoleName(r) == name) return r;
  }
  return std::nullopt;
}

SceneError::SceneError(std::string message, std::vector<std::string> problemList)
    : fw::Error(joinProblems(message, problemList)), problems(std::move(problemList)) {}

glm::mat4 Camera::view() const { return glm::lookAtRH(position, target, up); }

CameraBasis Camera::basis() const {
  CameraBasis b;
  b.forward = glm::normalize(glm::dvec3(target) - glm::dvec3(position));
  b.right = glm::normalize(glm::cross(b.forward, glm::dvec3(up)));
  b.up = glm::cross(b.right, b.forward);
  return b;
}

glm::mat4 Camera::projection(float aspect) const {
  // glm's right-handed, depth 0..1 projection; Vulkan's clip space has Y pointing down.
  glm::mat4 p = glm::perspectiveRH_ZO(glm::radians(fovYDegrees), aspect, nearPlane, farPlane);
  p[1][1] *= -1.0f;
  return p;
}

const Model& Scene::model(const std::string& id) const {
  for (const auto& m : models) {
    if (m.id == id) return m;
  }
  throw fw::Error(file.string() + ": no model with id \"" + id + "\"");
}

const Texture& Scene::texture(const std::string& id) const {
  for (const auto& t : textures) {
    if (t.id == id) return t;
  }
  throw fw::Error(file.string() + ": no texture with id \"" + id + "\"");
}

std::size_t Scene::instanceCount() const {
  std::size_t n = 0;
  for (const auto& t : techniques) n += t.instances.size();
  return n;
}

Bounds sceneBounds(const Scene& scene) {
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const Technique& technique : scene.techniques) {
    for (const Instance& instance : technique.instances) {
      const glm::dmat4 world(instance.world);
      for (const glm::vec3& v : scene.model(instance.model).mesh.positions) {
        const glm::dvec3 p(world * glm::dvec4(glm::dvec3(v), 1.0));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
      }
    }
  }
  if (!(lo.x <= hi.x)) return {};  // no vertices
  return {glm::vec3(lo), glm::vec3(hi)};
}

}  // namespace fw::scene
