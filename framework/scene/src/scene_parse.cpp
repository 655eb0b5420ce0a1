// loadScene: reads the course's scene JSON (plus camera, lights, render) into fw::scene::Scene.
//
// Every problem is collected, not just the first, as "FILE: /json/pointer: expected ..., got ..."
// (fw::json's dialect, shared with the shape codec). Robustness: the file is size-limited, its
// nesting depth is checked by a SAX pass before nlohmann builds the document (which also names
// the JSON path, line and column of a syntax error or of a number such as 1e400), and every value is type-checked
// before it is read (fw::json::Reader), so no input can crash or hang the loader. The sections are
// in scene_assets.cpp and scene_frame.cpp.
#include "scene_reader.hpp"

#include <algorithm>
#include <fstream>

namespace fw::scene {

namespace detail {

SceneReader::SceneReader(const std::filesystem::path& file)
    : fw::json::Reader(file.string()), baseDir_(file.parent_path()) {}

std::filesystem::path SceneReader::resolve(const std::string& file) const {
  return (baseDir_ / std::filesystem::path(file)).lexically_normal();
}

bool SceneReader::checkFile(const std::filesystem::path& file, const std::string& path) {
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

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string child(const std::string& path, std::string_view key) { return path + "/" + fw::json::escapeToken(key); }
std::string child(const std::string& path, std::size_t index) { return path + "/" + std::to_string(index); }

std::string listIds(const std::vector<std::string>& ids) {
  if (ids.empty()) return "none are defined";
  std::string out;
  for (std::size_t i = 0; i < ids.size() && i < 20; ++i) out += (i ? ", " : "") + ("\"" + ids[i] + "\"");
  if (ids.size() > 20) out += ", ... (" + std::to_string(ids.size()) + " in all)";
  return out;
}

/// Records `id` at `path`, reporting a duplicate.
void claimId(SceneReader& p, std::map<std::string, std::string>& seen, const std::string& id, const std::string& path,
             const std::string& kind) {
  auto [it, inserted] = seen.emplace(id, path);
  if (!inserted) p.problem(path, "duplicate " + kind + " id \"" + id + "\" (first defined at " + it->second + ")");
}
}  // namespace detail

namespace {

using namespace detail;

constexpr std::uintmax_t kMaxFileBytes = 64u << 20;
constexpr std::size_t kMaxDepth = 64;

Scene parseText(const std::string& text, const std::filesystem::path& file) {
  const std::string label = file.string();
  SceneReader p(file);
  Scene scene;
  scene.file = file;
  auto fail = [&]() -> Scene {
    // Likely typos explain many errors (a misspelt "models" is also a missing one), so they come along.
    for (const auto& w : p.warnings) p.problems.push_back("warning: " + w);
    throw SceneError(
        label + ": " + std::to_string(p.problems.size()) + (p.problems.size() == 1 ? " problem" : " problems"),
        p.problems);
  };
  std::optional<Json> parsed = p.parse(text, /*ignoreComments=*/true, kMaxDepth);
  if (!parsed) return fail();
  const Json& root = *parsed;
  if (!root.is_object()) {
    p.expected("", "a JSON object with \"models\" and \"instances\"", &root);
    return fail();
  }
  p.warnUnknown(root, "", {"assets", "models", "textures", "instances", "camera", "lights", "render"});
  const auto assets = parseAssets(p, root);
  parseModels(p, root, assets, scene);
  parseTextures(p, root, scene);
  parseInstances(p, root, scene);
  parseCamera(p, root, scene);
  parseLights(p, root, scene);
  parseRender(p, root, scene);
  if (!p.ok()) return fail();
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
  auto single = [&](const std::string& what) { return SceneError(label + ": 1 problem", {label + ": " + what}); };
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
