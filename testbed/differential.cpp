// The differential run: implementations against the oracle, compared, their failures shrunk (see differential.hpp).
#include "differential.hpp"

#include "command.hpp"
#include "fw/base/error.hpp"
#include "fw/differential/implementation.hpp"
#include "fw/differential/shrink.hpp"
#include "fw/plugin/plugin_implementation.hpp"
#include "oracle/cgal/oracle.hpp"
#include "stats.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <vector>

namespace testbed {

using fw::cases::Case;
using fw::differential::Answer;
using fw::differential::Implementation;
using fw::differential::Outcome;

namespace {

/// An --impl value split: "NAME=IMPL" gives the alias NAME ("" without one) and IMPL.
std::pair<std::string, std::string> splitAlias(const std::string& spec) {
  const auto eq = spec.find('=');
  const auto colon = spec.find(':');
  if (eq == std::string::npos || (colon != std::string::npos && colon < eq)) return {"", spec};
  return {spec.substr(0, eq), spec.substr(eq + 1)};
}

bool isAliasName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.';
  });
}

/// An implementation shown under the name the command line gave it (--impl NAME=IMPL).
class Aliased final : public Implementation {
 public:
  Aliased(std::string name, std::unique_ptr<Implementation> inner) : name_(std::move(name)), inner_(std::move(inner)) {}
  const std::string& name() const override { return name_; }
  std::vector<Answer> answer(std::span<const fw::differential::ColliderPair> pairs) override {
    return inner_->answer(pairs);
  }
  bool hasContacts() const override { return inner_->hasContacts(); }
  std::vector<fw::differential::ContactAnswer> contacts(
      std::span<const fw::differential::ColliderPair> pairs) override {
    return inner_->contacts(pairs);
  }

 private:
  std::string name_;
  std::unique_ptr<Implementation> inner_;
};

}  // namespace

CLI::Validator implValidator() {
  return CLI::Validator(
      [](const std::string& value) -> std::string {
        const auto [alias, impl] = splitAlias(value);
        if (value.find('=') != std::string::npos && !isAliasName(alias))
          return "expected NAME=IMPL with a NAME of letters, digits, '_', '-' or '.', got '" + value + "'";
        if (impl == "robust" || impl == "legacy" || (impl.starts_with("plugin:") && impl.size() > 7)) return {};
        return "expected [NAME=]robust, legacy or plugin:PATH.so, got '" + value + "'";
      },
      "[NAME=]robust|legacy|plugin:PATH.so");
}

namespace {}  // namespace

Impls makeImpls(const std::vector<std::string>& specs, std::chrono::milliseconds timeout) {
  Impls out;
  std::set<std::string> names;
  for (const std::string& spec : specs) {
    const auto [alias, impl] = splitAlias(spec);
    try {
      out.push_back(fw::plugin::makeImplementation(impl, {timeout, 64}));
    } catch (const fw::Error& e) {
      throw UsageError(e.what());  // exit 2 before any case: the plug-in cannot be used
    }
    if (!alias.empty()) out.back() = std::make_unique<Aliased>(alias, std::move(out.back()));
    if (!names.insert(out.back()->name()).second) {
      throw UsageError("--impl " + spec + ": " + out.back()->name() +
                       " is given twice (tell them apart with --impl NAME=" + impl + ")");
    }
  }
  return out;
}

namespace {

bool isVerdict(Outcome o) { return o == Outcome::Collides || o == Outcome::Separate; }

/// Wrong by the oracle: a failure, or a verdict that differs outside the band.
bool isWrong(const Answer& a, const oracle::cgal::Verdict& v) {
  if (fw::differential::isFailure(a.outcome)) return true;
  return isVerdict(a.outcome) && (a.outcome == Outcome::Collides) != v.collides && !v.inBand;
}

/// The family's name in the stats ("(none)" for cases whose file does not say).
std::string familyOf(const Case& c) { return c.family.empty() ? "(none)" : c.family; }

// ---- JSON ----
using JsonValue = nlohmann::ordered_json;

/// Appends `value` as the result lines write JSON: ", " between members and ": " after keys (which
/// nlohmann's dump() does not do), members in insertion order; every string and scalar dumped by
/// nlohmann (escaped, invalid UTF-8 replaced).
void appendJson(std::string& out, const JsonValue& value) {
  const auto dump = [](const JsonValue& v) { return v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); };
  if (!value.is_object()) {
    out += dump(value);
    return;
  }
  out += '{';
  bool first = true;
  for (const auto& member : value.items()) {
    if (!first) out += ", ";
    first = false;
    out += dump(JsonValue(member.key()));
    out += ": ";
    appendJson(out, member.value());
  }
  out += '}';
}

}  // namespace

