// Case files and the case generator (see fw/cases/cases.hpp).
#include "fw/cases/cases.hpp"
#include "fw/cases/exact_scale.hpp"

#include "draws.hpp"

#include "fw/base/error.hpp"
#include "fw/collision/shape_json.hpp"
#include "fw/collision/shape_layout.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <stdexcept>

namespace fw::cases {

using fw::collision::Collider;
using fw::collision::ShapeType;

const std::vector<std::string>& caseKeys() {
  static const std::vector<std::string> kKeys = {"a",         "b",      "family",       "scale",       "impl",
                                                 "impl_spec", "answer", "source_index", "contact_rule"};
  return kKeys;
}

namespace {

constexpr int kMaxScale = 300;  // |k| beyond this leaves the float range for any non-zero entry

/// Warns about every key of `obj` not in `known` ("unknown key (ignored)").
void warnUnknownKeys(fw::json::Reader& reader, const fw::json::Json& obj, const fw::json::Path& path,
                     const std::vector<std::string>& known) {
  for (const auto& member : obj.items()) {
    if (std::find(known.begin(), known.end(), member.key()) == known.end())
      reader.warn(path / std::string_view(member.key()), "unknown key (ignored)");
  }
}

/// The case's "scale" (absent: 0): an integer in [-kMaxScale, kMaxScale]; problems go to `reader`.
int readScale(fw::json::Reader& reader, const fw::json::Json& j, const fw::json::Path& root) {
  const auto it = j.find("scale");
  if (it == j.end()) return 0;
  const fw::json::Path path = root / "scale";
  if (!it->is_number_integer() || std::abs(it->get<std::int64_t>()) > kMaxScale) {
    reader.expected(path, "an integer exponent k in [-300, 300] (the pair is judged at 2^k times its size)", &*it);
    return 0;
  }
  return static_cast<int>(it->get<std::int64_t>());
}

}  // namespace

Case parseCase(std::string_view line, std::vector<std::string>* warnings) {
  const fw::json::Json j = fw::collision::parseJson(line);
  fw::json::Reader reader;
  const fw::json::Path root;
  if (!j.is_object()) {
    reader.expected(root, "a case object {\"a\": SHAPE, \"b\": SHAPE}", &j);
    throw fw::Error(reader.problems.front());
  }
  static const std::vector<std::string> kShapeKeys = {"type", "params", "world", "children"};
  const fw::collision::ShapeNodeHook onNode = [&](const fw::json::Json& node, const fw::json::Path& path) {
    warnUnknownKeys(reader, node, path, kShapeKeys);
  };
  Case c;
  for (const char* side : {"a", "b"}) {
    const fw::json::Json* shape = reader.member(j, side, root, true, "a SHAPE object");
    if (shape == nullptr) break;
    auto collider = fw::collision::readShape(reader, *shape, root / side, {}, onNode);
    if (!collider) break;
    (side[0] == 'a' ? c.a : c.b) = std::move(*collider);
  }
  c.scale = readScale(reader, j, root);
  if (!reader.ok()) throw fw::Error(reader.problems.front());
  if (auto it = j.find("family"); it != j.end() && it->is_string()) c.family = it->get<std::string>();
  if (auto it = j.find("impl"); it != j.end() && it->is_string()) c.impl = it->get<std::string>();
  (void)applyScale(c);  // throws "/scale: ..." when 2^k does not scale the pair exactly
  warnUnknownKeys(reader, j, root, caseKeys());
  if (warnings) warnings->insert(warnings->end(), reader.warnings.begin(), reader.warnings.end());
  return c;
}

std::string formatCase(const Case& c) {
  std::string out = "{\"a\": ";
  fw::collision::appendShape(out, c.a);
  out += ", \"b\": ";
  fw::collision::appendShape(out, c.b);
  if (!c.family.empty()) out += ", \"family\": \"" + c.family + "\"";
  if (c.scale != 0) out += ", \"scale\": " + std::to_string(c.scale);
  out += "}";
  return out;
}

std::string pairName(const Case& c) {
  ShapeType x = c.a.type, y = c.b.type;
  if (y < x) std::swap(x, y);
  return std::string(fw::collision::shapeTypeName(x)) + "-" + std::string(fw::collision::shapeTypeName(y));
}

// ---- generator ----
namespace {

enum Family { kRandom, kParallel, kNearParallel, kTouching, kNested, kFlat, kSingular, kLarge, kBvh, kFamilyCount };
enum ExtremeFamily { kHuge = kFamilyCount, kDeep, kTinyScale, kHugeScale, kFirstHull };

// Note: every draw is its own statement (or sits in a braced list, which C++ evaluates left to
// right). The arguments of one call and the operands of one operator are evaluated in an order C++
// leaves open, and GCC and clang differ: two draws in one expression would give the release build
// and the clang fuzz build different cases from the same seed. tests/collision/collide_command.cmake
// pins the bytes of a generated file.

}  // namespace

// The draws the families share (draws.hpp: hull_cases.cpp uses them too).
namespace detail {

glm::vec3 uniform3(RandomSource& d, double lo, double hi, double scale) {
  const auto x = static_cast<float>(d.uniform(lo, hi) * scale);
  const auto y = static_cast<float>(d.uniform(lo, hi) * scale);
  const auto z = static_cast<float>(d.uniform(lo, hi) * scale);
  return {x, y, z};
}

glm::vec3 randomUnit(RandomSource& d) {
  for (;;) {
    const glm::vec3 v = uniform3(d, -1, 1);
    const float l = glm::length(v);
    if (l > 0.1f && l <= 1.0f) return v / l;
  }
}

glm::mat4 randomRotation(RandomSource& d) {
  const auto angle = static_cast<float>(d.uniform(0, 6.2831853));
  const glm::vec3 axis = randomUnit(d);
  return glm::rotate(glm::mat4(1.0f), angle, axis);
}

/// A linear part: rotation, or rotation * non-uniform scale * rotation (shear), or plain scale.
glm::mat4 randomLinear(RandomSource& d, bool allowShear) {
  const int kind = d.index(allowShear ? 4 : 3);
  const glm::vec3 s = uniform3(d, 0.3, 2.0);
  switch (kind) {
    case 0: return randomRotation(d);
    case 1: return glm::scale(glm::mat4(1.0f), s);
    case 2: return randomRotation(d) * glm::scale(glm::mat4(1.0f), s);
    default: {  // shear
      const glm::mat4 first = randomRotation(d);
      const glm::mat4 second = randomRotation(d);
      return first * glm::scale(glm::mat4(1.0f), s) * second;
    }
  }
}

/// A leaf shape of `type` centred near the local origin with size ~ `size`.
Collider randomLeaf(RandomSource& d, ShapeType type, float size) {
  const glm::vec3 c = uniform3(d, -0.2, 0.2, size);
  const glm::vec3 h = uniform3(d, 0.2, 1.0, size);
  switch (type) {
    case ShapeType::Point: return Collider::point(c);
    case ShapeType::Sphere: return Collider::sphere(c, static_cast<float>(d.uniform(0.2, 1.0) * size));
    case ShapeType::Aabb: return Collider::aabb(c - h, c + h);
    case ShapeType::Obb: return Collider::obb(c - h, c + h);
    case ShapeType::Capsule: {
      const glm::vec3 dir = randomUnit(d);
      const glm::vec3 e = dir * static_cast<float>(d.uniform(0.0, 1.0) * size);
      return Collider::capsule(c - e, c + e, static_cast<float>(d.uniform(0.1, 0.6) * size));
    }
    case ShapeType::Hull:      // the hull families draw their own (hull_cases.cpp)
    case ShapeType::Cylinder:  // and the cylinder families theirs (cylinder_cases.cpp)
    case ShapeType::Bvh: break;
  }
  return Collider::point(c);
}

ShapeType randomLeafType(RandomSource& d) { return static_cast<ShapeType>(d.index(5)); }

Collider randomBvh(RandomSource& d, float size, int depth) {
  std::vector<Collider> children;
  const int n = d.index(depth == 0 ? 5 : 3);  // 0 children sometimes: an empty node
  for (int i = 0; i < n; ++i) {
    Collider child = (depth < 1 && d.chance(0.3)) ? randomBvh(d, size * 0.6f, depth + 1)
                                                  : randomLeaf(d, randomLeafType(d), size * 0.5f);
    const glm::vec3 dir = randomUnit(d);
    const auto distance = static_cast<float>(d.uniform(0, 0.8) * size);
    child.world = glm::translate(glm::mat4(1.0f), dir * distance) * randomLinear(d, true);
    children.push_back(std::move(child));
  }
  return Collider::bvh(std::move(children));
}

float boundRadius(const Collider& c) {
  const fw::collision::Aabb b = fw::collision::worldBounds(c);
  if (b.isEmpty()) return 0.0f;
  return 0.5f * glm::length(b.max - b.min);
}

glm::vec3 boundCentre(const Collider& c) {
  const fw::collision::Aabb b = fw::collision::worldBounds(c);
  if (b.isEmpty()) return glm::vec3(c.world[3]);
  return 0.5f * (b.min + b.max);
}

/// Moves b so that its bound centre sits at distance t * (rA + rB) from a's, in a random direction.
void place(RandomSource& d, const Collider& a, Collider& b, double tLo, double tHi) {
  const float ra = boundRadius(a), rb = boundRadius(b);
  const glm::vec3 dir = randomUnit(d);
  const glm::vec3 target = boundCentre(a) + dir * static_cast<float>(d.uniform(tLo, tHi) * (ra + rb));
  const glm::vec3 shift = target - boundCentre(b);
  b.world[3] += glm::vec4(shift, 0.0f);
}

/// An aabb or obb (same layout) from its corners.
Collider box(ShapeType type, glm::vec3 lo, glm::vec3 hi, const glm::mat4& world) {
  return type == ShapeType::Aabb ? Collider::aabb(lo, hi, world) : Collider::obb(lo, hi, world);
}

Collider withWorld(Collider c, const glm::mat4& w) {
  c.world = w * c.world;
  return c;
}

}  // namespace detail

using namespace detail;  // NOLINT(google-build-using-namespace): the generator's own draws

const std::vector<std::string>& familyNames() {
  static const std::vector<std::string> kNames = {
      "random", "parallel_faces", "near_parallel_edges", "touching", "nested",
      "flat",   "singular",       "large_coordinates",   "bvh"};
  return kNames;
}

const std::vector<std::string>& extremeFamilyNames() {
  static const std::vector<std::string> kNames = {"huge_magnitudes", "deep_nesting"};
  return kNames;
}

const std::vector<std::string>& scaledFamilyNames() {
  static const std::vector<std::string> kNames = {"tiny_scale", "huge_scale"};
  return kNames;
}

const std::vector<std::pair<std::string, int>>& generatedFamilies() {
  static const std::vector<std::pair<std::string, int>> kFamilies = [] {
    std::vector<std::pair<std::string, int>> out;
    const int standard = static_cast<int>(familyNames().size());
    const int firstScaled = standard + static_cast<int>(extremeFamilyNames().size());
    for (int k = 0; k < standard; ++k) out.emplace_back(familyNames()[static_cast<std::size_t>(k)], k);
    for (std::size_t k = 0; k < scaledFamilyNames().size(); ++k)
      out.emplace_back(scaledFamilyNames()[k], firstScaled + static_cast<int>(k));
    for (std::size_t k = 0; k < hullFamilyNames().size(); ++k)
      out.emplace_back(hullFamilyNames()[k], kFirstHull + static_cast<int>(k));
    const int firstCylinder = kFirstHull + static_cast<int>(hullFamilyNames().size());
    for (std::size_t k = 0; k < cylinderFamilyNames().size(); ++k)
      out.emplace_back(cylinderFamilyNames()[k], firstCylinder + static_cast<int>(k));
    return out;
  }();
  return kFamilies;
}

namespace {

/// A leaf of `type` and `size` under a random (sheared) linear part: the leaf drawn first.
Collider leafUnderLinear(RandomSource& d, ShapeType type, float size) {
  Collider leaf = randomLeaf(d, type, size);
  return withWorld(std::move(leaf), randomLinear(d, true));
}

/// A leaf of a random type (drawn first) and `size` under a random (sheared) linear part.
Collider anyLeafUnderLinear(RandomSource& d, float size) {
  const ShapeType type = randomLeafType(d);
  return leafUnderLinear(d, type, size);
}

/// A size drawn in [lo, hi) (a statement of its own: see the note on draws above).
float drawSize(RandomSource& d, double lo, double hi) { return static_cast<float>(d.uniform(lo, hi)); }

/// random: two random leaves under random (sheared) matrices, placed near each other.
void randomPair(RandomSource& d, Case& out) {
  out.a = anyLeafUnderLinear(d, 1.0f);
  const ShapeType tb = randomLeafType(d);
  out.b = leafUnderLinear(d, tb, drawSize(d, 0.3, 2.0));
  place(d, out.a, out.b, 0.0, 0.9);
}

/// parallel_faces: two boxes with the same orientation (obb, or an aabb under a plain scale), face
/// to face along one local axis with a gap of a tiny fraction of their size (either sign or zero).
void parallelFaces(RandomSource& d, Case& out) {
  const bool aligned = d.chance(0.3);
  const glm::mat4 lin = aligned ? glm::scale(glm::mat4(1.0f), uniform3(d, 0.5, 2)) : randomLinear(d, true);
  const ShapeType ta = aligned && d.chance(0.5) ? ShapeType::Aabb : ShapeType::Obb;
  const ShapeType tb = aligned && d.chance(0.5) ? ShapeType::Aabb : ShapeType::Obb;
  const glm::vec3 ha = uniform3(d, 0.3, 1);
  const glm::vec3 hb = uniform3(d, 0.3, 1);
  const int axis = d.index(3);
  const double gaps[] = {-1e-2, -1e-3, 0.0, 1e-3, 1e-2, 3e-2};
  glm::vec3 offset = uniform3(d, -0.5, 0.5);
  const double gap = gaps[d.index(6)];
  const float side = d.chance(0.5) ? 1.0f : -1.0f;
  offset[axis] = static_cast<float>((ha[axis] + hb[axis]) * (1.0 + gap)) * side;
  out.a = box(ta, -ha, ha, lin);
  out.b = box(tb, offset - hb, offset + hb, lin);
  const glm::mat4 shift = glm::translate(glm::mat4(1.0f), uniform3(d, -10, 10));
  out.a.world = shift * out.a.world;
  out.b.world = shift * out.b.world;
}

/// near_parallel_edges: boxes far from the origin, the second turned by a tiny angle from the
/// first, edge to edge.
void nearParallelEdges(RandomSource& d, Case& out) {
  const glm::vec3 farDir = randomUnit(d);
  const glm::vec3 far = farDir * drawSize(d, 1e3, 1e4);
  const glm::mat4 r = randomRotation(d);
  const double angle = std::pow(10.0, d.uniform(-5, -1));
  const glm::mat4 r2 = glm::rotate(glm::mat4(1.0f), static_cast<float>(angle), randomUnit(d)) * r;
  const ShapeType tb = d.chance(0.7) ? ShapeType::Obb : static_cast<ShapeType>(d.index(5));
  const float sizeA = drawSize(d, 0.5, 5);
  out.a = withWorld(randomLeaf(d, ShapeType::Obb, sizeA), glm::translate(glm::mat4(1.0f), far) * r);
  const float sizeB = drawSize(d, 0.5, 5);
  out.b = withWorld(randomLeaf(d, tb, sizeB), glm::translate(glm::mat4(1.0f), far) * r2);
  // Edge to edge: offset along a diagonal of the first box's frame.
  const float dx = d.chance(0.5) ? 1.0f : -1.0f;
  const float dy = d.chance(0.5) ? 1.0f : -1.0f;
  const auto dz = static_cast<float>(d.index(3) - 1);
  const glm::vec3 dir = glm::normalize(glm::vec3(r * glm::vec4(dx, dy, dz, 0)));
  const float ra = boundRadius(out.a), rb = boundRadius(out.b);
  out.b.world[3] += glm::vec4(dir * static_cast<float>(d.uniform(0.35, 0.85) * (ra + rb)), 0.0f);
}

/// touching: axis-aligned contact at exactly representable coordinates: a shared face plane, a
/// point on a face, a sphere or capsule tangent to a face, or a gap of +-1/4.
void touchingContacts(RandomSource& d, Case& out) {
  const float q[] = {-0.25f, 0.0f, 0.0f, 0.25f, 0.25f};
  const float gap = q[d.index(5)];
  const float h = static_cast<float>(1 + d.index(4));
  out.a = Collider::aabb(glm::vec3(-h), glm::vec3(h));
  if (d.chance(0.5)) out.a.type = ShapeType::Obb;
  const int axis = d.index(3);
  glm::vec3 c;
  for (int k = 0; k < 3; ++k) c[k] = static_cast<float>(d.index(3)) - 1.0f;
  switch (d.index(4)) {
    case 0: {
      const float hb = static_cast<float>(1 + d.index(3));
      c[axis] = h + hb + gap;
      out.b = box(d.chance(0.5) ? ShapeType::Obb : ShapeType::Aabb, c - hb, c + hb, glm::mat4(1.0f));
      break;
    }
    case 1:
      c[axis] = h + gap;
      out.b = Collider::point(c);
      break;
    case 2: {
      const float r = static_cast<float>(1 + d.index(3));
      c[axis] = h + r + gap;
      out.b = Collider::sphere(c, r);
      break;
    }
    default: {
      const float r = 0.5f * static_cast<float>(1 + d.index(3));
      c[axis] = h + r + gap;
      glm::vec3 c2 = c;
      c2[(axis + 1) % 3] += 2.0f;
      out.b = Collider::capsule(c, c2, r);
      break;
    }
  }
  const glm::mat4 shift = glm::translate(glm::mat4(1.0f), glm::vec3(static_cast<float>(d.index(64)) - 32.0f));
  out.a.world = shift * out.a.world;
  out.b.world = shift * out.b.world;
  if (d.chance(0.5)) std::swap(out.a, out.b);
}

/// nested: a small shape deep inside a large one, or just outside it.
void nestedShapes(RandomSource& d, Case& out) {
  out.a = leafUnderLinear(d, static_cast<ShapeType>(1 + d.index(4)), 4.0f);
  out.b = anyLeafUnderLinear(d, 0.1f);
  place(d, out.a, out.b, 0.0, 0.75);
}

/// flat: boxes with a zero extent, capsules of zero length / radius, spheres of radius zero.
void flatShapes(RandomSource& d, Case& out) {
  auto flatten = [&](Collider c) {
    using namespace fw::collision::param;
    auto& p = c.params;
    if (c.type == ShapeType::Aabb || c.type == ShapeType::Obb) {
      const int axis = d.index(3);
      p[kBoxMax + axis] = p[kBoxMin + axis];
      if (d.chance(0.3)) p[kBoxMax + (axis + 1) % 3] = p[kBoxMin + (axis + 1) % 3];
    } else if (c.type == ShapeType::Capsule) {
      if (d.chance(0.5))
        p[kCapsuleRadius] = 0.0f;
      else
        std::copy_n(p.begin() + kCapsuleP1, 3, p.begin() + kCapsuleP2);  // zero length
    } else if (c.type == ShapeType::Sphere && d.chance(0.5)) {
      p[kSphereRadius] = 0.0f;
    }
    return c;
  };
  const ShapeType boxes[] = {ShapeType::Aabb, ShapeType::Obb, ShapeType::Obb, ShapeType::Capsule, ShapeType::Sphere};
  Collider a = flatten(randomLeaf(d, boxes[d.index(5)], 1.0f));
  out.a = withWorld(std::move(a), randomLinear(d, true));
  const ShapeType tb = d.chance(0.6) ? boxes[d.index(3)] : randomLeafType(d);
  Collider b = flatten(randomLeaf(d, tb, 1.0f));
  out.b = withWorld(std::move(b), randomLinear(d, true));
  place(d, out.a, out.b, 0.0, 0.6);
}

/// singular: world matrices of rank 2 or 1: shapes squashed to a plane or a line.
void singularMatrices(RandomSource& d, Case& out) {
  auto singular = [&]() {
    glm::mat4 s = glm::scale(glm::mat4(1.0f), uniform3(d, 0.5, 2));
    s[2] = glm::vec4(0.0f);
    if (d.chance(0.3)) s[1] = glm::vec4(0.0f);
    s[3] = glm::vec4(0, 0, 0, 1);
    const glm::mat4 first = randomRotation(d);
    const glm::mat4 second = randomRotation(d);
    return first * s * second;
  };
  const auto shape = [&](double pSingular) {
    const ShapeType type = randomLeafType(d);
    Collider leaf = randomLeaf(d, type, 1.0f);
    const glm::mat4 m = d.chance(pSingular) ? singular() : randomLinear(d, true);
    return withWorld(std::move(leaf), m);
  };
  out.a = shape(0.8);
  out.b = shape(0.5);
  place(d, out.a, out.b, 0.0, 0.6);
}

/// large_coordinates: two random leaves thousands of units from the origin.
void largeCoordinates(RandomSource& d, Case& out) {
  const glm::vec3 farDir = randomUnit(d);
  const glm::vec3 far = farDir * drawSize(d, 5e3, 1.2e4);
  const auto farLeaf = [&] {
    const ShapeType type = randomLeafType(d);
    Collider leaf = randomLeaf(d, type, drawSize(d, 0.1, 10));
    return withWorld(std::move(leaf), glm::translate(glm::mat4(1.0f), far) * randomLinear(d, true));
  };
  out.a = farLeaf();
  out.b = farLeaf();
  place(d, out.a, out.b, 0.0, 0.9);
}

/// bvh: a random bvh tree against a bvh or a leaf.
void bvhPair(RandomSource& d, Case& out) {
  Collider tree = randomBvh(d, 2.0f, 0);
  const glm::mat4 move = glm::translate(glm::mat4(1.0f), randomUnit(d) * 3.0f);
  out.a = withWorld(std::move(tree), move * randomLinear(d, true));
  if (d.chance(0.4)) {
    Collider other = randomBvh(d, 1.5f, 0);
    out.b = withWorld(std::move(other), randomLinear(d, true));
  } else {
    out.b = anyLeafUnderLinear(d, 1.0f);
  }
  place(d, out.a, out.b, 0.0, 0.8);
}

Case generateStandard(RandomSource& d, int family) {
  Case out;
  out.family = familyNames().at(static_cast<std::size_t>(family));
  switch (family) {
    case kParallel: parallelFaces(d, out); break;
    case kNearParallel: nearParallelEdges(d, out); break;
    case kTouching: touchingContacts(d, out); break;
    case kNested: nestedShapes(d, out); break;
    case kFlat: flatShapes(d, out); break;
    case kSingular: singularMatrices(d, out); break;
    case kLarge: largeCoordinates(d, out); break;
    case kBvh: bvhPair(d, out); break;
    case kRandom:
    default: randomPair(d, out); break;
  }
  return out;
}

constexpr double kFloatLimit = 3.0e38;  // just under FLT_MAX (3.4e38): every scaled number stays finite

/// Every collider of the tree, parents first (explicit stack).
std::vector<Collider*> nodesOf(Collider& root) {
  std::vector<Collider*> out{&root};
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (Collider& child : out[i]->children) out.push_back(&child);
  }
  return out;
}

/// huge_magnitudes: a standard case blown up towards the float limit, as a uniform scaling of the
/// whole configuration by s1 * s2 (so the exact verdict is that of the base case, up to the
/// rounding of the scaled floats): params and every translation times s1 (params up to +-3e38),
/// then the roots' world matrices times a uniform scale s2 (world scales up to 3e38).
Case generateHuge(RandomSource& d) {
  Case out = generateStandard(d, d.index(kFamilyCount));
  out.family = extremeFamilyNames()[0];
  const int mode = d.index(3);  // 0: params only, 1: world only, 2: both (world coordinates to ~1e77)
  double paramMax = 1e-30, translationMax = 1e-30, linearMax = 1e-30;
  std::vector<Collider*> nodes = nodesOf(out.a), nodesB = nodesOf(out.b);
  nodes.insert(nodes.end(), nodesB.begin(), nodesB.end());
  for (const Collider* c : nodes) {
    for (int i = 0; i < fw::collision::paramCount(c->type); ++i)
      paramMax = std::max(paramMax, std::abs(double(c->params[i])));
    for (int i = 0; i < 3; ++i) translationMax = std::max(translationMax, std::abs(double(c->world[3][i])));
  }
  for (const Collider* root : {&out.a, &out.b}) {
    for (int col = 0; col < 3; ++col)
      for (int row = 0; row < 3; ++row) linearMax = std::max(linearMax, std::abs(double(root->world[col][row])));
  }
  const double s1Limit = kFloatLimit / std::max(paramMax, translationMax);
  const double s1 = mode == 1 ? 1.0 : std::min(s1Limit, std::pow(10.0, d.uniform(20.0, std::log10(s1Limit))));
  for (Collider* c : nodes) {
    for (int i = 0; i < fw::collision::paramCount(c->type); ++i) c->params[i] = static_cast<float>(c->params[i] * s1);
    for (int i = 0; i < 3; ++i) c->world[3][i] = static_cast<float>(c->world[3][i] * s1);
  }
  if (mode != 0) {
    // The roots' translations were scaled by s1 already; s2 multiplies their whole affine map.
    translationMax = 1e-30;
    for (const Collider* root : {&out.a, &out.b})
      for (int i = 0; i < 3; ++i) translationMax = std::max(translationMax, std::abs(double(root->world[3][i])));
    const double s2Limit = kFloatLimit / std::max(linearMax, translationMax);
    const double s2 = std::min(s2Limit, std::pow(10.0, d.uniform(20.0, std::log10(s2Limit))));
    for (Collider* root : {&out.a, &out.b}) {
      for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 3; ++row) root->world[col][row] = static_cast<float>(root->world[col][row] * s2);
    }
  }
  return out;
}

