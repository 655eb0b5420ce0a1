// The judging run's counters (stats.hpp): JSON, merging, the --stats tables, and `testbed
// merge-stats FILE.json...`, which adds up the --stats-json files of the shards of a run.
#include "command.hpp"
#include "contact_stats.hpp"
#include "stats.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace testbed {

namespace {

using Json = nlohmann::ordered_json;

/// The members of Counts, with their JSON names, in one table (JSON, merging and reading use it).
constexpr std::pair<const char*, std::uint64_t Counts::*> kCountMembers[] = {
    {"cases", &Counts::cases},
    {"answered", &Counts::answered},
    {"unsupported", &Counts::unsupported},
    {"failed", &Counts::failed},
    {"false_positives", &Counts::falsePositive},
    {"false_negatives", &Counts::falseNegative},
    {"in_band_answered", &Counts::inBand},
    {"in_band_exact", &Counts::inBandExact},
};

Json countsJson(const Counts& c) {
  Json j = Json::object();
  for (const auto& [key, member] : kCountMembers) j[key] = c.*member;
  return j;
}

Json groupJson(const std::map<std::string, Counts>& groups) {
  Json j = Json::object();
  for (const auto& [name, c] : groups) j[name] = countsJson(c);
  return j;
}

Counts countsFrom(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) throw UsageError(path + ": expected an object of counts");
  Counts c;
  for (const auto& [key, member] : kCountMembers) c.*member = countAt(j, key, path);
  return c;
}

std::map<std::string, Counts> groupFrom(const nlohmann::json& j, const char* key, const std::string& path) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_object()) throw UsageError(path + "/" + key + ": expected an object");
  std::map<std::string, Counts> out;
  for (const auto& [name, c] : it->items()) out[name] = countsFrom(c, path + "/" + key + "/" + name);
  return out;
}

void addGroups(std::map<std::string, Counts>& into, const std::map<std::string, Counts>& from) {
  for (const auto& [name, c] : from) into[name].add(c);
}

// ---- the tables ----

/// Prints one table: a title row with the implementation names, then `rows` (label, one cell per
/// implementation).
void printTable(const std::string& title, const Stats& stats,
                const std::vector<std::pair<std::string, std::vector<std::string>>>& rows) {
  std::size_t width = 8;
  for (const ImplStats& s : stats.impls) width = std::max(width, s.name.size());
  for (const auto& row : rows)
    for (const std::string& cell : row.second) width = std::max(width, cell.size());
  std::printf("%-34s", title.c_str());
  for (const ImplStats& s : stats.impls) std::printf("  %*s", static_cast<int>(width), s.name.c_str());
  std::printf("\n");
  for (const auto& [label, cells] : rows) {
    std::printf("  %-32s", label.c_str());
    for (const std::string& cell : cells) std::printf("  %*s", static_cast<int>(width), cell.c_str());
    std::printf("\n");
  }
}

/// One row per group name (over every implementation's groups): "NAME (cases)" and cell(counts).
template <class Cell>
std::vector<std::pair<std::string, std::vector<std::string>>> groupRows(
    const Stats& stats, std::map<std::string, Counts> ImplStats::*groups, Cell cell) {
  std::map<std::string, std::uint64_t> totals;
  for (const ImplStats& s : stats.impls)
    for (const auto& [name, c] : s.*groups) totals[name] = std::max(totals[name], c.cases);
  std::vector<std::pair<std::string, std::vector<std::string>>> rows;
  for (const auto& [name, total] : totals) {
    std::vector<std::string> cells;
    for (const ImplStats& s : stats.impls) {
      const auto it = (s.*groups).find(name);
      cells.push_back(cell(it == (s.*groups).end() ? Counts{} : it->second));
    }
    rows.emplace_back(name + " (" + std::to_string(total) + ")", std::move(cells));
  }
  return rows;
}

std::string wrongCell(const Counts& c) {
  std::string cell = std::to_string(c.falsePositive) + "+" + std::to_string(c.falseNegative);
  if (c.failed) cell += "+" + std::to_string(c.failed) + "F";
  return cell;
}

}  // namespace

void Counts::add(const Counts& other) {
  for (const auto& [key, member] : kCountMembers) this->*member += other.*member;
}

Json statsToJson(const Stats& stats) {
  Json impls = Json::array();
  for (const ImplStats& s : stats.impls) {
    impls.push_back({{"name", s.name},
                     {"total", countsJson(s.total)},
                     {"by_pair", groupJson(s.byPair)},
                     {"by_family", groupJson(s.byFamily)},
                     {"only_wrong", s.onlyWrong},
                     {"only_wrong_cases", s.onlyWrongCases}});
  }
  return {{"cases", stats.cases},
          {"wrong_cases", stats.wrongCases},
          {"in_band", stats.inBand},
          {"failed_cases", stats.failedCases},
          {"impls", impls}};
}

