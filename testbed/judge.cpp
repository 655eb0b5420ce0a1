// Judging implementations against the oracle, comparing them, shrinking their failures (see judge.hpp).
#include "judge.hpp"

#include "command.hpp"
#include "fw/base/error.hpp"
#include "fw/collision/broad_phase.hpp"
#include "fw/plugin/implementation.hpp"
#include "fw/plugin/shrink.hpp"
#include "oracle/cgal/oracle.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <set>

namespace testbed {

using fw::cases::Case;
using fw::plugin::Answer;
using fw::plugin::Implementation;
using fw::plugin::Outcome;

CLI::Validator implValidator() {
  return CLI::Validator(
      [](const std::string& value) -> std::string {
        if (value == "robust" || value == "legacy" || (value.starts_with("plugin:") && value.size() > 7)) return {};
        return "expected robust, legacy or plugin:PATH.so, got '" + value + "'";
      },
      "robust|legacy|plugin:PATH.so");
}

namespace {

using Impls = std::vector<std::unique_ptr<Implementation>>;

Impls makeImpls(const std::vector<std::string>& specs, std::chrono::milliseconds timeout) {
  Impls out;
  std::set<std::string> names;
  for (const std::string& spec : specs) {
    try {
      out.push_back(fw::plugin::makeImplementation(spec, {timeout, 64}));
    } catch (const fw::Error& e) {
      throw UsageError(e.what());  // exit 2 before any case: the plug-in cannot be used
    }
    if (!names.insert(out.back()->name()).second) throw UsageError("--impl " + spec + ": " + out.back()->name() + " is given twice");
  }
  return out;
}

bool isVerdict(Outcome o) { return o == Outcome::Collides || o == Outcome::Separate; }

/// Wrong by the oracle: a failure, or a verdict that differs outside the band.
bool isWrong(const Answer& a, const oracle::cgal::Verdict& v) {
  if (fw::plugin::isFailure(a.outcome)) return true;
  return isVerdict(a.outcome) && (a.outcome == Outcome::Collides) != v.collides && !v.inBand;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (static_cast<unsigned char>(ch) < 0x20) continue;
    out += ch;
  }
  return out + "\"";
}

/// The case as a line of the case format, with extra keys (ignored by readers) before the last '}'.
std::string caseLine(const Case& c, const std::string& extra) {
  std::string line = fw::cases::formatCase(c);
  if (!extra.empty()) line.insert(line.size() - 1, extra);
  return line;
}

/// The per-implementation counters.
struct Tally {
  std::size_t wrong = 0, failed = 0, unsupported = 0;
  std::map<std::string, std::size_t> wrongByPair, wrongByFamily;
};

void printStats(const Impls& impls, const std::vector<Tally>& tallies, const std::map<std::string, std::size_t>& totalByPair,
                const std::map<std::string, std::size_t>& totalByFamily, const std::vector<std::vector<std::size_t>>& onlyWrong) {
  std::size_t width = 8;
  for (const auto& impl : impls) width = std::max(width, impl->name().size());
  const auto header = [&](const char* title) {
    std::printf("%-34s", title);
    for (const auto& impl : impls) std::printf("  %*s", static_cast<int>(width), impl->name().c_str());
    std::printf("\n");
  };
  const auto rows = [&](const std::map<std::string, std::size_t>& totals, auto member) {
    for (const auto& [name, total] : totals) {
      const std::string label = name + " (" + std::to_string(total) + ")";
      std::printf("  %-32s", label.c_str());
      for (const Tally& t : tallies) {
        const auto& m = t.*member;
        const auto it = m.find(name);
        std::printf("  %*zu", static_cast<int>(width), it == m.end() ? std::size_t{0} : it->second);
      }
      std::printf("\n");
    }
  };
  header("wrong by pair type (cases)");
  rows(totalByPair, &Tally::wrongByPair);
  header("wrong by family (cases)");
  rows(totalByFamily, &Tally::wrongByFamily);
  header("totals");
  const auto total = [&](const char* label, auto member) {
    std::printf("  %-32s", label);
    for (const Tally& t : tallies) std::printf("  %*zu", static_cast<int>(width), t.*member);
    std::printf("\n");
  };
  total("wrong (failures included)", &Tally::wrong);
  total("failed (crash, hang, garbage)", &Tally::failed);
  total("unsupported", &Tally::unsupported);
  if (impls.size() > 1) {
    std::printf("cases where exactly one is wrong:\n");
    for (std::size_t k = 0; k < impls.size(); ++k) {
      std::printf("  only %s: %zu", impls[k]->name().c_str(), onlyWrong[k].size());
      for (std::size_t j = 0; j < onlyWrong[k].size() && j < 20; ++j) std::printf("%s%zu", j ? ", " : " (cases ", onlyWrong[k][j]);
      if (!onlyWrong[k].empty()) std::printf(onlyWrong[k].size() > 20 ? ", ...)" : ")");
      std::printf("\n");
    }
  }
}

/// Shrinks the wrong cases of every implementation; writes --shrink, appends to --regress.
void shrinkWrong(const std::vector<Case>& cases, const Impls& impls, const std::vector<std::vector<Outcome>>& outcomes,
                 const std::vector<std::vector<char>>& wrong, const JudgeOptions& options) {
  std::vector<std::string> lines;
  std::set<std::string> seen;
  for (std::size_t k = 0; k < impls.size(); ++k) {
    Implementation& impl = *impls[k];
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const Outcome original = outcomes[k][i];
      // Hangs are reported, not shrunk (every check would wait for the watchdog).
      if (!wrong[k][i] || original == Outcome::Hung) continue;
      // "Fails the same way": the same wrong verdict, still outside the band, by the exact oracle;
      // or the same failure (a crash or a garbage answer) again.
      const fw::plugin::StillFails stillFails = [&](const Case& c) {
        if (impl.answer(c).outcome != original) return false;
        if (!isVerdict(original)) return true;
        const oracle::cgal::Verdict v = oracle::cgal::judge(c.a, c.b);
        return !v.inBand && v.collides != (original == Outcome::Collides);
      };
      const fw::plugin::ShrinkResult r = fw::plugin::shrinkCase(cases[i], stillFails);
      const fw::plugin::CaseSize before = fw::plugin::measure(cases[i]), after = fw::plugin::measure(r.shrunk);
      std::fprintf(stderr,
                   "collide: case %zu (%s answers %s): shrunk from %zu shapes, %zu numbers, %zu digits to %zu shapes, %zu "
                   "numbers, %zu digits in %zu checks%s\n",
                   i, impl.name().c_str(), fw::plugin::outcomeName(original), before.shapes, before.nontrivialNumbers,
                   before.digits, after.shapes, after.nontrivialNumbers, after.digits, r.checks,
                   r.budgetExhausted ? " (check budget used up)" : "");
      const std::string line = caseLine(r.shrunk, ", \"impl\": " + jsonString(impl.name()) + ", \"answer\": \"" +
                                                      fw::plugin::outcomeName(original) + "\", \"source_index\": " + std::to_string(i));
      // Identical shrunk cases (the same bug reached from several cases) are written once.
      if (seen.insert(fw::cases::formatCase(r.shrunk)).second) lines.push_back(line);
    }
  }
  if (options.shrink) {
    std::ofstream out(*options.shrink);
    if (!out) throw UsageError("--shrink: cannot write " + *options.shrink);
    for (const auto& l : lines) out << l << '\n';
    std::fprintf(stderr, "collide: %zu shrunk cases written to %s\n", lines.size(), options.shrink->c_str());
  }
  if (options.regress) {
    // Append only cases the file does not hold yet (compared as cases, without the extra keys).
    std::set<std::string> present;
    {
      std::ifstream in(*options.regress);
      std::string line;
      while (std::getline(in, line)) {
        if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
        try {
          present.insert(fw::cases::formatCase(fw::cases::parseCase(line)));
        } catch (const std::exception&) {
        }
      }
    }
    std::ofstream out(*options.regress, std::ios::app);
    if (!out) throw UsageError("--regress: cannot write " + *options.regress);
    std::size_t added = 0;
    for (const auto& l : lines) {
      if (present.insert(fw::cases::formatCase(fw::cases::parseCase(l))).second) {
        out << l << '\n';
        ++added;
      }
    }
    std::fprintf(stderr, "collide: %zu new regression cases appended to %s\n", added, options.regress->c_str());
  }
}

}  // namespace

