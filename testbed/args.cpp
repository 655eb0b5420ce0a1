#include "args.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "command.hpp"

namespace testbed {

Args::Args(std::string command, std::string synopsis, std::string description)
    : command_(std::move(command)), synopsis_(std::move(synopsis)), description_(std::move(description)) {}

Args& Args::option(std::string name, std::string valueName, std::string help, std::string defaultValue) {
  order_.push_back(name);
  options_[name] = Option{std::move(valueName), std::move(help), std::move(defaultValue), false, false};
  last_ = std::move(name);
  return *this;
}

Args& Args::flag(std::string name, std::string help) {
  order_.push_back(name);
  options_[name] = Option{{}, std::move(help), {}, true, false};
  last_ = std::move(name);
  return *this;
}

Args& Args::positional(std::string name, std::string help, bool optional) {
  positionals_.push_back(Positional{std::move(name), std::move(help), optional});
  return *this;
}

Args& Args::required() {
  options_.at(last_).isRequired = true;
  return *this;
}

bool Args::parse(std::span<const std::string> argv) {
  for (std::size_t i = 0; i < argv.size(); ++i) {
    const std::string& a = argv[i];
    if (a == "--help" || a == "-h") {
      std::fputs(help().c_str(), stdout);
      return false;
    }
    if (a.rfind("--", 0) == 0 && a.size() > 2) {
      std::string name = a.substr(2);
      std::optional<std::string> inlineValue;
      if (auto eq = name.find('='); eq != std::string::npos) {
        inlineValue = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      auto it = options_.find(name);
      if (it == options_.end()) throw UsageError("unknown option --" + name + " (see testbed " + command_ + " --help)");
      if (it->second.isFlag) {
        if (inlineValue) throw UsageError("--" + name + " takes no value");
        flagsSet_.push_back(name);
        continue;
      }
      if (inlineValue) {
        values_[name] = *inlineValue;
      } else {
        if (i + 1 >= argv.size()) throw UsageError("--" + name + " needs a value: " + it->second.valueName);
        values_[name] = argv[++i];
      }
      continue;
    }
    positionalValues_.push_back(a);
  }
  for (const auto& [name, opt] : options_) {
    if (opt.isRequired && !values_.count(name)) throw UsageError("missing required option --" + name + " " + opt.valueName);
  }
  std::size_t needed = 0;
  for (const auto& p : positionals_) needed += p.optional ? 0 : 1;
  if (positionalValues_.size() < needed) {
    throw UsageError("missing argument " + positionals_[positionalValues_.size()].name + " (see testbed " + command_ + " --help)");
  }
  if (positionalValues_.size() > positionals_.size()) {
    throw UsageError("unexpected argument '" + positionalValues_[positionals_.size()] + "'");
  }
  return true;
}

bool Args::has(const std::string& name) const {
  if (values_.count(name)) return true;
  auto it = options_.find(name);
  return it != options_.end() && !it->second.defaultValue.empty();
}

bool Args::flagSet(const std::string& name) const {
  return std::find(flagsSet_.begin(), flagsSet_.end(), name) != flagsSet_.end();
}

std::optional<std::string> Args::getOptional(const std::string& name) const {
  if (auto it = values_.find(name); it != values_.end()) return it->second;
  auto it = options_.find(name);
  if (it != options_.end() && !it->second.defaultValue.empty()) return it->second.defaultValue;
  return std::nullopt;
}

std::string Args::get(const std::string& name) const {
  auto v = getOptional(name);
  if (!v) throw UsageError("missing option --" + name);
  return *v;
}

std::int64_t Args::getInt(const std::string& name, std::int64_t min, std::int64_t max) const {
  const std::string s = get(name);
  std::int64_t v = 0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || v < min || v > max) {
    throw UsageError("--" + name + " expects an integer in [" + std::to_string(min) + ", " + std::to_string(max) +
                     "], got '" + s + "'");
  }
  return v;
}

double Args::getDouble(const std::string& name, double min, double max) const {
  const std::string s = get(name);
  double v = 0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size() || !std::isfinite(v) || v < min || v > max) {
    std::ostringstream os;
    os << "--" << name << " expects a number in [" << min << ", " << max << "], got '" << s << "'";
    throw UsageError(os.str());
  }
  return v;
}

std::vector<std::int64_t> Args::getIntList(const std::string& name, std::int64_t min, std::int64_t max) const {
  const std::string s = get(name);
  std::vector<std::int64_t> out;
  std::size_t start = 0;
  while (start <= s.size()) {
    std::size_t end = s.find(',', start);
    if (end == std::string::npos) end = s.size();
    std::int64_t v = 0;
    auto [ptr, ec] = std::from_chars(s.data() + start, s.data() + end, v);
    if (ec != std::errc() || ptr != s.data() + end || v < min || v > max) {
      throw UsageError("--" + name + " expects comma-separated integers in [" + std::to_string(min) + ", " +
                       std::to_string(max) + "], got '" + s + "'");
    }
    out.push_back(v);
    start = end + 1;
  }
  return out;
}

std::string Args::getChoice(const std::string& name, const std::vector<std::string>& choices) const {
  const std::string s = get(name);
  if (std::find(choices.begin(), choices.end(), s) != choices.end()) return s;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : "|") + c;
  throw UsageError("--" + name + " expects one of " + list + ", got '" + s + "'");
}

const std::string& Args::positionalValue(std::size_t index) const {
  if (index >= positionalValues_.size()) throw UsageError("missing argument " + positionals_.at(index).name);
  return positionalValues_[index];
}

std::string Args::help() const {
  std::ostringstream os;
  os << "usage: testbed " << command_ << " " << synopsis_ << "\n\n" << description_ << "\n";
  if (!positionals_.empty()) {
    os << "\narguments:\n";
    for (const auto& p : positionals_) os << "  " << p.name << "\n      " << p.help << (p.optional ? " (optional)" : "") << "\n";
  }
  os << "\noptions:\n";
  for (const auto& name : order_) {
    const Option& o = options_.at(name);
    os << "  --" << name << (o.isFlag ? "" : " " + o.valueName) << "\n      " << o.help;
    if (!o.defaultValue.empty()) os << " (default: " << o.defaultValue << ")";
    if (o.isRequired) os << " (required)";
    os << "\n";
  }
  os << "  --help\n      this text\n";
  return os.str();
}

}  // namespace testbed
