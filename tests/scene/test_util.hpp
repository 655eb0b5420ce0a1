// Helpers shared by the scene tests.
#pragma once

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace scene_test {

inline std::filesystem::path sourceDir() { return TESTBED_SOURCE_DIR; }
inline std::filesystem::path scenesDir() { return sourceDir() / "scenes"; }

inline std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// Writes `text` to `file` byte for byte.
inline void writeText(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary) << text;
}

/// A scene's `text` with its "assets/..." and "../assets/..." paths made absolute (scenes/assets),
/// so that a copy written elsewhere still finds the shipped meshes.
inline std::string withAbsoluteAssets(std::string text) {
  std::string to = "\"";
  to += (scenesDir() / "assets").string();
  to += '/';
  for (const std::string from : {"\"../assets/", "\"assets/"}) {
    for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
      text.replace(at, from.size(), to);
  }
  return text;
}

/// The OUT_DIR of a scene writer's command line (`program` OUT_DIR), made empty; nullopt, with the
/// usage printed, unless there is exactly one argument.
inline std::optional<std::filesystem::path> outputFolder(int argc, char** argv, const char* program) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", program);
    return std::nullopt;
  }
  const std::filesystem::path out = argv[1];
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  return out;
}

}  // namespace scene_test
