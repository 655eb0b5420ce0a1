// The shape codec (fw/collision/shape_codec.hpp): SHAPE and ray JSON round-trip to the same floats,
// every kind of bad input is rejected with the JSON pointer of the offending value and what was
// expected, and trees nested 10,000 and 100,000 levels deep decode and encode without recursion.
#include "fw/base/error.hpp"
#include "fw/cases/cases.hpp"
#include "fw/collision/shape_codec.hpp"
#include "fw/collision/shape_layout.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using namespace fw::collision;  // the codec's API is the subject of every test here

/// The message decodeShape / decodeRay / parseCase throws for `text` ("" if it decodes).
template <class Decode>
std::string errorOf(Decode decode, const std::string& text) {
  try {
    (void)decode(text);
  } catch (const fw::Error& e) {
    return e.what();
  }
  return "";
}

/// Equality of two trees (params in use, matrices, children; -0 == 0, which "%.9g" and JSON's
/// integer "-0" do not keep apart), walked with a stack.
bool sameFloats(const Collider& a, const Collider& b) {
  std::vector<std::pair<const Collider*, const Collider*>> todo{{&a, &b}};
  while (!todo.empty()) {
    const auto [x, y] = todo.back();
    todo.pop_back();
    if (x->type != y->type || x->children.size() != y->children.size()) return false;
    for (int i = 0; i < fw::collision::paramCount(x->type); ++i) {
      if (x->params[static_cast<std::size_t>(i)] != y->params[static_cast<std::size_t>(i)]) return false;
    }
    if (x->world != y->world) return false;
    for (std::size_t i = 0; i < x->children.size(); ++i) todo.push_back({&x->children[i], &y->children[i]});
  }
  return true;
}

/// Takes a deep tree apart iteratively: Collider's implicit destructor recurses once per level,
/// which is not what these tests are about (the codec is).
void dismantle(Collider&& root) {
  std::vector<Collider> pending;
  pending.push_back(std::move(root));
  while (!pending.empty()) {
    Collider c = std::move(pending.back());
    pending.pop_back();
    for (Collider& child : c.children) pending.push_back(std::move(child));
    c.children.clear();
  }
}

TEST(ShapeCodec, GeneratedCasesRoundTripToTheSameFloats) {
  fw::cases::RandomSource draw(31);
  for (int i = 0; i < 3000; ++i) {
    const fw::cases::Case c = fw::cases::generateCase(draw, i % static_cast<int>(fw::cases::familyNames().size()));
    for (const Collider* side : {&c.a, &c.b}) {
      const std::string text = encodeShape(*side);
      const Collider back = decodeShape(text);
      ASSERT_TRUE(sameFloats(*side, back)) << text;
      // Text is stable from the first decode on (a "-0" written by %.9g reads back as 0).
      EXPECT_EQ(encodeShape(decodeShape(encodeShape(back))), encodeShape(back));
    }
    const fw::cases::Case parsed = fw::cases::parseCase(fw::cases::formatCase(c));
    ASSERT_TRUE(sameFloats(parsed.a, c.a) && sameFloats(parsed.b, c.b));
    EXPECT_EQ(parsed.family, c.family);
  }
}

