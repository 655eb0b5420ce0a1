// Random mixed-shape scenes and rays (deterministic per seed, drawn through fw::cases::RandomSource).
#include "fw/cases/random_scene.hpp"

#include "fw/cases/cases.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace fw::cases {

using fw::collision::Collider;
using fw::collision::Ray;

namespace {

// The scene draws: uniform doubles with 53 random bits (RandomSource::Resolution::Bits53), so that the
// scenes are the same as when this generator had its own engine.
// Note: several draws in one expression sit in a braced list (evaluated left to right) or in
// statements of their own: the order of a call's arguments is left open by C++, and GCC and clang
// differ, so plain (...) would give the release and the clang fuzz builds different scenes.
glm::vec3 inCube(RandomSource& d, double half) {
  return glm::vec3{static_cast<float>(d.uniform(-half, half)), static_cast<float>(d.uniform(-half, half)),
                   static_cast<float>(d.uniform(-half, half))};
}

glm::vec3 unitVector(RandomSource& d) {
  glm::dvec3 v{d.normal(), d.normal(), d.normal()};
  const double l = glm::length(v);
  return l > 0.0 ? glm::vec3(v / l) : glm::vec3(0, 0, 1);
}

glm::mat4 rotation(RandomSource& d) {
  const glm::quat q = glm::normalize(glm::quat{static_cast<float>(d.normal()), static_cast<float>(d.normal()),
                                               static_cast<float>(d.normal()), static_cast<float>(d.normal())});
  return glm::mat4_cast(q);
}

/// A placement: translation, rotation and scale, sometimes sheared (R1 * S * R2), sometimes flat.
glm::mat4 placement(RandomSource& rng, glm::vec3 at, bool allowShear) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), at) * rotation(rng);
  const glm::vec3 scale{static_cast<float>(rng.uniform(0.5, 2.0)), static_cast<float>(rng.uniform(0.5, 2.0)),
                        static_cast<float>(rng.uniform(0.5, 2.0))};
  if (rng.chance(0.6)) m = m * glm::scale(glm::mat4(1.0f), scale);
  if (allowShear && rng.chance(0.3)) m = m * rotation(rng);  // S between two rotations: shear
  return m;
}

Collider leafShape(RandomSource& rng, double size, const glm::mat4& world, bool allowBvh, int depth) {
  const float s = static_cast<float>(size);
  const double pick = rng.unit();
  const glm::vec3 offset = inCube(rng, 0.2 * size);
  if (pick < 0.05) return Collider::point(offset, world);
  if (pick < 0.25) return Collider::sphere(offset, s * static_cast<float>(rng.uniform(0.3, 1.0)), world);
  if (pick < 0.60) {
    glm::vec3 half{s * static_cast<float>(rng.uniform(0.2, 1.0)), s * static_cast<float>(rng.uniform(0.2, 1.0)),
                   s * static_cast<float>(rng.uniform(0.2, 1.0))};
    if (rng.chance(0.08)) half[static_cast<int>(rng.uniform(0, 2.999))] = 0.0f;  // flat box
    return pick < 0.38 ? Collider::aabb(offset - half, offset + half, world)
                       : Collider::obb(offset - half, offset + half, world);
  }
  if (pick < 0.85 || !allowBvh || depth > 1) {
    const glm::vec3 dir = unitVector(rng);
    const glm::vec3 axis = dir * (s * static_cast<float>(rng.uniform(0.1, 1.0)));
    return Collider::capsule(offset - axis, offset + axis, s * static_cast<float>(rng.uniform(0.1, 0.5)), world);
  }
  std::vector<Collider> children;
  const int n = static_cast<int>(rng.uniform(0, 3.999));  // 0 .. 3 children: an empty bvh now and then
  for (int i = 0; i < n + 1 - (rng.chance(0.1) ? 1 : 0); ++i) {
    const glm::mat4 local = placement(rng, inCube(rng, 0.6 * size), true);
    children.push_back(leafShape(rng, size * 0.5, local, true, depth + 1));
  }
  return Collider::bvh(std::move(children), world);
}

}  // namespace

