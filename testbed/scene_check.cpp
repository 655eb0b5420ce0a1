// `testbed scene-check SCENE.json`: loads and validates a scene, printing every problem with its
// JSON path (exit 2), or a one-line summary (exit 0). Warnings (likely typos of known keys) are
// printed but do not fail the check.
#include <cstdio>
#include <memory>
#include <string>

#include "command.hpp"
#include "fw/scene/scene.hpp"

namespace {

/// The command line of `testbed scene-check`.
struct SceneCheckArgs {
  std::string scene;
};

int runSceneCheck(const SceneCheckArgs& args) {
  try {
    const fw::scene::Scene scene = fw::scene::loadScene(args.scene);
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

/// `testbed scene-check`: its line in `testbed --help` and its own --help.
const testbed::CommandText kHelp{"scene-check", "load and validate a scene JSON, listing every problem", "SCENE.json",
                                 R"(Loads and validates a scene (models, textures, instances, colliders, camera, lights,
render settings); prints every problem as FILE: /json/path: what was expected.)"};

}  // namespace

void testbed::addSceneCheckCommand(CLI::App& program, int& exitStatus) {
  const auto [cmd, args] = addCommand(program, kHelp, exitStatus, &runSceneCheck);
  cmd->add_option("SCENE.json", args->scene, "the scene file")->required();
}
