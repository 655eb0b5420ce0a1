// `testbed collide`: runs collision cases through fw::collision (robust or legacy) and optionally
// the exact oracle, or generates case files.
//
//   testbed collide --cases F.jsonl [--impl robust|legacy|plugin:PATH.so]... [--oracle cgal] [--json] [--stats]
//                   [--stats-json F.json] [--only-wrong] [--shrink OUT.jsonl] [--regress FILE.jsonl]
//                   [--plugin-timeout-ms MS] [--shard I/N] [--contacts]
//   testbed collide --generate N --seed S [--families F,...] [--types T,...] [--shard I/N] [--out F.jsonl]
//   testbed collide --generate N --seed S ... --oracle cgal [judging options]   (judged in memory)
//
// --shard I/N (I from 1) takes the I-th of N consecutive blocks of the run's cases (the generated
// sequence, or the file's lines), numbered as in the whole run: the N shards together are exactly
// the single run, and their --stats-json files add up to its stats (`testbed merge-stats`).
//
// Output: one line per case, then "N cases, M wrong, K in band" (wrong = disagrees with the oracle
// outside the band). Exit 0, 1 when M > 0, 2 on bad input (a malformed line is named by number).
// This file parses the command line and reads or writes case files; running the implementations
// (built-in or plug-ins), comparing them and shrinking is differential.cpp's.
#include "collide_contacts.hpp"
#include "command.hpp"
#include "differential.hpp"
#include "fw/cases/cases.hpp"
#include "options.hpp"

#include "fw/base/error.hpp"
#include "fw/collision/collider.hpp"
#include "oracle/cgal/oracle.hpp"

#include <algorithm>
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
  std::optional<std::string> shard;   // --shard I/N
  std::vector<std::string> families;  // --families (generated names)
  std::vector<std::string> types;     // --types (shape type names)
  bool contacts = false;              // --contacts: contacts instead of verdicts
  bool manifold = false;              // --manifold: with --contacts, robust's manifolds too
};

/// A shard of a run: block `index` (1-based) of `count`.
struct Shard {
  std::int64_t index = 1, count = 1;
  /// The block's case numbers [begin, end) of a run of n cases.
  [[nodiscard]] std::pair<std::int64_t, std::int64_t> block(std::int64_t n) const {
    return {(index - 1) * n / count, index * n / count};
  }
};

Shard parseShard(const std::optional<std::string>& text) {
  if (!text) return {};
  Shard s;
  char slash = 0, rest = 0;
  const int got = std::sscanf(text->c_str(), "%ld%c%ld%c", &s.index, &slash, &s.count, &rest);
  if (got != 3 || slash != '/' || s.count < 1 || s.index < 1 || s.index > s.count)
    throw testbed::UsageError("--shard: expected I/N with 1 <= I <= N, got '" + *text + "'");
  return s;
}

/// The generateCase numbers of --families (all of generatedFamilies() when empty), in cycle order.
std::vector<std::pair<std::string, int>> chosenFamilies(const std::vector<std::string>& names) {
  const auto& all = fw::cases::generatedFamilies();
  if (names.empty()) return all;
  std::vector<std::pair<std::string, int>> out;
  for (const std::string& name : names) {
    const auto it = std::find_if(all.begin(), all.end(), [&](const auto& f) { return f.first == name; });
    if (it == all.end()) {
      std::string known;
      for (const auto& f : all) known += (known.empty() ? "" : ", ") + f.first;
      throw testbed::UsageError("--families: no family '" + name + "' (one of " + known + ")");
    }
    out.push_back(*it);
  }
  return out;
}

/// True when every shape type of the case's two trees (bvh nodes included) is in `types`.
bool onlyTypes(const Case& c, const std::vector<std::string>& types) {
  std::vector<const fw::collision::Collider*> stack{&c.a, &c.b};
  while (!stack.empty()) {
    const fw::collision::Collider* n = stack.back();
    stack.pop_back();
    if (std::find(types.begin(), types.end(), fw::collision::shapeTypeName(n->type)) == types.end()) return false;
    for (const auto& child : n->children) stack.push_back(&child);
  }
  return true;
}