std::string caseLine(const Case& c, const nlohmann::ordered_json& extra) {
  std::string line = fw::cases::formatCase(c), members;
  appendJson(members, extra);
  if (members.size() > 2) line.insert(line.size() - 1, ", " + members.substr(1, members.size() - 2));
  return line;
}

void reportShrink(std::size_t index, const std::string& impl, const std::string& answer, const Case& original,
                  const fw::differential::ShrinkResult& r) {
  const fw::differential::CaseSize before = fw::differential::measure(original),
                                   after = fw::differential::measure(r.shrunk);
  std::fprintf(stderr,
               "collide: case %zu (%s answers %s): shrunk from %zu shapes, %zu numbers, %zu digits to %zu shapes, %zu "
               "numbers, %zu digits in %zu checks%s\n",
               index, impl.c_str(), answer.c_str(), before.shapes, before.nontrivialNumbers, before.digits,
               after.shapes, after.nontrivialNumbers, after.digits, r.checks,
               r.budgetExhausted ? " (check budget used up)" : "");
}

namespace {

/// What the run learns, case by case: the inputs of the stats, the shrinker and the summary.
struct Results {
  Results(const Impls& impls, std::size_t cases)
      : outcomes(impls.size(), std::vector<Outcome>(cases)), wrong(impls.size(), std::vector<char>(cases, 0)) {
    for (const auto& impl : impls) stats.impls.push_back({impl->name(), {}, {}, {}, 0, {}});
    stats.cases = cases;
  }
  std::vector<std::vector<Outcome>> outcomes;  ///< [implementation][case]
  std::vector<std::vector<char>> wrong;        ///< [implementation][case]: wrong by the oracle
  Stats stats;                                 ///< the counters (stats.hpp)
};

/// The answers of every implementation to one case, and what they mean.
struct CaseAnswers {
  std::size_t index = 0;              ///< the case's number in the file (or the whole run: --shard)
  std::size_t slot = 0;               ///< its place in this run's list
  std::vector<const Answer*> byImpl;  ///< one per implementation, in --impl order
  oracle::cgal::Verdict verdict;      ///< the oracle's (only with --oracle)
  bool anyWrong = false;
  std::string wrongNames;  ///< the implementations wrong on it, space-separated
};

/// The oracle's verdict on the case, counted into the totals.
oracle::cgal::Verdict askOracle(const Case& c, Results& results) {
  const oracle::cgal::Verdict v = oracle::cgal::judge(c.a, c.b);
  results.stats.inBand += v.inBand;
  return v;
}

/// One answer counted into `counts` (verdicts against the oracle's only when `verdict` is given).
void countAnswer(Counts& counts, const Answer& a, const oracle::cgal::Verdict* verdict) {
  ++counts.cases;
  if (a.outcome == Outcome::Unsupported) ++counts.unsupported;
  if (fw::differential::isFailure(a.outcome)) ++counts.failed;
  if (!isVerdict(a.outcome)) return;
  ++counts.answered;
  if (verdict == nullptr) return;
  const bool collides = a.outcome == Outcome::Collides;
  if (verdict->inBand) {
    ++counts.inBand;
    counts.inBandExact += collides == verdict->collides;
  } else if (collides != verdict->collides) {
    ++(collides ? counts.falsePositive : counts.falseNegative);
  }
}

/// Counts each implementation's answer to the case (reporting failures on stderr with the case)
/// and marks the wrong ones.
void scoreCase(const Case& c, CaseAnswers& ca, const Impls& impls, bool withOracle, Results& results) {
  bool anyFailed = false;
  const std::string pair = fw::cases::pairName(c), family = familyOf(c);
  for (std::size_t k = 0; k < impls.size(); ++k) {
    const Answer& a = *ca.byImpl[k];
    results.outcomes[k][ca.slot] = a.outcome;
    ImplStats& s = results.stats.impls[k];
    const oracle::cgal::Verdict* verdict = withOracle ? &ca.verdict : nullptr;
    for (Counts* counts : {&s.total, &s.byPair[pair], &s.byFamily[family]}) countAnswer(*counts, a, verdict);
    if (fw::differential::isFailure(a.outcome)) {
      anyFailed = true;
      std::fprintf(
          stderr,
          "testbed collide: %s failed on case %zu: %s (%s); a fresh worker takes the next case. The case:\n%s\n",
          impls[k]->name().c_str(), ca.index, fw::differential::outcomeName(a.outcome), a.detail.c_str(),
          fw::cases::formatCase(c).c_str());
    }
    if (withOracle && isWrong(a, ca.verdict)) {
      results.wrong[k][ca.slot] = 1;
      ca.anyWrong = true;
      ca.wrongNames += (ca.wrongNames.empty() ? "" : " ") + impls[k]->name();
    }
  }
  results.stats.wrongCases += ca.anyWrong;
  results.stats.failedCases += anyFailed;
}

/// The result line of a case as text: "i collides [oracle=separate [in-band] [WRONG]]" with one
/// implementation, "i NAME=collides NAME=FAILED(crash) ... [oracle=...] [WRONG: NAME ...]" with several.
std::string textLine(const CaseAnswers& ca, const Impls& impls, bool withOracle) {
  const auto value = [](const Answer& a) -> std::string {
    if (fw::differential::isFailure(a.outcome))
      return std::string("FAILED(") + fw::differential::outcomeName(a.outcome) + ")";
    return fw::differential::outcomeName(a.outcome);
  };
  const bool single = impls.size() == 1;
  std::string line = std::to_string(ca.index);
  for (std::size_t k = 0; k < impls.size(); ++k)
    line += " " + (single ? "" : impls[k]->name() + "=") + value(*ca.byImpl[k]);
  if (withOracle) {
    line += std::string(" oracle=") + (ca.verdict.collides ? "collides" : "separate") +
            (ca.verdict.inBand ? " in-band" : "");
    if (ca.anyWrong) line += single ? " WRONG" : " WRONG: " + ca.wrongNames;
  }
  return line;
}

/// The result line of a case as JSON: {"index": i, "collides": b|null, ...}; with several
/// implementations "collides" and "wrong" are objects keyed by implementation name.
std::string jsonLine(const CaseAnswers& ca, const Impls& impls, const Results& results, bool withOracle) {
  const auto verdict = [](const Answer& a) -> JsonValue {
    if (!isVerdict(a.outcome)) return nullptr;
    return a.outcome == Outcome::Collides;
  };
  JsonValue line = {{"index", ca.index}};
  if (impls.size() == 1) {
    const Answer& a = *ca.byImpl[0];
    line["collides"] = verdict(a);
    if (!isVerdict(a.outcome)) line["outcome"] = fw::differential::outcomeName(a.outcome);
    if (fw::differential::isFailure(a.outcome)) line["detail"] = a.detail;
  } else {
    JsonValue& collides = line["collides"] = JsonValue::object();
    for (std::size_t k = 0; k < impls.size(); ++k) collides[impls[k]->name()] = verdict(*ca.byImpl[k]);
    // What a null means: "unsupported", or a failure ("crash", "hang", "garbage").
    JsonValue outcomes = JsonValue::object();
    for (std::size_t k = 0; k < impls.size(); ++k) {
      if (!isVerdict(ca.byImpl[k]->outcome))
        outcomes[impls[k]->name()] = fw::differential::outcomeName(ca.byImpl[k]->outcome);
    }
    if (!outcomes.empty()) line["outcome"] = std::move(outcomes);
  }
  if (withOracle) {
    line["oracle"] = ca.verdict.collides;
    line["in_band"] = ca.verdict.inBand;
    if (impls.size() == 1) {
      line["wrong"] = ca.anyWrong;
    } else {
      JsonValue& wrong = line["wrong"] = JsonValue::object();
      for (std::size_t k = 0; k < impls.size(); ++k) wrong[impls[k]->name()] = results.wrong[k][ca.slot] != 0;
    }
  }
  std::string out;
  appendJson(out, line);
  return out;
}

/// Answers every case with every implementation (in blocks: plug-ins batch them), asks the oracle,
/// scores and prints one result line per case, with progress on stderr.
void runCases(const std::vector<Case>& cases, const Impls& impls, const DifferentialOptions& options,
              Results& results) {
  const std::size_t n = cases.size(), m = impls.size();
  auto last = std::chrono::steady_clock::now();
  constexpr std::size_t kBlock = 512;  // cases answered per implementation at a time (plug-ins batch them)
  for (std::size_t begin = 0; begin < n; begin += kBlock) {
    const std::size_t end = std::min(n, begin + kBlock);
    const std::span<const Case> block(cases.data() + begin, end - begin);
    std::vector<std::vector<Answer>> answers(m);
    for (std::size_t k = 0; k < m; ++k) answers[k] = impls[k]->answerAll(block);
    for (std::size_t i = begin; i < end; ++i) {
      CaseAnswers ca;
      ca.index = options.firstIndex + i;
      ca.slot = i;
      for (std::size_t k = 0; k < m; ++k) ca.byImpl.push_back(&answers[k][i - begin]);
      if (options.oracle) ca.verdict = askOracle(cases[i], results);
      scoreCase(cases[i], ca, impls, options.oracle, results);
      if (options.onlyWrong && !ca.anyWrong) continue;
      const std::string line =
          options.json ? jsonLine(ca, impls, results, options.oracle) : textLine(ca, impls, options.oracle);
      std::fputs(line.c_str(), stdout);
      std::fputc('\n', stdout);
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - last > std::chrono::seconds(3)) {
      std::fprintf(stderr, "collide: %zu / %zu cases, %llu wrong so far\n", end, n,
                   static_cast<unsigned long long>(results.stats.wrongCases));
      last = now;
    }
  }
}

/// Per implementation, the cases where it alone is wrong, into the stats (counted, the first listed).
void countOnlyWrong(Results& results, std::size_t firstIndex) {
  const std::size_t m = results.wrong.size(), n = m ? results.wrong[0].size() : 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t count = 0, who = 0;
    for (std::size_t k = 0; k < m; ++k) {
      if (results.wrong[k][i]) {
        ++count;
        who = k;
      }
    }
    if (count != 1) continue;
    ImplStats& s = results.stats.impls[who];
    ++s.onlyWrong;
    if (s.onlyWrongCases.size() < Stats::kListed) s.onlyWrongCases.push_back(firstIndex + i);
  }
}

