// The JSON reader and its one error dialect (see fw/base/json_reader.hpp).
#include "fw/base/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fw::json {

std::string Path::str() const {
  // Walk up to the root (iteratively: a path may be 100,000 tokens long), then print downwards.
  std::vector<const Path*> chain;
  for (const Path* p = this; p != nullptr; p = p->parent_) chain.push_back(p);
  std::string out = chain.back()->prefix_;
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    const Path* p = *it;
    if (p->parent_ == nullptr) continue;
    out += '/';
    out += p->isIndex_ ? std::to_string(p->index_) : escapeToken(p->key_);
  }
  return out;
}

std::string escapeToken(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string numberText(double v) {
  std::ostringstream os;
  os.precision(9);
  os << v;
  return os.str();
}

std::string describe(const Json* v) {
  if (v == nullptr) return "nothing (the key is missing)";
  switch (v->type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return v->get<bool>() ? "true" : "false";
    case Json::value_t::string: return "a string";
    case Json::value_t::array:
      return "an array of " + std::to_string(v->size()) + (v->size() == 1 ? " element" : " elements");
    case Json::value_t::object: return "an object";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "the number " + numberText(v->get<double>());
    default: return "an unreadable value";
  }
}

bool Range::contains(double v) const {
  return std::isfinite(v) && (minOpen ? v > min : v >= min) && (maxOpen ? v < max : v <= max);
}

std::string Range::text() const {
  if (text_ != nullptr) return text_;
  return std::string("a finite number in ") + (minOpen ? "(" : "[") + numberText(min) + ", " + numberText(max) +
         (maxOpen ? ")" : "]");
}

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

/// The known key within two edits of `key` (case-insensitive; keys of 4 letters or more), if any.
std::optional<std::string_view> nearKey(const std::string& key, std::initializer_list<std::string_view> known) {
  const std::string k = lower(key);
  for (std::string_view candidate : known) {
    const std::string c = lower(std::string(candidate));
    if (k == c || (c.size() >= 4 && editDistance(k, c) <= 2)) return candidate;
  }
  return std::nullopt;
}

/// A SAX pass that builds nothing: it follows the JSON path of the value being read, so that a
/// parse error can be reported where it happened ("/models/1/collider/params/3") with its line and
/// column. The path is a stack of frames (no recursion).
class ErrorLocator : public nlohmann::json_sax<Json> {
 public:
  /// Locates errors in `text` (which must outlive this); nesting deeper than `maxDepth` levels is
  /// one too (0: any depth).
  ErrorLocator(std::string_view text, std::size_t maxDepth) : text_(text), maxDepth_(maxDepth) {}

  std::string path;     ///< the JSON pointer of the value being read at the error
  std::string message;  ///< "not valid JSON at line L, column C: what" (empty until an error)

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return open(false); }
  bool key(string_t& k) override {
    frames_.back().key = k;
    frames_.back().hasKey = true;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(true); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override;

 private:
  struct Frame {
    bool array = false;
    bool hasKey = false;
    std::size_t index = 0;
    std::string key;
  };
  /// A value is complete: the next one is the array's next element, or follows the object's next key.
  bool value() {
    if (!frames_.empty()) {
      ++frames_.back().index;
      frames_.back().hasKey = false;
    }
    return true;
  }
  bool open(bool array) {
    if (maxDepth_ != 0 && frames_.size() >= maxDepth_) {
      path = pathNow();
      message = "expected JSON nested at most " + std::to_string(maxDepth_) + " levels deep, got deeper nesting";
      return false;
    }
    frames_.push_back({array, false, 0, {}});
    return true;
  }
  [[nodiscard]] std::string pathNow() const {
    std::string out;
    for (const Frame& f : frames_) {
      if (!f.array && !f.hasKey) continue;
      out += '/';
      out += f.array ? std::to_string(f.index) : escapeToken(f.key);
    }
    return out;
  }
  bool close() {
    frames_.pop_back();
    return value();
  }
  std::string_view text_;
  std::size_t maxDepth_;
  std::vector<Frame> frames_;
};

bool ErrorLocator::parse_error(std::size_t position, const std::string& lastToken,
                               const nlohmann::detail::exception& e) {
  path = pathNow();
  // nlohmann's own text, without its "[json.exception.parse_error.101] " prefix and position.
  std::string what = e.what();
  if (const auto close = what.find("] "); what.rfind("[json.exception.", 0) == 0 && close != std::string::npos) {
    what.erase(0, close + 2);
  }
  if (what.rfind("parse error at line ", 0) == 0) {
    if (const auto colon = what.find(": "); colon != std::string::npos) what.erase(0, colon + 2);
  }
  if (e.id == 406) what += " (expected a finite number)";
  // Line and column (1-based) of the first byte of the token the parser stopped at.
  const std::size_t at = std::min(text_.size(), position - std::min(position, lastToken.size()));
  const std::size_t lineStart = text_.rfind('\n', at == 0 ? 0 : at - 1);
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(text_.begin(), text_.begin() + at, '\n'));
  const std::size_t column = lineStart == std::string_view::npos || at == 0 ? at + 1 : at - lineStart;
  message = "not valid JSON at line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + what;
  return false;
}

}  // namespace

