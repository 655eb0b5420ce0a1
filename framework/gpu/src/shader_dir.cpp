#include "fw/gpu/shader_dir.hpp"

#include <cstdint>
#include <cstdlib>
#include <fstream>

#include "fw/base/error.hpp"

#ifndef TESTBED_SHADER_DIR
#define TESTBED_SHADER_DIR "shaders"
#endif

namespace fw::gpu {

std::filesystem::path shaderDir() {
  if (const char* env = std::getenv("TESTBED_SHADER_DIR"); env != nullptr && *env != '\0') return env;
  return TESTBED_SHADER_DIR;
}

std::filesystem::path shaderPath(const std::filesystem::path& name) {
  std::filesystem::path p = name;
  if (p.extension() != ".spv") p += ".spv";
  return p.is_absolute() ? p : shaderDir() / p;
}

std::vector<std::uint32_t> readSpirv(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary | std::ios::ate);
  if (!in) {
    throw Error("cannot open shader '" + file.string() +
                "': build the testbed_shaders target, or point TESTBED_SHADER_DIR at the folder with the .spv files");
  }
  const auto size = static_cast<std::size_t>(in.tellg());
  if (size == 0 || size % 4 != 0)
    throw Error("shader '" + file.string() + "' is not SPIR-V (size not a multiple of 4)");
  std::vector<std::uint32_t> words(size / 4);
  in.seekg(0);
  in.read(reinterpret_cast<char*>(words.data()), static_cast<std::streamsize>(size));
  if (words[0] != 0x07230203u) throw Error("shader '" + file.string() + "' is not SPIR-V (bad magic number)");
  return words;
}

}  // namespace fw::gpu