/// The shrunk case of every wrong answer (a hang excepted) of every implementation, each a case
/// line with "impl", "answer" and "source_index" added; identical shrunk cases once.
std::vector<std::string> shrinkWrong(const std::vector<Case>& cases, const Impls& impls,
                                     const std::vector<std::string>& specs, const Results& results,
                                     std::size_t firstIndex) {
  std::vector<std::string> lines;
  std::set<std::string> seen;
  for (std::size_t k = 0; k < impls.size(); ++k) {
    Implementation& impl = *impls[k];
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const Outcome original = results.outcomes[k][i];
      // Hangs are reported, not shrunk (every check would wait for the watchdog).
      if (!results.wrong[k][i] || original == Outcome::Hung) continue;
      // "Fails the same way": the same wrong verdict, still outside the band, by the exact oracle;
      // or the same failure (a crash or a garbage answer) again.
      const fw::differential::StillFails stillFails = [&](const Case& c) {
        if (impl.answer(c).outcome != original) return false;
        if (!isVerdict(original)) return true;
        const oracle::cgal::Verdict v = oracle::cgal::judge(c.a, c.b);
        return !v.inBand && v.collides != (original == Outcome::Collides);
      };
      const fw::differential::ShrinkResult r = fw::differential::shrinkCase(cases[i], stillFails);
      reportShrink(firstIndex + i, impl.name(), fw::differential::outcomeName(original), cases[i], r);
      const JsonValue extra = {{"impl", impl.name()},
                               {"impl_spec", specs[k]},
                               {"answer", fw::differential::outcomeName(original)},
                               {"source_index", firstIndex + i}};
      // Identical shrunk cases (the same bug reached from several cases) are written once.
      if (seen.insert(fw::cases::formatCase(r.shrunk)).second) lines.push_back(caseLine(r.shrunk, extra));
    }
  }
  return lines;
}