Stats statsFromJson(const nlohmann::json& j, const std::string& source) {
  if (!j.is_object()) throw UsageError(source + ": /: expected the object `collide --stats-json` writes");
  Stats stats;
  stats.cases = countAt(j, "cases", source + ": ");
  stats.wrongCases = countAt(j, "wrong_cases", source + ": ");
  stats.inBand = countAt(j, "in_band", source + ": ");
  stats.failedCases = countAt(j, "failed_cases", source + ": ");
  const auto impls = j.find("impls");
  if (impls == j.end() || !impls->is_array()) throw UsageError(source + ": /impls: expected an array");
  for (std::size_t k = 0; k < impls->size(); ++k) {
    const nlohmann::json& i = (*impls)[k];
    const std::string path = source + ": /impls/" + std::to_string(k);
    if (!i.is_object() || !i.contains("name") || !i["name"].is_string())
      throw UsageError(path + "/name: expected the implementation's name");
    ImplStats s;
    s.name = i["name"].get<std::string>();
    s.total = countsFrom(i.value("total", nlohmann::json()), path + "/total");
    s.byPair = groupFrom(i, "by_pair", path);
    s.byFamily = groupFrom(i, "by_family", path);
    s.onlyWrong = countAt(i, "only_wrong", path);
    const auto list = i.find("only_wrong_cases");
    if (list == i.end() || !list->is_array()) throw UsageError(path + "/only_wrong_cases: expected an array");
    for (const auto& v : *list) {
      if (!v.is_number_unsigned()) throw UsageError(path + "/only_wrong_cases: expected case indices");
      s.onlyWrongCases.push_back(v.get<std::uint64_t>());
    }
    stats.impls.push_back(std::move(s));
  }
  return stats;
}

void mergeStats(Stats& into, const Stats& from, const std::string& source) {
  if (into.impls.empty() && into.cases == 0) {
    into = from;
    return;
  }
  bool same = into.impls.size() == from.impls.size();
  for (std::size_t k = 0; same && k < from.impls.size(); ++k) same = into.impls[k].name == from.impls[k].name;
  if (!same) throw UsageError(source + ": judged by other implementations than the files before it");
  into.cases += from.cases;
  into.wrongCases += from.wrongCases;
  into.inBand += from.inBand;
  into.failedCases += from.failedCases;
  for (std::size_t k = 0; k < from.impls.size(); ++k) {
    ImplStats& s = into.impls[k];
    const ImplStats& f = from.impls[k];
    s.total.add(f.total);
    addGroups(s.byPair, f.byPair);
    addGroups(s.byFamily, f.byFamily);
    s.onlyWrong += f.onlyWrong;
    // The smallest kListed of the union: exact, since each input holds its own smallest kListed.
    s.onlyWrongCases.insert(s.onlyWrongCases.end(), f.onlyWrongCases.begin(), f.onlyWrongCases.end());
    std::sort(s.onlyWrongCases.begin(), s.onlyWrongCases.end());
    s.onlyWrongCases.erase(std::unique(s.onlyWrongCases.begin(), s.onlyWrongCases.end()), s.onlyWrongCases.end());
    if (s.onlyWrongCases.size() > Stats::kListed) s.onlyWrongCases.resize(Stats::kListed);
  }
}

void printStats(const Stats& stats) {
  printTable("wrong by pair type (cases)", stats, groupRows(stats, &ImplStats::byPair, wrongCell));
  printTable("wrong by family (cases)", stats, groupRows(stats, &ImplStats::byFamily, wrongCell));
  std::printf("  (false positives + false negatives [+ failures F], outside the band)\n");
  printTable("answered/unsupported by pair type", stats, groupRows(stats, &ImplStats::byPair, [](const Counts& c) {
               return std::to_string(c.answered) + "/" + std::to_string(c.unsupported);
             }));
  printTable("in band: exactly right/answered", stats, groupRows(stats, &ImplStats::byPair, [](const Counts& c) {
               return std::to_string(c.inBandExact) + "/" + std::to_string(c.inBand);
             }));
  std::vector<std::pair<std::string, std::vector<std::string>>> totals;
  const auto total = [&](const char* label, auto value) {
    std::vector<std::string> cells;
    for (const ImplStats& s : stats.impls) cells.push_back(std::to_string(value(s.total)));
    totals.emplace_back(label, std::move(cells));
  };
  total("wrong (failures included)", [](const Counts& c) { return c.wrong(); });
  total("false positives", [](const Counts& c) { return c.falsePositive; });
  total("false negatives", [](const Counts& c) { return c.falseNegative; });
  total("failed (crash, hang, garbage)", [](const Counts& c) { return c.failed; });
  total("answered", [](const Counts& c) { return c.answered; });
  total("unsupported", [](const Counts& c) { return c.unsupported; });
  total("in band, answered", [](const Counts& c) { return c.inBand; });
  total("in band, exactly right", [](const Counts& c) { return c.inBandExact; });
  printTable("totals", stats, totals);
  if (stats.impls.size() > 1) {
    std::printf("cases where exactly one is wrong:\n");
    for (const ImplStats& s : stats.impls) {
      std::printf("  only %s: %llu", s.name.c_str(), static_cast<unsigned long long>(s.onlyWrong));
      for (std::size_t j = 0; j < s.onlyWrongCases.size(); ++j)
        std::printf("%s%llu", j ? ", " : " (cases ", static_cast<unsigned long long>(s.onlyWrongCases[j]));
      if (!s.onlyWrongCases.empty()) std::printf(s.onlyWrong > s.onlyWrongCases.size() ? ", ...)" : ")");
      std::printf("\n");
    }
  }
}

