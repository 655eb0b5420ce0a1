// The cylinder families of the case generator (fw/cases/cases.hpp, cylinderFamilyNames).
//
// Every draw is its own statement, as in cases.cpp (the evaluation order of a call's arguments is
// left open by C++, and GCC and clang differ).
#include "draws.hpp"

#include "fw/collision/pair_tests.hpp"
#include "fw/collision/placed.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace fw::cases {

using fw::collision::Collider;
using fw::collision::ShapeType;

const std::vector<std::string>& cylinderFamilyNames() {
  static const std::vector<std::string> kNames = {"cylinder_random", "cylinder_caps", "cylinder_rims",
                                                  "cylinder_sides",  "cylinder_deep", "cylinder_grazing"};
  return kNames;
}

namespace detail {
namespace {

enum CylinderFamily { kCylRandom, kCylCaps, kCylRims, kCylSides, kCylDeep, kCylGrazing };

constexpr double kPi = 3.14159265358979;

/// A cylinder of radius r along z from 0 to h (its bottom cap on z = 0).
Collider uprightCylinder(float r, float h) { return Collider::cylinder({0, 0, 0}, {0, 0, h}, r); }

/// A random cylinder centred near the origin, size ~ `size`, any axis.
Collider randomCylinder(RandomSource& d, float size) {
  const glm::vec3 c = uniform3(d, -0.2, 0.2, size);
  const glm::vec3 dir = randomUnit(d);
  const auto half = static_cast<float>(d.uniform(0.05, 1.0) * size);
  const auto r = static_cast<float>(d.uniform(0.1, 0.8) * size);
  return Collider::cylinder(c - dir * half, c + dir * half, r);
}

/// A random leaf of any type but bvh (cylinders included), under a random (sheared) linear part.
Collider anyShape(RandomSource& d, float size) {
  const bool cylinder = d.chance(0.4);
  Collider c = cylinder ? randomCylinder(d, size) : randomLeaf(d, randomLeafType(d), size);
  return withWorld(std::move(c), randomLinear(d, true));
}

/// The gap of a touching family: -1e-2 .. 1e-2 of `size`, or 0.
double touchingGap(RandomSource& d, double size) {
  const double gaps[] = {-1e-2, -1e-3, 0.0, 1e-3, 1e-2};
  return gaps[d.index(5)] * size;
}

/// One random rigid motion (the last step of the touching families).
glm::mat4 rigidMotion(RandomSource& d) {
  const glm::vec3 t = uniform3(d, -10, 10);
  return glm::translate(glm::mat4(1.0f), t) * randomRotation(d);
}

/// cylinder_caps: a cylinder standing on its cap on a box's top face (z = 0) or on another
/// cylinder's cap, tilted by 1e-6 .. 1e-2 rad, at a gap.
void capsPair(RandomSource& d, Case& out) {
  const auto size = static_cast<float>(d.uniform(0.5, 2.0));
  const auto r = static_cast<float>(d.uniform(0.2, 1.0) * size);
  const auto h = static_cast<float>(d.uniform(0.2, 1.5) * size);
  const double gap = touchingGap(d, size);
  const double tilt = std::pow(10.0, d.uniform(-6, -2));
  const glm::vec3 axis = glm::normalize(uniform3(d, -1, 1) * glm::vec3(1, 1, 0) + glm::vec3(1e-3f, 2e-3f, 0.0f));
  const glm::vec3 shift = uniform3(d, -0.3, 0.3, size);
  const glm::mat4 at = glm::translate(glm::mat4(1.0f), glm::vec3(shift.x, shift.y, static_cast<float>(gap)));
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), static_cast<float>(tilt), axis);
  Collider base;
  if (d.chance(0.5)) {
    const glm::vec3 e = uniform3(d, 0.5, 1.5, size);
    base = Collider::obb(glm::vec3(-e.x, -e.y, -e.z), glm::vec3(e.x, e.y, 0.0f));
  } else {
    const auto rb = static_cast<float>(d.uniform(0.3, 1.2) * size);
    base = Collider::cylinder({0, 0, -h}, {0, 0, 0}, rb);
  }
  const glm::mat4 motion = rigidMotion(d);
  out.a = withWorld(std::move(base), motion);
  out.b = withWorld(uprightCylinder(r, h), motion * at * turn);
}