TEST(ShapeCodec, ReadsTheCaseFormatAsDesignMdWritesIt) {
  // Hand-written: a scaled obb inside a bvh whose world translates by (5, 0, 0); types in any case.
  const Collider c = decodeShape(
      R"({"type": "BVH", "world": [1,0,0,0, 0,1,0,0, 0,0,1,0, 5,0,0,1], "extra": "ignored", "children": [)"
      R"({"type": "OOBB", "params": [-1, -2, -3, 1, 2, 3], "world": [2,0,0,0, 0,2,0,0, 0,0,2,0, 0,0,0,1]}]})");
  ASSERT_EQ(c.type, ShapeType::Bvh);
  EXPECT_EQ(c.world[3], glm::vec4(5, 0, 0, 1));
  ASSERT_EQ(c.children.size(), 1u);
  const fw::collision::Obb box = c.children[0].asObb();
  EXPECT_EQ(box.min, glm::vec3(-1, -2, -3));
  EXPECT_EQ(box.max, glm::vec3(1, 2, 3));
  EXPECT_EQ(c.children[0].world[0][0], 2.0f);
  // World bounds as docs/collision.md defines them: x in 5 + 2 * [-1, 1].
  const fw::collision::Aabb b = fw::collision::worldBounds(c);
  EXPECT_LE(b.min.x, 3.0f);
  EXPECT_FLOAT_EQ(b.min.x, 3.0f);
  EXPECT_GE(b.max.x, 7.0f);
  EXPECT_FLOAT_EQ(b.max.x, 7.0f);
  // A bvh without children is an empty bvh in the case format.
  EXPECT_TRUE(decodeShape(R"({"type": "bvh"})").children.empty());
}

struct BadShape {
  std::string name;
  std::string json;
  std::string message;  ///< the exact message: pointer, then what was expected
};

class ShapeCodecErrors : public ::testing::TestWithParam<BadShape> {};

TEST_P(ShapeCodecErrors, NameThePointerAndTheExpectation) {
  EXPECT_EQ(errorOf([](const std::string& t) { return decodeShape(t); }, GetParam().json), GetParam().message);
}

INSTANTIATE_TEST_SUITE_P(
    EveryClass, ShapeCodecErrors,
    ::testing::Values(
        BadShape{
            "NotAnObject", "[1, 2]",
            "/: expected a SHAPE object {\"type\", \"params\", \"world\", \"children\"}, got an array of 2 elements"},
        BadShape{"MissingType", R"({"params": [0, 0, 0]})",
                 "/type: expected a string, got nothing (the key is missing)"},
        BadShape{"UnknownType", R"({"type": "cube"})",
                 "/type: expected one of Point, Sphere, AABB, OBB, Capsule, BVH, Hull, Cylinder, got \"cube\""},
        BadShape{"ParamNotNumber", R"({"type": "sphere", "params": [0, 0, "x", 1]})",
                 "/params/2: expected a finite number, got a string"},
        BadShape{"ParamCount", R"({"type": "capsule", "params": [0, 0, 0]})",
                 "/params: expected 7 numbers [x1,y1,z1,x2,y2,z2,r] for a capsule collider, got 3 numbers"},
        BadShape{"ParamsMissing", R"({"type": "aabb"})",
                 "/params: expected 6 numbers [xmin,ymin,zmin,xmax,ymax,zmax] for an aabb collider, got nothing (the "
                 "key is missing)"},
        BadShape{"ParamOverflowsFloat", R"({"type": "sphere", "params": [0, 0, 0, 1e39]})",
                 "/params/3: expected a number within the float range (|x| <= 3.40282347e+38), got the number 1e+39"},
        BadShape{"NegativeRadius", R"({"type": "sphere", "params": [0, 0, 0, -1]})",
                 "/params/3: expected a radius >= 0, got -1"},
        BadShape{"MinAboveMax", R"({"type": "obb", "params": [0, 2, 0, 1, 1, 1]})",
                 "/params: expected min <= max on axis y, got min 2 > max 1"},
        BadShape{"WorldCount", R"({"type": "point", "params": [0, 0, 0], "world": [1, 0]})",
                 "/world: expected an array of 16 finite numbers, got an array of 2 elements"},
        BadShape{
            "WorldNotAffine",
            R"({"type": "point", "params": [0, 0, 0], "world": [1,0,0,0.5, 0,1,0,0, 0,0,1,0, 0,0,0,1]})",
            "/world: expected an affine matrix (column-major: elements 3, 7, 11 = 0 and 15 = 1), got 0.5, 0, 0, 1"},
        BadShape{"ChildrenOnALeaf", R"({"type": "point", "params": [0, 0, 0], "children": []})",
                 "/children: expected children only on a BVH collider, got them on a point"},
        BadShape{"ChildrenNotArray", R"({"type": "bvh", "children": {}})",
                 "/children: expected an array of child colliders, got an object"},
        BadShape{
            "DeepChild",
            R"({"type": "bvh", "children": [{"type": "bvh", "children": [{"type": "point", "params": [0, 0, 0]}, {"type": "point", "params": [0, "y", 0]}]}]})",
            "/children/0/children/1/params/1: expected a finite number, got a string"},
        BadShape{
            "ChildNotAnObject", R"({"type": "bvh", "children": [3]})",
            "/children/0: expected a SHAPE object {\"type\", \"params\", \"world\", \"children\"}, got the number 3"}),
    [](const ::testing::TestParamInfo<BadShape>& info) { return info.param.name; });

