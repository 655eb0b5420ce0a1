// `testbed pairs --shapes FILE.jsonl [--json]`: every colliding pair among the shapes, found through
// fw::collision::BroadPhase (binned SAH tree, robust narrow phase), one per line with i < j, sorted,
// then a count line. Shapes are numbered from 0 in file order. Exit 0, or 2 on bad input.
// `--impl plugin:PATH.so`: the same BVH's candidate pairs answered by a plug-in in its worker
// (differential.cpp); exit 1 when it failed on or did not support a candidate pair.
#include "command.hpp"
#include "differential.hpp"
#include "fw/collision/broad_phase.hpp"
#include "options.hpp"
#include "shape_io.hpp"

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

namespace {

/// The command line of `testbed pairs`.
struct PairsArgs {
  std::string shapes;
  std::string impl = "robust";
  bool json = false;
  std::int64_t pluginTimeoutMs = 2000;
};

int runPairs(const PairsArgs& args) {
  if (args.impl.starts_with("plugin:")) {
    return testbed::pluginPairs(testbed::shape_io::readShapes(args.shapes), args.impl, args.json,
                                std::chrono::milliseconds(args.pluginTimeoutMs));
  }
  const auto impl = args.impl == "legacy" ? fw::collision::Algorithm::Legacy : fw::collision::Algorithm::Robust;
  const std::vector<fw::collision::Collider> shapes = testbed::shape_io::readShapes(args.shapes);
  const auto tree = fw::collision::BroadPhase::build(shapes);
  const auto pairs = tree.selfPairs(impl);
  const bool json = args.json;
  for (const auto& p : pairs) {
    if (json)
      std::printf("{\"a\": %u, \"b\": %u}\n", p.a, p.b);
    else
      std::printf("%u %u\n", p.a, p.b);
  }
  std::printf("%zu pairs\n", pairs.size());
  return testbed::kExitOk;
}

/// `testbed pairs`: its line in `testbed --help` and its own --help.
const testbed::CommandText kHelp{
    "pairs", "every colliding pair among the shapes of a file, through the BVH",
    "--shapes FILE.jsonl [--json] [--impl robust|legacy|plugin:PATH.so] [--plugin-timeout-ms MS]",
    R"(Prints every colliding pair of shapes (one SHAPE per line, numbered from 0) as "i j",
or {"a": i, "b": j} with --json, i < j, then "N pairs". Found through the BVH.)"};

}  // namespace

void testbed::addPairsCommand(CLI::App& program, int& exitStatus) {
  const auto [cmd, args] = addCommand(program, kHelp, exitStatus, &runPairs);
  addShapesOption(*cmd, args->shapes);
  cmd->add_option("--impl", args->impl, "narrow phase implementation")
      ->type_name("IMPL")
      ->capture_default_str()
      ->check(testbed::implValidator());
  addPluginTimeoutOption(*cmd, args->pluginTimeoutMs, "pair");
  cmd->add_flag("--json", args->json, "one JSON object per pair line");
}