/// The per-implementation lines ("NAME: W wrong, F failed, U unsupported"; with one implementation
/// only when it failed on or did not support a case) and "N cases, M wrong, K in band".
void printSummary(const Stats& stats) {
  const auto n = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
  if (stats.impls.size() > 1) {
    for (const ImplStats& s : stats.impls) {
      std::printf("%s: %llu wrong, %llu failed, %llu unsupported\n", s.name.c_str(), n(s.total.wrong()),
                  n(s.total.failed), n(s.total.unsupported));
    }
  } else if (stats.impls[0].total.failed || stats.impls[0].total.unsupported) {
    std::printf("%s: %llu failed, %llu unsupported\n", stats.impls[0].name.c_str(), n(stats.impls[0].total.failed),
                n(stats.impls[0].total.unsupported));
  }
  std::printf("%llu cases, %llu wrong, %llu in band\n", n(stats.cases), n(stats.wrongCases), n(stats.inBand));
}

/// --check-regressions: every case whose "impl" names one of the implementations must still be wrong
/// for it, and every case right for robust when it runs; false when one is not (each reported).
bool regressionsHold(const std::vector<Case>& cases, const Impls& impls, const Results& results,
                     std::size_t firstIndex) {
  std::size_t checked = 0, broken = 0;
  for (std::size_t k = 0; k < impls.size(); ++k) {
    const bool robust = impls[k]->name() == "robust";
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const bool expectWrong = cases[i].impl == impls[k]->name();
      if (!expectWrong && !robust) continue;
      ++checked;
      if ((results.wrong[k][i] != 0) == expectWrong) continue;
      ++broken;
      std::fprintf(stderr, "collide: case %zu: %s is %s\n", firstIndex + i, impls[k]->name().c_str(),
                   expectWrong ? "no longer wrong on it (fixed? remove the line or move it)" : "wrong on it");
    }
  }
  std::printf("regressions: %zu expectations, %zu hold, %zu do not\n", checked, checked - broken, broken);
  return broken == 0;
}

}  // namespace

