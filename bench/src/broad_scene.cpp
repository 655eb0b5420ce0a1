#include "broad_scene.hpp"

#include "bench_common.hpp"
#include "fw/cases/cases.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace bench {

using fw::cases::RandomSource;
using fw::collision::Collider;

std::string_view motionName(Motion motion) { return motion == Motion::Replace ? "replace" : "small"; }

std::size_t BroadScene::advance() {
  current = (current + 1) % sequence.size();
  place(sequence[current]);
  return sequence[current];
}

void BroadScene::place(std::size_t f) {
  const std::vector<glm::mat4>& m = frames[f];
  for (std::size_t i = 0; i < objects.size(); ++i) objects[i].world = m[i];
}

namespace {

double cubeHalf(std::size_t count) {
  return 0.5 * std::cbrt(static_cast<double>(std::max<std::size_t>(count, 1)) * 4.0);
}

glm::vec3 inCube(RandomSource& d, double half) {
  return {d.uniform(-half, half), d.uniform(-half, half), d.uniform(-half, half)};
}

}  // namespace

BroadScene makeBroadScene(std::size_t count, Motion motion, std::size_t frameCount, std::uint64_t seed) {
  RandomSource d(seed * 0xD1B54A32D192ED03ull + static_cast<std::uint64_t>(motion) + count * 7);
  const double half = cubeHalf(count);
  BroadScene s;
  s.objects.reserve(count);
  s.frames.assign(frameCount, std::vector<glm::mat4>(count));
  std::vector<glm::vec3> velocity(count), axis(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double size = 0.5 * std::exp(d.uniform(-0.7, 0.7));
    const glm::vec3 h(size * d.uniform(0.25, 0.75), size * d.uniform(0.25, 0.75), size * d.uniform(0.25, 0.75));
    s.frames[0][i] = affine(randomRotation(d), inCube(d, half));
    s.objects.push_back(Collider::obb(-h, h, s.frames[0][i]));
    velocity[i] = randomUnit(d) * 0.01f;
    axis[i] = randomUnit(d);
  }
  for (std::size_t f = 1; f < frameCount; ++f) {
    for (std::size_t i = 0; i < count; ++i) {
      if (motion == Motion::Replace) {
        s.frames[f][i] = affine(randomRotation(d), inCube(d, half));
      } else {
        const glm::mat4& prev = s.frames[f - 1][i];
        const glm::mat3 turn = glm::mat3(glm::rotate(glm::mat4(1.0f), 0.01f, axis[i]));
        s.frames[f][i] = affine(turn * glm::mat3(prev), glm::vec3(prev[3]) + velocity[i]);
      }
    }
  }
  for (std::size_t f = 0; f < frameCount; ++f) s.sequence.push_back(f);
  if (motion == Motion::Small)
    for (std::size_t f = frameCount - 1; f-- > 1;) s.sequence.push_back(f);
  s.place(0);
  return s;
}

std::vector<fw::collision::Ray> makeRays(const BroadScene& scene, std::size_t count, std::uint64_t seed) {
  RandomSource d(seed * 0x9E3779B97F4A7C15ull + 99);
  const double half = cubeHalf(scene.objects.size()) * 1.1;
  std::vector<fw::collision::Ray> rays(count);
  for (fw::collision::Ray& r : rays) {
    r.origin = inCube(d, half);
    r.dir = randomUnit(d);
    if (!scene.objects.empty() && d.chance(1.0 / 3.0)) {
      const glm::vec3 to =
          glm::vec3(scene.objects[static_cast<std::size_t>(d.index(static_cast<int>(scene.objects.size())))].world[3]) -
          r.origin;
      if (glm::length(to) > 0.0f) r.dir = glm::normalize(to);
    }
    r.tmax = static_cast<float>(2.0 * std::sqrt(3.0) * half);
  }
  return rays;
}

std::vector<fw::collision::Ray> makeCameraRays(const BroadScene& scene, int side) {
  const double half = cubeHalf(scene.objects.size()) * 1.1;
  const glm::vec3 eye(0.0f, 0.0f, static_cast<float>(2.5 * half));
  const float focal = 1.0f / std::tan(glm::radians(30.0f));  // 60 degrees across
  std::vector<fw::collision::Ray> rays;
  rays.reserve(static_cast<std::size_t>(side) * static_cast<std::size_t>(side));
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x) {
      const float u = (static_cast<float>(x) + 0.5f) / static_cast<float>(side) * 2.0f - 1.0f;
      const float v = (static_cast<float>(y) + 0.5f) / static_cast<float>(side) * 2.0f - 1.0f;
      fw::collision::Ray r;
      r.origin = eye;
      r.dir = glm::normalize(glm::vec3(u, v, -focal));
      r.tmax = static_cast<float>(5.0 * half);
      rays.push_back(r);
    }
  }
  return rays;
}

}  // namespace bench
