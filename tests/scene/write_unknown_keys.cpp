// Writes the unknown-key mutants of every shipped scene (scenes/*.json, scenes/checks/*.json) into
// the folder given on the command line, for tests/cli/strict_scenes.cmake:
//   NAME_all.json    every object of the scene given the key "zzUnknownKey" at once, and
//   NAME_all.paths   the JSON path of each of those keys, one per line;
//   NAME_K.json      one such key only, on the first object of each kind (array indices aside),
//   single.txt       "FILE|PATH" per single mutant.
// Asset paths are made absolute first, so that a mutant still finds the shipped meshes.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>

#include "mutations.hpp"
#include "test_util.hpp"

int main(int argc, char** argv) {
  constexpr const char* kKey = "zzUnknownKey";
  using Json = nlohmann::json;
  const auto folder = scene_test::outputFolder(argc, argv, "scene_write_unknown_keys");
  if (!folder) return 2;
  const std::filesystem::path& out = *folder;
  const std::filesystem::path scenes = scene_test::scenesDir();
  std::ofstream single(out / "single.txt");
  std::size_t scenesWritten = 0, singles = 0;
  for (const auto& dir : {scenes, scenes / "checks"}) {
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
      if (entry.path().extension() != ".json") continue;
      const std::string name = (dir == scenes ? "" : "checks_") + entry.path().stem().string();
      const Json original = Json::parse(scene_test::withAbsoluteAssets(scene_test::readText(entry.path())));
      std::vector<Json::json_pointer> pointers;
      scene_test::collectPointers(original, Json::json_pointer{}, pointers);
      Json all = original;
      std::string paths;
      std::set<std::string> kinds;
      for (const auto& p : pointers) {
        if (!original.at(p).is_object()) continue;
        const Json::json_pointer key = p / kKey;
        all[key] = 1;
        paths += key.to_string() + "\n";
        const std::string kind = std::regex_replace(p.to_string(), std::regex("/[0-9]+"), "/N");
        if (!kinds.insert(kind).second) continue;
        Json one = original;
        one[key] = 1;
        const auto file = out / (name + "_" + std::to_string(kinds.size()) + ".json");
        scene_test::writeText(file, one.dump(1));
        single << file.string() << "|" << key.to_string() << "\n";
        ++singles;
      }
      scene_test::writeText(out / (name + "_all.json"), all.dump(1));
      scene_test::writeText(out / (name + "_all.paths"), paths);
      ++scenesWritten;
    }
  }
  std::printf("wrote the unknown-key mutants of %zu scenes (%zu single ones) to %s\n", scenesWritten, singles,
              out.string().c_str());
  return scenesWritten == 0 ? 1 : 0;
}
