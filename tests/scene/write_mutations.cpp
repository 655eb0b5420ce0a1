// Writes a sample of mutated scenes (plus empty, binary, invalid-UTF-8 and directory "scenes") into
// the folder given on the command line, for the CLI test that runs `testbed scene-check` on each.
// Asset paths are made absolute first, so that a mutated scene still finds the shipped meshes.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mutations.hpp"

namespace {
void write(const std::filesystem::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: scene_write_mutations OUT_DIR\n");
    return 2;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  const std::filesystem::path scenes = std::filesystem::path(TESTBED_SOURCE_DIR) / "scenes";
  std::size_t written = 0;
  for (const char* name : {"shapes", "colliders", "many_lights"}) {
    std::ifstream in(scenes / (std::string(name) + ".json"), std::ios::binary);
    if (!in) continue;
    std::stringstream ss;
    ss << in.rdbuf();
    std::string text = ss.str();
    const std::string from = "\"assets/", to = "\"" + (scenes / "assets").string() + "/";
    for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
    write(out / (std::string(name) + "_original.json"), text);
    const auto mutations = scene_test::mutateScene(text, 0x5eed0000u + written, 30);
    for (std::size_t i = 0; i < mutations.size(); ++i) {
      write(out / (std::string(name) + "_" + std::to_string(i) + ".json"), mutations[i].text);
    }
    written += mutations.size() + 1;
  }
  write(out / "empty.json", "");
  write(out / "binary.json", std::string("\x00\x01\xff\xfe\x7f{[\"", 8));
  write(out / "invalid_utf8.json", "{\"models\": [{\"id\": \"\xff\xfe\", \"model\": \"x.obj\"}], \"instances\": []}");
  std::filesystem::create_directories(out / "directory.json");
  std::printf("wrote %zu mutated scenes and 4 special files to %s\n", written, out.string().c_str());
  return written == 0 ? 1 : 0;
}