/// Generated cases [begin, end) of the run (the families in turn; with --types, each family's
/// cases redrawn until they hold only those types), the ones before `begin` drawn and dropped.
std::vector<Case> generatedCases(const CollideArgs& args, std::int64_t begin, std::int64_t end) {
  const auto families = chosenFamilies(args.families);
  const auto count = static_cast<std::int64_t>(families.size());
  fw::cases::RandomSource draw(static_cast<std::uint64_t>(args.seed));
  std::vector<Case> out;
  for (std::int64_t i = 0; i < end; ++i) {
    const auto& [name, family] = families[static_cast<std::size_t>(i % count)];
    Case c = fw::cases::generateCase(draw, family);
    for (int tries = 1; !args.types.empty() && !onlyTypes(c, args.types); ++tries) {
      if (tries == 100000)
        throw testbed::UsageError("--types: family " + name + " drew no case of only those types in 100000 tries");
      c = fw::cases::generateCase(draw, family);
    }
    if (i >= begin) out.push_back(std::move(c));
  }
  return out;
}

/// Writes the generated cases of the shard (--generate without --oracle).
int writeGenerated(const std::vector<Case>& cases, const std::optional<std::string>& path) {
  std::ofstream file;
  std::ostream* out = &std::cout;
  if (path) {
    file.open(*path);
    if (!file) throw testbed::UsageError("--out: cannot write " + *path);
    out = &file;
  }
  for (const Case& c : cases) *out << fw::cases::formatCase(c) << '\n';
  return testbed::kExitOk;
}

/// Reads a case file, every line parsed first: a malformed line anywhere is exit 2 before any output.
std::vector<Case> readCases(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw testbed::UsageError("--cases: cannot read " + path);
  std::vector<Case> cases;
  std::string line;
  for (std::size_t lineNo = 1; std::getline(in, line); ++lineNo) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::vector<std::string> warnings;  // unknown keys (a typo changes nothing silently)
    try {
      cases.push_back(fw::cases::parseCase(line, &warnings));  // decoded and validated by the shape codec
    } catch (const std::exception& e) {
      throw testbed::UsageError(path + ":" + std::to_string(lineNo) + ": " + e.what());
    }
    for (const std::string& w : warnings)
      std::fprintf(stderr, "testbed collide: warning: %s:%zu: %s\n", path.c_str(), lineNo, w.c_str());
  }
  return cases;
}

/// --contacts: one implementation's contact per case, judged by the contact oracle with --oracle.
int runContactCases(const std::vector<Case>& cases, const CollideArgs& args, std::size_t firstIndex) {
  const testbed::DifferentialOptions& d = args.differential;
  if (d.impls.size() != 1)
    throw testbed::UsageError("--contacts takes one --impl (robust or plugin:PATH.so with testbed_contact)");
  if (d.checkRegressions) throw testbed::UsageError("--contacts takes no --check-regressions");
  if (args.manifold && d.impls.front() != "robust")
    throw testbed::UsageError("--manifold: only robust answers manifolds (fw::collision::contactManifold), not " +
                              d.impls.front());
  return testbed::runContacts(cases, {d.oracle, d.json, d.stats, d.onlyWrong, firstIndex, d.impls.front(),
                                      d.pluginTimeout, d.shrink, d.regress, d.statsJson, args.manifold});
}

int run(const CollideArgs& args) {
  if (args.manifold && !args.contacts) throw testbed::UsageError("--manifold goes with --contacts");
  const Shard shard = parseShard(args.shard);
  testbed::DifferentialOptions options = args.differential;
  if (!options.oracle && (options.stats || options.statsJson || options.onlyWrong || options.shrink ||
                          options.regress || options.checkRegressions))
    throw testbed::UsageError(
        "--stats, --stats-json, --only-wrong, --shrink, --regress and --check-regressions need --oracle cgal (the "
        "judge)");
  if (args.generate) {
    if (args.cases) throw testbed::UsageError("give --cases or --generate, not both");
    const auto [begin, end] = shard.block(*args.generate);
    std::vector<Case> cases = generatedCases(args, begin, end);
    if (args.contacts && !args.out) return runContactCases(cases, args, static_cast<std::size_t>(begin));
    if (!args.oracle) return writeGenerated(cases, args.out);
    if (args.out) throw testbed::UsageError("--out writes generated cases: leave out --oracle to write them");
    options.firstIndex = static_cast<std::size_t>(begin);
    return testbed::runDifferential(cases, options);  // judged in memory
  }
  if (!args.families.empty() || !args.types.empty())
    throw testbed::UsageError("--families and --types aim --generate (give --generate N)");
  if (!args.cases) throw testbed::UsageError("give --cases FILE.jsonl (or --generate N)");
  std::vector<Case> cases = readCases(*args.cases);
  const auto [begin, end] = shard.block(static_cast<std::int64_t>(cases.size()));
  cases =
      std::vector<Case>(std::make_move_iterator(cases.begin() + begin), std::make_move_iterator(cases.begin() + end));
  if (args.contacts) return runContactCases(cases, args, static_cast<std::size_t>(begin));
  options.firstIndex = static_cast<std::size_t>(begin);
  // Every implementation, the oracle, the result lines, stats and shrinking: differential.cpp.
  return testbed::runDifferential(cases, options);
}

