// Internal to fw::scene: what the scene sections share. SceneReader is fw::json::Reader (the typed
// getters and the one error dialect, "FILE: /json/pointer: expected ..., got ...") plus the scene
// file's folder, against which relative paths resolve. Sections are split by what they read:
// scene_assets.cpp (assets, models and their colliders, textures: everything that loads a file)
// and scene_frame.cpp (instances, camera, lights, render); scene_parse.cpp runs them in order.
#pragma once

#include "fw/base/json_reader.hpp"
#include "fw/scene/scene.hpp"

#include <filesystem>
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace fw::scene::detail {

using Json = fw::json::Json;
using fw::json::kCoordinate;
using fw::json::kNonNegative;
using fw::json::kPositive;
using fw::json::kUnit;
using fw::json::Range;

/// The reader of one scene file.
class SceneReader : public fw::json::Reader {
 public:
  /// `file` labels every message; relative paths resolve against its folder.
  explicit SceneReader(const std::filesystem::path& file);

  /// The scene-relative `file` as a path from here.
  [[nodiscard]] std::filesystem::path resolve(const std::string& file) const;
  /// True when `file` names an existing regular file; otherwise records a problem at `path`.
  bool checkFile(const std::filesystem::path& file, const std::string& path);

 private:
  std::filesystem::path baseDir_;
};

/// Lower-cased copy.
[[nodiscard]] std::string lower(std::string s);
/// path + "/" + key (escaped) as text: scene sections are at most 64 levels deep.
[[nodiscard]] std::string child(const std::string& path, std::string_view key);
/// path + "/" + index as text.
[[nodiscard]] std::string child(const std::string& path, std::size_t index);
/// "\"a\", \"b\"" (at most 20), or "none are defined".
[[nodiscard]] std::string listIds(const std::vector<std::string>& ids);
/// Records `id` at `path` in `seen`, reporting a duplicate of `kind`.
void claimId(SceneReader& p, std::map<std::string, std::string>& seen, const std::string& id, const std::string& path,
             const std::string& kind);

/// Calls fn(element, elementPath) for each element of the array `list` (nullptr: none) that is an
/// object, after warning about keys within two edits of `known`; any other element is a problem
/// "expected WHAT". Paths are listPath/0, listPath/1, ...
template <class Fn>
void forEachObject(SceneReader& p, const Json* list, const std::string& listPath, const std::string& what,
                   std::initializer_list<std::string_view> known, Fn&& fn) {
  if (list == nullptr) return;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string path = child(listPath, i);
    const Json& item = (*list)[i];
    if (!item.is_object()) {
      p.expected(path, what, &item);
      continue;
    }
    p.warnUnknown(item, path, known);
    fn(item, path);
  }
}

/// One entry of "assets": a glTF/OBJ file that models refer to by id.
struct AssetDef {
  std::filesystem::path file;
  MeshFormat format = MeshFormat::Gltf;
  bool fileOk = false;
};

/// "assets" (optional).
[[nodiscard]] std::map<std::string, AssetDef> parseAssets(SceneReader& p, const Json& root);
/// "models", with their meshes and colliders.
void parseModels(SceneReader& p, const Json& root, const std::map<std::string, AssetDef>& assets, Scene& scene);
/// "textures" (optional), each file's header checked.
void parseTextures(SceneReader& p, const Json& root, Scene& scene);
/// "instances" grouped by technique (after models and textures: it checks their ids).
void parseInstances(SceneReader& p, const Json& root, Scene& scene);
/// "camera" (optional).
void parseCamera(SceneReader& p, const Json& root, Scene& scene);
/// "lights" (optional).
void parseLights(SceneReader& p, const Json& root, Scene& scene);
/// "render" (optional).
void parseRender(SceneReader& p, const Json& root, Scene& scene);

}  // namespace fw::scene::detail
