// `testbed random-scenes --count N --seed S --out DIR [--width W] [--height H]`: seeded random
// scenes for check-render (fw/cases/random_render_scene.hpp), random-<seed>.json in DIR.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "command.hpp"
#include "fw/base/error.hpp"
#include "fw/cases/random_render_scene.hpp"
#include "options.hpp"

namespace {

namespace fs = std::filesystem;

struct RandomScenesArgs {
  std::uint32_t count = 20;
  std::uint64_t seed = 1;
  std::string out = "out/random-scenes";
  std::uint32_t width = 0, height = 0;
};

int runRandomScenes(const RandomScenesArgs& args) {
  fs::create_directories(args.out);
  // The meshes and texture of scenes/assets, named relative to the output folder.
  const fs::path assets = fs::path(std::string(TESTBED_SOURCE_DIR) + "/scenes/assets").lexically_normal();
  const std::string relative = assets.lexically_relative(fs::absolute(args.out).lexically_normal()).generic_string();
  for (std::uint32_t k = 0; k < args.count; ++k) {
    const fs::path file = fs::path(args.out) / ("random-" + std::to_string(args.seed + k) + ".json");
    std::ofstream(file, std::ios::binary)
        << fw::cases::randomRenderScene(args.seed + k, relative, args.width, args.height);
    if (!std::ofstream(file, std::ios::app)) throw fw::Error("random-scenes: could not write " + file.string());
  }
  std::printf("random-scenes: wrote %u scenes into %s\n", args.count, args.out.c_str());
  return testbed::kExitOk;
}

/// `testbed random-scenes`: its line in `testbed --help` and its own --help.
const testbed::CommandText kHelp{
    "random-scenes", "seeded random scenes for check-render (JSON)",
    "[--count N] [--seed S] [--out DIR] [--width W] [--height H]",
    R"(Writes seeded random scenes, scenes nobody wrote by hand, to look for cases the shipped ones
miss: a textured floor and 2-9 shapes (a third with a random 3x4 matrix: shear, mirrors), a
random camera (a fifth grazing the floor, a third among the shapes), 1 to 300 lights (a fifth
around the camera, a fifth on the floor; radius 0.1-12 m, intensity up to 400), 1-301 x 1-211
pixels. Scene k is DIR/random-<S+k>.json; the same seed always gives the same scenes. The
meshes and texture are those of scenes/assets, named relative to DIR. Then, for example:
  scripts/check-render-all.sh DIR/*.json     # every mode and view, 333x217)"};

}  // namespace

void testbed::addRandomScenesCommand(CLI::App& program, int& exitStatus) {
  auto args = std::make_shared<RandomScenesArgs>();
  CLI::App* cmd = addCommand(program, kHelp);
  cmd->add_option("--count", args->count, "scenes to write")->check(CLI::Range(1u, 1000000u))->capture_default_str();
  addSeedOption(*cmd, args->seed, "the first scene's seed; scene k uses seed + k");
  cmd->add_option("--out", args->out, "folder for random-<seed>.json")->type_name("DIR")->capture_default_str();
  cmd->add_option("--width", args->width, "every scene's width (0: random)")
      ->check(CLI::Range(0u, 16384u))
      ->capture_default_str();
  cmd->add_option("--height", args->height, "every scene's height (0: random)")
      ->check(CLI::Range(0u, 16384u))
      ->capture_default_str();
  cmd->callback([args, &exitStatus] { exitStatus = runRandomScenes(*args); });
}
