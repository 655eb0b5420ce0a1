// Helpers shared by the scene tests.
#pragma once

#include <filesystem>
#include <fstream>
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

}  // namespace scene_test