/// deep_nesting: a chain of bvhs hundreds to thousands of levels deep (each level a small rigid
/// step, now and then with an empty sibling) around one leaf, against a leaf placed near it.
Case generateDeep(RandomSource& d) {
  Case out;
  out.family = extremeFamilyNames()[1];
  const int depth = static_cast<int>(std::pow(10.0, d.uniform(2.0, 3.7)));  // 100 .. 5000 levels
  Collider node = randomLeaf(d, randomLeafType(d), 1.0f);
  const float step = 1.0f / static_cast<float>(depth);
  for (int i = 0; i < depth; ++i) {
    std::vector<Collider> kids;
    kids.push_back(std::move(node));
    if (d.chance(0.05)) kids.push_back(Collider::bvh({}));
    glm::mat4 m(1.0f);
    if (!d.chance(0.5)) {
      const glm::vec3 stepDir = randomUnit(d);
      const auto angle = static_cast<float>(d.uniform(-0.01, 0.01));
      const glm::vec3 axis = randomUnit(d);
      m = glm::translate(glm::mat4(1.0f), stepDir * step) * glm::rotate(glm::mat4(1.0f), angle, axis);
    }
    node = Collider::bvh(std::move(kids), m);
  }
  out.a = std::move(node);
  const ShapeType tb = randomLeafType(d);
  out.b = leafUnderLinear(d, tb, drawSize(d, 0.3, 2.0));
  place(d, out.a, out.b, 0.0, 0.9);
  if (d.chance(0.5)) std::swap(out.a, out.b);
  return out;
}

/// tiny_scale / huge_scale: a standard case with "scale": k, k drawn in [lo, hi] and halved towards
/// 0 until 2^k scales the pair exactly (k = 0 always does).
Case generateScaled(RandomSource& d, int family, int lo, int hi) {
  Case out = generateStandard(d, d.index(kFamilyCount));
  out.family = scaledFamilyNames()[static_cast<std::size_t>(family - kTinyScale)];
  out.scale = lo + d.index(hi - lo + 1);
  while (out.scale != 0 && !tryApplyScale(out)) out.scale /= 2;
  return out;
}

}  // namespace

Case generateCase(RandomSource& d, int family) {
  const int firstCylinder = kFirstHull + static_cast<int>(hullFamilyNames().size());
  if (family >= firstCylinder) return detail::generateCylinder(d, family - firstCylinder);
  if (family >= kFirstHull) return detail::generateHull(d, family - kFirstHull);
  if (family == kTinyScale) return generateScaled(d, family, -124, -20);
  if (family == kHugeScale) return generateScaled(d, family, 20, 124);
  if (family == kHuge) return generateHuge(d);
  if (family == kDeep) return generateDeep(d);
  return generateStandard(d, family);
}

}  // namespace fw::cases
