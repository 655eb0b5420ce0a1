// `testbed collide --contacts` (see collide_contacts.hpp): each case's contact from the
// implementation (robust's fw::collision::contact or a plug-in's testbed_contact), answered at the
// case's scale and brought back to unit scale (the scale rule of docs/collision.md), printed, judged
// by oracle::cgal::judgeContact, and its wrong cases shrunk.
#include "collide_contacts.hpp"

#include "command.hpp"
#include "contact_stats.hpp"
#include "differential.hpp"
#include "fw/collision/contact.hpp"
#include "fw/differential/shrink.hpp"
#include "oracle/cgal/contact.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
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

/// One result line.
std::string resultLine(std::size_t index, const Contact& c, const oracle::cgal::ContactJudgement* j, bool json) {
  std::string line;
  const auto field = [&](const char* key, const std::string& value) {
    line += json ? std::string(", \"") + key + "\": " + value : std::string(" ") + key + "=" + value;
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
  if (j != nullptr) {
    const char* verdict = j->exact.verdict.collides ? "collides" : "separate";
    if (json) {
      field("oracle", j->exact.verdict.collides ? "true" : "false");
      field("in_band", j->exact.verdict.inBand ? "true" : "false");
      field("oracle_separation", number(j->exact.separation, true));
      field("separation_error", number(j->separationError, true));
      field("normal_excess", number(j->normalExcess, true));
      field("wrong", j->wrong ? "true" : "false");
    } else {
      field("oracle", verdict);
      field("separation_error", number(j->separationError, false));
      field("normal_excess", number(j->normalExcess, false));
      if (j->exact.verdict.inBand) line += " in-band";
      if (j->wrong) line += " WRONG";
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

/// How a case's contact fails: its failure ("crash", "garbage"), the broken rule, or "" when right
/// (unsupported and in-band answers included).
std::string failureOf(const Case& c, const ContactAnswer& a, oracle::cgal::ContactJudgement* judged = nullptr) {
  if (fw::differential::isFailure(a.answer.outcome)) return fw::differential::outcomeName(a.answer.outcome);
  if (a.answer.outcome == Outcome::Unsupported) return "";
  const oracle::cgal::ContactJudgement j = oracle::cgal::judgeContact(c.a, c.b, a.contact);
  if (judged) *judged = j;
  return brokenRule(j);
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
      return failureOf(c, impl.contact(c)) == failure;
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
      std::printf("%s\n", resultLine(index, a.contact, nullptr, options.json).c_str());
      continue;
    }
    oracle::cgal::ContactJudgement j;
    failures[i] = failureOf(k, a, &j);
    stats.wrong += j.wrong ? 1 : 0;
    stats.inBand += j.exact.verdict.inBand ? 1 : 0;
    stats.byPair[fw::cases::pairName(k)].add(j);
    stats.byFamily[k.family.empty() ? "(none)" : k.family].add(j);
    if (!options.onlyWrong || j.wrong) std::printf("%s\n", resultLine(index, a.contact, &j, options.json).c_str());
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