Reader::Reader(std::string label, std::size_t maxProblems) : label_(std::move(label)), maxProblems_(maxProblems) {}

std::string Reader::line(const Path& path, const std::string& what) const {
  std::string out;
  if (!label_.empty()) out.append(label_).append(": ");
  const std::string p = path.str();
  out.append(p.empty() ? std::string_view("/") : std::string_view(p)).append(": ").append(what);
  return out;
}

void Reader::problem(const Path& path, const std::string& what) {
  ++count_;
  if (problems.size() < maxProblems_) {
    problems.push_back(line(path, what));
  } else if (problems.size() == maxProblems_) {
    const std::string rest = "more than " + std::to_string(maxProblems_) + " problems; the rest are not listed";
    problems.push_back(label_.empty() ? rest : label_ + ": " + rest);
  }
}

void Reader::expected(const Path& path, const std::string& expectation, const Json* got) {
  problem(path, "expected " + expectation + ", got " + describe(got));
}

void Reader::warn(const Path& path, const std::string& what) { warnings.push_back(line(path, what)); }

void Reader::warnTypos(const Json& obj, const Path& path, std::initializer_list<std::string_view> known) {
  for (const auto& [key, value] : obj.items()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    if (auto candidate = nearKey(key, known)) {
      warn(path / std::string_view(key), "unknown key (ignored); did you mean \"" + std::string(*candidate) + "\"?");
    }
  }
}

void Reader::warnUnknown(const Json& obj, const Path& path, std::initializer_list<std::string_view> known) {
  for (const auto& [key, value] : obj.items()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    const auto candidate = nearKey(key, known);
    warn(path / std::string_view(key), candidate
                                           ? "unknown key (ignored); did you mean \"" + std::string(*candidate) + "\"?"
                                           : std::string("unknown key (ignored)"));
  }
}

std::optional<Json> Reader::parse(std::string_view text, bool ignoreComments, std::size_t maxDepth) {
  // The SAX pass builds nothing and knows the JSON path, line and column of an error: it runs first
  // when the depth is limited (so that no deep tree is built), otherwise only after a failure.
  if (maxDepth == 0) {
    try {
      return Json::parse(text, nullptr, true, ignoreComments);
    } catch (const Json::exception&) {
    }
  }
  ErrorLocator locator(text, maxDepth);
  if (Json::sax_parse(text, &locator, Json::input_format_t::json, true, ignoreComments)) {
    try {
      return Json::parse(text, nullptr, true, ignoreComments);
    } catch (const Json::exception& e) {
      problem(Path(), std::string("not valid JSON: ") + e.what());  // cannot happen: the SAX pass accepted it
      return std::nullopt;
    }
  }
  problem(Path(locator.path), locator.message.empty() ? std::string("not valid JSON") : locator.message);
  return std::nullopt;
}

