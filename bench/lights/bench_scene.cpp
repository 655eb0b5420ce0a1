#include "bench_scene.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "fw/base/error.hpp"
#include "fw/cases/cases.hpp"
#include "fw/scene/mesh.hpp"

namespace bench::lights {

namespace {

namespace scene = fw::scene;

constexpr double kMaxLightTests = 1e8;  // light tests per lights-per-pixel measurement

/// The camera of the benchmark scene.
scene::Camera benchCamera() {
  scene::Camera camera;
  camera.position = {0.0f, 16.0f, 10.0f};
  camera.target = {0.0f, 0.0f, -2.0f};
  camera.fovYDegrees = 60.0f;
  camera.nearPlane = 0.5f;
  camera.farPlane = 100.0f;
  return camera;
}

/// The bounds (x, z) of the floor `camera` sees at `aspect`: the four corner rays of the view
/// frustum meet the plane y = 0.
LightBox visibleFloor(const scene::Camera& camera, double aspect) {
  const glm::dvec3 eye(camera.position);
  const scene::CameraBasis basis = camera.basis();
  const glm::dvec3 &f = basis.forward, &s = basis.right, &u = basis.up;
  const double ty = std::tan(glm::radians(double(camera.fovYDegrees)) / 2.0), tx = ty * aspect;
  LightBox box{glm::vec3(1e30f), glm::vec3(-1e30f)};
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const glm::dvec3 d = f + s * (sx * tx) + u * (sy * ty);
      if (d.y >= -1e-3) throw fw::Error("bench-lights: the benchmark camera sees above the horizon");
      const glm::dvec3 hit = eye + d * (-eye.y / d.y);
      box.lo = glm::min(box.lo, glm::vec3(hit));
      box.hi = glm::max(box.hi, glm::vec3(hit));
    }
  }
  box.lo.y = 0.1f;
  box.hi.y = 3.0f;
  return box;
}

/// An OBJ model of `assets`, loaded.
scene::Model objModel(const std::string& id, const std::filesystem::path& assets, const std::string& file) {
  scene::Model model;
  model.id = id;
  model.vertexDescriptor = "VDmesh";
  model.file = (assets / file).lexically_normal();
  model.format = scene::MeshFormat::Obj;
  model.mesh = scene::loadMesh(model.file, model.format);
  return model;
}

/// An instance textured with "palette", placed as scene.hpp's translate / eulerAngles / scale
/// (the course's order T * Ry * Rx * Rz * S).
scene::Instance paletteInstance(std::string id, std::string model, glm::vec3 translate, float yawDegrees,
                                glm::vec3 scale) {
  scene::Instance inst;
  inst.id = std::move(id);
  inst.model = std::move(model);
  inst.textures = {"palette"};
  glm::mat4 w = glm::translate(glm::mat4{1.0f}, translate);
  w = glm::rotate(w, glm::radians(yawDegrees), glm::vec3{0, 1, 0});
  w = glm::rotate(w, glm::radians(0.0f), glm::vec3{1, 0, 0});
  w = glm::rotate(w, glm::radians(0.0f), glm::vec3{0, 0, 1});
  inst.world = glm::scale(w, scale);
  return inst;
}

}  // namespace

