// `testbed raycast --shapes FILE.jsonl --rays FILE.jsonl [--json]`: the closest hit of each ray
// among the shapes, through fw::collision::BroadPhase: "r hit i t" / "r miss", or with --json
// {"index": r, "hit": true, "shape": i, "t": d} / {"index": r, "hit": false, "shape": null, "t": null};
// then "R rays, H hits". t is in units of dir (origin + t dir), 0 when the ray starts inside; ties go
// to the smaller shape index. --any answers any-hit instead (hit or miss, no shape or t).
#include "command.hpp"
#include "fw/collision/broad_phase.hpp"
#include "options.hpp"
#include "shape_io.hpp"

#include <cstdio>
#include <memory>
#include <string>

namespace {

/// The command line of `testbed raycast`.
struct RaycastArgs {
  std::string shapes;
  std::string rays;
  bool json = false;
  bool any = false;
};

int runRaycast(const RaycastArgs& args) {
  const auto shapes = testbed::shape_io::readShapes(args.shapes);
  const auto rays = testbed::shape_io::readRays(args.rays);
  const auto tree = fw::collision::BroadPhase::build(shapes);
  const bool json = args.json;
  std::size_t hits = 0;
  for (std::size_t r = 0; r < rays.size(); ++r) {
    if (args.any) {
      const bool hit = tree.anyHit(rays[r]);
      hits += hit ? 1 : 0;
      if (json)
        std::printf("{\"index\": %zu, \"hit\": %s}\n", r, hit ? "true" : "false");
      else
        std::printf("%zu %s\n", r, hit ? "hit" : "miss");
      continue;
    }
    const auto hit = tree.closestHit(rays[r]);
    if (hit) {
      ++hits;
      if (json)
        std::printf("{\"index\": %zu, \"hit\": true, \"shape\": %u, \"t\": %.10g}\n", r, hit->id, hit->t);
      else
        std::printf("%zu hit %u %.10g\n", r, hit->id, hit->t);
    } else {
      if (json)
        std::printf("{\"index\": %zu, \"hit\": false, \"shape\": null, \"t\": null}\n", r);
      else
        std::printf("%zu miss\n", r);
    }
  }
  std::printf("%zu rays, %zu hits\n", rays.size(), hits);
  return testbed::kExitOk;
}

/// `testbed raycast`: its line in `testbed --help` and its own --help.
const testbed::CommandText kHelp{
    "raycast", "closest hit of each ray among the shapes of a file, through the BVH",
    "--shapes FILE.jsonl --rays FILE.jsonl [--json] [--any]",
    R"(Casts each ray (one {"origin": [x,y,z], "dir": [x,y,z], "tmax": t} per line) against the
shapes (one SHAPE per line, numbered from 0) and prints the closest hit per ray.)"};

}  // namespace

void testbed::addRaycastCommand(CLI::App& program, int& exitStatus) {
  const auto [cmd, args] = addCommand(program, kHelp, exitStatus, &runRaycast);
  addShapesOption(*cmd, args->shapes);
  cmd->add_option("--rays", args->rays, "the rays, one JSON object per line")->type_name("FILE.jsonl")->required();
  cmd->add_flag("--json", args->json, "one JSON object per ray line");
  cmd->add_flag("--any", args->any, "any-hit queries (hit or not) instead of closest hits");
}
