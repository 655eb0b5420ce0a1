// How long ColliderShow::update() takes for a mixed random scene (fw::cases::randomScene: spheres,
// aabbs, obbs with shear, capsules, points, small bvh colliders): every collider moved since the
// last frame (setWorld for each, then update), and none moved (update alone).
// Args: collider count, circle segments. Counters: vertices in the buffer, vertices rewritten.
#include "fw/cases/random_scene.hpp"
#include "fw/debug/collider_show.hpp"

#include <benchmark/benchmark.h>
#include <glm/gtc/matrix_transform.hpp>

#include <vector>

namespace {

/// A show over `count` random colliders seen from outside the scene.
struct Scene {
  std::vector<fw::collision::Collider> colliders;
  std::vector<glm::mat4> rest, moved;  // two poses per collider, so every frame changes
  fw::debug::ColliderShow show;

  Scene(std::size_t count, int segments) : colliders(fw::cases::randomScene(count, 2024)) {
    const glm::mat4 nudge = glm::translate(glm::mat4(1.0f), glm::vec3(0.01f, -0.02f, 0.015f)) *
                            glm::rotate(glm::mat4(1.0f), 0.01f, glm::vec3(0, 1, 0));
    show.setSegments(segments);
    show.setView(glm::vec3(200.0f, 120.0f, -150.0f), 1080.0 / 0.9);
    for (std::uint32_t id = 0; id < colliders.size(); ++id) {
      show.set(id, colliders[id]);
      rest.push_back(colliders[id].world);
      moved.push_back(nudge * colliders[id].world);
    }
  }
};

void counters(benchmark::State& state, const fw::debug::ColliderShow& show, std::size_t rewritten) {
  state.counters["vertices"] = static_cast<double>(show.vertices().size());
  state.counters["rewritten"] = static_cast<double>(rewritten);
}

void allMoving(benchmark::State& state) {
  Scene scene(static_cast<std::size_t>(state.range(0)), static_cast<int>(state.range(1)));
  scene.show.update();
  bool odd = false;
  std::size_t rewritten = 0;
  for (auto _ : state) {
    odd = !odd;
    const std::vector<glm::mat4>& pose = odd ? scene.moved : scene.rest;
    for (std::uint32_t id = 0; id < pose.size(); ++id) scene.show.setWorld(id, pose[id]);
    rewritten = scene.show.update().count;
    benchmark::DoNotOptimize(scene.show.vertices().data());
  }
  counters(state, scene.show, rewritten);
}

void noneMoving(benchmark::State& state) {
  Scene scene(static_cast<std::size_t>(state.range(0)), static_cast<int>(state.range(1)));
  scene.show.update();
  std::size_t rewritten = 0;
  for (auto _ : state) {
    rewritten = scene.show.update().count;
    benchmark::DoNotOptimize(scene.show.vertices().data());
  }
  counters(state, scene.show, rewritten);
}

}  // namespace

BENCHMARK(allMoving)->ArgsProduct({{10000}, {8, 16}})->Unit(benchmark::kMicrosecond);
BENCHMARK(noneMoving)->ArgsProduct({{10000}, {8, 16}})->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
