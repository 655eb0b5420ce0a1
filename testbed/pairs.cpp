// `testbed pairs --shapes FILE.jsonl [--json]`: every colliding pair among the shapes, found through
// fw::collision::BroadPhase (binned SAH tree, robust narrow phase), one per line with i < j, sorted,
// then a count line. Shapes are numbered from 0 in file order. Exit 0, or 2 on bad input.
#include "args.hpp"
#include "command.hpp"
#include "fw/collision/broad_phase.hpp"
#include "shape_io.hpp"

#include <cstdio>

namespace {

int runPairs(std::span<const std::string> argv) {
  testbed::Args args("pairs", "--shapes FILE.jsonl [--json] [--impl robust|legacy]",
                     "Prints every colliding pair of shapes (one SHAPE per line, numbered from 0) as \"i j\",\n"
                     "or {\"a\": i, \"b\": j} with --json, i < j, then \"N pairs\". Found through the BVH.");
  args.option("shapes", "FILE.jsonl", "the shapes, one SHAPE JSON object per line").required();
  args.option("impl", "robust|legacy", "narrow phase implementation", "robust");
  args.flag("json", "one JSON object per pair line");
  if (!args.parse(argv)) return testbed::kExitOk;
  const auto impl = args.getChoice("impl", {"robust", "legacy"}) == "legacy" ? fw::collision::Impl::Legacy
                                                                            : fw::collision::Impl::Robust;
  const std::vector<fw::collision::Collider> shapes = testbed::shape_io::readShapes(args.get("shapes"));
  const auto tree = fw::collision::BroadPhase::build(shapes);
  const auto pairs = tree.selfPairs(impl);
  const bool json = args.flagSet("json");
  for (const auto& p : pairs) {
    if (json) std::printf("{\"a\": %u, \"b\": %u}\n", p.a, p.b);
    else std::printf("%u %u\n", p.a, p.b);
  }
  std::printf("%zu pairs\n", pairs.size());
  return testbed::kExitOk;
}

}  // namespace

TESTBED_COMMAND("pairs", "every colliding pair among the shapes of a file, through the BVH", runPairs);
