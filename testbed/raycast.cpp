// `testbed raycast --shapes FILE.jsonl --rays FILE.jsonl [--json]`: the closest hit of each ray
// among the shapes, through fw::collision::BroadPhase: "r hit i t" / "r miss", or with --json
// {"index": r, "hit": true, "shape": i, "t": d} / {"index": r, "hit": false, "shape": null, "t": null};
// then "R rays, H hits". t is in units of dir (origin + t dir), 0 when the ray starts inside; ties go
// to the smaller shape index. --any answers any-hit instead (hit or miss, no shape or t).
#include "args.hpp"
#include "command.hpp"
#include "fw/collision/broad_phase.hpp"
#include "shape_io.hpp"

#include <cstdio>

namespace {

int runRaycast(std::span<const std::string> argv) {
  testbed::Args args("raycast", "--shapes FILE.jsonl --rays FILE.jsonl [--json] [--any]",
                     "Casts each ray (one {\"origin\": [x,y,z], \"dir\": [x,y,z], \"tmax\": t} per line) against the\n"
                     "shapes (one SHAPE per line, numbered from 0) and prints the closest hit per ray.");
  args.option("shapes", "FILE.jsonl", "the shapes, one SHAPE JSON object per line").required();
  args.option("rays", "FILE.jsonl", "the rays, one JSON object per line").required();
  args.flag("json", "one JSON object per ray line");
  args.flag("any", "any-hit queries (hit or not) instead of closest hits");
  if (!args.parse(argv)) return testbed::kExitOk;
  const auto shapes = testbed::shape_io::readShapes(args.get("shapes"));
  const auto rays = testbed::shape_io::readRays(args.get("rays"));
  const auto tree = fw::collision::BroadPhase::build(shapes);
  const bool json = args.flagSet("json");
  std::size_t hits = 0;
  for (std::size_t r = 0; r < rays.size(); ++r) {
    if (args.flagSet("any")) {
      const bool hit = tree.anyHit(rays[r]);
      hits += hit ? 1 : 0;
      if (json) std::printf("{\"index\": %zu, \"hit\": %s}\n", r, hit ? "true" : "false");
      else std::printf("%zu %s\n", r, hit ? "hit" : "miss");
      continue;
    }
    const auto hit = tree.closestHit(rays[r]);
    if (hit) {
      ++hits;
      if (json) std::printf("{\"index\": %zu, \"hit\": true, \"shape\": %u, \"t\": %.10g}\n", r, hit->id, hit->t);
      else std::printf("%zu hit %u %.10g\n", r, hit->id, hit->t);
    } else {
      if (json) std::printf("{\"index\": %zu, \"hit\": false, \"shape\": null, \"t\": null}\n", r);
      else std::printf("%zu miss\n", r);
    }
  }
  std::printf("%zu rays, %zu hits\n", rays.size(), hits);
  return testbed::kExitOk;
}

}  // namespace

TESTBED_COMMAND("raycast", "closest hit of each ray among the shapes of a file, through the BVH", runRaycast);
