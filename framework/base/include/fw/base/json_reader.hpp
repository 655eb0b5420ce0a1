// fw::json: reads JSON values into typed data and reports every problem in the project's one error
// dialect,
//     LABEL: /json/pointer: expected WHAT, got WHAT-IT-WAS
// (LABEL is the file, or nothing; the pointer is RFC 6901, "/" for the document itself). The typed
// getters (string, number in a range, arrays of n numbers, vec3, object, array, boolean) check a
// value before reading it, record a problem and return nullopt / nullptr when it is wrong, so a
// caller can go on and report the other problems too. Used by the scene loader and the shape codec.
//
// Paths are built lazily: a Path is a chain of tokens (a key or an index) whose parents live on the
// caller's stack or in a tree walker's frame list; its text is made only when a problem is
// reported. So a walk over a tree nested 100,000 levels deep stays linear in time and memory.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

namespace fw::json {

using Json = nlohmann::json;

/// A JSON pointer, built lazily. A child refers to its parent, which must outlive it.
class Path {
 public:
  /// The document root (printed "/").
  Path() = default;
  /// A root given as pointer text that is already escaped, e.g. "/models/3/collider" ("" = the document).
  Path(std::string prefix) : prefix_(std::move(prefix)) {}  // NOLINT: implicit, paths are often plain text
  /// The same from a C string.
  Path(const char* prefix) : prefix_(prefix) {}  // NOLINT
  /// parent + "/" + key (escaped when printed); `key` must outlive this Path.
  Path(const Path& parent, std::string_view key) : parent_(&parent), key_(key) {}
  /// parent + "/" + index.
  Path(const Path& parent, std::size_t index) : parent_(&parent), index_(index), isIndex_(true) {}

  /// This path followed by `key` (the result refers to *this).
  [[nodiscard]] Path operator/(std::string_view key) const { return Path(*this, key); }
  /// This path followed by `index` (the result refers to *this).
  [[nodiscard]] Path operator/(std::size_t index) const { return Path(*this, index); }

  /// The pointer text ("" for the document root; problem messages print that as "/").
  [[nodiscard]] std::string str() const;

 private:
  const Path* parent_ = nullptr;
  std::string prefix_;  ///< root only
  std::string_view key_;
  std::size_t index_ = 0;
  bool isIndex_ = false;
};

/// RFC 6901 escaping of one pointer token ("~" -> "~0", "/" -> "~1").
[[nodiscard]] std::string escapeToken(std::string_view key);
/// A number as messages print it (9 significant digits).
[[nodiscard]] std::string numberText(double v);
/// "a string", "an array of 2 elements", "the number 1e+07", "nothing (the key is missing)" for nullptr.
[[nodiscard]] std::string describe(const Json* value);

/// The numeric limits of one field, for both the check and the "expected ..." text.
struct Range {
  double min = -1e6;            ///< smallest allowed value
  double max = 1e6;             ///< largest allowed value
  bool minOpen = false;         ///< min itself excluded
  bool maxOpen = false;         ///< max itself excluded
  const char* text_ = nullptr;  ///< the expectation text, when not the generic "a finite number in [min, max]"

  /// True when v is finite and within the range.
  [[nodiscard]] bool contains(double v) const;
  /// What the range expects, e.g. "a finite number in (0, 180)".
  [[nodiscard]] std::string text() const;
};

/// |x| <= 1e6: transforms, camera and scene collider coordinates.
inline constexpr Range kCoordinate{-1e6, 1e6, false, false, "a finite number with |x| <= 1e6"};
/// [0, 1e6].
inline constexpr Range kNonNegative{0.0, 1e6};
/// (0, 1e6].
inline constexpr Range kPositive{0.0, 1e6, true, false};
/// [0, 1].
inline constexpr Range kUnit{0.0, 1.0};
/// Any finite double (the shape codec then checks that it is finite as a float too).
inline constexpr Range kFinite{-1.7976931348623157e308, 1.7976931348623157e308, false, false, "a finite number"};

/// Collects problems (and warnings) about one document, each "LABEL: PATH: what".
class Reader {
 public:
  /// `label` names the document in every message ("" for none); at most `maxProblems` are listed.
  explicit Reader(std::string label = {}, std::size_t maxProblems = 1000);