/// cylinder_rims: a cylinder tipped over by 0.2 .. 1.3 rad so that its rim's lowest point rests on a
/// box's top face or edge, or on a wedge hull's ridge, at a gap.
void rimsPair(RandomSource& d, Case& out) {
  const auto size = static_cast<float>(d.uniform(0.5, 2.0));
  const auto r = static_cast<float>(d.uniform(0.2, 1.0) * size);
  const auto h = static_cast<float>(d.uniform(0.2, 1.5) * size);
  const double gap = touchingGap(d, size);
  const double tip = d.uniform(0.2, 1.3);
  const double spin = d.uniform(0.0, 2.0 * kPi);
  const bool onEdge = d.chance(0.5);
  // Tipped about x by `tip`: the rim point (0, -r, 0) is the lowest, at z = -r sin(tip).
  const glm::mat4 tipped = glm::rotate(glm::mat4(1.0f), static_cast<float>(tip), glm::vec3(1, 0, 0));
  const float drop = r * static_cast<float>(std::sin(tip));
  const float rimY = -r * static_cast<float>(std::cos(tip));
  const glm::mat4 lift = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -rimY, drop + static_cast<float>(gap)));
  Collider base;
  const glm::vec3 e = uniform3(d, 0.5, 1.5, size);
  if (onEdge) {  // the box's top edge along x at y = 0, z = 0: the box lies at y <= 0
    base = Collider::obb(glm::vec3(-e.x, -2.0f * e.y, -e.z), glm::vec3(e.x, 0.0f, 0.0f));
  } else {
    base = Collider::obb(glm::vec3(-e.x, -e.y, -e.z), glm::vec3(e.x, e.y, 0.0f));
  }
  const glm::mat4 turn = glm::rotate(glm::mat4(1.0f), static_cast<float>(spin), glm::vec3(0, 0, 1));
  const glm::mat4 motion = rigidMotion(d);
  out.a = withWorld(std::move(base), motion);
  out.b = withWorld(uprightCylinder(r, h), motion * (onEdge ? glm::mat4(1.0f) : turn) * lift * tipped);
}

/// cylinder_sides: two cylinders, or a cylinder and a capsule, lying side by side with nearly
/// parallel axes (turned by 0 .. 1e-2 rad), at a gap.
void sidesPair(RandomSource& d, Case& out) {
  const auto size = static_cast<float>(d.uniform(0.5, 2.0));
  const auto ra = static_cast<float>(d.uniform(0.2, 1.0) * size);
  const auto rb = static_cast<float>(d.uniform(0.2, 1.0) * size);
  const auto la = static_cast<float>(d.uniform(0.5, 2.0) * size);
  const auto lb = static_cast<float>(d.uniform(0.5, 2.0) * size);
  const double gap = touchingGap(d, size);
  const double turn = d.chance(0.3) ? 0.0 : std::pow(10.0, d.uniform(-6, -2));
  const float slide = static_cast<float>(d.uniform(-0.5, 0.5)) * la;
  const Collider a = Collider::cylinder({-la, 0, 0}, {la, 0, 0}, ra);
  const glm::mat4 at = glm::translate(glm::mat4(1.0f), glm::vec3(slide, 0.0f, ra + rb + static_cast<float>(gap)));
  const glm::mat4 turned = glm::rotate(glm::mat4(1.0f), static_cast<float>(turn), glm::vec3(0, 0, 1));
  Collider b =
      d.chance(0.5) ? Collider::cylinder({-lb, 0, 0}, {lb, 0, 0}, rb) : Collider::capsule({-lb, 0, 0}, {lb, 0, 0}, rb);
  const glm::mat4 motion = rigidMotion(d);
  out.a = withWorld(a, motion);
  out.b = withWorld(std::move(b), motion * at * turned);
}

/// The point of the world form lowest along u (its core's support along -u, moved by the radius).
glm::dvec3 lowest(const Collider& c, const glm::dvec3& u) {
  const fw::collision::PlacedCollider placed = fw::collision::PlacedCollider::place(c);
  const fw::collision::ConvexHull h = std::visit([](const auto& f) { return fw::collision::toHull(f); }, placed.form());
  return fw::collision::coreSupport(h, -u) - h.radius * u;
}

/// cylinder_grazing: b moved to graze a random (sheared) cylinder.
void grazingPair(RandomSource& d, Case& out) {
  out.a = withWorld(randomCylinder(d, 1.0f), randomLinear(d, true));
  out.b = anyShape(d, static_cast<float>(d.uniform(0.3, 1.5)));
  graze(d, out);
}

}  // namespace

void graze(RandomSource& d, Case& out) {
  const glm::dvec3 u(randomUnit(d));
  const double gaps[] = {-1e-4, -1e-6, 0.0, 1e-6, 1e-4};
  const double gap = gaps[d.index(5)];
  const glm::dvec3 highA = lowest(out.a, -u), lowB = lowest(out.b, u);
  out.b.world[3] += glm::vec4(glm::vec3(highA - lowB + gap * u), 0.0f);
}

Case generateCylinder(RandomSource& d, int k) {
  Case out;
  out.family = cylinderFamilyNames().at(static_cast<std::size_t>(k));
  switch (k) {
    case kCylCaps: capsPair(d, out); break;
    case kCylRims: rimsPair(d, out); break;
    case kCylSides: sidesPair(d, out); break;
    case kCylDeep: {
      out.a = withWorld(randomCylinder(d, 3.0f), randomLinear(d, true));
      out.b = anyShape(d, static_cast<float>(d.uniform(0.1, 2.5)));
      place(d, out.a, out.b, 0.0, 0.3);
      break;
    }
    case kCylGrazing: grazingPair(d, out); break;
    case kCylRandom:
    default: {
      out.a = withWorld(randomCylinder(d, 1.0f), randomLinear(d, true));
      out.b = anyShape(d, static_cast<float>(d.uniform(0.3, 2.0)));
      place(d, out.a, out.b, 0.0, 0.9);
      break;
    }
  }
  if (d.chance(0.5)) std::swap(out.a, out.b);
  return out;
}

}  // namespace detail
}  // namespace fw::cases
