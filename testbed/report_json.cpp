// results.json (docs/report.md, "results.json"), the --baseline comparison against an earlier one,
// and the atomic file writes of the page and the results.
#include <fstream>
#include <map>
#include <string>

#include "fw/base/error.hpp"
#include "report_model.hpp"

namespace testbed::report {
namespace {

using Json = nlohmann::json;

Json countsOf(std::size_t pass, std::size_t fail, std::size_t skipped, std::size_t known) {
  return {{"pass", pass}, {"fail", fail}, {"skipped", skipped}, {"known", known}};
}

Json tableJson(const Table& t) {
  Json rows = Json::array();
  for (const auto& row : t.rows) {
    Json cells = Json::array();
    for (const Cell& c : row) cells.push_back(c.text);
    rows.push_back(std::move(cells));
  }
  return {{"title", t.title}, {"header", t.header}, {"rows", std::move(rows)}};
}

Json plotJson(const Plot& p) {
  Json series = Json::array();
  for (const Series& s : p.series) series.push_back({{"name", s.name}, {"points", s.points}});
  return {{"title", p.title}, {"x", p.xLabel}, {"y", p.yLabel}, {"series", std::move(series)}};
}

Json sectionJson(const Section& s) {
  Json checks = Json::array();
  for (const Card& c : s.cards) {
    checks.push_back({{"id", c.id},
                      {"title", c.title},
                      {"status", statusName(c.status)},
                      {"summary", c.summary},
                      {"command", c.command},
                      {"metrics", c.metrics}});
  }
  Json tables = Json::array(), plots = Json::array();
  for (const Table& t : s.tables) tables.push_back(tableJson(t));
  for (const Plot& p : s.plots) plots.push_back(plotJson(p));
  return {{"id", s.id},
          {"title", s.title},
          {"note", s.note},
          {"error", s.error},
          {"seconds", s.seconds},
          {"counts",
           countsOf(s.count(Status::Pass), s.count(Status::Fail), s.count(Status::Skipped), s.count(Status::Known))},
          {"checks", std::move(checks)},
          {"tables", std::move(tables)},
          {"plots", std::move(plots)}};
}

/// check id -> status of a results.json's every check; throws fw::Error naming the JSON path.
std::map<std::string, std::string> checkStatuses(const Json& doc, const std::string& where) {
  std::map<std::string, std::string> out;
  if (!doc.is_object() || !doc.contains("sections") || !doc["sections"].is_array())
    throw fw::Error(where + ": /sections: expected an array (is this a testbed report's results.json?)");
  for (std::size_t i = 0; i < doc["sections"].size(); ++i) {
    const Json& checks = doc["sections"][i].value("checks", Json::array());
    for (std::size_t k = 0; k < checks.size(); ++k) {
      const Json& c = checks[k];
      if (!c.is_object() || !c.contains("id") || !c["id"].is_string() || !c.contains("status") ||
          !c["status"].is_string())
        throw fw::Error(where + ": /sections/" + std::to_string(i) + "/checks/" + std::to_string(k) +
                        ": expected an object with string \"id\" and \"status\"");
      out[c["id"].get<std::string>()] = c["status"].get<std::string>();
    }
  }
  return out;
}

}  // namespace

Json toJson(const Report& report) {
  const Environment& e = report.environment;
  const Totals t = totals(report);
  Json sections = Json::array();
  for (const Section& s : report.sections) sections.push_back(sectionJson(s));
  Json doc = {{"format", "testbed-report 1"},
              {"command", report.command},
              {"finished", report.finished},
              {"quick", report.quick},
              {"seconds", report.seconds},
              {"verdict", t.fail == 0 && t.errors == 0 ? "pass" : "fail"},
              {"counts", countsOf(t.pass, t.fail, t.skipped, t.known)},
              {"environment",
               {{"device", e.device},
                {"driver", e.driver},
                {"cpu", e.cpu},
                {"cores", e.cores},
                {"load_average", e.loadAverage},
                {"host", e.host},
                {"commit", e.commit},
                {"dirty", e.dirty},
                {"build_type", e.buildType},
                {"started", e.started}}},
              {"pending", report.pending},
              {"sections", std::move(sections)}};
  if (report.baseline) {
    const BaselineDiff& b = *report.baseline;
    doc["baseline"] = {
        {"file", b.file}, {"regressions", b.regressions}, {"fixes", b.fixes}, {"new", b.added}, {"removed", b.removed}};
  }
  return doc;
}

BaselineDiff compareBaseline(const Json& current, const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw fw::Error("--baseline: cannot read " + file.string());
  const Json old = Json::parse(in, nullptr, false);
  if (old.is_discarded()) throw fw::Error("--baseline: " + file.string() + ": not valid JSON");
  const auto before = checkStatuses(old, file.string());
  const auto now = checkStatuses(current, "this run");
  BaselineDiff diff;
  diff.file = file.string();
  for (const auto& [id, status] : now) {
    const auto it = before.find(id);
    if (it == before.end()) {
      diff.added.push_back(id);
    } else if (status == "fail" && it->second != "fail") {
      diff.regressions.push_back(id);
    } else if (status != "fail" && it->second == "fail") {
      diff.fixes.push_back(id);
    }
  }
  for (const auto& [id, status] : before)
    if (!now.count(id)) diff.removed.push_back(id);
  return diff;
}

void writeAtomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path temporary = file.string() + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    if (!out) throw fw::Error(temporary.string() + ": cannot write");
  }
  std::filesystem::rename(temporary, file);
}

}  // namespace testbed::report
