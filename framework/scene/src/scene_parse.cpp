// loadScene: reads the course's scene JSON (plus camera, lights, render) into fw::scene::Scene.
//
// Every problem is collected, not just the first, as "FILE: /json/pointer: expected ..., got ...".
// Robustness: the file is size-limited, its nesting depth is checked by a pre-scan before nlohmann
// parses it (deep nesting would otherwise overflow the parser's recursion), and every value is
// type-checked before it is read, so no input can crash or hang the loader.
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "fw/scene/scene.hpp"

#if FW_SCENE_HAS_COLLISION
#include "fw/collision/fit.hpp"
#endif

namespace fw::scene {
namespace {

using Json = nlohmann::json;

constexpr std::uintmax_t kMaxFileBytes = 64u << 20;
constexpr int kMaxDepth = 64;
constexpr double kMaxCoordinate = 1e6;  // transforms, camera, collider params, light positions
constexpr std::size_t kMaxProblems = 1000;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// RFC 6901 escaping of one JSON pointer token.
std::string token(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::string child(const std::string& path, std::string_view key) { return path + "/" + token(key); }
std::string child(const std::string& path, std::size_t index) { return path + "/" + std::to_string(index); }

std::string numberText(double v) {
  std::ostringstream os;
  os.precision(9);
  os << v;
  return os.str();
}

/// "a string", "an array of 2 elements", "the number 1e+07", ... for "got ..." messages.
std::string describe(const Json* v) {
  if (v == nullptr) return "nothing (the key is missing)";
  switch (v->type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return v->get<bool>() ? "true" : "false";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return "an array of " + std::to_string(v->size()) + (v->size() == 1 ? " element" : " elements");
    case Json::value_t::object: return "an object";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "the number " + numberText(v->get<double>());
    default: return "an unreadable value";
  }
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

/// Numeric limits of one field, for both the check and the "expected ..." text.
struct Range {
  double min = -kMaxCoordinate;
  double max = kMaxCoordinate;
  bool minOpen = false;  ///< min itself excluded
  bool maxOpen = false;
  [[nodiscard]] bool contains(double v) const {
    return std::isfinite(v) && (minOpen ? v > min : v >= min) && (maxOpen ? v < max : v <= max);
  }
  [[nodiscard]] std::string text() const {
    if (min == -kMaxCoordinate && max == kMaxCoordinate && !minOpen && !maxOpen) return "a finite number with |x| <= 1e6";
    return std::string("a finite number in ") + (minOpen ? "(" : "[") + numberText(min) + ", " + numberText(max) +
           (maxOpen ? ")" : "]");
  }
};

constexpr Range kCoordinate{};
constexpr Range kNonNegative{0.0, kMaxCoordinate};
constexpr Range kPositive{0.0, kMaxCoordinate, true, false};
constexpr Range kUnit{0.0, 1.0};

class Parser {
 public:
  Parser(std::string label, std::filesystem::path baseDir) : label_(std::move(label)), baseDir_(std::move(baseDir)) {}

  std::vector<std::string> problems;
  std::vector<std::string> warnings;

  void problem(const std::string& path, const std::string& what) {
    if (problems.size() < kMaxProblems) {
      problems.push_back(label_ + ": " + (path.empty() ? "/" : path) + ": " + what);
    } else if (problems.size() == kMaxProblems) {
      problems.push_back(label_ + ": more than " + std::to_string(kMaxProblems) + " problems; the rest are not listed");
    }
  }
  void expected(const std::string& path, const std::string& expectation, const Json* got) {
    problem(path, "expected " + expectation + ", got " + describe(got));
  }
  void warn(const std::string& path, const std::string& what) { warnings.push_back(label_ + ": " + path + ": " + what); }

  /// Warns about keys of `obj` that look like typos of `known` ones (unknown keys are otherwise allowed).
  void warnTypos(const Json& obj, const std::string& path, std::initializer_list<std::string_view> known) {
    for (const auto& [key, value] : obj.items()) {
      if (std::find(known.begin(), known.end(), key) != known.end()) continue;
      const std::string k = lower(key);
      for (std::string_view candidate : known) {
        const std::string c = lower(std::string(candidate));
        if (k == c || (c.size() >= 4 && editDistance(k, c) <= 2)) {
          warn(child(path, key), "unknown key (ignored); did you mean \"" + std::string(candidate) + "\"?");
          break;
        }
      }
    }
  }

  [[nodiscard]] std::filesystem::path resolve(const std::string& file) const {
    return (baseDir_ / std::filesystem::path(file)).lexically_normal();
  }

  /// True when `file` names an existing regular file; otherwise records a problem at `path`.
  bool checkFile(const std::filesystem::path& file, const std::string& path) {
    std::error_code ec;
    const auto status = std::filesystem::status(file, ec);
    if (ec || !std::filesystem::exists(status)) {
      problem(path, "file not found: " + file.string());
      return false;
    }
    if (!std::filesystem::is_regular_file(status)) {
      problem(path, "not a regular file: " + file.string());
      return false;
    }
    return true;
  }

  // ---- typed getters: each records a problem and returns nullopt when the value is wrong ----

  /// obj[key] if obj has it; a missing required key is a problem.
  const Json* member(const Json& obj, std::string_view key, const std::string& path, bool required,
                     const std::string& expectation) {
    auto it = obj.find(key);
    if (it != obj.end()) return &*it;
    if (required) expected(child(path, key), expectation, nullptr);
    return nullptr;
  }

  std::optional<std::string> string(const Json& obj, std::string_view key, const std::string& path, bool required) {
    const Json* v = member(obj, key, path, required, "a string");
    if (v == nullptr) return std::nullopt;
    if (!v->is_string()) {
      expected(child(path, key), "a string", v);
      return std::nullopt;
    }
    return v->get<std::string>();
  }

  std::optional<double> number(const Json& v, const std::string& path, const Range& range) {
    if (!v.is_number() || !range.contains(v.get<double>())) {
      expected(path, range.text(), &v);
      return std::nullopt;
    }
    return v.get<double>();
  }

  std::optional<float> number(const Json& obj, std::string_view key, const std::string& path, const Range& range,
                              bool required = false) {
    const Json* v = member(obj, key, path, required, range.text());
    if (v == nullptr) return std::nullopt;
    auto d = number(*v, child(path, key), range);
    return d ? std::optional<float>(static_cast<float>(*d)) : std::nullopt;
  }

  /// An array of exactly `n` numbers (n = 0: any count up to `maxCount`) within `range`.
  std::optional<std::vector<float>> numbers(const Json& v, const std::string& path, std::size_t n, const Range& range,
                                            std::size_t maxCount = 64) {
    const std::string what = n == 0 ? "an array of finite numbers" : "an array of " + std::to_string(n) + " finite numbers";
    if (!v.is_array() || (n != 0 && v.size() != n) || v.size() > maxCount) {
      expected(path, what, &v);
      return std::nullopt;
    }
    std::vector<float> out;
    bool ok = true;
    for (std::size_t i = 0; i < v.size(); ++i) {
      auto d = number(v[i], child(path, i), range);
      ok = ok && d.has_value();
      if (d) out.push_back(static_cast<float>(*d));
    }
    return ok ? std::optional(out) : std::nullopt;
  }

  std::optional<glm::vec3> vec3(const Json& obj, std::string_view key, const std::string& path, const Range& range,
                                bool required = false) {
    const Json* v = member(obj, key, path, required, "an array of 3 finite numbers");
    if (v == nullptr) return std::nullopt;
    auto xs = numbers(*v, child(path, key), 3, range);
    return xs ? std::optional(glm::vec3{(*xs)[0], (*xs)[1], (*xs)[2]}) : std::nullopt;
  }

  /// The object at obj[key] (nullptr if absent or not an object; the latter is a problem).
  const Json* object(const Json& obj, std::string_view key, const std::string& path, bool required) {
    const Json* v = member(obj, key, path, required, "an object");
    if (v != nullptr && !v->is_object()) {
      expected(child(path, key), "an object", v);
      return nullptr;
    }
    return v;
  }

  const Json* array(const Json& obj, std::string_view key, const std::string& path, bool required) {
    const Json* v = member(obj, key, path, required, "an array");
    if (v != nullptr && !v->is_array()) {
      expected(child(path, key), "an array", v);
      return nullptr;
    }
    return v;
  }

 private:
  std::string label_;
  std::filesystem::path baseDir_;
};

std::string listIds(const std::vector<std::string>& ids) {
  if (ids.empty()) return "none are defined";
  std::string out;
  for (std::size_t i = 0; i < ids.size() && i < 20; ++i) out += (i ? ", " : "") + ("\"" + ids[i] + "\"");
  if (ids.size() > 20) out += ", ... (" + std::to_string(ids.size()) + " in all)";
  return out;
}

/// Records `id` at `path`, reporting a duplicate.
void claimId(Parser& p, std::map<std::string, std::string>& seen, const std::string& id, const std::string& path,
             const std::string& kind) {
  auto [it, inserted] = seen.emplace(id, path);
  if (!inserted) p.problem(path, "duplicate " + kind + " id \"" + id + "\" (first defined at " + it->second + ")");
}

// ---------------------------------------------------------------- colliders

/// Fitted box of `mesh` for the "AABB"/"OBB" shorthand or empty params.
void fitCollider(ColliderDef& def, const MeshData& mesh) {
#if FW_SCENE_HAS_COLLISION
  const collision::FittedBox box = def.type == "aabb" ? collision::fitAABB(mesh.positions) : collision::fitOBB(mesh.positions);
  def.params = {box.min.x, box.min.y, box.min.z, box.max.x, box.max.y, box.max.z};
  def.local = box.frame;
#else
  // Until fw::collision is built: the per-axis min/max box (a valid, if loose, OBB too).
  glm::vec3 lo = mesh.positions.front(), hi = lo;
  for (const auto& q : mesh.positions) lo = glm::min(lo, q), hi = glm::max(hi, q);
  def.params = {lo.x, lo.y, lo.z, hi.x, hi.y, hi.z};
  def.local = glm::mat4{1.0f};
#endif
  def.fitted = true;
}

std::optional<ColliderDef> parseCollider(Parser& p, const Json& v, const std::string& path, const MeshData* mesh,
                                         bool inheritedVisible, int depth) {
  static const std::vector<std::string> kTypes = {"point", "sphere", "aabb", "obb", "capsule", "bvh"};
  ColliderDef def;
  if (v.is_string()) {
    const std::string t = lower(v.get<std::string>());
    if (t != "aabb" && t != "obb") {
      p.problem(path, "expected \"AABB\", \"OBB\" (fitted to the mesh) or a collider object, got the string \"" +
                          v.get<std::string>() + "\"");
      return std::nullopt;
    }
    def.type = t;
    def.visible = false;
    if (mesh != nullptr && !mesh->positions.empty()) fitCollider(def, *mesh);
    return def;
  }
  if (!v.is_object()) {
    p.expected(path, "a collider object or the string \"AABB\"/\"OBB\"", &v);
    return std::nullopt;
  }
  p.warnTypos(v, path, {"type", "visible", "params", "children"});
  bool ok = true;
  if (auto t = p.string(v, "type", path, true)) {
    def.type = lower(*t);
    if (def.type == "oobb") def.type = "obb";  // the course's CLD_OOBB
    if (std::find(kTypes.begin(), kTypes.end(), def.type) == kTypes.end()) {
      p.problem(child(path, "type"), "expected one of Point, Sphere, AABB, OBB, Capsule, BVH, got \"" + *t + "\"");
      ok = false;
    }
  } else {
    ok = false;
  }
  def.visible = inheritedVisible;
  if (const Json* vis = p.member(v, "visible", path, false, "true or false")) {
    if (vis->is_boolean()) {
      def.visible = vis->get<bool>();
    } else {
      p.expected(child(path, "visible"), "true or false", vis);
      ok = false;
    }
  }
  if (const Json* params = p.member(v, "params", path, false, "an array")) {
    if (auto xs = p.numbers(*params, child(path, "params"), 0, kCoordinate)) {
      def.params = *xs;
    } else {
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  const std::string paramsPath = child(path, "params");
  const std::size_t n = def.params.size();
  auto countProblem = [&](const std::string& expectation) {
    p.problem(paramsPath, "expected " + expectation + " for a " + def.type + " collider, got " + std::to_string(n) + " numbers");
    ok = false;
  };
  if (def.type == "point" && n != 3) countProblem("3 numbers [x,y,z]");
  if (def.type == "sphere") {
    if (n != 4) countProblem("4 numbers [x,y,z,r]");
    else if (def.params[3] < 0.0f) p.problem(child(paramsPath, 3), "expected a radius >= 0, got " + numberText(def.params[3])), ok = false;
  }
  if (def.type == "capsule") {
    if (n != 7) countProblem("7 numbers [x1,y1,z1,x2,y2,z2,r]");
    else if (def.params[6] < 0.0f) p.problem(child(paramsPath, 6), "expected a radius >= 0, got " + numberText(def.params[6])), ok = false;
  }
  if (def.type == "aabb" || def.type == "obb") {
    if (n == 0) {
      if (mesh != nullptr && !mesh->positions.empty()) fitCollider(def, *mesh);
    } else if (n != 6) {
      countProblem("6 numbers [xmin,ymin,zmin,xmax,ymax,zmax] (or none, to fit the mesh)");
    } else {
      for (int a = 0; a < 3; ++a) {
        if (def.params[static_cast<std::size_t>(a)] > def.params[static_cast<std::size_t>(a + 3)]) {
          p.problem(paramsPath, "expected min <= max on axis " + std::string(1, "xyz"[a]) + ", got min " +
                                    numberText(def.params[static_cast<std::size_t>(a)]) + " > max " +
                                    numberText(def.params[static_cast<std::size_t>(a + 3)]));
          ok = false;
        }
      }
    }
  }
  if (def.type == "bvh" && n != 0) countProblem("no params (a BVH's bound is the union of its children)");
  const Json* children = p.member(v, "children", path, false, "an array");
  if (def.type == "bvh") {
    if (children == nullptr || !children->is_array()) {
      p.expected(child(path, "children"), "an array of child colliders", children);
      return std::nullopt;
    }
    if (depth >= 16) {
      p.problem(child(path, "children"), "expected a BVH at most 16 levels deep");
      return std::nullopt;
    }
    for (std::size_t i = 0; i < children->size(); ++i) {
      auto c = parseCollider(p, (*children)[i], child(child(path, "children"), i), mesh, def.visible, depth + 1);
      if (c) def.children.push_back(std::move(*c));
      else ok = false;
    }
  } else if (children != nullptr) {
    p.problem(child(path, "children"), "expected children only on a BVH collider, got them on a " + def.type);
    ok = false;
  }
  return ok ? std::optional(std::move(def)) : std::nullopt;
}

// ---------------------------------------------------------------- sections

struct AssetDef {
  std::filesystem::path file;
  MeshFormat format = MeshFormat::Gltf;
  bool fileOk = false;
};

std::optional<MeshFormat> meshFormat(Parser& p, const std::string& value, const std::string& path, bool allowAsset,
                                     bool& isAsset) {
  const std::string f = lower(value);
  isAsset = false;
  if (f == "obj") return MeshFormat::Obj;
  if (f == "gltf" || f == "glb") return MeshFormat::Gltf;
  if (f == "asset" && allowAsset) {
    isAsset = true;
    return MeshFormat::Gltf;
  }
  if (f == "mgcg") {
    p.problem(path, "the course's encrypted MGCG container is not supported; convert the model to glTF or OBJ");
    return std::nullopt;
  }
  p.problem(path, std::string("expected \"OBJ\", \"GLTF\"") + (allowAsset ? " or \"ASSET\"" : "") + ", got \"" + value + "\"");
  return std::nullopt;
}

std::map<std::string, AssetDef> parseAssets(Parser& p, const Json& root) {
  std::map<std::string, AssetDef> assets;
  const Json* list = p.array(root, "assets", "", false);
  if (list == nullptr) return assets;
  std::map<std::string, std::string> seen;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string path = child("/assets", i);
    const Json& a = (*list)[i];
    if (!a.is_object()) {
      p.expected(path, "an asset object {\"id\", \"file\", \"format\"}", &a);
      continue;
    }
    p.warnTypos(a, path, {"id", "file", "format"});
    auto id = p.string(a, "id", path, true);
    auto file = p.string(a, "file", path, true);
    auto format = p.string(a, "format", path, false);
    if (id) claimId(p, seen, *id, child(path, "id"), "asset");
    AssetDef def;
    bool isAsset = false;
    if (format) {
      auto f = meshFormat(p, *format, child(path, "format"), false, isAsset);
      if (!f) continue;
      def.format = *f;
    } else if (file) {
      def.format = lower(std::filesystem::path(*file).extension().string()) == ".obj" ? MeshFormat::Obj : MeshFormat::Gltf;
    }
    if (!id || !file) continue;
    def.file = p.resolve(*file);
    def.fileOk = p.checkFile(def.file, child(path, "file"));
    assets.emplace(*id, def);
  }
  return assets;
}

void parseModels(Parser& p, const Json& root, const std::map<std::string, AssetDef>& assets, Scene& scene) {
  const Json* list = p.array(root, "models", "", true);
  if (list == nullptr) return;
  std::map<std::string, std::string> seen;
  std::vector<std::string> assetIds;
  for (const auto& [id, a] : assets) assetIds.push_back(id);
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string path = child("/models", i);
    const Json& m = (*list)[i];
    if (!m.is_object()) {
      p.expected(path, "a model object {\"id\", \"VD\", \"model\", \"format\"}", &m);
      continue;
    }
    p.warnTypos(m, path, {"id", "VD", "model", "format", "node", "collider"});
    Model model;
    auto id = p.string(m, "id", path, true);
    if (id) claimId(p, seen, *id, child(path, "id"), "model");
    if (auto vd = p.string(m, "VD", path, false)) model.vertexDescriptor = *vd;
    auto file = p.string(m, "model", path, true);
    auto format = p.string(m, "format", path, false);
    if (const Json* node = p.member(m, "node", path, false, "a mesh name or index")) {
      if (node->is_string()) model.node = node->get<std::string>();
      else if (node->is_number_unsigned()) model.node = std::to_string(node->get<std::uint64_t>());
      else p.expected(child(path, "node"), "a mesh name (string) or index (integer >= 0)", node);
    }
    bool isAsset = false;
    bool fileOk = false;
    if (format) {
      if (auto f = meshFormat(p, *format, child(path, "format"), true, isAsset)) model.format = *f;
    } else if (file) {
      model.format = lower(std::filesystem::path(*file).extension().string()) == ".obj" ? MeshFormat::Obj : MeshFormat::Gltf;
    }
    if (file && isAsset) {
      auto it = assets.find(*file);
      if (it == assets.end()) {
        p.problem(child(path, "model"), "unknown asset id \"" + *file + "\" (known assets: " + listIds(assetIds) + ")");
      } else {
        model.file = it->second.file;
        model.format = it->second.format;
        fileOk = it->second.fileOk;  // a missing asset file is reported once, at /assets
      }
    } else if (file && format) {
      model.file = p.resolve(*file);
      fileOk = p.checkFile(model.file, child(path, "model"));
    } else if (file) {
      model.file = p.resolve(*file);
      fileOk = p.checkFile(model.file, child(path, "model"));
    }
    if (fileOk) {
      try {
        model.mesh = loadMesh(model.file, model.format, model.node);
      } catch (const std::exception& e) {
        p.problem(child(path, "model"), e.what());
      }
    }
    if (const Json* c = p.member(m, "collider", path, false, "a collider")) {
      const MeshData* mesh = model.mesh.positions.empty() ? nullptr : &model.mesh;
      try {
        model.collider = parseCollider(p, *c, child(path, "collider"), mesh, false, 0);
      } catch (const std::exception& e) {  // fitting rejects NaN/Inf vertices
        p.problem(child(path, "collider"), std::string("cannot fit the collider: ") + e.what());
      }
    }
    if (id) {
      model.id = *id;
      scene.models.push_back(std::move(model));
    }
  }
}

void parseTextures(Parser& p, const Json& root, Scene& scene) {
  const Json* list = p.array(root, "textures", "", false);
  if (list == nullptr) return;
  std::map<std::string, std::string> seen;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string path = child("/textures", i);
    const Json& t = (*list)[i];
    if (!t.is_object()) {
      p.expected(path, "a texture object {\"id\", \"texture\", \"format\"}", &t);
      continue;
    }
    p.warnTypos(t, path, {"id", "texture", "format"});
    Texture tex;
    auto id = p.string(t, "id", path, true);
    if (id) claimId(p, seen, *id, child(path, "id"), "texture");
    if (auto file = p.string(t, "texture", path, true)) {
      tex.file = p.resolve(*file);
      p.checkFile(tex.file, child(path, "texture"));
    }
    if (auto format = p.string(t, "format", path, false)) {
      if (*format == "C" || *format == "c") tex.srgb = true;
      else if (*format == "D" || *format == "d") tex.srgb = false;
      else p.problem(child(path, "format"), "expected \"C\" (colour, sRGB) or \"D\" (linear data), got \"" + *format + "\"");
    }
    if (id) {
      tex.id = *id;
      scene.textures.push_back(std::move(tex));
    }
  }
}

/// world = T * Ry * Rx * Rz * S (the course's order), or "matrix" (column-major).
std::optional<glm::mat4> parseTransform(Parser& p, const Json& e, const std::string& path) {
  const Json* matrix = p.member(e, "matrix", path, false, "");
  const bool hasTrs = e.contains("translate") || e.contains("eulerAngles") || e.contains("scale");
  if (matrix != nullptr) {
    if (hasTrs) {
      p.problem(path, "expected either \"matrix\" or \"translate\"/\"eulerAngles\"/\"scale\", got both");
      return std::nullopt;
    }
    auto xs = p.numbers(*matrix, child(path, "matrix"), 16, kCoordinate);
    if (!xs) return std::nullopt;
    const glm::mat4 m = glm::make_mat4(xs->data());
    if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f) {
      p.problem(child(path, "matrix"), "expected an affine matrix (column-major: elements 3, 7, 11 = 0 and 15 = 1), got " +
                                           numberText(m[0][3]) + ", " + numberText(m[1][3]) + ", " + numberText(m[2][3]) +
                                           ", " + numberText(m[3][3]));
      return std::nullopt;
    }
    return m;
  }
  bool ok = true;
  glm::vec3 t{0.0f}, r{0.0f}, s{1.0f};
  if (e.contains("translate")) {
    auto v = p.vec3(e, "translate", path, kCoordinate);
    ok = ok && v.has_value();
    if (v) t = *v;
  }
  if (e.contains("eulerAngles")) {
    auto v = p.vec3(e, "eulerAngles", path, kCoordinate);
    ok = ok && v.has_value();
    if (v) r = *v;
  }
  if (const Json* sc = p.member(e, "scale", path, false, "")) {
    if (sc->is_number()) {  // uniform scale
      auto v = p.number(*sc, child(path, "scale"), kCoordinate);
      ok = ok && v.has_value();
      if (v) s = glm::vec3{static_cast<float>(*v)};
    } else {
      auto v = p.vec3(e, "scale", path, kCoordinate);
      ok = ok && v.has_value();
      if (v) s = *v;
    }
  }
  if (!ok) return std::nullopt;
  glm::mat4 w = glm::translate(glm::mat4{1.0f}, t);
  w = glm::rotate(w, glm::radians(r.y), glm::vec3{0, 1, 0});
  w = glm::rotate(w, glm::radians(r.x), glm::vec3{1, 0, 0});
  w = glm::rotate(w, glm::radians(r.z), glm::vec3{0, 0, 1});
  return glm::scale(w, s);
}

void parseInstances(Parser& p, const Json& root, Scene& scene) {
  const Json* groups = p.array(root, "instances", "", true);
  if (groups == nullptr) return;
  std::vector<std::string> modelIds, textureIds;
  for (const auto& m : scene.models) modelIds.push_back(m.id);
  for (const auto& t : scene.textures) textureIds.push_back(t.id);
  std::map<std::string, std::string> seen;
  for (std::size_t g = 0; g < groups->size(); ++g) {
    const std::string gpath = child("/instances", g);
    const Json& group = (*groups)[g];
    if (!group.is_object()) {
      p.expected(gpath, "an object {\"technique\", \"elements\"}", &group);
      continue;
    }
    p.warnTypos(group, gpath, {"technique", "elements"});
    Technique technique;
    if (auto name = p.string(group, "technique", gpath, true)) technique.name = *name;
    const Json* elements = p.array(group, "elements", gpath, true);
    if (elements == nullptr) continue;
    for (std::size_t i = 0; i < elements->size(); ++i) {
      const std::string path = child(child(gpath, "elements"), i);
      const Json& e = (*elements)[i];
      if (!e.is_object()) {
        p.expected(path, "an instance object {\"id\", \"model\", \"texture\", transform}", &e);
        continue;
      }
      p.warnTypos(e, path, {"id", "model", "texture", "matrix", "translate", "eulerAngles", "scale", "color",
                            "specular", "shininess"});
      Instance inst;
      bool ok = true;
      auto model = p.string(e, "model", path, true);
      if (model) {
        inst.model = *model;
        if (std::find(modelIds.begin(), modelIds.end(), *model) == modelIds.end()) {
          p.problem(child(path, "model"), "unknown model id \"" + *model + "\" (known models: " + listIds(modelIds) + ")");
          ok = false;
        }
      } else {
        ok = false;
      }
      if (e.contains("id")) {
        auto id = p.string(e, "id", path, false);
        if (id) {
          inst.id = *id;
          claimId(p, seen, *id, child(path, "id"), "instance");
        }
        ok = ok && id.has_value();
      } else if (model) {
        inst.id = *model + "#" + std::to_string(scene.instanceCount() + technique.instances.size());
      }
      if (const Json* tex = p.member(e, "texture", path, false, "")) {
        std::vector<const Json*> names;
        if (tex->is_string()) names.push_back(tex);
        else if (tex->is_array()) for (const auto& t : *tex) names.push_back(&t);
        else p.expected(child(path, "texture"), "an array of texture ids", tex), ok = false;
        for (std::size_t k = 0; k < names.size(); ++k) {
          const std::string tpath = tex->is_string() ? child(path, "texture") : child(child(path, "texture"), k);
          if (!names[k]->is_string()) {
            p.expected(tpath, "a texture id (string)", names[k]);
            ok = false;
            continue;
          }
          const std::string name = names[k]->get<std::string>();
          if (std::find(textureIds.begin(), textureIds.end(), name) == textureIds.end()) {
            p.problem(tpath, "unknown texture id \"" + name + "\" (known textures: " + listIds(textureIds) + ")");
            ok = false;
          }
          inst.textures.push_back(name);
        }
      }
      if (auto w = parseTransform(p, e, path)) inst.world = *w;
      else ok = false;
      if (e.contains("color")) {
        auto c = p.vec3(e, "color", path, kNonNegative);
        if (c) inst.color = *c;
        else ok = false;
      }
      if (e.contains("specular")) {
        auto s = p.number(e, "specular", path, kNonNegative);
        if (s) inst.specular = *s;
        else ok = false;
      }
      if (e.contains("shininess")) {
        auto s = p.number(e, "shininess", path, kPositive);
        if (s) inst.shininess = *s;
        else ok = false;
      }
      if (ok) technique.instances.push_back(std::move(inst));
    }
    scene.techniques.push_back(std::move(technique));
  }
}

void parseCamera(Parser& p, const Json& root, Scene& scene) {
  const Json* cam = p.object(root, "camera", "", false);
  if (cam == nullptr) return;
  const std::string path = "/camera";
  p.warnTypos(*cam, path, {"position", "target", "up", "fovY", "near", "far"});
  Camera& c = scene.camera;
  bool ok = true;
  auto take = [&](auto value, auto& into) {
    if (value) into = *value;
    else ok = false;
  };
  if (cam->contains("position")) take(p.vec3(*cam, "position", path, kCoordinate), c.position);
  if (cam->contains("target")) take(p.vec3(*cam, "target", path, kCoordinate), c.target);
  if (cam->contains("up")) take(p.vec3(*cam, "up", path, kCoordinate), c.up);
  if (cam->contains("fovY")) take(p.number(*cam, "fovY", path, Range{0.0, 180.0, true, true}), c.fovYDegrees);
  if (cam->contains("near")) take(p.number(*cam, "near", path, kPositive), c.nearPlane);
  if (cam->contains("far")) take(p.number(*cam, "far", path, kPositive), c.farPlane);
  if (!ok) return;
  const glm::vec3 d = c.target - c.position;
  if (glm::length(d) == 0.0f) {
    p.problem(child(path, "target"), "expected a target different from the camera position, got the same point");
  } else if (glm::length(c.up) == 0.0f || glm::length(glm::cross(glm::normalize(d), glm::normalize(c.up))) < 1e-6f) {
    p.problem(child(path, "up"), "expected an up vector not parallel to the view direction (target - position), got a parallel or zero one");
  }
  if (c.farPlane <= c.nearPlane) {
    p.problem(child(path, "far"), "expected far > near (" + numberText(c.nearPlane) + "), got " + numberText(c.farPlane));
  }
}

void parseLights(Parser& p, const Json& root, Scene& scene) {
  const Json* lights = p.object(root, "lights", "", false);
  if (lights == nullptr) return;
  const std::string path = "/lights";
  p.warnTypos(*lights, path, {"ambient", "point"});
  if (lights->contains("ambient")) {
    if (auto a = p.vec3(*lights, "ambient", path, kNonNegative)) scene.lights.ambient = *a;
  }
  const Json* points = p.array(*lights, "point", path, false);
  if (points == nullptr) return;
  for (std::size_t i = 0; i < points->size(); ++i) {
    const std::string lpath = child(child(path, "point"), i);
    const Json& l = (*points)[i];
    if (!l.is_object()) {
      p.expected(lpath, "a point light {\"position\", \"color\", \"intensity\", \"radius\"}", &l);
      continue;
    }
    p.warnTypos(l, lpath, {"position", "color", "intensity", "radius"});
    PointLight light;
    bool ok = true;
    if (auto v = p.vec3(l, "position", lpath, kCoordinate, true)) light.position = *v;
    else ok = false;
    if (l.contains("color")) {
      if (auto v = p.vec3(l, "color", lpath, kNonNegative)) light.color = *v;
      else ok = false;
    }
    if (l.contains("intensity")) {
      if (auto v = p.number(l, "intensity", lpath, kNonNegative)) light.intensity = *v;
      else ok = false;
    }
    if (l.contains("radius")) {
      if (auto v = p.number(l, "radius", lpath, kPositive)) light.radius = *v;
      else ok = false;
    }
    if (ok) scene.lights.points.push_back(light);
  }
}

void parseRender(Parser& p, const Json& root, Scene& scene) {
  const Json* r = p.object(root, "render", "", false);
  if (r == nullptr) return;
  const std::string path = "/render";
  p.warnTypos(*r, path, {"mode", "view", "clearColor", "width", "height"});
  RenderSettings& s = scene.render;
  auto choice = [&](std::string_view key, const std::vector<std::string>& choices, std::string& into) {
    auto v = p.string(*r, key, path, false);
    if (!v) return;
    if (std::find(choices.begin(), choices.end(), *v) == choices.end()) {
      std::string list;
      for (const auto& c : choices) list += (list.empty() ? "" : "|") + c;
      p.problem(child(path, key), "expected one of " + list + ", got \"" + *v + "\"");
      return;
    }
    into = *v;
  };
  choice("mode", {"forward", "deferred"}, s.mode);
  choice("view", {"composite", "albedo", "normal", "position", "depth"}, s.view);
  if (r->contains("clearColor")) {
    if (auto c = p.vec3(*r, "clearColor", path, kUnit)) s.clearColor = *c;
  }
  for (std::string_view key : {"width", "height"}) {
    const Json* v = p.member(*r, key, path, false, "");
    if (v == nullptr) continue;
    if (!v->is_number_integer() || v->get<std::int64_t>() < 1 || v->get<std::int64_t>() > 16384) {
      p.expected(child(path, key), "an integer in [1, 16384]", v);
      continue;
    }
    (key == "width" ? s.width : s.height) = static_cast<std::uint32_t>(v->get<std::int64_t>());
  }
}

/// Deepest nesting of [ and { outside strings; stops counting past `limit`.
std::pair<int, std::size_t> nestingDepth(const std::string& text, int limit) {
  int depth = 0;
  bool inString = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') inString = false;
      continue;
    }
    if (c == '"') inString = true;
    else if (c == '[' || c == '{') {
      if (++depth > limit) return {depth, i};
    } else if (c == ']' || c == '}') {
      depth = std::max(0, depth - 1);
    }
  }
  return {depth, text.size()};
}

