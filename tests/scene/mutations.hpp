// Deterministic mutations of a scene file, for the robustness tests: truncation, byte flips, values
// of the wrong type, huge numbers, NaN/Infinity literals, 10000-level nesting, deleted keys,
// duplicated ids, file paths that point nowhere. Shared by the GoogleTest suite and the writer of
// the files that the CLI test feeds to `testbed scene-check`.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace scene_test {

/// SplitMix64: a fixed, portable sequence (std distributions differ between standard libraries).
struct Rng {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
};

struct Mutation {
  std::string kind;
  std::string text;
};

inline void collectPointers(const nlohmann::json& j, const nlohmann::json::json_pointer& at,
                            std::vector<nlohmann::json::json_pointer>& out) {
  out.push_back(at);
  if (j.is_object()) {
    for (const auto& [k, v] : j.items()) collectPointers(v, at / k, out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) collectPointers(j[i], at / i, out);
  }
}

inline std::string deepNesting(std::size_t levels, bool balanced, bool objects) {
  std::string s;
  for (std::size_t i = 0; i < levels; ++i) s += objects ? "{\"k\":" : "[";
  s += "0";
  if (balanced)
    for (std::size_t i = 0; i < levels; ++i) s += objects ? "}" : "]";
  return s;
}

/// A bvh chain `levels` deep ending in a point, as JSON text (built as text: nlohmann copies and
/// prints a value recursively, which a 20,000-level tree would overflow the stack with).
inline std::string bvhChain(std::size_t levels) {
  std::string s;
  for (std::size_t i = 0; i < levels; ++i) s += "{\"type\":\"BVH\",\"children\":[";
  s += "{\"type\":\"point\",\"params\":[0,0,0]}";
  for (std::size_t i = 0; i < levels; ++i) s += "]}";
  return s;
}

/// `count` mutations of `text` (a valid scene), the same for the same seed.
inline std::vector<Mutation> mutateScene(const std::string& text, std::uint64_t seed, std::size_t count) {
  using Json = nlohmann::json;
  Rng rng{seed};
  const Json original = Json::parse(text);
  std::vector<Json::json_pointer> all, numbers, strings, members, idArrays;
  collectPointers(original, Json::json_pointer{}, all);
  for (const auto& p : all) {
    const Json& v = original.at(p);
    if (v.is_number()) numbers.push_back(p);
    if (v.is_string()) strings.push_back(p);
    if (!p.empty() && original.at(p.parent_pointer()).is_object()) members.push_back(p);
    const std::string s = p.to_string();
    if (v.is_array() && (s == "/models" || s == "/textures" || s == "/assets" || s == "/lights/point" ||
                         (s.rfind("/instances/", 0) == 0 && s.size() > 9 && s.find("/elements") != std::string::npos &&
                          s.substr(s.size() - 9) == "/elements"))) {
      idArrays.push_back(p);
    }
  }
  const std::vector<Json> wrongValues = {Json("a string"),
                                         Json(12345),
                                         Json(nullptr),
                                         Json(true),
                                         Json::array(),
                                         Json::object(),
                                         Json::array({1, 2}),
                                         Json(-1),
                                         Json(0),
                                         Json(0.5),
                                         Json::array({"x", "y", "z"}),
                                         Json("")};  // invalid UTF-8 comes from byte flips
  const std::vector<std::string> hugeNumbers = {
      "1e300", "-1e308", "1e39", "3.5e38", "1e7", "-1e7", "1e400", "1e-400", "123456789012345678901234567890", "-0"};
  const std::vector<std::string> badLiterals = {"NaN", "nan", "Infinity", "-Infinity", "inf",
                                                "1e",  "--1", "0x10",     ".5"};
  auto pick = [&](const std::vector<Json::json_pointer>& from) {
    return from.empty() ? all[rng.below(all.size())] : from[rng.below(from.size())];
  };
  auto replaceText = [&](Json j, const Json::json_pointer& p, const std::string& literal) {
    if (p.empty()) return literal;
    j.at(p) = "__MUTATION__";
    std::string s = j.dump(2);
    const auto at = s.find("\"__MUTATION__\"");
    return s.replace(at, 14, literal);
  };
  std::vector<Mutation> out;
  for (std::size_t i = 0; i < count; ++i) {
    Mutation m;
    Json j = original;
    switch (i % 10) {
      case 0:
        m.kind = "truncate";
        m.text = text.substr(0, rng.below(text.size()));
        break;
      case 1: {
        m.kind = "flip bytes";
        m.text = text;
        const std::size_t flips = 1 + rng.below(4);
        for (std::size_t k = 0; k < flips && !m.text.empty(); ++k) {
          m.text[rng.below(m.text.size())] = static_cast<char>(rng.next() & 0xff);
        }
        break;
      }
      case 2: {
        m.kind = "wrong type";
        const auto p = pick(all);
        if (p.empty())
          j = wrongValues[rng.below(wrongValues.size())];
        else
          j.at(p) = wrongValues[rng.below(wrongValues.size())];
        m.text = j.dump(2);
        break;
      }
      case 3:
        m.kind = "huge number";
        m.text = replaceText(j, pick(numbers), hugeNumbers[rng.below(hugeNumbers.size())]);
        break;
      case 4:
        m.kind = "bad number literal";
        m.text = replaceText(j, pick(numbers), badLiterals[rng.below(badLiterals.size())]);
        break;
      case 5:
        m.kind = "deep nesting";
        m.text = replaceText(j, pick(all), deepNesting(10000, rng.below(2) == 0, rng.below(2) == 0));
        break;
      case 6: {
        m.kind = "delete key";
        const auto p = pick(members);
        if (!p.empty()) j.at(p.parent_pointer()).erase(p.back());
        m.text = j.dump(2);
        break;
      }
      case 7: {
        m.kind = "duplicate id";
        const auto p = pick(idArrays);
        Json& arr = j.at(p);
        if (arr.is_array() && !arr.empty()) arr.push_back(arr[rng.below(arr.size())]);
        m.text = j.dump(2);
        break;
      }
      case 8: {
        m.kind = "missing file";
        const auto p = pick(strings);
        if (!p.empty() && j.at(p).is_string()) j.at(p) = "missing/" + j.at(p).get<std::string>();
        m.text = j.dump(2);
        break;
      }
      default: {
        m.kind = "wrong type + delete key";
        auto p = pick(members);
        if (!p.empty()) j.at(p) = wrongValues[rng.below(wrongValues.size())];
        p = pick(members);
        if (!p.empty() && j.contains(p) && j.at(p.parent_pointer()).is_object())
          j.at(p.parent_pointer()).erase(p.back());
        m.text = j.dump(2);
        break;
      }
    }
    out.push_back(std::move(m));
  }
  return out;
}

}  // namespace scene_test