  std::vector<std::string> problems;  ///< every problem so far, in order
  std::vector<std::string> warnings;  ///< non-fatal remarks (likely typos of known keys)

  /// True while no problem has been recorded.
  [[nodiscard]] bool ok() const { return count_ == 0; }
  /// How many problems were recorded (also those past the listing limit).
  [[nodiscard]] std::size_t count() const { return count_; }
  /// Records "LABEL: PATH: what".
  void problem(const Path& path, const std::string& what);
  /// Records "LABEL: PATH: expected EXPECTATION, got DESCRIPTION-OF-GOT".
  void expected(const Path& path, const std::string& expectation, const Json* got);
  /// Records a warning "LABEL: PATH: what".
  void warn(const Path& path, const std::string& what);
  /// Warns about keys of `obj` within two edits of a `known` one (unknown keys are otherwise allowed).
  void warnTypos(const Json& obj, const Path& path, std::initializer_list<std::string_view> known);
  /// Warns about every key of `obj` not in `known`: "unknown key (ignored)", plus "did you mean ...?"
  /// for one within two edits of a known key.
  void warnUnknown(const Json& obj, const Path& path, std::initializer_list<std::string_view> known);

  /// Parses `text` as JSON (comments allowed when `ignoreComments`). On a syntax error or a number
  /// beyond the double range (1e400) records "LABEL: PATH: not valid JSON at line L, column C: what",
  /// PATH being the value the parser was reading, and on nesting deeper than `maxDepth` levels
  /// (0: no limit) "LABEL: PATH: expected JSON nested at most N levels deep, got deeper nesting";
  /// then returns nullopt. Iterative: any depth.
  [[nodiscard]] std::optional<Json> parse(std::string_view text, bool ignoreComments = true, std::size_t maxDepth = 0);

  /// obj[key] if obj has it; a missing required key is a problem ("expected EXPECTATION, got nothing").
  [[nodiscard]] const Json* member(const Json& obj, std::string_view key, const Path& path, bool required,
                                   const std::string& expectation);
  /// obj[key] as a string.
  [[nodiscard]] std::optional<std::string> string(const Json& obj, std::string_view key, const Path& path,
                                                  bool required);
  /// v as true / false.
  [[nodiscard]] std::optional<bool> boolean(const Json& v, const Path& path);
  /// v as a number within `range`.
  [[nodiscard]] std::optional<double> number(const Json& v, const Path& path, const Range& range);
  /// obj[key] as a number within `range`, converted to float.
  [[nodiscard]] std::optional<float> number(const Json& obj, std::string_view key, const Path& path, const Range& range,
                                            bool required = false);
  /// An array of exactly `n` numbers (n = 0: any count up to `maxCount`) within `range`, as doubles.
  [[nodiscard]] std::optional<std::vector<double>> numbers(const Json& v, const Path& path, std::size_t n,
                                                           const Range& range, std::size_t maxCount = 64);
  /// The same converted to float.
  [[nodiscard]] std::optional<std::vector<float>> floats(const Json& v, const Path& path, std::size_t n,
                                                         const Range& range, std::size_t maxCount = 64);
  /// obj[key] as an array of 3 numbers within `range`.
  [[nodiscard]] std::optional<glm::vec3> vec3(const Json& obj, std::string_view key, const Path& path,
                                              const Range& range, bool required = false);
  /// The object at obj[key] (nullptr if absent or not an object; the latter is a problem).
  [[nodiscard]] const Json* object(const Json& obj, std::string_view key, const Path& path, bool required);
  /// The array at obj[key] (nullptr if absent or not an array; the latter is a problem).
  [[nodiscard]] const Json* array(const Json& obj, std::string_view key, const Path& path, bool required);

 private:
  [[nodiscard]] std::string line(const Path& path, const std::string& what) const;
  /// obj[key] if it passes (v.*is)(), else nullptr (a problem when present or required).
  [[nodiscard]] const Json* typed(const Json& obj, std::string_view key, const Path& path, bool required,
                                  const char* expectation, bool (Json::*is)() const noexcept);
  std::string label_;
  std::size_t maxProblems_;
  std::size_t count_ = 0;
};

}  // namespace fw::json