const Json* Reader::member(const Json& obj, std::string_view key, const Path& path, bool required,
                           const std::string& expectation) {
  auto it = obj.find(key);
  if (it != obj.end()) return &*it;
  if (required) expected(path / key, expectation, nullptr);
  return nullptr;
}

std::optional<std::string> Reader::string(const Json& obj, std::string_view key, const Path& path, bool required) {
  const Json* v = member(obj, key, path, required, "a string");
  if (v == nullptr) return std::nullopt;
  if (!v->is_string()) {
    expected(path / key, "a string", v);
    return std::nullopt;
  }
  return v->get<std::string>();
}

std::optional<bool> Reader::boolean(const Json& v, const Path& path) {
  if (!v.is_boolean()) {
    expected(path, "true or false", &v);
    return std::nullopt;
  }
  return v.get<bool>();
}

std::optional<double> Reader::number(const Json& v, const Path& path, const Range& range) {
  if (!v.is_number() || !range.contains(v.get<double>())) {
    expected(path, range.text(), &v);
    return std::nullopt;
  }
  return v.get<double>();
}

std::optional<float> Reader::number(const Json& obj, std::string_view key, const Path& path, const Range& range,
                                    bool required) {
  const Json* v = member(obj, key, path, required, range.text());
  if (v == nullptr) return std::nullopt;
  auto d = number(*v, path / key, range);
  return d ? std::optional<float>(static_cast<float>(*d)) : std::nullopt;
}

std::optional<std::vector<double>> Reader::numbers(const Json& v, const Path& path, std::size_t n, const Range& range,
                                                   std::size_t maxCount) {
  const std::string what =
      n == 0 ? "an array of finite numbers" : "an array of " + std::to_string(n) + " finite numbers";
  if (!v.is_array() || (n != 0 && v.size() != n) || v.size() > maxCount) {
    expected(path, what, &v);
    return std::nullopt;
  }
  std::vector<double> out;
  bool ok = true;
  for (std::size_t i = 0; i < v.size(); ++i) {
    auto d = number(v[i], path / i, range);
    ok = ok && d.has_value();
    if (d) out.push_back(*d);
  }
  return ok ? std::optional(out) : std::nullopt;
}

std::optional<std::vector<float>> Reader::floats(const Json& v, const Path& path, std::size_t n, const Range& range,
                                                 std::size_t maxCount) {
  auto xs = numbers(v, path, n, range, maxCount);
  if (!xs) return std::nullopt;
  return std::vector<float>(xs->begin(), xs->end());
}

std::optional<glm::vec3> Reader::vec3(const Json& obj, std::string_view key, const Path& path, const Range& range,
                                      bool required) {
  const Json* v = member(obj, key, path, required, "an array of 3 finite numbers");
  if (v == nullptr) return std::nullopt;
  auto xs = numbers(*v, path / key, 3, range);
  return xs ? std::optional(glm::vec3{(*xs)[0], (*xs)[1], (*xs)[2]}) : std::nullopt;
}

const Json* Reader::typed(const Json& obj, std::string_view key, const Path& path, bool required,
                          const char* expectation, bool (Json::*is)() const noexcept) {
  const Json* v = member(obj, key, path, required, expectation);
  if (v != nullptr && !(v->*is)()) {
    expected(path / key, expectation, v);
    return nullptr;
  }
  return v;
}

const Json* Reader::object(const Json& obj, std::string_view key, const Path& path, bool required) {
  return typed(obj, key, path, required, "an object", &Json::is_object);
}

const Json* Reader::array(const Json& obj, std::string_view key, const Path& path, bool required) {
  return typed(obj, key, path, required, "an array", &Json::is_array);
}

}  // namespace fw::json