TEST(ShapeCodec, MalformedJsonSaysNotJson) {
  EXPECT_EQ(errorOf([](const std::string& t) { return decodeShape(t); }, R"({"type": )").rfind("not JSON: ", 0), 0u);
}

TEST(ShapeCodec, CaseErrorsNameTheSide) {
  const auto parse = [](const std::string& t) { return fw::cases::parseCase(t); };
  EXPECT_EQ(
      errorOf(
          parse,
          R"({"a": {"type": "point", "params": [0, 0, 0]}, "b": {"type": "bvh", "children": [{"type": "sphere", "params": [0, 0, 0]}]}})"),
      "/b/children/0/params: expected 4 numbers [x,y,z,r] for a sphere collider, got 3 numbers");
  EXPECT_EQ(errorOf(parse, R"({"a": {"type": "point", "params": [0, 0, 0]}})"),
            "/b: expected a SHAPE object, got nothing (the key is missing)");
  EXPECT_EQ(errorOf(parse, "7"), "/: expected a case object {\"a\": SHAPE, \"b\": SHAPE}, got the number 7");
}

TEST(CaseFormat, ScaleRoundTripsAndMustBeAnExactIntegerExponent) {
  const auto parse = [](const std::string& t) { return fw::cases::parseCase(t); };
  const std::string pair =
      R"({"a": {"type": "point", "params": [0, 0, 0], "world": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 3, 0, 0, 1]}, "b": {"type": "sphere", "params": [0, 0, 0, 1]})";
  const fw::cases::Case c = fw::cases::parseCase(pair + R"(, "scale": -40})");
  EXPECT_EQ(c.scale, -40);
  EXPECT_EQ(fw::cases::parseCase(fw::cases::formatCase(c)).scale, -40);
  EXPECT_EQ(fw::cases::parseCase(pair + "}").scale, 0);
  EXPECT_EQ(errorOf(parse, pair + R"(, "scale": 1.5})").rfind("/scale: expected an integer exponent", 0), 0u);
  EXPECT_EQ(errorOf(parse, pair + R"(, "scale": "tiny"})").rfind("/scale: expected an integer exponent", 0), 0u);
  // 2^200 takes the translation 3 past the float range: not exact, refused.
  EXPECT_EQ(errorOf(parse, pair + R"(, "scale": 200})").rfind("/scale: expected an exponent k for which 2^k", 0), 0u);
}

TEST(CaseFormat, UnknownKeysOfTheCaseAndItsShapesAreWarnedAboutWithTheirPath) {
  std::vector<std::string> warnings;
  const fw::cases::Case c = fw::cases::parseCase(
      R"({"a": {"type": "bvh", "children": [{"type": "point", "params": [0, 0, 0], "eulerAngle": [0, 0, 0]}]},)"
      R"( "b": {"type": "point", "params": [0, 0, 0]}, "famliy": "x", "impl": "legacy", "source_index": 3})",
      &warnings);
  EXPECT_EQ(c.family, "");
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("/a/children/0/eulerAngle: unknown key (ignored)"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[1].find("/famliy: unknown key (ignored)"), std::string::npos) << warnings[1];
}

