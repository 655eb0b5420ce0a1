// `testbed collide`: runs collision cases through fw::collision (robust or legacy) and optionally
// the exact oracle, or generates case files.
//
//   testbed collide --cases F.jsonl [--impl robust|legacy|plugin:PATH.so]... [--oracle cgal] [--json] [--stats]
//                   [--shrink OUT.jsonl] [--regress FILE.jsonl] [--plugin-timeout-ms MS]
//   testbed collide --generate N --seed S [--out F.jsonl]
//
// Output: one line per case, then "N cases, M wrong, K in band" (wrong = disagrees with the oracle
// outside the band). Exit 0, 1 when M > 0, 2 on bad input (a malformed line is named by number).
// This file parses the command line and reads or writes case files; running the implementations
// (built-in or plug-ins), comparing them and shrinking is differential.cpp's.
#include "command.hpp"
#include "differential.hpp"
#include "fw/cases/cases.hpp"
#include "options.hpp"

#include "fw/base/error.hpp"
#include "fw/collision/collider.hpp"
#include "oracle/cgal/oracle.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>

namespace {

using fw::cases::Case;

/// The command line of `testbed collide`: --cases to run cases, or --generate to write them.
struct CollideArgs {
  std::optional<std::string> cases;
  testbed::DifferentialOptions differential;  // --impl (repeatable), --oracle, --json, --stats, --shrink, --regress
  std::optional<std::string> oracle;
  std::int64_t pluginTimeoutMs = 2000;
  std::optional<std::int64_t> generate;
  std::int64_t seed = 1;
  std::optional<std::string> out;
};

int generate(const CollideArgs& args) {
  const auto n = *args.generate;
  const auto seed = args.seed;
  std::ofstream file;
  std::ostream* out = &std::cout;
  if (const auto& path = args.out) {
    file.open(*path);
    if (!file) throw testbed::UsageError("--out: cannot write " + *path);
    out = &file;
  }
  fw::cases::RandomSource draw(static_cast<std::uint64_t>(seed));
  const auto& families = fw::cases::generatedFamilies();  // the standard ones, then tiny_scale and huge_scale
  const auto count = static_cast<std::int64_t>(families.size());
  for (std::int64_t i = 0; i < n; ++i) {
    const int family = families[static_cast<std::size_t>(i % count)].second;
    *out << fw::cases::formatCase(fw::cases::generateCase(draw, family)) << '\n';
  }
  return testbed::kExitOk;
}

int run(const CollideArgs& args) {
  if (args.generate) return generate(args);
  const auto& casesPath = args.cases;
  if (!casesPath) throw testbed::UsageError("give --cases FILE.jsonl (or --generate N)");
  std::ifstream in(*casesPath);
  if (!in) throw testbed::UsageError("--cases: cannot read " + *casesPath);
  // Read and parse everything first: a malformed line anywhere is exit 2 before any output.
  std::vector<Case> cases;
  std::string line;
  for (std::size_t lineNo = 1; std::getline(in, line); ++lineNo) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::vector<std::string> warnings;  // unknown keys (a typo changes nothing silently)
    try {
      cases.push_back(fw::cases::parseCase(line, &warnings));  // decoded and validated by the shape codec
    } catch (const std::exception& e) {
      throw testbed::UsageError(*casesPath + ":" + std::to_string(lineNo) + ": " + e.what());
    }
    for (const std::string& w : warnings)
      std::fprintf(stderr, "testbed collide: warning: %s:%zu: %s\n", casesPath->c_str(), lineNo, w.c_str());
  }

  // Every implementation, the oracle, the result lines, stats and shrinking: differential.cpp.
  return testbed::runDifferential(cases, args.differential);
}

/// `testbed collide`: its line in `testbed --help` and its own --help.
const testbed::CommandText kHelp{
    "collide", "run collision cases against the exact oracle, or generate cases",
    "--cases FILE.jsonl [--impl robust|legacy|plugin:PATH.so]... [--oracle cgal] [--json] [--stats] [--shrink "
    "OUT.jsonl] [--regress FILE.jsonl] [--plugin-timeout-ms MS] | --generate N --seed S [--out FILE.jsonl]",
    R"(Runs collision cases through the framework's colliders (and the exact oracle), or writes random and adversarial cases.)"};

}  // namespace

void testbed::addCollideCommand(CLI::App& program, int& exitStatus) {
  auto args = std::make_shared<CollideArgs>();
  CLI::App* cmd = addCommand(program, kHelp);
  cmd->add_option("--cases", args->cases, "the cases, one {\"a\": SHAPE, \"b\": SHAPE} per line")
      ->type_name("FILE.jsonl");
  cmd->add_option("--impl", args->differential.impls,
                  "which implementation answers: robust, legacy or plugin:PATH.so (include/testbed/collider_plugin.h); "
                  "repeat it to compare several side by side")
      ->type_name("IMPL")
      ->capture_default_str()
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->check(testbed::implValidator());
  cmd->add_option("--oracle", args->oracle, "judge every case with the exact oracle")
      ->type_name("ORACLE")
      ->check(CLI::IsMember({"cgal"}));
  cmd->add_flag("--json", args->differential.json, "one JSON object per result line");
  cmd->add_flag("--stats", args->differential.stats,
                "with --oracle: wrong answers by pair type and family, per implementation");
  cmd->add_option("--shrink", args->differential.shrink,
                  "with --oracle: shrink every wrong case (outside the band) to a minimal one that fails the same way, "
                  "written here in the case format")
      ->type_name("OUT.jsonl");
  cmd->add_option("--regress", args->differential.regress,
                  "with --oracle: append the shrunk cases (new ones only) to this regression file")
      ->type_name("FILE.jsonl");
  addPluginTimeoutOption(*cmd, args->pluginTimeoutMs, "case");
  cmd->add_option("--generate", args->generate, "write N generated cases instead (families in turn)")
      ->type_name("N")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1'000'000'000}));
  addSeedOption(*cmd, args->seed, "seed for --generate");
  cmd->add_option("--out", args->out, "where --generate writes (default stdout)")->type_name("FILE.jsonl");
  cmd->callback([args, &exitStatus] {
    args->differential.oracle = args->oracle.has_value();  // CLI11 admits only "cgal"
    args->differential.pluginTimeout = std::chrono::milliseconds(args->pluginTimeoutMs);
    exitStatus = run(*args);
  });
}