std::vector<Collider> randomScene(std::size_t count, std::uint64_t seed) {
  RandomSource rng(seed * 0x9E3779B97F4A7C15ull + 1, RandomSource::Resolution::Bits53);
  // About 0.5 m objects; 4 m^3 of room per object gives a couple of neighbours each.
  const double half = 0.5 * std::cbrt(static_cast<double>(std::max<std::size_t>(count, 1)) * 4.0);
  std::vector<Collider> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    double size = 0.5 * std::exp(0.4 * rng.normal());
    if (rng.chance(0.002))
      size *= 10.0;
    else if (rng.chance(0.02))
      size *= 1e-3;
    if (!out.empty() && rng.chance(0.03)) {
      // A face-touching twin: an axis-aligned box and the same box shifted by its own width.
      const glm::vec3 at = inCube(rng, half);
      const glm::vec3 extent(static_cast<float>(size), static_cast<float>(size * 0.7), static_cast<float>(size * 1.3));
      out.push_back(Collider::aabb(-extent * 0.5f, extent * 0.5f, glm::translate(glm::mat4(1.0f), at)));
      if (++i == count) break;
      const glm::vec3 next = at + glm::vec3(extent.x, 0.0f, 0.0f);
      out.push_back(Collider::aabb(-extent * 0.5f, extent * 0.5f, glm::translate(glm::mat4(1.0f), next)));
      continue;
    }
    out.push_back(leafShape(rng, size, placement(rng, inCube(rng, half), true), true, 0));
  }
  return out;
}

std::vector<Ray> randomRays(std::size_t count, std::uint64_t seed, std::span<const Collider> objects) {
  RandomSource rng(seed * 0xD1B54A32D192ED03ull + 7, RandomSource::Resolution::Bits53);
  fw::collision::Aabb box = fw::collision::Aabb::empty();
  for (const Collider& c : objects) box = box.unite(fw::collision::worldBounds(c));
  if (box.isEmpty()) box = {glm::vec3(-1.0f), glm::vec3(1.0f)};
  const glm::vec3 centre = (box.min + box.max) * 0.5f;
  const glm::vec3 half = (box.max - box.min) * 0.55f + 1e-3f;
  const double diagonal = 2.0 * glm::length(glm::dvec3(half));
  std::vector<Ray> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    Ray ray;
    const double kind = rng.unit();
    const auto objectCentre = [&] {
      const Collider& c =
          objects[static_cast<std::size_t>(rng.unit() * static_cast<double>(objects.size())) % objects.size()];
      const fw::collision::Aabb b = fw::collision::worldBounds(c);
      return b.isEmpty() ? centre : (b.min + b.max) * 0.5f;
    };
    ray.origin = centre + glm::vec3{static_cast<float>(rng.uniform(-1, 1) * half.x),
                                    static_cast<float>(rng.uniform(-1, 1) * half.y),
                                    static_cast<float>(rng.uniform(-1, 1) * half.z)};
    if (!objects.empty() && kind < 0.2) ray.origin = objectCentre();
    glm::vec3 dir = unitVector(rng);
    if (!objects.empty() && kind >= 0.5 && kind < 0.55) {
      // Grazing: aimed exactly at a corner of an object's world bounds.
      const fw::collision::Aabb b = fw::collision::worldBounds(
          objects[static_cast<std::size_t>(rng.unit() * static_cast<double>(objects.size())) % objects.size()]);
      if (!b.isEmpty()) {
        const glm::vec3 corner{rng.chance(0.5) ? b.min.x : b.max.x, rng.chance(0.5) ? b.min.y : b.max.y,
                               rng.chance(0.5) ? b.min.z : b.max.z};
        if (glm::length(corner - ray.origin) > 0.0f) dir = glm::normalize(corner - ray.origin);
      }
    }
    if (!objects.empty() && kind >= 0.2 && kind < 0.5) {
      const glm::vec3 to = objectCentre() - ray.origin;
      if (glm::length(to) > 0.0f) dir = glm::normalize(to);
    }
    const float length = static_cast<float>(std::exp(rng.uniform(std::log(0.1), std::log(10.0))));
    ray.dir = dir * length;
    ray.tmax = static_cast<float>(diagonal * rng.uniform(0.1, 1.0) / length);
    out.push_back(ray);
  }
  return out;
}

}  // namespace fw::cases
