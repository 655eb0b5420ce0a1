// `testbed scene-check SCENE.json [--strict]`: loads and validates a scene, printing every problem
// with its JSON path (exit 2), or a one-line summary (exit 0). Warnings (unknown keys) go to stderr
// and do not fail the check, unless --strict.
#include <cstdio>
#include <memory>
#include <string>

#include "command.hpp"
#include "fw/scene/scene.hpp"
#include "options.hpp"

namespace {

/// The command line of `testbed scene-check`.
struct SceneCheckArgs {
  std::string scene;
  bool strict = false;
};

int runSceneCheck(const SceneCheckArgs& args) {
  try {
    const fw::scene::Scene scene = testbed::loadScene(args.scene, args.strict);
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
render settings); prints every problem as FILE: /json/path: what was expected, and each
warning (an unknown key, ignored) to stderr; --strict makes the warnings problems.)"};

}  // namespace

void testbed::addSceneCheckCommand(CLI::App& program, int& exitStatus) {
  const auto [cmd, args] = addCommand(program, kHelp, exitStatus, &runSceneCheck);
  cmd->add_option("SCENE.json", args->scene, "the scene file")->required();
  addStrictOption(*cmd, args->strict);
}