Scene parseText(const std::string& text, const std::filesystem::path& file) {
  const std::string label = file.string();
  Parser p(label, file.parent_path());
  Scene scene;
  scene.file = file;
  auto fail = [&]() -> Scene {
    // Likely typos explain many errors (a misspelt "models" is also a missing one), so they come along.
    for (const auto& w : p.warnings) p.problems.push_back("warning: " + w);
    throw SceneError(label + ": " + std::to_string(p.problems.size()) + (p.problems.size() == 1 ? " problem" : " problems"),
                     p.problems);
  };
  if (auto [depth, at] = nestingDepth(text, kMaxDepth); depth > kMaxDepth) {
    p.problem("", "expected JSON nested at most " + std::to_string(kMaxDepth) + " levels deep, got deeper nesting at byte " +
                      std::to_string(at));
    return fail();
  }
  Json root;
  try {
    root = Json::parse(text, nullptr, true, /*ignore_comments=*/true);
  } catch (const Json::exception& e) {
    p.problem("", std::string("not valid JSON: ") + e.what());
    return fail();
  }
  if (!root.is_object()) {
    p.expected("", "a JSON object with \"models\" and \"instances\"", &root);
    return fail();
  }
  p.warnTypos(root, "", {"assets", "models", "textures", "instances", "camera", "lights", "render"});
  const auto assets = parseAssets(p, root);
  parseModels(p, root, assets, scene);
  parseTextures(p, root, scene);
  parseInstances(p, root, scene);
  parseCamera(p, root, scene);
  parseLights(p, root, scene);
  parseRender(p, root, scene);
  if (!p.problems.empty()) return fail();
  scene.warnings = std::move(p.warnings);
  return scene;
}

}  // namespace

Scene loadSceneFromText(const std::string& text, const std::filesystem::path& file) {
  try {
    return parseText(text, file);
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& e) {
    // Nothing should reach here; if something does, it is still reported as a scene problem.
    const std::string problem = file.string() + ": internal error while reading the scene: " + e.what();
    throw SceneError(file.string() + ": 1 problem", {problem});
  }
}

Scene loadScene(const std::filesystem::path& file) {
  const std::string label = file.string();
  auto single = [&](const std::string& what) {
    return SceneError(label + ": 1 problem", {label + ": " + what});
  };
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status)) {
    throw single("file not found (looked for " + std::filesystem::absolute(file, ec).lexically_normal().string() + ")");
  }
  if (std::filesystem::is_directory(status)) throw single("is a directory, expected a scene JSON file");
  if (!std::filesystem::is_regular_file(status)) throw single("is not a regular file");
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) throw single("cannot read the file size: " + ec.message());
  if (size > kMaxFileBytes) {
    throw single("expected a scene file of at most 64 MiB, got " + std::to_string(size) + " bytes");
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw single("cannot open the file for reading");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) throw single("could not read the whole file");
  return loadSceneFromText(text, file);
}

}  // namespace fw::scene
