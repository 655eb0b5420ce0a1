// `testbed collide`: runs collision cases through fw::collision (robust or legacy) and optionally
// the exact oracle, or generates case files.
//
//   testbed collide --cases F.jsonl [--impl robust|legacy] [--oracle cgal] [--json] [--stats]
//   testbed collide --generate N --seed S [--out F.jsonl]
//
// Output: one line per case, then "N cases, M wrong, K in band" (wrong = disagrees with the oracle
// outside the band). Exit 0, 1 when M > 0, 2 on bad input (a malformed line is named by number).
#include "fw/cases/cases.hpp"
#include "command.hpp"

#include "fw/collision/collider.hpp"
#include "fw/base/error.hpp"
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
  std::string impl = "robust";
  std::optional<std::string> oracle;
  bool json = false, stats = false;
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
  fw::cases::Draw draw(static_cast<std::uint64_t>(seed));
  const int families = static_cast<int>(fw::cases::familyNames().size());
  for (std::int64_t i = 0; i < n; ++i) *out << fw::cases::formatCase(fw::cases::generateCase(draw, static_cast<int>(i % families))) << '\n';
  return testbed::kExitOk;
}

int run(const CollideArgs& args) {
  if (args.generate) return generate(args);
  const auto& casesPath = args.cases;
  if (!casesPath) throw testbed::UsageError("give --cases FILE.jsonl (or --generate N)");
  const fw::collision::Impl impl = args.impl == "legacy" ? fw::collision::Impl::Legacy : fw::collision::Impl::Robust;
  const bool useOracle = args.oracle.has_value();  // CLI11 admits only "cgal"
  const bool json = args.json, stats = args.stats;

  std::ifstream in(*casesPath);
  if (!in) throw testbed::UsageError("--cases: cannot read " + *casesPath);
  // Read and parse everything first: a malformed line anywhere is exit 2 before any output.
  std::vector<Case> cases;
  std::string line;
  for (std::size_t lineNo = 1; std::getline(in, line); ++lineNo) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      cases.push_back(fw::cases::parseCase(line));  // decoded and validated by the shape codec
    } catch (const std::exception& e) {
      throw testbed::UsageError(*casesPath + ":" + std::to_string(lineNo) + ": " + e.what());
    }
  }

  std::size_t wrong = 0, inBand = 0;
  std::map<std::string, std::size_t> wrongByPair, wrongByFamily, totalByPair;
  auto last = std::chrono::steady_clock::now();
  std::string outLine;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    const bool collides = fw::collision::collidesWith(c.a, c.b, impl);
    outLine.clear();
    if (useOracle) {
      const oracle::cgal::Verdict v = oracle::cgal::judge(c.a, c.b);
      const bool isWrong = collides != v.collides && !v.inBand;
      wrong += isWrong;
      inBand += v.inBand;
      ++totalByPair[fw::cases::pairName(c)];
      if (isWrong) {
        ++wrongByPair[fw::cases::pairName(c)];
        ++wrongByFamily[c.family.empty() ? "(none)" : c.family];
      }
      if (json) {
        outLine = "{\"index\": " + std::to_string(i) + ", \"collides\": " + (collides ? "true" : "false") +
                  ", \"oracle\": " + (v.collides ? "true" : "false") + ", \"in_band\": " + (v.inBand ? "true" : "false") +
                  ", \"wrong\": " + (isWrong ? "true" : "false") + "}";
      } else {
        outLine = std::to_string(i) + (collides ? " collides" : " separate") + " oracle=" + (v.collides ? "collides" : "separate") +
                  (v.inBand ? " in-band" : "") + (isWrong ? " WRONG" : "");
      }
    } else {
      outLine = json ? "{\"index\": " + std::to_string(i) + ", \"collides\": " + (collides ? "true" : "false") + "}"
                     : std::to_string(i) + (collides ? " collides" : " separate");
    }
    std::fputs(outLine.c_str(), stdout);
    std::fputc('\n', stdout);
    const auto now = std::chrono::steady_clock::now();
    if (now - last > std::chrono::seconds(3)) {
      std::fprintf(stderr, "collide: %zu / %zu cases, %zu wrong so far\n", i + 1, cases.size(), wrong);
      last = now;
    }
  }
  if (stats && useOracle) {
    std::printf("wrong by pair type:\n");
    for (const auto& [name, total] : totalByPair) {
      std::printf("  %-16s %zu wrong of %zu\n", name.c_str(), wrongByPair.count(name) ? wrongByPair[name] : 0, total);
    }
    std::printf("wrong by family:\n");
    for (const auto& [name, count] : wrongByFamily) std::printf("  %-20s %zu\n", name.c_str(), count);
  }
  std::printf("%zu cases, %zu wrong, %zu in band\n", cases.size(), wrong, inBand);
  return wrong > 0 ? testbed::kExitCheckFailed : testbed::kExitOk;
}

}  // namespace

void testbed::addCollideCommand(CLI::App& program, int& exitStatus) {
  auto args = std::make_shared<CollideArgs>();
  CLI::App* cmd = addCommand(
      program, "collide", "run collision cases against the exact oracle, or generate cases",
      "--cases FILE.jsonl [--impl robust|legacy] [--oracle cgal] [--json] [--stats] | --generate N --seed S [--out FILE.jsonl]",
      "Runs collision cases through the framework's colliders (and the exact oracle), or writes random and adversarial cases.");
  cmd->add_option("--cases", args->cases, "the cases, one {\"a\": SHAPE, \"b\": SHAPE} per line")->type_name("FILE.jsonl");
  cmd->add_option("--impl", args->impl, "which pair tests answer")
      ->type_name("IMPL")
      ->capture_default_str()
      ->check(CLI::IsMember({"robust", "legacy"}));
  cmd->add_option("--oracle", args->oracle, "judge every case with the exact oracle")
      ->type_name("ORACLE")
      ->check(CLI::IsMember({"cgal"}));
  cmd->add_flag("--json", args->json, "one JSON object per result line");
  cmd->add_flag("--stats", args->stats, "with --oracle: wrong answers grouped by pair type and family");
  cmd->add_option("--generate", args->generate, "write N generated cases instead (families in turn)")
      ->type_name("N")
      ->check(CLI::Range(std::int64_t{0}, std::int64_t{1'000'000'000}));
  cmd->add_option("--seed", args->seed, "seed for --generate")
      ->type_name("S")
      ->capture_default_str()
      ->check(CLI::Range(std::int64_t{0}, INT64_MAX));
  cmd->add_option("--out", args->out, "where --generate writes (default stdout)")->type_name("FILE.jsonl");
  cmd->callback([args, &exitStatus] { exitStatus = run(*args); });
}
