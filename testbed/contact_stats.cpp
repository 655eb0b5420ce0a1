// The counters of a contacts run (contact_stats.hpp): JSON both ways, merging and the tables.
#include "contact_stats.hpp"

#include "command.hpp"
#include "oracle/cgal/contact.hpp"
#include "oracle/cgal/manifold.hpp"
#include "stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace testbed {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kKind = "contacts";

/// j[key] as an error in band units (a number >= 0); UsageError naming `path` otherwise.
double errorAt(const nlohmann::json& j, const char* key, const std::string& path) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number() || !(it->get<double>() >= 0.0))
    throw UsageError(path + "/" + key + ": expected an error in band units (a number >= 0)");
  return it->get<double>();
}

Json groupJson(const std::map<std::string, ContactErrors>& groups) {
  Json j = Json::object();
  for (const auto& [name, e] : groups)
    j[name] = {{"cases", e.cases},
               {"wrong", e.wrong},
               {"separation_error", e.separation},
               {"normal_excess", e.normal},
               {"manifold_excess", e.manifold}};
  return j;
}

std::map<std::string, ContactErrors> groupFrom(const nlohmann::json& j, const char* key, const std::string& path) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_object()) throw UsageError(path + "/" + key + ": expected an object");
  std::map<std::string, ContactErrors> out;
  for (const auto& [name, g] : it->items()) {
    const std::string at = path + "/" + key + "/" + name;
    if (!g.is_object()) throw UsageError(at + ": expected an object of counts and errors");
    out[name] = {countAt(g, "cases", at), countAt(g, "wrong", at), errorAt(g, "separation_error", at),
                 errorAt(g, "normal_excess", at), errorAt(g, "manifold_excess", at)};
  }
  return out;
}

void printGroups(const char* title, const std::map<std::string, ContactErrors>& groups, bool manifolds) {
  std::printf("%-24s %8s %8s %16s %16s%s\n", title, "cases", "wrong", "depth err/delta", "normal err/delta",
              manifolds ? "   manifold/delta" : "");
  for (const auto& [name, e] : groups) {
    std::printf("%-24s %8llu %8llu %16.3g %16.3g", name.c_str(), static_cast<unsigned long long>(e.cases),
                static_cast<unsigned long long>(e.wrong), e.separation, e.normal);
    if (manifolds) std::printf(" %16.3g", e.manifold);
    std::printf("\n");
  }
}

}  // namespace

void ContactErrors::add(const oracle::cgal::ContactJudgement& j) {
  ++cases;
  wrong += j.wrong ? 1 : 0;
  const double delta = j.exact.verdict.delta;
  if (std::isfinite(j.separationError)) separation = std::max(separation, std::abs(j.separationError) / delta);
  if (std::isfinite(j.normalExcess)) normal = std::max(normal, j.normalExcess / delta);
}

void ContactErrors::merge(const ContactErrors& other) {
  cases += other.cases;
  wrong += other.wrong;
  separation = std::max(separation, other.separation);
  normal = std::max(normal, other.normal);
  manifold = std::max(manifold, other.manifold);
}

void ContactStats::addManifold(const std::string& pair, const std::string& family,
                               const oracle::cgal::ManifoldJudgement& j, bool contactWrong) {
  ++manifolds;
  manifoldWrong += j.wrong ? 1 : 0;
  unjudgedPoints += static_cast<std::uint64_t>(j.unjudgedPoints);
  const bool newlyWrong = j.wrong && !contactWrong;
  wrong += newlyWrong ? 1 : 0;
  for (ContactErrors* e : {&byPair[pair], &byFamily[family.empty() ? "(none)" : family]}) {
    e->wrong += newlyWrong ? 1 : 0;
    e->manifold = std::max(e->manifold, j.worst);
  }
}

bool isContactStats(const nlohmann::json& j) { return j.is_object() && j.contains("kind") && j["kind"] == kKind; }

nlohmann::ordered_json contactStatsToJson(const ContactStats& s) {
  return {{"kind", kKind},
          {"impl", s.impl},
          {"cases", s.cases},
          {"wrong", s.wrong},
          {"in_band", s.inBand},
          {"failed", s.failed},
          {"unsupported", s.unsupported},
          {"manifolds", s.manifolds},
          {"manifold_wrong", s.manifoldWrong},
          {"unjudged_points", s.unjudgedPoints},
          {"by_pair", groupJson(s.byPair)},
          {"by_family", groupJson(s.byFamily)}};
}

ContactStats contactStatsFromJson(const nlohmann::json& j, const std::string& source) {
  const std::string at = source + ": ";
  if (!isContactStats(j))
    throw UsageError(at + "/kind: expected \"contacts\" (the file `collide --contacts --stats-json` writes)");
  if (!j.contains("impl") || !j["impl"].is_string()) throw UsageError(at + "/impl: expected the implementation's name");
  ContactStats s;
  s.impl = j["impl"].get<std::string>();
  s.cases = countAt(j, "cases", at);
  s.wrong = countAt(j, "wrong", at);
  s.inBand = countAt(j, "in_band", at);
  s.failed = countAt(j, "failed", at);
  s.unsupported = countAt(j, "unsupported", at);
  s.manifolds = countAt(j, "manifolds", at);
  s.manifoldWrong = countAt(j, "manifold_wrong", at);
  s.unjudgedPoints = countAt(j, "unjudged_points", at);
  s.byPair = groupFrom(j, "by_pair", at);
  s.byFamily = groupFrom(j, "by_family", at);
  return s;
}

void mergeContactStats(ContactStats& into, const ContactStats& from, const std::string& source) {
  if (into.impl.empty() && into.cases == 0) {
    into = from;
    return;
  }
  if (into.impl != from.impl)
    throw UsageError(source + ": /impl: judged " + from.impl + ", the files before it " + into.impl);
  into.cases += from.cases;
  into.wrong += from.wrong;
  into.inBand += from.inBand;
  into.failed += from.failed;
  into.unsupported += from.unsupported;
  into.manifolds += from.manifolds;
  into.manifoldWrong += from.manifoldWrong;
  into.unjudgedPoints += from.unjudgedPoints;
  for (const auto& [name, e] : from.byPair) into.byPair[name].merge(e);
  for (const auto& [name, e] : from.byFamily) into.byFamily[name].merge(e);
}

void printContactStats(const ContactStats& stats) {
  const bool manifolds = stats.manifolds > 0;
  printGroups("pair", stats.byPair, manifolds);
  printGroups("family", stats.byFamily, manifolds);
  if (manifolds)
    std::printf("manifolds: %llu judged, %llu wrong, %llu points the surface rule left unjudged\n",
                static_cast<unsigned long long>(stats.manifolds), static_cast<unsigned long long>(stats.manifoldWrong),
                static_cast<unsigned long long>(stats.unjudgedPoints));
}

void writeContactStatsJson(const ContactStats& stats, const std::string& path) {
  writeStatsFile(contactStatsToJson(stats), path);
}

}  // namespace testbed