int judgeCases(const std::vector<Case>& cases, const JudgeOptions& options) {
  if ((options.shrink || options.regress) && !options.oracle) throw UsageError("--shrink and --regress need --oracle cgal (the judge)");
  const Impls impls = makeImpls(options.impls, options.pluginTimeout);
  const std::size_t n = cases.size(), m = impls.size();
  const bool single = m == 1;

  std::vector<std::vector<Outcome>> outcomes(m, std::vector<Outcome>(n));
  std::vector<std::vector<char>> wrongFlags(m, std::vector<char>(n, 0));
  std::vector<Tally> tallies(m);
  std::map<std::string, std::size_t> totalByPair, totalByFamily;
  std::size_t wrongCases = 0, inBand = 0, failedCases = 0;
  auto last = std::chrono::steady_clock::now();
  constexpr std::size_t kBlock = 512;  // cases answered per implementation at a time (plug-ins batch them)
  std::string line;
  for (std::size_t begin = 0; begin < n; begin += kBlock) {
    const std::size_t end = std::min(n, begin + kBlock);
    const std::span<const Case> block(cases.data() + begin, end - begin);
    std::vector<std::vector<Answer>> answers(m);
    for (std::size_t k = 0; k < m; ++k) answers[k] = impls[k]->answerAll(block);
    for (std::size_t i = begin; i < end; ++i) {
      const Case& c = cases[i];
      oracle::cgal::Verdict v;
      if (options.oracle) {
        v = oracle::cgal::judge(c.a, c.b);
        inBand += v.inBand;
        ++totalByPair[fw::cases::pairName(c)];
        ++totalByFamily[c.family.empty() ? "(none)" : c.family];
      }
      bool anyWrong = false, anyFailed = false;
      std::string wrongNames;
      for (std::size_t k = 0; k < m; ++k) {
        const Answer& a = answers[k][i - begin];
        outcomes[k][i] = a.outcome;
        Tally& t = tallies[k];
        if (a.outcome == Outcome::Unsupported) ++t.unsupported;
        if (fw::plugin::isFailure(a.outcome)) {
          ++t.failed;
          anyFailed = true;
          std::fprintf(stderr, "testbed collide: %s failed on case %zu: %s (%s); a fresh worker takes the next case. The case:\n%s\n",
                       impls[k]->name().c_str(), i, fw::plugin::outcomeName(a.outcome), a.detail.c_str(),
                       fw::cases::formatCase(c).c_str());
        }
        if (options.oracle && isWrong(a, v)) {
          wrongFlags[k][i] = 1;
          anyWrong = true;
          ++t.wrong;
          ++t.wrongByPair[fw::cases::pairName(c)];
          ++t.wrongByFamily[c.family.empty() ? "(none)" : c.family];
          wrongNames += (wrongNames.empty() ? "" : " ") + impls[k]->name();
        }
      }
      wrongCases += anyWrong;
      failedCases += anyFailed;

      // The result line.
      line = options.json ? "{\"index\": " + std::to_string(i) : std::to_string(i);
      const auto value = [&](const Answer& a) -> std::string {
        if (options.json) return isVerdict(a.outcome) ? (a.outcome == Outcome::Collides ? "true" : "false") : "null";
        if (fw::plugin::isFailure(a.outcome)) return std::string("FAILED(") + fw::plugin::outcomeName(a.outcome) + ")";
        return fw::plugin::outcomeName(a.outcome);
      };
      if (single) {
        const Answer& a = answers[0][i - begin];
        line += options.json ? ", \"collides\": " + value(a) : " " + value(a);
        if (options.json && !isVerdict(a.outcome)) line += ", \"outcome\": \"" + std::string(fw::plugin::outcomeName(a.outcome)) + "\"";
        if (options.json && fw::plugin::isFailure(a.outcome)) line += ", \"detail\": " + jsonString(a.detail);
      } else {
        if (options.json) line += ", \"collides\": {";
        for (std::size_t k = 0; k < m; ++k) {
          const Answer& a = answers[k][i - begin];
          line += options.json ? (k ? ", " : "") + jsonString(impls[k]->name()) + ": " + value(a) : " " + impls[k]->name() + "=" + value(a);
        }
        if (options.json) line += "}";
      }
      if (options.oracle) {
        if (options.json) {
          line += std::string(", \"oracle\": ") + (v.collides ? "true" : "false") + ", \"in_band\": " + (v.inBand ? "true" : "false");
          if (single) {
            line += std::string(", \"wrong\": ") + (anyWrong ? "true" : "false");
          } else {
            line += ", \"wrong\": {";
            for (std::size_t k = 0; k < m; ++k) line += (k ? ", " : "") + jsonString(impls[k]->name()) + ": " + (wrongFlags[k][i] ? "true" : "false");
            line += "}";
          }
        } else {
          line += std::string(" oracle=") + (v.collides ? "collides" : "separate") + (v.inBand ? " in-band" : "");
          if (anyWrong) line += single ? " WRONG" : " WRONG: " + wrongNames;
        }
      }
      if (options.json) line += "}";
      std::fputs(line.c_str(), stdout);
      std::fputc('\n', stdout);
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last > std::chrono::seconds(3)) {
      std::fprintf(stderr, "collide: %zu / %zu cases, %zu wrong so far\n", end, n, wrongCases);
      last = now;
    }
  }

  if (options.stats && options.oracle) {
    std::vector<std::vector<std::size_t>> onlyWrong(m);
    for (std::size_t i = 0; i < n; ++i) {
      std::size_t count = 0, who = 0;
      for (std::size_t k = 0; k < m; ++k) {
        if (wrongFlags[k][i]) {
          ++count;
          who = k;
        }
      }
      if (count == 1) onlyWrong[who].push_back(i);
    }
    printStats(impls, tallies, totalByPair, totalByFamily, onlyWrong);
  }
  if (options.shrink || options.regress) shrinkWrong(cases, impls, outcomes, wrongFlags, options);
  if (!single) {
    for (std::size_t k = 0; k < m; ++k) {
      std::printf("%s: %zu wrong, %zu failed, %zu unsupported\n", impls[k]->name().c_str(), tallies[k].wrong, tallies[k].failed,
                  tallies[k].unsupported);
    }
  } else if (tallies[0].failed || tallies[0].unsupported) {
    std::printf("%s: %zu failed, %zu unsupported\n", impls[0]->name().c_str(), tallies[0].failed, tallies[0].unsupported);
  }
  std::printf("%zu cases, %zu wrong, %zu in band\n", n, wrongCases, inBand);
  return wrongCases > 0 || failedCases > 0 ? kExitCheckFailed : kExitOk;
}

