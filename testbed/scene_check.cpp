// `testbed scene-check SCENE.json`: loads and validates a scene, printing every problem with its
// JSON path (exit 2), or a one-line summary (exit 0). Warnings (likely typos of known keys) are
// printed but do not fail the check.
#include <cstdio>

#include "args.hpp"
#include "command.hpp"
#include "fw/scene/scene.hpp"

namespace {

int runSceneCheck(std::span<const std::string> argv) {
  testbed::Args args("scene-check", "SCENE.json",
                     "Loads and validates a scene (models, textures, instances, colliders, camera, lights,\n"
                     "render settings); prints every problem as FILE: /json/path: what was expected.");
  args.positional("SCENE.json", "the scene file");
  if (!args.parse(argv)) return testbed::kExitOk;
  try {
    const fw::scene::Scene scene = fw::scene::loadScene(args.positionalValue(0));
    for (const auto& w : scene.warnings) std::printf("warning: %s\n", w.c_str());
    std::printf("ok: %zu models, %zu instances, %zu lights\n", scene.models.size(), scene.instanceCount(),
                scene.lights.points.size());
    return testbed::kExitOk;
  } catch (const fw::scene::SceneError& e) {
    for (const auto& p : e.problems) std::printf("%s\n", p.c_str());
    std::fflush(stdout);
    std::fprintf(stderr, "testbed scene-check: %zu problem%s\n", e.problems.size(), e.problems.size() == 1 ? "" : "s");
    return testbed::kExitBadInput;
  }
}

}  // namespace

TESTBED_COMMAND("scene-check", "load and validate a scene JSON, listing every problem", runSceneCheck);
