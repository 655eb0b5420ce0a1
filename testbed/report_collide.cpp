// The report's collision section: what `testbed collide --generate N --seed S` then `collide --impl
// robust --impl legacy [--impl plugin:...] --oracle cgal --stats --shrink` does, in process: every
// implementation on every generated case against the exact oracle (oracle::cgal::judge); wrong
// answers outside the band of docs/collision.md by pair type and by family; and the worst failures
// of each implementation (a crash or garbage answer first, then one wrong case per pair type), each
// shrunk by fw::differential::shrinkCase, written to DIR/cases/ and drawn as a wireframe
// (report_wireframe.cpp) with the command that reproduces it.
//
// robust and every plug-in must be right (0 wrong, 0 failed). legacy is the course's algorithm, wrong
// by design on some cases (docs/collision.md): its check fails only when it crashes or gets worse
// than a known bound, and its wrong cases show as "known".
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "fw/base/error.hpp"
#include "fw/cases/cases.hpp"
#include "fw/differential/implementation.hpp"
#include "fw/differential/shrink.hpp"
#include "fw/plugin/plugin_implementation.hpp"
#include "oracle/cgal/oracle.hpp"
#include "report_model.hpp"
#include "report_wireframe.hpp"

namespace testbed::report {
namespace {

using fw::cases::Case;
using fw::differential::Answer;
using fw::differential::Outcome;

/// legacy's wrong share above which its check fails: the README's table has 191 wrong in 100000
/// cases (0.2%) at seed 2024; ten times that is a regression, not noise.
constexpr double kLegacyWrongShareBound = 0.02;
/// Failures shown and shrunk per implementation.
constexpr std::size_t kShownFailures = 4;

/// Generated cases: --cases, else 20000 (2000 with --quick).
std::size_t caseCount(const Settings& s) { return s.cases.value_or(s.quick ? 2000 : 20000); }

bool isVerdict(Outcome o) { return o == Outcome::Collides || o == Outcome::Separate; }

/// Wrong by the oracle: a failure, or a verdict that differs outside the band.
bool isWrong(const Answer& a, const oracle::cgal::Verdict& v) {
  if (fw::differential::isFailure(a.outcome)) return true;
  return isVerdict(a.outcome) && (a.outcome == Outcome::Collides) != v.collides && !v.inBand;
}

/// What one implementation did over every case.
struct ImplRun {
  std::unique_ptr<fw::differential::Implementation> impl;
  std::string spec;
  std::vector<Answer> answers;
  std::vector<std::size_t> wrongCases;
  std::size_t failed = 0, unsupported = 0;
  std::map<std::string, std::size_t> wrongByPair, wrongByFamily;
};

/// The cases to shrink and show: failures (crash, garbage) first, then the first wrong case of each
/// pair type; hangs are reported, not shrunk (every check would wait for the watchdog).
std::vector<std::size_t> shownFailures(const ImplRun& run, const std::vector<Case>& cases) {
  std::vector<std::size_t> shown;
  std::set<std::string> pairs;
  for (const std::size_t i : run.wrongCases)
    if (fw::differential::isFailure(run.answers[i].outcome) && run.answers[i].outcome != Outcome::Hung &&
        shown.size() < kShownFailures)
      shown.push_back(i);
  for (const std::size_t i : run.wrongCases) {
    if (shown.size() >= kShownFailures) break;
    if (isVerdict(run.answers[i].outcome) && pairs.insert(fw::cases::pairName(cases[i])).second) shown.push_back(i);
  }
  return shown;
}

/// The shrunk form of wrong case `i` of `run`, written to DIR/cases/, as a card.
Card failureCard(ImplRun& run, const Case& original, std::size_t i, const Settings& settings, Status status) {
  const Outcome outcome = run.answers[i].outcome;
  const fw::differential::StillFails stillFails = [&](const Case& c) {
    if (run.impl->answer(c).outcome != outcome) return false;
    if (!isVerdict(outcome)) return true;
    const oracle::cgal::Verdict v = oracle::cgal::judge(c.a, c.b);
    return !v.inBand && v.collides != (outcome == Outcome::Collides);
  };
  fw::differential::ShrinkOptions options;
  options.maxChecks = settings.quick ? 600 : 3000;
  const fw::differential::ShrinkResult shrunk = fw::differential::shrinkCase(original, stillFails, options);
  const std::string name = run.impl->name();
  std::string fileName = name + "-" + std::to_string(i) + ".jsonl";
  std::replace_if(
      fileName.begin(), fileName.end(), [](char c) { return !std::isalnum(c) && c != '-' && c != '.'; }, '_');
  const std::filesystem::path file = settings.out / "cases" / fileName;
  std::filesystem::create_directories(file.parent_path());
  std::ofstream(file) << fw::cases::formatCase(shrunk.shrunk) << '\n';
  const fw::differential::CaseSize before = fw::differential::measure(original),
                                   after = fw::differential::measure(shrunk.shrunk);
  Card card;
  card.id = "collide/" + name + "/case-" + std::to_string(i);
  card.title = name + " on case " + std::to_string(i) + " (" + fw::cases::pairName(original) + ", " +
               (original.family.empty() ? "no family" : original.family) + ")";
  card.status = status;
  card.badness = isVerdict(outcome) ? 1.0 : 2.0;
  const oracle::cgal::Verdict truth = oracle::cgal::judge(shrunk.shrunk.a, shrunk.shrunk.b);
  card.summary = std::string("answers ") + fw::differential::outcomeName(outcome) + ", the exact oracle says " +
                 (truth.collides ? "collides" : "separate") + "; shrunk from " + std::to_string(before.shapes) +
                 " shapes, " + std::to_string(before.nontrivialNumbers) + " numbers to " +
                 std::to_string(after.shapes) + " shapes, " + std::to_string(after.nontrivialNumbers) + " numbers";
  card.command = settings.testbed.string() + " collide --cases " + shellQuote(file.string()) + " --impl " +
                 shellQuote(run.spec) + " --oracle cgal";
  card.facts = {{"shrunk case", fw::cases::formatCase(shrunk.shrunk)}, {"file", file.string()}};
  card.svg = wireframeSvg(shrunk.shrunk.a, shrunk.shrunk.b);
  card.metrics = {{"impl", name}, {"source_index", i}, {"answer", fw::differential::outcomeName(outcome)}};
  return card;
}

/// The table of wrong answers by `key` (pair type or family) per implementation.
Table wrongTable(const std::string& title, const std::map<std::string, std::size_t>& totals,
                 const std::vector<ImplRun>& runs, std::map<std::string, std::size_t> ImplRun::*member) {
  Table table{title, {title.substr(title.rfind(' ') + 1) + " (cases)"}, {}, ""};
  for (const ImplRun& r : runs) table.header.push_back(r.impl->name());
  for (const auto& [key, total] : totals) {
    std::vector<Cell> row{{key + " (" + std::to_string(total) + ")", "", ""}};
    for (const ImplRun& r : runs) {
      const auto it = (r.*member).find(key);
      const std::size_t n = it == (r.*member).end() ? 0 : it->second;
      row.push_back({std::to_string(n), n ? "bad" : "dim", ""});
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

/// The check of one implementation, as a card.
Card implCard(const ImplRun& r, std::size_t n, std::size_t inBand, bool legacy, const Settings& settings,
              const std::filesystem::path& casesFile) {
  Card card;
  const std::size_t wrong = r.wrongCases.size();
  const double share = n ? static_cast<double>(wrong) / static_cast<double>(n) : 0.0;
  const bool ok = legacy ? r.failed == 0 && share <= kLegacyWrongShareBound : wrong == 0 && r.failed == 0;
  card.id = "collide/" + r.impl->name();
  card.title = r.impl->name() + " against the exact oracle";
  card.status = ok ? Status::Pass : Status::Fail;
  card.badness = share + static_cast<double>(r.failed);
  card.summary = std::to_string(wrong) + " wrong of " + std::to_string(n) + " cases outside the band (" +
                 std::to_string(inBand) + " in band, where any answer is accepted), " + std::to_string(r.failed) +
                 " failed, " + std::to_string(r.unsupported) + " unsupported" +
                 (legacy ? "; legacy may be wrong on up to " + number(100 * kLegacyWrongShareBound) +
                               "% (the course's algorithms, docs/collision.md)"
                         : "");
  card.command = settings.testbed.string() + " collide --cases " + shellQuote(casesFile.string()) + " --impl " +
                 shellQuote(r.spec) + " --oracle cgal --stats";
  card.metrics = {{"cases", n}, {"wrong", wrong}, {"failed", r.failed}, {"unsupported", r.unsupported}};
  return card;
}

/// Answers every case with `run`'s implementation, in blocks (plug-ins batch them), with progress.
void answerAll(ImplRun& run, const std::vector<Case>& cases, Progress& progress) {
  constexpr std::size_t kBlock = 2048;
  for (std::size_t begin = 0; begin < cases.size(); begin += kBlock) {
    const std::size_t end = std::min(cases.size(), begin + kBlock);
    const std::vector<Answer> block = run.impl->answerAll(std::span<const Case>(cases.data() + begin, end - begin));
    run.answers.insert(run.answers.end(), block.begin(), block.end());
    progress.step("collide " + run.impl->name());
  }
}

Section runCollide(const Settings& settings, Progress& progress) {
  Section section;
  const std::size_t n = caseCount(settings);
  fw::cases::RandomSource draw(settings.seed);
  const int families = static_cast<int>(fw::cases::familyNames().size());
  std::vector<Case> cases;
  for (std::size_t i = 0; i < n; ++i) cases.push_back(fw::cases::generateCase(draw, static_cast<int>(i % families)));
  const std::filesystem::path casesFile = settings.out / "cases" / "generated.jsonl";
  std::filesystem::create_directories(casesFile.parent_path());
  {
    std::ofstream out(casesFile);
    for (const Case& c : cases) out << fw::cases::formatCase(c) << '\n';
  }
  section.note = std::to_string(n) + " generated cases (testbed collide --generate " + std::to_string(n) + " --seed " +
                 std::to_string(settings.seed) + ", the families in turn" +
                 (settings.quick ? "; --quick: the full report runs 20000" : "") +
                 "), each judged by the exact oracle (CGAL); wrong = a verdict that differs outside the band";

  std::vector<ImplRun> runs;
  std::vector<std::string> specs{"robust", "legacy"};
  for (const std::string& spec : settings.impls)  // robust and legacy run anyway: once each
    if (std::find(specs.begin(), specs.end(), spec) == specs.end()) specs.push_back(spec);
  for (const std::string& spec : specs) {
    ImplRun r;
    r.spec = spec;
    try {
      r.impl = fw::plugin::makeImplementation(spec, {std::chrono::milliseconds(2000), 64});
    } catch (const fw::Error& e) {
      throw fw::Error(std::string("--impl ") + spec + ": " + e.what());
    }
    answerAll(r, cases, progress);
    runs.push_back(std::move(r));
  }
  std::map<std::string, std::size_t> totalByPair, totalByFamily;
  std::size_t inBand = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const oracle::cgal::Verdict v = oracle::cgal::judge(cases[i].a, cases[i].b);
    const std::string pair = fw::cases::pairName(cases[i]), family = cases[i].family;
    ++totalByPair[pair];
    ++totalByFamily[family];
    inBand += v.inBand;
    for (ImplRun& r : runs) {
      const Answer& a = r.answers[i];
      r.unsupported += a.outcome == Outcome::Unsupported;
      r.failed += fw::differential::isFailure(a.outcome);
      if (!isWrong(a, v)) continue;
      r.wrongCases.push_back(i);
      ++r.wrongByPair[pair];
      ++r.wrongByFamily[family];
    }
    if (i % 1000 == 999) progress.step("collide oracle");
  }
  section.tables.push_back(wrongTable("Wrong answers by pair type", totalByPair, runs, &ImplRun::wrongByPair));
  section.tables.push_back(wrongTable("Wrong answers by family", totalByFamily, runs, &ImplRun::wrongByFamily));
  for (ImplRun& r : runs) {
    const bool legacy = r.spec == "legacy";
    section.cards.push_back(implCard(r, n, inBand, legacy, settings, casesFile));
    for (const std::size_t i : shownFailures(r, cases))
      section.cards.push_back(failureCard(r, cases[i], i, settings, legacy ? Status::Known : Status::Fail));
    progress.step("collide shrink " + r.impl->name());
  }
  return section;
}

}  // namespace

SectionRunner collideSection() {
  return {"collide", "Collision: every implementation against the exact oracle",
          [](const Settings& s) {
            const std::size_t n = caseCount(s), impls = 2 + s.impls.size();
            return impls * ((n + 2047) / 2048 + 1) + n / 1000;
          },
          &runCollide};
}

}  // namespace testbed::report