std::uint64_t countAt(const nlohmann::json& j, const char* key, const std::string& path) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number_unsigned())
    throw UsageError(path + "/" + key + ": expected a count (an integer >= 0)");
  return it->get<std::uint64_t>();
}

void writeStatsFile(const nlohmann::ordered_json& j, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw UsageError("--stats-json: cannot write " + path);
  out << j.dump(1) << '\n';
  if (!out) throw UsageError("--stats-json: cannot write " + path);
}

void writeStatsJson(const Stats& stats, const std::string& path) { writeStatsFile(statsToJson(stats), path); }

namespace {

/// The command line of `testbed merge-stats`.
struct MergeArgs {
  std::vector<std::string> files;
  std::string out;
};

/// A file's JSON; UsageError naming the file when it cannot be read or parsed.
nlohmann::json readJson(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw UsageError(file + ": cannot read");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(file + ": not JSON: " + e.what());
  }
}

/// Prints the merged run's last line, "N cases, M wrong, K in band", and gives merge-stats' exit status.
int summary(std::uint64_t cases, std::uint64_t wrong, std::uint64_t inBand, std::uint64_t failed) {
  std::printf("%llu cases, %llu wrong, %llu in band\n", static_cast<unsigned long long>(cases),
              static_cast<unsigned long long>(wrong), static_cast<unsigned long long>(inBand));
  return wrong || failed ? kExitCheckFailed : kExitOk;
}

/// The shards of a `collide --contacts` run (the first file's "kind" chose this path).
int mergeContacts(const MergeArgs& args, const std::vector<nlohmann::json>& files) {
  ContactStats merged;
  for (std::size_t i = 0; i < files.size(); ++i)
    mergeContactStats(merged, contactStatsFromJson(files[i], args.files[i]), args.files[i]);
  if (!args.out.empty()) writeContactStatsJson(merged, args.out);
  printContactStats(merged);
  return summary(merged.cases, merged.wrong, merged.inBand, merged.failed);
}

int runMerge(const MergeArgs& args) {
  std::vector<nlohmann::json> files;
  for (const std::string& file : args.files) files.push_back(readJson(file));
  if (isContactStats(files.front())) return mergeContacts(args, files);
  Stats merged;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (isContactStats(files[i]))
      throw UsageError(args.files[i] + ": /kind: a contacts run's stats, the files before it judge verdicts");
    mergeStats(merged, statsFromJson(files[i], args.files[i]), args.files[i]);
  }
  if (!args.out.empty()) writeStatsJson(merged, args.out);
  printStats(merged);
  return summary(merged.cases, merged.wrongCases, merged.inBand, merged.failedCases);
}

const CommandText kHelp{"merge-stats", "add up the --stats-json files of the shards of a collide run",
                        "FILE.json... [--out MERGED.json]",
                        R"(Adds up `testbed collide --stats-json` files (every count is a sum, so the shards of a run
merge into exactly the single run's stats), prints the --stats tables and "N cases, M wrong, K in
band". The files of a `collide --contacts` run merge the same way (counts add up, the largest errors
are kept). Exit 1 when a case was wrong or failed, 2 on a file that cannot be read or is not such a
file, or on verdict and contact files mixed.)"};

}  // namespace

void addMergeStatsCommand(CLI::App& program, int& exitStatus) {
  const auto [cmd, args] = addCommand(program, kHelp, exitStatus, &runMerge);
  cmd->add_option("FILE", args->files, "--stats-json files of one run's shards")->type_name("FILE.json")->required();
  cmd->add_option("--out", args->out, "also write the merged stats here (the same format)")->type_name("MERGED.json");
}

}  // namespace testbed
