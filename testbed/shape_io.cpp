// Shapes and rays files (see shape_io.hpp).
#include "shape_io.hpp"

#include "fw/cases/cases.hpp"
#include "command.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace testbed::shape_io {

fw::collision::Collider parseShape(std::string_view line) {
  // Reuse the case parser: the shape as case side "a" (errors then read "a.params ..." -> "shape.params ...").
  std::string wrapped = "{\"a\": ";
  wrapped += line;
  wrapped += ", \"b\": {\"type\": \"point\", \"params\": [0, 0, 0]}}";
  try {
    nlohmann::json check = nlohmann::json::parse(line);  // a malformed line reports its own JSON error
    if (!check.is_object()) throw std::runtime_error("a SHAPE is a JSON object {\"type\": ..., \"params\": [...]}");
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("not JSON: ") + e.what());
  }
  fw::collision::Collider c;
  try {
    c = fw::cases::parseCase(wrapped).a;
  } catch (const std::runtime_error& e) {
    std::string what = e.what();
    if (what.rfind("a.", 0) == 0 || what.rfind("a ", 0) == 0) what = "shape" + what.substr(1);
    throw std::runtime_error(what);
  }
  fw::collision::validate(c);
  return c;
}

fw::collision::Ray parseRay(std::string_view line) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(std::string("not JSON: ") + e.what());
  }
  if (!j.is_object()) throw std::runtime_error("a ray is {\"origin\": [x,y,z], \"dir\": [x,y,z], \"tmax\": t}");
  auto vec3 = [&](const char* key) {
    if (!j.contains(key) || !j[key].is_array() || j[key].size() != 3) {
      throw std::runtime_error(std::string(key) + " must be an array of 3 numbers");
    }
    glm::vec3 v;
    for (int i = 0; i < 3; ++i) {
      if (!j[key][i].is_number()) throw std::runtime_error(std::string(key) + "[" + std::to_string(i) + "] must be a number");
      v[i] = static_cast<float>(j[key][i].get<double>());
    }
    return v;
  };
  fw::collision::Ray ray;
  ray.origin = vec3("origin");
  ray.dir = vec3("dir");
  if (j.contains("tmax")) {
    if (!j["tmax"].is_number()) throw std::runtime_error("tmax must be a number");
    ray.tmax = static_cast<float>(j["tmax"].get<double>());
  }
  fw::collision::validate(ray);
  return ray;
}

namespace {

template <class T, class Parse>
std::vector<T> readLines(const std::string& path, Parse parse) {
  std::ifstream in(path);
  if (!in) throw UsageError("cannot open " + path);
  std::vector<T> out;
  std::string line;
  for (std::size_t lineNo = 1; std::getline(in, line); ++lineNo) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    try {
      out.push_back(parse(line));
    } catch (const std::exception& e) {
      throw UsageError(path + ":" + std::to_string(lineNo) + ": " + e.what());
    }
  }
  return out;
}

}  // namespace

std::vector<fw::collision::Collider> readShapes(const std::string& path) {
  return readLines<fw::collision::Collider>(path, [](const std::string& l) { return parseShape(l); });
}

std::vector<fw::collision::Ray> readRays(const std::string& path) {
  return readLines<fw::collision::Ray>(path, [](const std::string& l) { return parseRay(l); });
}

}  // namespace testbed::shape_io
