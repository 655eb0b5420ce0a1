// `testbed collide --contacts` (see collide_contacts.hpp): each case's contact from the
// implementation (robust's fw::collision::contact or a plug-in's testbed_contact), answered at the
// case's scale and brought back to unit scale (the scale rule of docs/collision.md), printed, judged
// by oracle::cgal::judgeContact, and its wrong cases shrunk.
#include "collide_contacts.hpp"

#include "command.hpp"
#include "contact_stats.hpp"
#include "differential.hpp"
#include "fw/cases/exact_scale.hpp"
#include "fw/collision/contact.hpp"
#include "fw/differential/shrink.hpp"
#include "oracle/cgal/contact.hpp"
#include "oracle/cgal/manifold.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <string>

namespace testbed {
namespace {

using fw::cases::Case;
using fw::collision::Contact;
using fw::differential::ContactAnswer;
using fw::differential::Outcome;

/// A number for a result line: 17 significant digits, JSON null (or "inf") when not finite.
std::string number(double x, bool json) {
  if (!std::isfinite(x)) return json ? "null" : "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string vec(const glm::dvec3& v, bool json) {
  const std::string inner =
      number(v.x, json) + (json ? ", " : ",") + number(v.y, json) + (json ? ", " : ",") + number(v.z, json);
  return json ? "[" + inner + "]" : inner;
}

/// robust's manifold of a case and, with --oracle, its judgement (a result line's manifold part).
struct ManifoldPart {
  fw::collision::Manifold manifold;
  std::optional<oracle::cgal::ManifoldJudgement> judged;
};

/// One result line: the contact, the oracle's judgement (j, when judged) and the manifold (m, with --manifold).
std::string resultLine(std::size_t index, const Contact& c, const oracle::cgal::ContactJudgement* j,
                       const ManifoldPart* m, bool json) {
  std::string line;
  const auto field = [&](const std::string& key, const std::string& value) {
    line += json ? ", \"" + key + "\": " + value : " " + key + "=" + value;
  };
  line = json ? "{\"index\": " + std::to_string(index) + ", \"collides\": " + (c.overlap ? "true" : "false")
              : std::to_string(index) + (c.overlap ? " collides" : " separate");
  if (c.overlap) {
    field("depth", number(c.depth, json));
    field("normal", vec(c.normal, json));
  } else {
    field("distance", number(c.distance, json));
  }
  field("point_a", vec(c.pointA, json));
  field("point_b", vec(c.pointB, json));
  if (m != nullptr) {
    std::string points;
    for (int i = 0; i < m->manifold.count; ++i) {
      const fw::collision::ManifoldPoint& q = m->manifold.points[static_cast<std::size_t>(i)];
      if (!json) {
        const std::string at = "m" + std::to_string(i);
        points += " " + at + "_a=" + vec(q.pointA, false) + " " + at + "_b=" + vec(q.pointB, false) + " " + at +
                  "_depth=" + number(q.depth, false) + " " + at + "_feature=" + std::to_string(q.feature);
        continue;
      }
      points += std::string(i ? ", " : "") + "{\"point_a\": " + vec(q.pointA, true) +
                ", \"point_b\": " + vec(q.pointB, true) + ", \"depth\": " + number(q.depth, true) +
                ", \"feature\": " + std::to_string(q.feature) + "}";
    }
    if (json) {
      field("manifold", "[" + points + "]");
    } else {
      field("manifold", std::to_string(m->manifold.count));
      line += points;
    }
    if (m->judged) {
      field("manifold_excess", number(m->judged->worst, json));
      if (m->judged->wrong) field("manifold_rule", json ? "\"" + m->judged->rule + "\"" : m->judged->rule);
    }
  }
  const bool wrong = (j && j->wrong) || (m && m->judged && m->judged->wrong);
  if (j != nullptr) {
    const char* verdict = j->exact.verdict.collides ? "collides" : "separate";
    if (json) {
      field("oracle", j->exact.verdict.collides ? "true" : "false");
      field("in_band", j->exact.verdict.inBand ? "true" : "false");
      field("oracle_separation", number(j->exact.separation, true));
      field("separation_error", number(j->separationError, true));
      field("normal_excess", number(j->normalExcess, true));
      field("wrong", wrong ? "true" : "false");
    } else {
      field("oracle", verdict);
      field("separation_error", number(j->separationError, false));
      field("normal_excess", number(j->normalExcess, false));
      if (j->exact.verdict.inBand) line += " in-band";
      if (wrong) line += " WRONG";
    }
  }
  return json ? line + "}" : line;
}

/// The rule of the contact band (docs/collision.md, "Contacts") a wrong contact breaks first:
/// "verdict", "separation" or "normal"; "" for a right one.
std::string brokenRule(const oracle::cgal::ContactJudgement& j) {
  if (!j.wrong) return "";
  if (j.verdictWrong) return "verdict";
  const double delta = j.exact.verdict.delta;
  return j.separationError <= 2.0 * delta ? "normal" : "separation";
}

/// How a case's contact fails: its failure ("crash", "garbage"), the broken rule, with `manifold`
/// robust's manifold's broken rule ("manifold-RULE"), or "" when right (unsupported and in-band
/// answers included). `judged` / `part` receive the judgements when given.
std::string failureOf(const Case& c, const ContactAnswer& a, bool manifold,
                      oracle::cgal::ContactJudgement* judged = nullptr, ManifoldPart* part = nullptr) {
  if (fw::differential::isFailure(a.answer.outcome)) return fw::differential::outcomeName(a.answer.outcome);
  if (a.answer.outcome == Outcome::Unsupported) return "";
  const oracle::cgal::ContactJudgement j = oracle::cgal::judgeContact(c.a, c.b, a.contact);
  if (judged) *judged = j;
  std::string rule = brokenRule(j);
  if (!manifold) return rule;
  ManifoldPart m{fw::cases::manifoldAtScale(c), std::nullopt};
  m.judged = oracle::cgal::judgeManifold(c.a, c.b, m.manifold, j.exact.verdict.delta);
  if (rule.empty() && m.judged->wrong) rule = "manifold-" + m.judged->rule;
  if (part) *part = std::move(m);
  return rule;
}

/// The line of a case the implementation did not answer: unsupported, or a failure.
std::string unansweredLine(std::size_t index, const fw::differential::Answer& a, bool json) {
  const char* what = fw::differential::outcomeName(a.outcome);
  const bool failed = fw::differential::isFailure(a.outcome);
  if (!json) return std::to_string(index) + (failed ? std::string(" FAILED(") + what + ") WRONG" : " unsupported");
  nlohmann::ordered_json line = {{"index", index}, {"collides", nullptr}, {"outcome", what}};
  if (failed) line["detail"] = a.detail;
  line["wrong"] = failed;
  return line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

/// Every wrong case (a hang excepted) shrunk to a smaller case whose contact fails the same way,
/// each a case line with "impl", "impl_spec", "answer" ("contact"), "contact_rule" and "source_index".
std::vector<std::string> shrinkWrong(const std::vector<Case>& cases, const std::vector<std::string>& failures,
                                     fw::differential::Implementation& impl, const ContactOptions& options) {
  std::vector<std::string> lines;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string& failure = failures[i];
    if (failure.empty() || failure == "hang") continue;  // hangs: every check would wait for the watchdog
    const fw::differential::StillFails stillFails = [&](const Case& c) {
      return failureOf(c, impl.contact(c), options.manifold) == failure;
    };
    const fw::differential::ShrinkResult r = fw::differential::shrinkCase(cases[i], stillFails, {4000});
    reportShrink(options.firstIndex + i, impl.name(), "a contact wrong by " + failure, cases[i], r);
    const nlohmann::ordered_json extra = {{"impl", impl.name()},
                                          {"impl_spec", options.impl},
                                          {"answer", "contact"},
                                          {"contact_rule", failure},
                                          {"source_index", options.firstIndex + i}};
    if (seen.insert(fw::cases::formatCase(r.shrunk)).second) lines.push_back(caseLine(r.shrunk, extra));
  }
  return lines;
}

}  // namespace

int runContacts(const std::vector<Case>& cases, const ContactOptions& options) {
  Impls impls = makeImpls({options.impl}, options.pluginTimeout);
  fw::differential::Implementation& impl = *impls.front();
  if (!impl.hasContacts())
    throw UsageError("--contacts --impl " + options.impl + ": " + impl.name() +
                     " answers no contacts (robust does, and a plug-in exporting testbed_contact, ABI 2)");
  ContactStats stats;
  stats.impl = impl.name();
  stats.cases = cases.size();
  std::vector<std::string> failures(cases.size());
  const std::vector<ContactAnswer> answers = impl.contactsAll(cases);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& k = cases[i];
    const ContactAnswer& a = answers[i];
    const std::size_t index = options.firstIndex + i;
    if (a.answer.outcome == Outcome::Unsupported || fw::differential::isFailure(a.answer.outcome)) {
      const bool bad = a.answer.outcome != Outcome::Unsupported;
      ++(bad ? stats.failed : stats.unsupported);
      if (bad) {
        failures[i] = fw::differential::outcomeName(a.answer.outcome);
        ++stats.wrong;
        std::fprintf(stderr, "testbed collide: %s failed on case %zu: %s (%s). The case:\n%s\n", impl.name().c_str(),
                     index, failures[i].c_str(), a.answer.detail.c_str(), fw::cases::formatCase(k).c_str());
      }
      if (!options.onlyWrong || bad) std::printf("%s\n", unansweredLine(index, a.answer, options.json).c_str());
      continue;
    }
    if (!options.oracle) {
      std::optional<ManifoldPart> m;
      if (options.manifold) m = ManifoldPart{fw::cases::manifoldAtScale(k), std::nullopt};
      std::printf("%s\n", resultLine(index, a.contact, nullptr, m ? &*m : nullptr, options.json).c_str());
      continue;
    }
    oracle::cgal::ContactJudgement j;
    ManifoldPart m;
    failures[i] = failureOf(k, a, options.manifold, &j, &m);
    stats.wrong += j.wrong ? 1 : 0;
    stats.inBand += j.exact.verdict.inBand ? 1 : 0;
    stats.byPair[fw::cases::pairName(k)].add(j);
    stats.byFamily[k.family.empty() ? "(none)" : k.family].add(j);
    if (options.manifold) stats.addManifold(fw::cases::pairName(k), k.family, *m.judged, j.wrong);
    const bool wrong = !failures[i].empty();
    if (!options.onlyWrong || wrong)
      std::printf("%s\n", resultLine(index, a.contact, &j, options.manifold ? &m : nullptr, options.json).c_str());
  }
  if (options.stats) printContactStats(stats);
  if (options.statsJson) writeContactStatsJson(stats, *options.statsJson);
  if (options.shrink || options.regress) {
    const std::vector<std::string> lines = shrinkWrong(cases, failures, impl, options);
    if (options.shrink) writeShrunk(lines, *options.shrink);
    if (options.regress) appendRegressions(lines, *options.regress);
  }
  const auto count = [](std::uint64_t n) { return static_cast<unsigned long long>(n); };
  if (stats.failed || stats.unsupported)
    std::printf("%s: %llu failed, %llu unsupported\n", impl.name().c_str(), count(stats.failed),
                count(stats.unsupported));
  std::printf("%llu cases, %llu wrong, %llu in band\n", count(stats.cases), count(stats.wrong), count(stats.inBand));
  return stats.wrong > 0 ? kExitCheckFailed : kExitOk;
}

}  // namespace testbed
