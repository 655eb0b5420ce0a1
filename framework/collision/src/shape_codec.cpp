// The shape and ray codec (shape_codec.hpp, shape_json.hpp).
//
// Decoding walks the SHAPE tree with an explicit stack of entries, one per node, kept in a deque so
// that each entry's JSON path can point at its parent's (the path is printed only when a problem is
// reported). A bvh's children vector is sized once before its children are decoded, so the entries
// can hold pointers to their output Collider.
#include "fw/collision/shape_json.hpp"

#include "fw/base/error.hpp"
#include "fw/collision/shape_layout.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <deque>
#include <string>
#include <vector>

namespace fw::collision {

namespace {

using json::Json;
using json::Path;
using json::Reader;

/// The numbers a decoder accepts: within `range`, and finite once rounded to float.
struct NumberRule {
  explicit NumberRule(double maxMagnitude) {
    if (maxMagnitude == 1e6) {
      range = json::kCoordinate;
    } else if (maxMagnitude > 0.0) {
      range = json::Range{-maxMagnitude, maxMagnitude};
    } else {
      range = json::kFinite;
    }
  }
  json::Range range;
};

/// An array of `n` numbers (0: up to 64) that are all finite floats.
std::optional<std::vector<float>> readFloats(Reader& r, const Json& v, const Path& path, std::size_t n,
                                             const NumberRule& rule) {
  const auto xs = r.numbers(v, path, n, rule.range, 64);
  if (!xs) return std::nullopt;
  std::vector<float> out(xs->size());
  bool ok = true;
  for (std::size_t i = 0; i < xs->size(); ++i) {
    out[i] = static_cast<float>((*xs)[i]);
    if (!std::isfinite(out[i])) {
      r.problem(path / i, "expected a number within the float range (|x| <= 3.40282347e+38), got the number " +
                              json::numberText((*xs)[i]));
      ok = false;
    }
  }
  return ok ? std::optional(std::move(out)) : std::nullopt;
}

std::string article(std::string_view name) {
  return (name == "aabb" || name == "obb") ? "an " + std::string(name) : "a " + std::string(name);
}

struct DecodeEntry {
  const Json* node;
  Collider* out;
  Path path;
  Path children;  ///< path / "children", the parent of the children's paths
  std::size_t depth;
};

/// A fitted box or hull for `type` (AABB, OBB or HULL) from options.fitBox, composed with c.world;
/// none: c keeps its params (a hull stays without points: the caller has reported why).
void fitBox(Collider& c, ShapeType type, const ShapeOptions& options) {
  c.type = type;
  if (auto box = options.fitBox(type)) {
    c.params = box->params;
    c.hull = box->hull;
    c.world = c.world * box->world;
  }
}

/// A hull's "points" (an array of at least 4 [x, y, z]) built into c.hull; problems reported. Without
/// them a hull is fitted to the mesh when the decoder may fit (the scenes' models).
bool decodePoints(Reader& r, const DecodeEntry& f, const NumberRule& rule, const ShapeOptions& options) {
  const Json& v = *f.node;
  Collider& c = *f.out;
  const auto it = v.find("points");
  const Path pointsPath = f.path / "points";
  if (c.type != ShapeType::Hull) {
    if (it != v.end())
      r.problem(pointsPath,
                "expected points only on a hull collider, got them on " + article(shapeLayout(c.type).name));
    return it == v.end();
  }
  if (it == v.end()) {
    if (options.fitBox) {
      fitBox(c, ShapeType::Hull, options);
      return true;
    }
    r.problem(pointsPath,
              "expected an array of at least 4 points [x, y, z] for a hull collider, got nothing (the key is missing)");
    return false;
  }
  if (!it->is_array() || it->size() < 4) {
    r.expected(pointsPath, "an array of at least 4 points [x, y, z] (not all in one plane)", &*it);
    return false;
  }
  std::vector<glm::vec3> points;
  points.reserve(it->size());
  for (std::size_t i = 0; i < it->size(); ++i) {
    const auto xyz = readFloats(r, (*it)[i], pointsPath / i, 3, rule);
    if (!xyz) return false;
    points.emplace_back((*xyz)[0], (*xyz)[1], (*xyz)[2]);
  }
  try {
    c.hull = std::make_shared<const HullShape>(buildHull(points));
  } catch (const fw::Error& e) {
    r.problem(
        pointsPath,
        std::string("expected the points of a solid convex hull, got points that qhull cannot hull: ") + e.what());
    return false;
  }
  return true;
}

/// The "AABB" / "OBB" shorthand (a string instead of a collider object): fits the box.
void decodeShorthand(Reader& r, const DecodeEntry& f, const ShapeOptions& options) {
  const Json& v = *f.node;
  const auto type = parseShapeType(v.get<std::string>());
  if (type == ShapeType::Aabb || type == ShapeType::Obb || type == ShapeType::Hull) {
    fitBox(*f.out, *type, options);
  } else {
    r.problem(f.path,
              "expected \"AABB\", \"OBB\", \"HULL\" (fitted to the mesh) or a collider object, got the string \"" +
                  v.get<std::string>() + "\"");
  }
}

/// The node's "world" (optional) into c.world; false on a problem (reported).
bool decodeWorld(Reader& r, const DecodeEntry& f, const NumberRule& rule) {
  const Json& v = *f.node;
  Collider& c = *f.out;
  const auto it = v.find("world");
  if (it == v.end()) return true;
  const Path worldPath = f.path / "world";
  const auto w = readFloats(r, *it, worldPath, 16, rule);
  if (!w) return false;
  for (int i = 0; i < 16; ++i) c.world[i / 4][i % 4] = (*w)[static_cast<std::size_t>(i)];
  if (c.world[0][3] != 0.0f || c.world[1][3] != 0.0f || c.world[2][3] != 0.0f || c.world[3][3] != 1.0f) {
    r.problem(worldPath, "expected an affine matrix (column-major: elements 3, 7, 11 = 0 and 15 = 1), got " +
                             json::numberText(c.world[0][3]) + ", " + json::numberText(c.world[1][3]) + ", " +
                             json::numberText(c.world[2][3]) + ", " + json::numberText(c.world[3][3]));
    return false;
  }
  return true;
}

/// What decodeParams found.
struct ParamsRead {
  bool ok = true;        ///< no problem reported
  bool needFit = false;  ///< no params on a box that may be fitted to the mesh
};

/// The node's "params" into c.params, their count checked against the shape's layout.
ParamsRead decodeParams(Reader& r, const DecodeEntry& f, const NumberRule& rule, const ShapeOptions& options) {
  const Json& v = *f.node;
  Collider& c = *f.out;
  const ShapeLayout& layout = shapeLayout(c.type);
  const std::string kind = article(layout.name) + " collider";
  const Path paramsPath = f.path / "params";
  const bool canFit = layout.box && options.fitBox;
  std::string expectation = layout.count == 0
                                ? (c.type == ShapeType::Hull ? "no params (a hull's shape is its \"points\")"
                                                             : "no params (a BVH's bound is the union of its children)")
                                : std::to_string(layout.count) + " numbers " + std::string(layout.fields);
  if (canFit) expectation += " (or none, to fit the mesh)";
  const auto it = v.find("params");
  if (it == v.end()) {
    if (canFit) return {true, true};
    if (layout.count > 0) {
      r.problem(paramsPath, "expected " + expectation + " for " + kind + ", got nothing (the key is missing)");
      return {false, false};
    }
    return {};
  }
  const auto xs = readFloats(r, *it, paramsPath, 0, rule);
  if (!xs) return {false, false};
  const std::size_t n = xs->size();
  if (n == 0 && canFit) return {true, true};
  if (n != static_cast<std::size_t>(layout.count)) {
    r.problem(paramsPath, "expected " + expectation + " for " + kind + ", got " + std::to_string(n) + " numbers");
    return {false, false};
  }
  std::copy(xs->begin(), xs->end(), c.params.begin());
  return {};
}

/// The params' values: a radius >= 0, a box's min <= max per axis (problems reported).
void checkParamValues(Reader& r, const DecodeEntry& f) {
  const Collider& c = *f.out;
  const ShapeLayout& layout = shapeLayout(c.type);
  const Path paramsPath = f.path / "params";
  if (c.type == ShapeType::Cylinder) {
    const std::size_t at = static_cast<std::size_t>(param::kCylinderRadius);
    if (!(c.params[at] > 0.0f))
      r.problem(paramsPath / at, "expected a cylinder radius > 0, got " + json::numberText(c.params[at]));
    if (std::equal(c.params.begin() + param::kCylinderP1, c.params.begin() + param::kCylinderP1 + 3,
                   c.params.begin() + param::kCylinderP2))
      r.problem(paramsPath, "expected distinct cylinder ends [x1,y1,z1] != [x2,y2,z2], got the same point twice");
    return;
  }
  if (layout.radius >= 0 && c.params[static_cast<std::size_t>(layout.radius)] < 0.0f) {
    r.problem(paramsPath / static_cast<std::size_t>(layout.radius),
              "expected a radius >= 0, got " + json::numberText(c.params[static_cast<std::size_t>(layout.radius)]));
  }
  if (!layout.box) return;
  for (int a = 0; a < 3; ++a) {
    const float lo = c.params[static_cast<std::size_t>(param::kBoxMin + a)];
    const float hi = c.params[static_cast<std::size_t>(param::kBoxMax + a)];
    if (lo > hi) {
      r.problem(paramsPath, "expected min <= max on axis " + std::string(1, "xyz"[a]) + ", got min " +
                                json::numberText(lo) + " > max " + json::numberText(hi));
    }
  }
}

/// The children array of a decoded BVH node to descend into (null: none, or a problem reported).
const Json* childrenToDescend(Reader& r, const DecodeEntry& f, const ShapeOptions& options) {
  const Json& v = *f.node;
  const auto kids = v.find("children");
  if (f.out->type != ShapeType::Bvh) {
    if (kids != v.end()) {
      r.problem(f.path / "children",
                "expected children only on a BVH collider, got them on " + article(shapeLayout(f.out->type).name));
    }
    return nullptr;
  }
  if (kids == v.end()) {
    if (options.bvhNeedsChildren) r.expected(f.path / "children", "an array of child colliders", nullptr);
    return nullptr;
  }
  if (!kids->is_array()) {
    r.expected(f.path / "children", "an array of child colliders", &*kids);
    return nullptr;
  }
  if (options.maxDepth > 0 && f.depth >= options.maxDepth) {
    r.problem(f.path / "children", "expected a BVH at most " + std::to_string(options.maxDepth) + " levels deep");
    return nullptr;
  }
  return &*kids;
}

/// Decodes one node into *f.out (not its children); returns the children array to descend into.
const Json* decodeNode(Reader& r, DecodeEntry& f, const NumberRule& rule, const ShapeOptions& options,
                       const ShapeNodeHook& onNode) {
  const Json& v = *f.node;
  if (v.is_string() && options.fitBox) {
    decodeShorthand(r, f, options);
    return nullptr;
  }
  if (!v.is_object()) {
    r.expected(f.path,
               options.fitBox ? "a collider object or the string \"AABB\"/\"OBB\""
                              : "a SHAPE object {\"type\", \"params\", \"world\", \"children\"}",
               &v);
    return nullptr;
  }
  if (onNode) onNode(v, f.path);
  const auto typeName = r.string(v, "type", f.path, true);
  if (!typeName) return nullptr;
  const auto type = parseShapeType(*typeName);
  if (!type) {
    r.problem(f.path / "type",
              "expected one of Point, Sphere, AABB, OBB, Capsule, BVH, Hull, Cylinder, got \"" + *typeName + "\"");
    return nullptr;
  }
  f.out->type = *type;
  // world first: a fitted box's frame composes with it.
  const bool worldOk = decodeWorld(r, f, rule);
  const ParamsRead params = decodeParams(r, f, rule, options);
  const bool pointsOk = worldOk && decodePoints(r, f, rule, options);
  const bool ok = worldOk && params.ok && pointsOk;
  if (ok && !params.needFit) checkParamValues(r, f);
  if (ok && params.needFit) fitBox(*f.out, f.out->type, options);
  return childrenToDescend(r, f, options);
}

void appendFloat(std::string& out, float f) {
  if (f == 0.0f && std::signbit(f)) {  // "-0" would read back as the integer 0, losing the sign
    out += "-0.0";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(f));
  out += buf;
}

void appendFloats(std::string& out, const float* xs, int n) {
  out += '[';
  for (int i = 0; i < n; ++i) {
    if (i) out += ", ";
    appendFloat(out, xs[i]);
  }
  out += ']';
}

/// Everything of a node up to its children (a bvh's "children": [ stays open).
void openShape(std::string& out, const Collider& c) {
  out += "{\"type\": \"";
  out += shapeTypeName(c.type);
  if (c.type == ShapeType::Hull && c.hull) {
    out += "\", \"points\": [";
    for (std::size_t i = 0; i < c.hull->vertices.size(); ++i) {
      if (i) out += ", ";
      appendFloats(out, &c.hull->vertices[i].x, 3);
    }
    out += "]";
  } else {
    out += "\", \"params\": ";
    appendFloats(out, c.params.data(), paramCount(c.type));
  }
  out += ", \"world\": [";
  for (int i = 0; i < 16; ++i) {
    if (i) out += ", ";
    appendFloat(out, c.world[i / 4][i % 4]);
  }
  out += "]";
  if (c.type == ShapeType::Bvh) out += ", \"children\": [";
}

}  // namespace

json::Json parseJson(std::string_view text) {
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {
    throw fw::Error(std::string("not JSON: ") + e.what());
  }
}

std::optional<Collider> readShape(Reader& reader, const Json& value, const Path& path, const ShapeOptions& options,
                                  const ShapeNodeHook& onNode) {
  const std::size_t before = reader.count();
  const NumberRule rule(options.maxMagnitude);
  Collider root;
  std::deque<DecodeEntry> entries;
  std::vector<std::size_t> todo;
  entries.push_back(DecodeEntry{&value, &root, path, {}, 0});
  entries.back().children = Path(entries.back().path, "children");
  todo.push_back(0);
  while (!todo.empty()) {
    DecodeEntry& f = entries[todo.back()];
    todo.pop_back();
    const Json* kids = decodeNode(reader, f, rule, options, onNode);
    if (kids == nullptr) continue;
    f.out->children.resize(kids->size());
    // Pushed last to first, so the first child is decoded next: problems come in document order.
    for (std::size_t i = kids->size(); i-- > 0;) {
      entries.push_back(DecodeEntry{&(*kids)[i], &f.out->children[i], Path(f.children, i), {}, f.depth + 1});
      entries.back().children = Path(entries.back().path, "children");
      todo.push_back(entries.size() - 1);
    }
  }
  if (reader.count() != before) return std::nullopt;
  return std::optional<Collider>(std::move(root));
}

std::optional<Ray> readRay(Reader& r, const Json& v, const Path& path) {
  if (!v.is_object()) {
    r.expected(path, "a ray object {\"origin\": [x,y,z], \"dir\": [x,y,z], \"tmax\": t}", &v);
    return std::nullopt;
  }
  const std::size_t before = r.count();
  const NumberRule rule(0.0);
  Ray ray;
  auto vec3 = [&](std::string_view key, glm::vec3& into) {
    const Json* m = r.member(v, key, path, true, "an array of 3 finite numbers");
    if (m == nullptr) return false;
    const auto xs = readFloats(r, *m, path / key, 3, rule);
    if (!xs) return false;
    into = glm::vec3((*xs)[0], (*xs)[1], (*xs)[2]);
    return true;
  };
  vec3("origin", ray.origin);
  if (vec3("dir", ray.dir)) {
    // The ray tests divide by |dir|^2: it must be a normal float, not zero or an underflow.
    const glm::dvec3 d(ray.dir);
    const double length2 = glm::dot(d, d);
    std::string got;
    appendFloats(got, &ray.dir.x, 3);
    if (length2 == 0.0) {
      r.problem(path / "dir", "expected a nonzero direction, got " + got);
    } else if (length2 < static_cast<double>(FLT_MIN)) {
      r.problem(path / "dir", "expected a direction whose squared length is a normal float (>= 1.17549435e-38), got " +
                                  got + " (squared length " + json::numberText(length2) + ")");
    }
  }
  if (const Json* t = r.member(v, "tmax", path, false, "")) {
    if (auto x = r.number(*t, path / "tmax", json::kFinite)) {
      const float f = static_cast<float>(*x);
      if (!std::isfinite(f) || f < 0.0f)
        r.expected(path / "tmax", "a number in [0, 3.40282347e+38]", t);
      else
        ray.tmax = f;
    }
  }
  if (r.count() != before) return std::nullopt;
  return ray;
}

Collider decodeShape(std::string_view text, const ShapeOptions& options) {
  const Json j = parseJson(text);
  Reader reader;
  auto c = readShape(reader, j, Path(), options);
  if (!c) throw fw::Error(reader.problems.front());
  return std::move(*c);
}

Ray decodeRay(std::string_view text) {
  const Json j = parseJson(text);
  Reader reader;
  auto ray = readRay(reader, j, Path());
  if (!ray) throw fw::Error(reader.problems.front());
  return *ray;
}

void appendShape(std::string& out, const Collider& root) {
  // Explicit stack of (node, next child): any depth.
  struct Item {
    const Collider* node;
    std::size_t next;
  };
  std::vector<Item> stack{{&root, 0}};
  openShape(out, root);
  while (!stack.empty()) {
    Item& top = stack.back();
    if (top.node->type == ShapeType::Bvh && top.next < top.node->children.size()) {
      const Collider& child = top.node->children[top.next];
      if (top.next++ > 0) out += ", ";
      openShape(out, child);
      stack.push_back({&child, 0});
      continue;
    }
    if (top.node->type == ShapeType::Bvh) out += "]";
    out += "}";
    stack.pop_back();
  }
}

std::string encodeShape(const Collider& collider) {
  std::string out;
  appendShape(out, collider);
  return out;
}

std::string encodeRay(const Ray& ray) {
  std::string out = "{\"origin\": ";
  appendFloats(out, &ray.origin.x, 3);
  out += ", \"dir\": ";
  appendFloats(out, &ray.dir.x, 3);
  out += ", \"tmax\": ";
  appendFloat(out, ray.tmax);
  out += "}";
  return out;
}

}  // namespace fw::collision