std::pair<scene::Scene, LightBox> benchScene(double aspect, std::uint64_t seed, const std::filesystem::path& assets) {
  const scene::Camera camera = benchCamera();
  const LightBox box = visibleFloor(camera, aspect);
  scene::Scene s;
  s.file = assets / "bench_lights.json";  // a name for messages; the scene is built here
  const std::array<const char*, 5> shapes{"cube", "sphere", "torus", "cylinder", "cone"};
  s.models.push_back(objModel("floor", assets, "plane.obj"));
  for (const char* shape : shapes) s.models.push_back(objModel(shape, assets, std::string(shape) + ".obj"));
  s.textures.push_back({"palette", (assets / "palette.png").lexically_normal(), true});

  scene::Technique lit{"Lit", {}};
  const glm::vec3 centre = (box.lo + box.hi) * 0.5f, half = (box.hi - box.lo) * 0.5f;
  scene::Instance floor =
      paletteInstance("floor", "floor", {centre.x, 0.0f, centre.z}, 0.0f, {half.x + 1.0f, 1.0f, half.z + 1.0f});
  floor.color = glm::vec3(0.6f);
  floor.specular = 0.2f;
  floor.shininess = 16.0f;
  lit.instances.push_back(std::move(floor));
  // A grid of shapes, 3 m apart, over the visible floor; each turned and tinted at random.
  fw::cases::RandomSource random(seed);
  int index = 0;
  for (float z = box.lo.z + 1.5f; z < box.hi.z - 1.0f; z += 3.0f) {
    for (float x = box.lo.x + 1.5f; x < box.hi.x - 1.0f; x += 3.0f, ++index) {
      const float yaw = static_cast<float>(random.uniform(0.0, 360.0));
      scene::Instance inst =
          paletteInstance("shape" + std::to_string(index), shapes[static_cast<std::size_t>(index) % shapes.size()],
                          {x, 0.8f, z}, yaw, glm::vec3(0.8f));
      for (int c = 0; c < 3; ++c) inst.color[c] = static_cast<float>(random.uniform(0.4, 1.0));
      inst.specular = static_cast<float>(random.uniform(0.1, 0.8));
      inst.shininess = static_cast<float>(random.uniform(8.0, 64.0));
      lit.instances.push_back(std::move(inst));
    }
  }
  s.techniques.push_back(std::move(lit));
  s.camera = camera;
  s.lights.ambient = glm::vec3(0.02f);
  return {std::move(s), box};
}

std::pair<scene::Scene, LightBox> benchDeepScene(std::uint64_t seed, const std::filesystem::path& assets) {
  scene::Scene s;
  s.file = assets / "bench_lights_deep.json";  // a name for messages; the scene is built here
  s.models.push_back(objModel("floor", assets, "plane.obj"));
  s.models.push_back(objModel("cube", assets, "cube.obj"));
  s.textures.push_back({"palette", (assets / "palette.png").lexically_normal(), true});
  scene::Technique lit{"Lit", {}};
  scene::Instance floor = paletteInstance("floor", "floor", {0.0f, 0.0f, -40.0f}, 0.0f, {40.0f, 1.0f, 42.0f});
  floor.color = glm::vec3(0.6f);
  lit.instances.push_back(std::move(floor));
  scene::Instance wall = paletteInstance("wall", "cube", {0.0f, 10.0f, -80.0f}, 0.0f, {80.0f, 20.0f, 0.5f});
  lit.instances.push_back(std::move(wall));
  // Pillars 0.5 m wide, 4 to 8 m tall, about 3 m apart in x and 4 m in z, jittered.
  fw::cases::RandomSource random(seed);
  int index = 0;
  for (float z = -3.0f; z > -70.0f; z -= 4.0f) {
    for (float x = -15.0f; x <= 15.0f; x += 3.0f, ++index) {
      const glm::vec3 at{x + static_cast<float>(random.uniform(-1.0, 1.0)), 0.0f,
                         z - static_cast<float>(random.uniform(0.0, 2.0))};
      const float height = static_cast<float>(random.uniform(4.0, 8.0));
      scene::Instance pillar =
          paletteInstance("pillar" + std::to_string(index), "cube", {at.x, height / 2, at.z},
                          static_cast<float>(random.uniform(0.0, 90.0)), {0.25f, height / 2, 0.25f});
      for (int c = 0; c < 3; ++c) pillar.color[c] = static_cast<float>(random.uniform(0.4, 1.0));
      pillar.specular = 0.3f;
      pillar.shininess = 24.0f;
      lit.instances.push_back(std::move(pillar));
    }
  }
  s.techniques.push_back(std::move(lit));
  s.camera.position = {0.0f, 1.7f, 0.0f};
  s.camera.target = {0.0f, 1.2f, -20.0f};
  s.camera.fovYDegrees = 60.0f;
  s.camera.nearPlane = 0.5f;
  s.camera.farPlane = 100.0f;
  s.lights.ambient = glm::vec3(0.02f);
  return {std::move(s), LightBox{{-16.0f, 0.1f, -72.0f}, {16.0f, 4.0f, -3.0f}}};
}

