// Random render scenes (random_render_scene.hpp), drawn with Python's random.Random in the order the
// Python generator this replaced drew them.
#include "fw/cases/random_render_scene.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <initializer_list>
#include <random>
#include <string>
#include <vector>

namespace fw::cases {

namespace {

using Json = nlohmann::ordered_json;

/// A seed sequence that hands std::mt19937 a ready state, word for word.
struct StateWords {
  using result_type = std::uint32_t;
  const std::array<std::uint32_t, 624>* words;
  template <class It>
  void generate(It begin, It end) const {
    for (std::size_t n = 0; begin != end; ++begin, ++n) *begin = (*words)[n % 624];
  }
};

/// Python's random.Random(seed) for a non-negative integer seed: MT19937 seeded by init_by_array
/// with the seed's 32-bit words, random() of 53 bits, and the methods the generator uses.
class PythonRandom {
 public:
  explicit PythonRandom(std::uint64_t seed) {
    std::vector<std::uint32_t> key{static_cast<std::uint32_t>(seed)};
    if (seed >> 32) key.push_back(static_cast<std::uint32_t>(seed >> 32));
    initByArray(key);
  }
  /// random.random(): [0, 1) with 53 random bits.
  double random() {
    const std::uint32_t a = next() >> 5, b = next() >> 6;
    return (a * 67108864.0 + b) * (1.0 / 9007199254740992.0);
  }
  /// random.uniform(a, b).
  double uniform(double a, double b) { return a + (b - a) * random(); }
  /// random.randint(a, b): a + _randbelow(b - a + 1).
  int randint(int a, int b) { return a + static_cast<int>(below(static_cast<std::uint32_t>(b - a + 1))); }
  /// random.choice(items).
  template <class T>
  T choice(std::initializer_list<T> items) {
    return items.begin()[below(static_cast<std::uint32_t>(items.size()))];
  }

