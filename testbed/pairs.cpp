// `testbed pairs --shapes FILE.jsonl [--json]`: every colliding pair among the shapes, found through
// fw::collision::BroadPhase (binned SAH tree, robust narrow phase), one per line with i < j, sorted,
// then a count line. Shapes are numbered from 0 in file order. Exit 0, or 2 on bad input.
// `--impl IMPL` (repeatable, [NAME=]robust|legacy|plugin:PATH.so) and `--oracle cgal`, as in
// collide: the same BVH's candidate pairs answered by each implementation (a plug-in in its worker)
// and judged by the exact oracle (docs/commands.md, "pairs and raycast output"); exit 1 when one is
// wrong outside the band, failed on or did not support a candidate pair.
#include "command.hpp"
#include "differential.hpp"
#include "fw/collision/broad_phase.hpp"
#include "options.hpp"
#include "oracle/cgal/oracle.hpp"
#include "shape_io.hpp"

#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace {

using fw::differential::Answer;
using fw::differential::Outcome;

/// The command line of `testbed pairs`.
struct PairsArgs {
  std::string shapes;
  std::vector<std::string> impls{"robust"};
  std::optional<std::string> oracle;
  bool json = false;
  std::int64_t pluginTimeoutMs = 2000;
};

/// One implementation's counts over the candidate pairs.
struct PairTally {
  std::size_t colliding = 0, wrong = 0, failed = 0, unsupported = 0;
};

/// One candidate pair's line: "a b NAME=answer ... [oracle=... [in-band]] [WRONG: NAME ...]", or its JSON.
std::string pairLine(fw::collision::LeafPair p, const testbed::Impls& impls, const std::vector<const Answer*>& answers,
                     const std::optional<oracle::cgal::Verdict>& verdict, const std::string& wrongNames, bool json) {
  std::string line;
  if (json) {
    line = "{\"a\": " + std::to_string(p.a) + ", \"b\": " + std::to_string(p.b) + ", \"answers\": {";
    for (std::size_t k = 0; k < impls.size(); ++k)
      line +=
          (k ? ", \"" : "\"") + impls[k]->name() + "\": \"" + fw::differential::outcomeName(answers[k]->outcome) + "\"";
    line += "}";
    if (verdict) {
      line += std::string(", \"oracle\": ") + (verdict->collides ? "true" : "false") +
              ", \"in_band\": " + (verdict->inBand ? "true" : "false") + ", \"wrong\": [";
      for (std::size_t k = 0, n = 0; k < impls.size(); ++k) {
        if (wrongNames.find(impls[k]->name()) == std::string::npos) continue;
        line += (n++ ? ", \"" : "\"") + impls[k]->name() + "\"";
      }
      line += "]";
    }
    return line + "}";
  }
  line = std::to_string(p.a) + " " + std::to_string(p.b);
  for (std::size_t k = 0; k < impls.size(); ++k)
    line += " " + impls[k]->name() + "=" + fw::differential::outcomeName(answers[k]->outcome);
  if (verdict)
    line +=
        std::string(" oracle=") + (verdict->collides ? "collides" : "separate") + (verdict->inBand ? " in-band" : "");
  if (!wrongNames.empty()) line += " WRONG:" + wrongNames;
  return line;
}

/// Several implementations and/or the oracle on the BVH's candidate pairs: a line for each pair
/// that any of them says collides (or that one failed on or did not support), per-implementation
/// counts, then "N pairs" (the oracle's colliding pairs with --oracle, else the first implementation's).
int comparePairs(const std::vector<fw::collision::Collider>& shapes, const PairsArgs& args) {
  const testbed::Impls impls = testbed::makeImpls(args.impls, std::chrono::milliseconds(args.pluginTimeoutMs));
  const auto tree = fw::collision::BroadPhase::build(shapes);
  // Candidate pairs (bounds only), sorted: what selfPairs gives the narrow phase.
  const std::vector<fw::collision::LeafPair> candidates = tree.candidatePairs();
  std::vector<fw::differential::ColliderPair> pairs;
  pairs.reserve(candidates.size());
  for (const auto& [a, b] : candidates) pairs.emplace_back(&shapes[a], &shapes[b]);
  std::vector<std::vector<Answer>> answers;
  for (const auto& impl : impls) answers.push_back(impl->answer(pairs));
  std::vector<PairTally> tallies(impls.size());
  std::size_t oracleColliding = 0;
  bool bad = false;
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    std::optional<oracle::cgal::Verdict> verdict;
    if (args.oracle) verdict = oracle::cgal::judge(shapes[candidates[i].a], shapes[candidates[i].b]);
    oracleColliding += verdict && verdict->collides;
    std::vector<const Answer*> row;
    std::string wrongNames;
    bool show = verdict && verdict->collides;
    for (std::size_t k = 0; k < impls.size(); ++k) {
      const Answer& a = answers[k][i];
      row.push_back(&a);
      PairTally& t = tallies[k];
      t.colliding += a.outcome == Outcome::Collides;
      t.unsupported += a.outcome == Outcome::Unsupported;
      t.failed += fw::differential::isFailure(a.outcome);
      const bool verdictAnswer = a.outcome == Outcome::Collides || a.outcome == Outcome::Separate;
      const bool wrong =
          fw::differential::isFailure(a.outcome) ||
          (verdict && verdictAnswer && !verdict->inBand && (a.outcome == Outcome::Collides) != verdict->collides);
      if (wrong) {
        ++t.wrong;
        wrongNames += " " + impls[k]->name();
      }
      show = show || a.outcome != Outcome::Separate;
      bad = bad || wrong || a.outcome == Outcome::Unsupported;
    }
    if (show) std::printf("%s\n", pairLine(candidates[i], impls, row, verdict, wrongNames, args.json).c_str());
  }
  for (std::size_t k = 0; k < impls.size(); ++k) {
    const PairTally& t = tallies[k];
    std::printf("%s: %zu pairs, %zu wrong, %zu failed, %zu unsupported\n", impls[k]->name().c_str(), t.colliding,
                t.wrong, t.failed, t.unsupported);
  }
  std::printf("%zu pairs\n", args.oracle ? oracleColliding : tallies[0].colliding);
  return bad ? testbed::kExitCheckFailed : testbed::kExitOk;
}