TEST(RayCodec, ReadsOriginDirAndOptionalTmax) {
  const fw::collision::Ray r = decodeRay(R"({"origin": [1, 2, 3], "dir": [0, 0, -2], "tmax": 4.5})");
  EXPECT_EQ(r.origin, glm::vec3(1, 2, 3));
  EXPECT_EQ(r.dir, glm::vec3(0, 0, -2));
  EXPECT_EQ(r.tmax, 4.5f);
  EXPECT_EQ(decodeRay(R"({"origin": [0, 0, 0], "dir": [1, 0, 0]})").tmax, std::numeric_limits<float>::max());
  const fw::collision::Ray back = decodeRay(fw::collision::encodeRay(r));
  EXPECT_EQ(back.origin, r.origin);
  EXPECT_EQ(back.dir, r.dir);
  EXPECT_EQ(back.tmax, r.tmax);
}

TEST(RayCodec, ZeroOrUnderflowingDirectionIsBadInputNamingDir) {
  const auto ray = [](const std::string& t) { return decodeRay(t); };
  EXPECT_EQ(errorOf(ray, R"({"origin": [0, 0, 0], "dir": [0, 0, 0]})"),
            "/dir: expected a nonzero direction, got [0, 0, 0]");
  for (const char* dir : {"[1e-45, 0, 0]", "[0, -1e-20, 1e-20]", "[1e-19, 0, 0]"}) {
    const std::string e = errorOf(ray, std::string(R"({"origin": [0, 0, 0], "dir": )") + dir + "}");
    EXPECT_EQ(
        e.rfind("/dir: expected a direction whose squared length is a normal float (>= 1.17549435e-38), got [", 0), 0u)
        << e;
  }
  // The smallest accepted lengths: |dir|^2 just above FLT_MIN.
  EXPECT_EQ(errorOf(ray, R"({"origin": [0, 0, 0], "dir": [1.1e-19, 0, 0]})"), "");
  EXPECT_EQ(errorOf(ray, R"({"origin": [0, 0, 0], "dir": [1, 0, 0], "tmax": -1})"),
            "/tmax: expected a number in [0, 3.40282347e+38], got the number -1");
  EXPECT_EQ(errorOf(ray, R"({"origin": [0, 0], "dir": [1, 0, 0]})"),
            "/origin: expected an array of 3 finite numbers, got an array of 2 elements");
}

/// A bvh chain `depth` levels deep around one sphere, as JSON text (built iteratively).
std::string nested(std::size_t depth, const std::string& leaf) {
  std::string out;
  out.reserve(depth * 32 + leaf.size());
  for (std::size_t i = 0; i < depth; ++i) out += R"({"type": "bvh", "children": [)";
  out += leaf;
  for (std::size_t i = 0; i < depth; ++i) out += "]}";
  return out;
}

class DeepShape : public ::testing::TestWithParam<std::size_t> {};

TEST_P(DeepShape, DecodesAndEncodesWithoutRecursion) {
  const std::size_t depth = GetParam();
  Collider c = decodeShape(nested(depth, R"({"type": "sphere", "params": [1, 2, 3, 4]})"));
  std::size_t levels = 0;
  const Collider* node = &c;
  while (node->type == ShapeType::Bvh) {
    ASSERT_EQ(node->children.size(), 1u);
    node = &node->children[0];
    ++levels;
  }
  EXPECT_EQ(levels, depth);
  EXPECT_EQ(node->asSphere().radius, 4.0f);
  // Encoding is iterative too, and decodes back to the same tree.
  const std::string text = encodeShape(c);
  EXPECT_EQ(
      text.size(),
      depth * std::string(
                  R"({"type": "bvh", "params": [], "world": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], "children": []})")
                  .size() +
          std::string(
              R"({"type": "sphere", "params": [1, 2, 3, 4], "world": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]})")
              .size());
  Collider back = decodeShape(text);
  EXPECT_TRUE(sameFloats(c, back));
  dismantle(std::move(back));
  dismantle(std::move(c));
}

