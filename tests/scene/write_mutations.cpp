// Writes a sample of mutated scenes (plus empty, binary, invalid-UTF-8 and directory "scenes") into
// the folder given on the command line, for the CLI test that runs `testbed scene-check` on each.
// Asset paths are made absolute first, so that a mutated scene still finds the shipped meshes.
#include <cstdio>
#include <filesystem>

#include "mutations.hpp"
#include "test_util.hpp"

using scene_test::writeText;

int main(int argc, char** argv) {
  const auto folder = scene_test::outputFolder(argc, argv, "scene_write_mutations");
  if (!folder) return 2;
  const std::filesystem::path& out = *folder;
  std::size_t written = 0;
  for (const char* name : {"shapes", "colliders", "many_lights"}) {
    const auto file = scene_test::scenesDir() / (std::string(name) + ".json");
    if (!std::filesystem::exists(file)) continue;
    const std::string text = scene_test::withAbsoluteAssets(scene_test::readText(file));
    writeText(out / (std::string(name) + "_original.json"), text);
    const auto mutations = scene_test::mutateScene(text, 0x5eed0000u + written, 30);
    for (std::size_t i = 0; i < mutations.size(); ++i) {
      writeText(out / (std::string(name) + "_" + std::to_string(i) + ".json"), mutations[i].text);
    }
    written += mutations.size() + 1;
  }
  writeText(out / "empty.json", "");
  writeText(out / "binary.json", std::string("\x00\x01\xff\xfe\x7f{[\"", 8));
  writeText(out / "invalid_utf8.json",
            "{\"models\": [{\"id\": \"\xff\xfe\", \"model\": \"x.obj\"}], \"instances\": []}");
  std::filesystem::create_directories(out / "directory.json");
  std::printf("wrote %zu mutated scenes and 4 special files to %s\n", written, out.string().c_str());
  return written == 0 ? 1 : 0;
}
