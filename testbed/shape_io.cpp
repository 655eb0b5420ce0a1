// Shapes and rays files (see shape_io.hpp).
#include "shape_io.hpp"

#include "command.hpp"
#include "fw/collision/shape_codec.hpp"

#include <fstream>

namespace testbed::shape_io {

namespace {

template <class T, class Decode>
std::vector<T> readLines(const std::string& path, Decode decode) {
  std::ifstream in(path);
  if (!in) throw UsageError("cannot open " + path);
  std::vector<T> out;
  std::string line;
  for (std::size_t lineNo = 1; std::getline(in, line); ++lineNo) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      out.push_back(decode(line));
    } catch (const std::exception& e) {
      throw UsageError(path + ":" + std::to_string(lineNo) + ": " + e.what());
    }
  }
  return out;
}

}  // namespace

std::vector<fw::collision::Collider> readShapes(const std::string& path) {
  return readLines<fw::collision::Collider>(path, [](const std::string& l) { return fw::collision::decodeShape(l); });
}

std::vector<fw::collision::Ray> readRays(const std::string& path) {
  return readLines<fw::collision::Ray>(path, [](const std::string& l) { return fw::collision::decodeRay(l); });
}

}  // namespace testbed::shape_io