 private:
  /// _randbelow_with_getrandbits(n): getrandbits(n.bit_length()) until below n.
  std::uint32_t below(std::uint32_t n) {
    const int k = std::bit_width(n);
    std::uint32_t r = k == 0 ? 0 : next() >> (32 - k);
    while (r >= n) r = next() >> (32 - k);
    return r;
  }
  std::uint32_t next() { return static_cast<std::uint32_t>(engine_()); }
  /// MT19937's init_by_array (the reference implementation CPython uses).
  void initByArray(const std::vector<std::uint32_t>& key) {
    std::array<std::uint32_t, 624> mt{};
    mt[0] = 19650218u;
    for (std::uint32_t i = 1; i < 624; ++i) mt[i] = 1812433253u * (mt[i - 1] ^ (mt[i - 1] >> 30)) + i;
    std::uint32_t i = 1, j = 0;
    for (std::size_t k = std::max<std::size_t>(624, key.size()); k > 0; --k) {
      mt[i] = (mt[i] ^ ((mt[i - 1] ^ (mt[i - 1] >> 30)) * 1664525u)) + key[j] + j;
      if (++i >= 624) mt[0] = mt[623], i = 1;
      if (++j >= key.size()) j = 0;
    }
    for (std::size_t k = 623; k > 0; --k) {
      mt[i] = (mt[i] ^ ((mt[i - 1] ^ (mt[i - 1] >> 30)) * 1566083941u)) - i;
      if (++i >= 624) mt[0] = mt[623], i = 1;
    }
    mt[0] = 0x80000000u;
    StateWords seq{&mt};  // std::mt19937 takes its state through a seed sequence
    engine_.seed(seq);
  }
  std::mt19937 engine_;
};

constexpr std::array<std::array<const char*, 3>, 8> kModels{{{"floor", "plane.obj", "OBJ"},
                                                             {"cube", "cube.obj", "OBJ"},
                                                             {"sphere", "sphere.gltf", "GLTF"},
                                                             {"torus", "torus.gltf", "GLTF"},
                                                             {"cone", "cone.gltf", "GLTF"},
                                                             {"cylinder", "cylinder.obj", "OBJ"},
                                                             {"capsule", "capsule.gltf", "GLTF"},
                                                             {"torus-glb", "torus.glb", "GLB"}}};

Json uniforms(PythonRandom& rng, int n, double lo, double hi) {
  Json out = Json::array();
  for (int i = 0; i < n; ++i) out.push_back(rng.uniform(lo, hi));
  return out;
}

/// A random 3x4 matrix (column-major, translation in 12-14), kept invertible.
Json shapeMatrix(PythonRandom& rng) {
  std::array<double, 16> m{};
  for (double& v : m) v = rng.uniform(-1, 1);
  m[3] = m[7] = m[11] = 0.0;
  m[15] = 1.0;
  m[12] = rng.uniform(-3, 3);
  m[13] = rng.uniform(-0.8, 1.5);
  m[14] = rng.uniform(-3, 3);
  const double det =
      m[0] * (m[5] * m[10] - m[6] * m[9]) - m[4] * (m[1] * m[10] - m[2] * m[9]) + m[8] * (m[1] * m[6] - m[2] * m[5]);
  if (std::abs(det) < 0.05) m[0] += 1, m[5] += 1, m[10] += 1;
  return Json(m);
}

Json shape(PythonRandom& rng, int i) {
  Json e;
  e["id"] = "shape" + std::to_string(i);
  e["model"] = kModels[1 + rng.choice<std::size_t>({0, 1, 2, 3, 4, 5, 6})][0];
  e["texture"] = {"palette"};
  e["color"] = uniforms(rng, 3, 0.1, 1);
  e["specular"] = rng.uniform(0, 1);
  e["shininess"] = rng.choice({1, 2, 8, 32, 128, 500});
  if (rng.random() < 0.3) {
    e["matrix"] = shapeMatrix(rng);
    return e;
  }
  e["translate"] = {rng.uniform(-3, 3), rng.uniform(-0.8, 1.5), rng.uniform(-3, 3)};
  e["eulerAngles"] = uniforms(rng, 3, -180, 180);
  e["scale"] = Json::array();
  for (int a = 0; a < 3; ++a) {
    const int sign = rng.choice({-1, 1});
    e["scale"].push_back(sign * rng.uniform(0.1, 1.6));
  }
  return e;
}

Json camera(PythonRandom& rng) {
  Json c;
  c["position"] = {rng.uniform(-6, 6), rng.uniform(-0.5, 6), rng.uniform(-6, 6)};
  c["target"] = {rng.uniform(-1, 1), rng.uniform(-1, 0.5), rng.uniform(-1, 1)};
  c["up"] = {0, 1, 0};
  c["fovY"] = rng.uniform(20, 100);
  c["near"] = rng.choice({0.05, 0.1, 0.3, 1.0});
  c["far"] = rng.uniform(12, 60);
  if (rng.random() < 0.2) {  // grazing the floor
    c["position"] = {rng.uniform(-5, 5), -1 + rng.uniform(0.01, 0.15), rng.uniform(-5, 5)};
    c["target"] = {rng.uniform(-8, 8), -1 + rng.uniform(-0.05, 0.2), rng.uniform(-8, 8)};
  }
  if (rng.random() < 0.3) {  // among the shapes: geometry cut by the near plane
    c["position"] = {rng.uniform(-2, 2), rng.uniform(-0.7, 1), rng.uniform(-2, 2)};
  }
  return c;
}

/// Three draws, then one of them: Python's choice([f(), g(), h()]) evaluates the list first.
double choiceOfThree(PythonRandom& rng, std::array<std::array<double, 2>, 3> ranges) {
  const double a = rng.uniform(ranges[0][0], ranges[0][1]);
  const double b = rng.uniform(ranges[1][0], ranges[1][1]);
  const double c = rng.uniform(ranges[2][0], ranges[2][1]);
  return rng.choice({a, b, c});
}

Json lights(PythonRandom& rng, const Json& cameraPosition) {
  const int count = rng.choice({1, 2, 5, 20, 100, 300});
  Json out = Json::array();
  for (int n = 0; n < count; ++n) {
    const double kind = rng.random();
    Json position;
    if (kind < 0.2) {  // around the camera
      position = Json::array();
      for (int a = 0; a < 3; ++a) position.push_back(cameraPosition[a].get<double>() + rng.uniform(-1, 1));
    } else if (kind < 0.4) {  // on the floor
      position = {rng.uniform(-4, 4), -1.0, rng.uniform(-4, 4)};
    } else {
      position = {rng.uniform(-4, 4), rng.uniform(-1.2, 3), rng.uniform(-4, 4)};
    }
    const double radius = count < 50 ? choiceOfThree(rng, {{{0.1, 1}, {1, 4}, {4, 12}}}) : rng.uniform(0.1, 1.5);
    const double intensity = choiceOfThree(rng, {{{0.5, 5}, {5, 60}, {60, 400}}});
    Json light;
    light["position"] = position;
    light["color"] = uniforms(rng, 3, 0.2, 1);
    light["intensity"] = intensity;
    light["radius"] = radius;
    out.push_back(light);
  }
  return out;
}

/// `v` (finite) as Python's repr writes it: the shortest digits that read back as `v`, fixed
/// notation for decimal exponents -4 to 15 (with ".0" when whole), else d.ddde+XX.
std::string pythonFloat(double v) {
  std::array<char, 64> buffer{};
  const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v, std::chars_format::scientific).ptr;
  std::string text(buffer.data(), end);
  std::string sign;
  if (text[0] == '-') sign = "-", text.erase(0, 1);
  const std::size_t e = text.find('e');
  const int exponent = std::stoi(text.substr(e + 1));
  std::string digits = text.substr(0, e);
  if (digits.size() > 1) digits.erase(1, 1);  // "d.ddd" -> "dddd"
  if (exponent < -4 || exponent >= 16) {
    const std::string rest = digits.substr(1);
    const std::string power = std::to_string(std::abs(exponent));
    return sign + digits[0] + (rest.empty() ? "" : "." + rest) + (exponent < 0 ? "e-" : "e+") +
           (power.size() < 2 ? "0" : "") + power;
  }
  if (exponent < 0) return sign + "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
  const std::size_t point = static_cast<std::size_t>(exponent) + 1;
  if (digits.size() <= point) return sign + digits + std::string(point - digits.size(), '0') + ".0";
  return sign + digits.substr(0, point) + "." + digits.substr(point);
}

/// `j` as Python's json.dumps writes it: ", " and ": " separators, keys in insertion order.
void pythonDump(const Json& j, std::string& out) {
  if (j.is_object()) {
    out += '{';
    bool first = true;
    for (const auto& [key, value] : j.items()) {
      out += first ? "" : ", ";
      first = false;
      out += Json(key).dump() + ": ";
      pythonDump(value, out);
    }
    out += '}';
  } else if (j.is_array()) {
    out += '[';
    for (std::size_t i = 0; i < j.size(); ++i) {
      if (i > 0) out += ", ";
      pythonDump(j[i], out);
    }
    out += ']';
  } else if (j.is_number_float()) {
    out += pythonFloat(j.get<double>());
  } else {
    out += j.dump();
  }
}

}  // namespace

