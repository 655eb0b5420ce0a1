// The params layout table, and Collider's factories and typed views over it (shape_layout.hpp).
#include "fw/collision/shape_layout.hpp"

#include "fw/base/error.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <initializer_list>
#include <string>

namespace fw::collision {

namespace {

constexpr std::array<ShapeLayout, kShapeTypeCount> kLayouts = {{
    {ShapeType::Point, "point", "Point", 3, "[x,y,z]", -1, false},
    {ShapeType::Sphere, "sphere", "Sphere", 4, "[x,y,z,r]", param::kSphereRadius, false},
    {ShapeType::Aabb, "aabb", "AABB", 6, "[xmin,ymin,zmin,xmax,ymax,zmax]", -1, true},
    {ShapeType::Obb, "obb", "OBB", 6, "[xmin,ymin,zmin,xmax,ymax,zmax]", -1, true},
    {ShapeType::Capsule, "capsule", "Capsule", 7, "[x1,y1,z1,x2,y2,z2,r]", param::kCapsuleRadius, false},
    {ShapeType::Bvh, "bvh", "BVH", 0, "", -1, false},
    {ShapeType::Hull, "hull", "Hull", 0, "", -1, false},
    {ShapeType::Cylinder, "cylinder", "Cylinder", 7, "[x1,y1,z1,x2,y2,z2,r]", param::kCylinderRadius, false},
}};

Collider make(ShapeType type, std::initializer_list<float> params, const glm::mat4& world) {
  Collider c;
  c.type = type;
  std::copy(params.begin(), params.end(), c.params.begin());
  c.world = world;
  return c;
}

void requireType(const Collider& c, ShapeType type) {
  if (c.type != type) {
    throw fw::Error("collider is a " + std::string(shapeTypeName(c.type)) + ", not a " +
                    std::string(shapeTypeName(type)));
  }
}

glm::vec3 vec(const Collider& c, int at) { return {c.params[at], c.params[at + 1], c.params[at + 2]}; }

}  // namespace

const ShapeLayout& shapeLayout(ShapeType type) { return kLayouts[static_cast<std::size_t>(type)]; }

std::string_view shapeTypeName(ShapeType type) { return shapeLayout(type).name; }

std::optional<ShapeType> parseShapeType(std::string_view name) {
  std::string lower(name);
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower == "oobb") return ShapeType::Obb;  // the course's CLD_OOBB
  for (const ShapeLayout& l : kLayouts) {
    if (l.name == lower) return l.type;
  }
  return std::nullopt;
}

int paramCount(ShapeType type) { return shapeLayout(type).count; }

Collider Collider::point(glm::vec3 p, const glm::mat4& world) { return make(ShapeType::Point, {p.x, p.y, p.z}, world); }
Collider Collider::sphere(glm::vec3 c, float r, const glm::mat4& world) {
  return make(ShapeType::Sphere, {c.x, c.y, c.z, r}, world);
}
Collider Collider::aabb(glm::vec3 lo, glm::vec3 hi, const glm::mat4& world) {
  return make(ShapeType::Aabb, {lo.x, lo.y, lo.z, hi.x, hi.y, hi.z}, world);
}
Collider Collider::obb(glm::vec3 lo, glm::vec3 hi, const glm::mat4& world) {
  return make(ShapeType::Obb, {lo.x, lo.y, lo.z, hi.x, hi.y, hi.z}, world);
}
Collider Collider::capsule(glm::vec3 p1, glm::vec3 p2, float r, const glm::mat4& world) {
  return make(ShapeType::Capsule, {p1.x, p1.y, p1.z, p2.x, p2.y, p2.z, r}, world);
}
Collider Collider::cylinder(glm::vec3 p1, glm::vec3 p2, float r, const glm::mat4& world) {
  return make(ShapeType::Cylinder, {p1.x, p1.y, p1.z, p2.x, p2.y, p2.z, r}, world);
}
Collider Collider::bvh(std::vector<Collider> children, const glm::mat4& world) {
  Collider c = make(ShapeType::Bvh, {}, world);
  c.children = std::move(children);
  return c;
}

Collider Collider::convexHull(std::span<const glm::vec3> points, const glm::mat4& world) {
  Collider c = make(ShapeType::Hull, {}, world);
  c.hull = std::make_shared<const HullShape>(buildHull(points));
  return c;
}

Point Collider::asPoint() const {
  requireType(*this, ShapeType::Point);
  return {vec(*this, param::kPoint)};
}
Sphere Collider::asSphere() const {
  requireType(*this, ShapeType::Sphere);
  return {vec(*this, param::kSphereCentre), params[param::kSphereRadius]};
}
Aabb Collider::asAabb() const {
  requireType(*this, ShapeType::Aabb);
  return {vec(*this, param::kBoxMin), vec(*this, param::kBoxMax)};
}
Obb Collider::asObb() const {
  requireType(*this, ShapeType::Obb);
  return {vec(*this, param::kBoxMin), vec(*this, param::kBoxMax)};
}
Capsule Collider::asCapsule() const {
  requireType(*this, ShapeType::Capsule);
  return {vec(*this, param::kCapsuleP1), vec(*this, param::kCapsuleP2), params[param::kCapsuleRadius]};
}

}  // namespace fw::collision

namespace fw::collision {

Cylinder Collider::asCylinder() const {
  requireType(*this, ShapeType::Cylinder);
  return {vec(*this, param::kCylinderP1), vec(*this, param::kCylinderP2), params[param::kCylinderRadius]};
}

const HullShape& Collider::asHull() const {
  requireType(*this, ShapeType::Hull);
  if (!hull) throw fw::Error("hull collider: it has no hull (make it with Collider::convexHull)");
  return *hull;
}

}  // namespace fw::collision