TEST_P(DeepShape, ErrorAtTheBottomNamesTheFullPointer) {
  const std::size_t depth = GetParam();
  const std::string e = errorOf([](const std::string& t) { return decodeShape(t); },
                                nested(depth, R"({"type": "sphere", "params": [1, 2, 3, -4]})"));
  std::string pointer;
  for (std::size_t i = 0; i < depth; ++i) pointer += "/children/0";
  EXPECT_EQ(e, pointer + "/params/3: expected a radius >= 0, got -4");
}

TEST_P(DeepShape, CaseParserTakesTheSameDepth) {
  const std::size_t depth = GetParam();
  fw::cases::Case c = fw::cases::parseCase(R"({"a": )" + nested(depth, R"({"type": "point", "params": [0, 0, 0]})") +
                                           R"(, "b": {"type": "point", "params": [0, 0, 0]}})");
  EXPECT_EQ(c.b.type, ShapeType::Point);
  const std::string e =
      errorOf([](const std::string& t) { return fw::cases::parseCase(t); },
              R"({"a": {"type": "point", "params": [0, 0, 0]}, "b": )" + nested(depth, R"({"type": "cube"})") + "}");
  EXPECT_EQ(
      e.size(),
      std::string("/b").size() + depth * std::string("/children/0").size() +
          std::string("/type: expected one of Point, Sphere, AABB, OBB, Capsule, BVH, Hull, Cylinder, got \"cube\"")
              .size());
  dismantle(std::move(c.a));
}

INSTANTIATE_TEST_SUITE_P(Levels, DeepShape, ::testing::Values(std::size_t{10'000}, std::size_t{100'000}));

}  // namespace

namespace {

/// Largest |number| of params and world entries, and the deepest level, of a tree (iteratively).
std::pair<double, std::size_t> extent(const Collider& root) {
  double largest = 0.0;
  std::size_t deepest = 0;
  std::vector<std::pair<const Collider*, std::size_t>> todo{{&root, 0}};
  while (!todo.empty()) {
    const auto [c, depth] = todo.back();
    todo.pop_back();
    deepest = std::max(deepest, depth);
    for (int i = 0; i < fw::collision::paramCount(c->type); ++i)
      largest = std::max(largest, std::abs(double(c->params[static_cast<std::size_t>(i)])));
    for (int i = 0; i < 16; ++i) largest = std::max(largest, std::abs(double(c->world[i / 4][i % 4])));
    for (const Collider& child : c->children) todo.push_back({&child, depth + 1});
  }
  return {largest, deepest};
}

TEST(ExtremeFamilies, ReachTheFloatLimitAndThousandsOfLevelsWithValidInput) {
  const int standard = static_cast<int>(fw::cases::familyNames().size());
  fw::cases::RandomSource draw(2024);
  double largest = 0.0;
  std::size_t deepest = 0, over1e37 = 0;
  for (int i = 0; i < 200; ++i) {
    const fw::cases::Case huge = fw::cases::generateCase(draw, standard);
    EXPECT_EQ(huge.family, "huge_magnitudes");
    fw::collision::validate(huge.a);  // every number a finite float, every matrix affine
    fw::collision::validate(huge.b);
    const double m = std::max(extent(huge.a).first, extent(huge.b).first);
    largest = std::max(largest, m);
    over1e37 += m > 1e37;
  }
  for (int i = 0; i < 20; ++i) {
    fw::cases::Case deep = fw::cases::generateCase(draw, standard + 1);
    EXPECT_EQ(deep.family, "deep_nesting");
    deepest = std::max({deepest, extent(deep.a).second, extent(deep.b).second});
    // The codec writes and reads them back (any depth).
    const fw::cases::Case back = fw::cases::parseCase(fw::cases::formatCase(deep));
    EXPECT_TRUE(sameFloats(back.a, deep.a) && sameFloats(back.b, deep.b));
  }
  EXPECT_GT(largest, 1e38);
  EXPECT_LE(largest, static_cast<double>(std::numeric_limits<float>::max()));
  EXPECT_GT(over1e37, 20u);
  EXPECT_GE(deepest, 2000u);
}

}  // namespace
