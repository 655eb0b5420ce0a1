// Plain replay driver for the fuzz targets (no clang, no libFuzzer): runs every file of the given
// directories (or the files given) through the target's LLVMFuzzerTestOneInput, which aborts on a
// finding. Linked with fuzz/sat (fuzz_sat_replay) and fuzz/bvh (bvh_fuzz_replay, in tests/bvh).
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
  std::size_t count = 0;
  for (int a = 1; a < argc; ++a) {
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_directory(argv[a])) {
      for (const auto& e : std::filesystem::directory_iterator(argv[a])) {
        if (e.is_regular_file()) files.push_back(e.path());
      }
    } else {
      files.emplace_back(argv[a]);
    }
    for (const auto& f : files) {
      std::ifstream in(f, std::ios::binary);
      const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
      ++count;
    }
  }
  std::printf("replayed %zu inputs, no finding\n", count);
  if (count == 0) {
    std::fprintf(stderr, "no inputs found\n");
    return 2;
  }
  return 0;
}