void writeShrunk(const std::vector<std::string>& lines, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw UsageError("--shrink: cannot write " + path);
  for (const auto& l : lines) out << l << '\n';
  std::fprintf(stderr, "collide: %zu shrunk cases written to %s\n", lines.size(), path.c_str());
}

void appendRegressions(const std::vector<std::string>& lines, const std::string& path) {
  std::set<std::string> present;
  {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      try {
        present.insert(fw::cases::formatCase(fw::cases::parseCase(line)));
      } catch (const std::exception&) {
      }
    }
  }
  std::ofstream out(path, std::ios::app);
  if (!out) throw UsageError("--regress: cannot write " + path);
  std::size_t added = 0;
  for (const auto& l : lines) {
    if (present.insert(fw::cases::formatCase(fw::cases::parseCase(l))).second) {
      out << l << '\n';
      ++added;
    }
  }
  std::fprintf(stderr, "collide: %zu new regression cases appended to %s\n", added, path.c_str());
}

int runDifferential(const std::vector<Case>& cases, const DifferentialOptions& options) {
  const Impls impls = makeImpls(options.impls, options.pluginTimeout);
  Results results(impls, cases.size());
  runCases(cases, impls, options, results);
  countOnlyWrong(results, options.firstIndex);
  if (options.stats) printStats(results.stats);
  if (options.statsJson) writeStatsJson(results.stats, *options.statsJson);
  if (options.shrink || options.regress) {
    const std::vector<std::string> lines = shrinkWrong(cases, impls, options.impls, results, options.firstIndex);
    if (options.shrink) writeShrunk(lines, *options.shrink);
    if (options.regress) appendRegressions(lines, *options.regress);
  }
  printSummary(results.stats);
  if (options.checkRegressions)
    return regressionsHold(cases, impls, results, options.firstIndex) ? kExitOk : kExitCheckFailed;
  return results.stats.wrongCases > 0 || results.stats.failedCases > 0 ? kExitCheckFailed : kExitOk;
}

}  // namespace testbed