int pluginPairs(const std::vector<fw::collision::Collider>& shapes, const std::string& impl, bool json,
                std::chrono::milliseconds timeout) {
  const Impls impls = makeImpls({impl}, timeout);
  const auto tree = fw::collision::BroadPhase::build(shapes);
  // Candidate pairs (bounds only), sorted: what selfPairs would give the narrow phase.
  const std::vector<fw::collision::LeafPair> candidates = tree.candidatePairs();
  std::vector<fw::plugin::ColliderPair> pairs;
  pairs.reserve(candidates.size());
  for (const auto& [a, b] : candidates) pairs.emplace_back(&shapes[a], &shapes[b]);
  const std::vector<Answer> answers = impls[0]->answer(pairs);
  std::size_t count = 0, failed = 0, unsupported = 0;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const auto [a, b] = candidates[k];
    const Answer& ans = answers[k];
    if (ans.outcome == Outcome::Collides) {
      ++count;
      if (json) std::printf("{\"a\": %u, \"b\": %u}\n", a, b);
      else std::printf("%u %u\n", a, b);
    } else if (ans.outcome == Outcome::Unsupported) {
      ++unsupported;
      std::fprintf(stderr, "testbed pairs: %s does not support shapes %u and %u (%s-%s)\n", impls[0]->name().c_str(), a, b,
                   std::string(fw::collision::shapeTypeName(shapes[a].type)).c_str(),
                   std::string(fw::collision::shapeTypeName(shapes[b].type)).c_str());
    } else if (fw::plugin::isFailure(ans.outcome)) {
      ++failed;
      std::fprintf(stderr, "testbed pairs: %s failed on shapes %u and %u: %s (%s)\n", impls[0]->name().c_str(), a, b,
                   fw::plugin::outcomeName(ans.outcome), ans.detail.c_str());
    }
  }
  std::printf("%zu pairs\n", count);
  if (failed || unsupported) {
    std::fprintf(stderr, "testbed pairs: %zu candidate pairs failed, %zu unsupported: the list may be incomplete\n", failed, unsupported);
    return kExitCheckFailed;
  }
  return kExitOk;
}

}  // namespace testbed