/// One plug-in: its colliding candidate pairs, printed as the built-in path prints them; exit 1
/// when it failed on or did not support a candidate pair (each reported on stderr).
int pluginPairs(const std::vector<fw::collision::Collider>& shapes, const PairsArgs& args) {
  const testbed::Impls impls = testbed::makeImpls(args.impls, std::chrono::milliseconds(args.pluginTimeoutMs));
  const auto tree = fw::collision::BroadPhase::build(shapes);
  const std::vector<fw::collision::LeafPair> candidates = tree.candidatePairs();
  std::vector<fw::differential::ColliderPair> pairs;
  for (const auto& [a, b] : candidates) pairs.emplace_back(&shapes[a], &shapes[b]);
  const std::vector<Answer> answers = impls[0]->answer(pairs);
  std::size_t count = 0, failed = 0, unsupported = 0;
  const char* name = impls[0]->name().c_str();
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const auto [a, b] = candidates[k];
    const Answer& ans = answers[k];
    if (ans.outcome == Outcome::Collides) {
      ++count;
      std::printf(args.json ? "{\"a\": %u, \"b\": %u}\n" : "%u %u\n", a, b);
    } else if (ans.outcome == Outcome::Unsupported) {
      ++unsupported;
      std::fprintf(stderr, "testbed pairs: %s does not support shapes %u and %u (%s-%s)\n", name, a, b,
                   std::string(fw::collision::shapeTypeName(shapes[a].type)).c_str(),
                   std::string(fw::collision::shapeTypeName(shapes[b].type)).c_str());
    } else if (fw::differential::isFailure(ans.outcome)) {
      ++failed;
      std::fprintf(stderr, "testbed pairs: %s failed on shapes %u and %u: %s (%s)\n", name, a, b,
                   fw::differential::outcomeName(ans.outcome), ans.detail.c_str());
    }
  }
  std::printf("%zu pairs\n", count);
  if (failed || unsupported) {
    std::fprintf(stderr, "testbed pairs: %zu candidate pairs failed, %zu unsupported: the list may be incomplete\n",
                 failed, unsupported);
    return testbed::kExitCheckFailed;
  }
  return testbed::kExitOk;
}

int runPairs(const PairsArgs& args) {
  const std::vector<fw::collision::Collider> shapes = testbed::shape_io::readShapes(args.shapes);
  if (args.impls.size() > 1 || args.oracle) return comparePairs(shapes, args);
  if (args.impls[0].find("plugin:") != std::string::npos) return pluginPairs(shapes, args);
  const auto impl =
      args.impls[0].ends_with("legacy") ? fw::collision::Algorithm::Legacy : fw::collision::Algorithm::Robust;
  const auto tree = fw::collision::BroadPhase::build(shapes);
  const auto pairs = tree.selfPairs(impl);
  for (const auto& p : pairs) std::printf(args.json ? "{\"a\": %u, \"b\": %u}\n" : "%u %u\n", p.a, p.b);
  std::printf("%zu pairs\n", pairs.size());
  return testbed::kExitOk;
}

/// `testbed pairs`: its line in `testbed --help` and its own --help.
const testbed::CommandText kHelp{
    "pairs", "every colliding pair among the shapes of a file, through the BVH",
    "--shapes FILE.jsonl [--json] [--impl [NAME=]robust|legacy|plugin:PATH.so]... [--oracle cgal] [--plugin-timeout-ms "
    "MS]",
    R"(Prints every colliding pair of shapes (one SHAPE per line, numbered from 0) as "i j",
or {"a": i, "b": j} with --json, i < j, then "N pairs". Found through the BVH.
With several --impl or --oracle cgal: "i j NAME=answer ... [oracle=... [in-band]] [WRONG: NAME ...]"
for each candidate pair one of them says collides, then a count line per implementation.)"};

}  // namespace

void testbed::addPairsCommand(CLI::App& program, int& exitStatus) {
  const auto [cmd, args] = addCommand(program, kHelp, exitStatus, &runPairs);
  addShapesOption(*cmd, args->shapes);
  cmd->add_option("--impl", args->impls, "narrow phase implementation; repeat it to compare several, as in collide")
      ->type_name("IMPL")
      ->capture_default_str()
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->check(testbed::implValidator());
  cmd->add_option("--oracle", args->oracle, "judge every candidate pair with the exact oracle")
      ->type_name("ORACLE")
      ->check(CLI::IsMember({"cgal"}));
  addPluginTimeoutOption(*cmd, args->pluginTimeoutMs, "pair");
  cmd->add_flag("--json", args->json, "one JSON object per pair line");
}