/// `testbed collide`: its line in `testbed --help` and its own --help.
const testbed::CommandText kHelp{
    "collide", "run collision cases against the exact oracle, or generate cases",
    "--cases FILE.jsonl [--impl [NAME=]robust|legacy|plugin:PATH.so]... [--oracle cgal] [--json] [--stats] "
    "[--stats-json FILE.json] [--only-wrong] [--check-regressions] [--shrink OUT.jsonl] [--regress FILE.jsonl] "
    "[--plugin-timeout-ms MS] [--shard I/N] [--contacts [--manifold]] | "
    "--generate N --seed S [--families F,...] [--types T,...] [--shard I/N] [--out FILE.jsonl | --oracle cgal ...]",
    R"(Runs collision cases through the framework's colliders (and the exact oracle), or writes random and adversarial cases.
A case with "scale": k is answered at 2^k times its size and judged at unit scale (docs/collision.md).
--generate with --oracle judges the generated cases instead of writing them.
--shard I/N runs the I-th of N consecutive blocks of the cases, numbered as in the whole run.
--contacts prints one implementation's contact per case (depth, normal and witness points, or distance and closest
points): robust's, or a plug-in's testbed_contact (--impl plugin:PATH.so, ABI 2); with --oracle cgal it judges them by
the contact band (docs/collision.md, "Contacts"), and --shrink / --regress shrink the wrong ones. --manifold adds
robust's contact manifold (up to 4 points with feature ids), judged by the manifold rules (docs/collision.md,
"Manifolds").)"};

}  // namespace

void testbed::addCollideCommand(CLI::App& program, int& exitStatus) {
  auto args = std::make_shared<CollideArgs>();
  CLI::App* cmd = addCommand(program, kHelp);
  cmd->add_option("--cases", args->cases, "the cases, one {\"a\": SHAPE, \"b\": SHAPE} per line")
      ->type_name("FILE.jsonl");
  cmd->add_option("--impl", args->differential.impls,
                  "which implementation answers: robust, legacy or plugin:PATH.so (include/testbed/collider_plugin.h), "
                  "NAME=... to name it (two builds of one plug-in side by side); repeat it to compare several")
      ->type_name("IMPL")
      ->capture_default_str()
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->check(testbed::implValidator());
  cmd->add_option("--oracle", args->oracle, "judge every case with the exact oracle")
      ->type_name("ORACLE")
      ->check(CLI::IsMember({"cgal"}));
  cmd->add_flag("--json", args->differential.json, "one JSON object per result line");
  cmd->add_flag("--contacts", args->contacts,
                "contacts of robust or of the one --impl plugin: depth, normal and witness points (colliding) or "
                "distance and closest points (separated); with --oracle cgal judged, with --stats the largest errors "
                "by pair type and family, with --shrink / --regress the wrong ones shrunk");
  cmd->add_flag("--manifold", args->manifold,
                "with --contacts (robust): each case's contact manifold too, up to 4 points with depths and feature "
                "ids; with --oracle cgal judged by the manifold rules");
  cmd->add_flag("--stats", args->differential.stats,
                "with --oracle: false positives and negatives by pair type and family, answered and unsupported "
                "counts, in-band cases answered exactly, per implementation");
  cmd->add_option(
         "--stats-json", args->differential.statsJson,
         "with --oracle: write the stats as JSON (testbed merge-stats adds such files up; with --contacts the contact "
         "stats)")
      ->type_name("FILE.json");
  cmd->add_flag("--only-wrong", args->differential.onlyWrong, "with --oracle: result lines of wrong cases only");
  cmd->add_flag("--check-regressions", args->differential.checkRegressions,
                "with --oracle, on a regression file: exit 0 when every case is still wrong for the implementation "
                "its \"impl\" names (where that one is given) and right for robust (where given), else 1");
  cmd->add_option("--shard", args->shard, "run the I-th (from 1) of N consecutive blocks of the cases")
      ->type_name("I/N");
  cmd->add_option("--families", args->families, "--generate only these families, in this order (comma-separated)")
      ->type_name("F,...")
      ->delimiter(',')
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--types", args->types,
                  "--generate only cases whose shapes are all of these types (point, sphere, aabb, obb, capsule, bvh, "
                  "hull, cylinder)")
      ->type_name("T,...")
      ->delimiter(',')
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->check(CLI::IsMember({"point", "sphere", "aabb", "obb", "capsule", "bvh", "hull", "cylinder"}));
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
