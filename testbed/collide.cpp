// `testbed collide`: runs collision cases through fw::collision (robust or legacy) and optionally
// the exact oracle, or generates case files.
//
//   testbed collide --cases F.jsonl [--impl robust|legacy] [--oracle cgal] [--json] [--stats]
//   testbed collide --generate N --seed S [--out F.jsonl]
//
// Output: one line per case, then "N cases, M wrong, K in band" (wrong = disagrees with the oracle
// outside the band). Exit 0, 1 when M > 0, 2 on bad input (a malformed line is named by number).
#include "args.hpp"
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
#include <string>

namespace {

using fw::cases::Case;

int generate(const testbed::Args& args) {
  const auto n = args.getInt("generate", 0, 1'000'000'000);
  const auto seed = args.getInt("seed", 0, INT64_MAX);
  std::ofstream file;
  std::ostream* out = &std::cout;
  if (const auto path = args.getOptional("out")) {
    file.open(*path);
    if (!file) throw testbed::UsageError("--out: cannot write " + *path);
    out = &file;
  }
  fw::cases::Draw draw(static_cast<std::uint64_t>(seed));
  const int families = static_cast<int>(fw::cases::familyNames().size());
  for (std::int64_t i = 0; i < n; ++i) *out << fw::cases::formatCase(fw::cases::generateCase(draw, static_cast<int>(i % families))) << '\n';
  return testbed::kExitOk;
}

int run(std::span<const std::string> argv) {
  testbed::Args args("collide", "--cases FILE.jsonl [--impl robust|legacy] [--oracle cgal] [--json] [--stats] | --generate N --seed S [--out FILE.jsonl]",
                     "Runs collision cases through the framework's colliders (and the exact oracle), or writes random and adversarial cases.");
  args.option("cases", "FILE.jsonl", "the cases, one {\"a\": SHAPE, \"b\": SHAPE} per line");
  args.option("impl", "robust|legacy", "which pair tests answer", "robust");
  args.option("oracle", "cgal", "judge every case with the exact oracle");
  args.flag("json", "one JSON object per result line");
  args.flag("stats", "with --oracle: wrong answers grouped by pair type and family");
  args.option("generate", "N", "write N generated cases instead (families in turn)");
  args.option("seed", "S", "seed for --generate", "1");
  args.option("out", "FILE.jsonl", "where --generate writes (default stdout)");
  if (!args.parse(argv)) return testbed::kExitOk;
  if (args.getOptional("generate")) return generate(args);
  const auto casesPath = args.getOptional("cases");
  if (!casesPath) throw testbed::UsageError("give --cases FILE.jsonl (or --generate N)");
  const fw::collision::Impl impl = args.getChoice("impl", {"robust", "legacy"}) == "legacy" ? fw::collision::Impl::Legacy : fw::collision::Impl::Robust;
  const bool useOracle = args.getOptional("oracle").has_value();
  if (useOracle && args.get("oracle") != "cgal") throw testbed::UsageError("--oracle: only cgal is available");
  const bool json = args.flagSet("json"), stats = args.flagSet("stats");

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

TESTBED_COMMAND("collide", "run collision cases against the exact oracle, or generate cases", run);