std::vector<scene::PointLight> drawLights(const LightBox& box, std::uint32_t count, std::uint64_t seed) {
  fw::cases::RandomSource random(seed);
  std::vector<scene::PointLight> lights(count);
  for (scene::PointLight& light : lights) {
    light.position = {random.uniform(box.lo.x, box.hi.x), random.uniform(box.lo.y, box.hi.y),
                      random.uniform(box.lo.z, box.hi.z)};
    light.color = {random.uniform(0.5, 1.0), random.uniform(0.5, 1.0), random.uniform(0.5, 1.0)};
    light.intensity = 1.0f;
  }
  return lights;
}

std::vector<std::uint32_t> coveredPixels(const oracle::cpu_shading::GBuffer& gbuffer) {
  std::vector<std::uint32_t> covered;
  for (std::uint32_t i = 0; i < gbuffer.position.size(); ++i) {
    if (gbuffer.position[i].w != 0.0f) covered.push_back(i);
  }
  return covered;
}

double lightsPerPixel(const oracle::cpu_shading::GBuffer& gbuffer, const std::vector<std::uint32_t>& covered,
                      const std::vector<scene::PointLight>& lights, double radius) {
  const std::size_t n = covered.size();
  if (n == 0 || lights.empty()) return 0.0;
  const double tests = double(n) * double(lights.size());
  const std::size_t stride = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(tests / kMaxLightTests)));
  const float r2 = static_cast<float>(radius * radius);
  std::uint64_t hits = 0, samples = 0;
  for (std::size_t k = 0; k < n; k += stride, ++samples) {
    const glm::vec3 x(gbuffer.position[covered[k]]);
    for (const scene::PointLight& light : lights) {
      const glm::vec3 d = light.position - x;
      hits += glm::dot(d, d) < r2 ? 1u : 0u;
    }
  }
  return double(hits) / double(samples);
}

double sweepRadius(const SweepTarget& target, const std::string& sweep, const LightBox& box,
                   std::vector<scene::PointLight>& lights, const oracle::cpu_shading::GBuffer& gbuffer,
                   const std::vector<std::uint32_t>& covered) {
  if (sweep == "fixed-radius") return target.radius;
  const bool surface = sweep == "surface-coverage";
  const float height = box.hi.y - box.lo.y;
  std::vector<float> fractions;  // surface-coverage: u per light, y = lo.y + u * min(r, height)
  if (surface) {
    for (const scene::PointLight& light : lights) fractions.push_back((light.position.y - box.lo.y) / height);
  }
  const auto place = [&](double r) {
    if (!surface) return;
    const float top = std::min(static_cast<float>(r), height);
    for (std::size_t i = 0; i < lights.size(); ++i) lights[i].position.y = box.lo.y + fractions[i] * top;
  };
  const double wanted = std::min(target.coverage, double(lights.size()));
  double r = std::cbrt(3.0 * wanted * box.volume() / (4.0 * std::numbers::pi * double(lights.size())));
  for (int round = 0; round < (surface ? 8 : 4); ++round) {
    r = std::min(r, box.diagonal());
    place(r);
    const double measured = lightsPerPixel(gbuffer, covered, lights, r);
    if (measured <= 0.0) {
      r *= 2.0;
    } else {
      r *= surface ? std::sqrt(wanted / measured) : std::cbrt(wanted / measured);
    }
  }
  r = std::min(r, box.diagonal());
  place(r);
  return r;
}

}  // namespace bench::lights
