// `testbed collide --contacts` (see collide_contacts.hpp): each case's contact from
// fw::collision::contact, answered at the case's scale and brought back to unit scale (the scale
// rule of docs/collision.md), printed, and judged by oracle::cgal::judgeContact.
#include "collide_contacts.hpp"

#include "command.hpp"
#include "fw/cases/exact_scale.hpp"
#include "fw/collision/contact.hpp"
#include "oracle/cgal/contact.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

namespace testbed {
namespace {

using fw::cases::Case;
using fw::collision::Contact;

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

/// The largest errors of one group of cases (a pair type or a family), in band units.
struct ErrorStats {
  std::size_t cases = 0, wrong = 0;
  double separation = 0.0, normal = 0.0;  // the largest error / delta
  void add(const oracle::cgal::ContactJudgement& j) {
    ++cases;
    wrong += j.wrong ? 1 : 0;
    const double delta = j.exact.verdict.delta;
    if (std::isfinite(j.separationError)) separation = std::max(separation, j.separationError / delta);
    if (std::isfinite(j.normalExcess)) normal = std::max(normal, j.normalExcess / delta);
  }
};

void printStats(const char* title, const std::map<std::string, ErrorStats>& groups) {
  std::printf("%-24s %8s %8s %16s %16s\n", title, "cases", "wrong", "depth err/delta", "normal err/delta");
  for (const auto& [name, s] : groups) {
    std::printf("%-24s %8zu %8zu %16.3g %16.3g\n", name.c_str(), s.cases, s.wrong, s.separation, s.normal);
  }
}

}  // namespace

int runContacts(const std::vector<Case>& cases, const ContactOptions& options) {
  std::size_t wrong = 0, inBand = 0;
  std::map<std::string, ErrorStats> byPair, byFamily;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& k = cases[i];
    const Contact c = fw::cases::contactAtScale(k);
    if (!options.oracle) {
      std::printf("%s\n", resultLine(options.firstIndex + i, c, nullptr, options.json).c_str());
      continue;
    }
    const oracle::cgal::ContactJudgement j = oracle::cgal::judgeContact(k.a, k.b, c);
    wrong += j.wrong ? 1 : 0;
    inBand += j.exact.verdict.inBand ? 1 : 0;
    byPair[fw::cases::pairName(k)].add(j);
    byFamily[k.family.empty() ? "(none)" : k.family].add(j);
    if (!options.onlyWrong || j.wrong)
      std::printf("%s\n", resultLine(options.firstIndex + i, c, &j, options.json).c_str());
  }
  if (options.stats) {
    printStats("pair", byPair);
    printStats("family", byFamily);
  }
  std::printf("%zu cases, %zu wrong, %zu in band\n", cases.size(), wrong, inBand);
  return wrong > 0 ? kExitCheckFailed : kExitOk;
}

}  // namespace testbed