std::string randomRenderScene(std::uint64_t seed, const std::string& assets, std::uint32_t width,
                              std::uint32_t height) {
  PythonRandom rng(seed);
  Json floor;
  floor["id"] = "floor";
  floor["model"] = "floor";
  floor["texture"] = {"palette"};
  floor["translate"] = {0, -1, 0};
  floor["scale"] = {rng.uniform(3, 12), 1, rng.uniform(3, 12)};
  floor["color"] = uniforms(rng, 3, 0.2, 1);
  floor["specular"] = rng.uniform(0, 1);
  floor["shininess"] = rng.choice({1, 4, 16, 64, 300});
  Json elements = Json::array({floor});
  const int shapes = rng.randint(2, 9);
  for (int i = 0; i < shapes; ++i) elements.push_back(shape(rng, i));
  const Json view = camera(rng);
  const Json points = lights(rng, view["position"]);
  Json w = width, h = height;
  if (width == 0) {
    const int a = rng.randint(1, 9), b = rng.randint(17, 301);
    w = rng.choice({a, b});
  }
  if (height == 0) {
    const int a = rng.randint(1, 9), b = rng.randint(13, 211);
    h = rng.choice({a, b});
  }
  Json scene;
  scene["models"] = Json::array();
  for (const auto& [id, file, format] : kModels) {
    scene["models"].push_back({{"id", id}, {"VD", "VDmesh"}, {"model", assets + "/" + file}, {"format", format}});
  }
  scene["textures"] = Json::array({{{"id", "palette"}, {"texture", assets + "/palette.png"}, {"format", "C"}}});
  scene["instances"] = Json::array({{{"technique", "Lit"}, {"elements", elements}}});
  scene["camera"] = view;
  const double ambient = rng.uniform(0, 0.1);
  scene["lights"] = {{"ambient", {ambient, ambient, ambient}}, {"point", points}};
  scene["render"] = {
      {"mode", "forward"}, {"view", "composite"}, {"clearColor", {0.05, 0.05, 0.08}}, {"width", w}, {"height", h}};
  std::string text;
  pythonDump(scene, text);
  return text;
}

}  // namespace fw::cases
