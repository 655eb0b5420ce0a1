// Contacts: how deep two colliders overlap and along which direction, or how far apart they are,
// with a witness point on each (docs/collision.md, "Contacts").
//
// Every robust leaf is a zonotope core (a point, a segment or a parallelepiped) swept by a ball, so
// one method serves every pair: the distance of the cores (closed form for points and segments,
// GJK otherwise); when the cores meet, the separating-axis test over every cross product of two
// core generators (the facet normals of the cores' Minkowski difference) gives the least overlap
// and its axis; the witness points come from the closest points of the pair pushed just apart
// along that axis. Box-box and capsule-box pairs take closed forms first: the same axes, then the
// feature pair of the least-overlap axis, or certified clamps (src/contact_box.cpp). A bvh answers
// with its deepest colliding leaf pair, else its nearest one.
// contactManifold adds the clipped face-to-face region of two boxes (src/contact_manifold.cpp);
// penetrationManifold answers it for overlapping pairs only.
#pragma once

#include "fw/collision/collider.hpp"
#include "fw/collision/placed.hpp"

#include <glm/glm.hpp>

#include <array>
#include <cstdint>
#include <optional>

namespace fw::collision {

/// The contact of two colliders a and b.
struct Contact {
  bool overlap = false;    ///< the verdict: exactly collidesWith(a, b, Algorithm::Robust)
  double depth = 0.0;      ///< overlap only: how far b must move along `normal` to touch a only (>= 0)
  double distance = 0.0;   ///< separated only: the gap between the sets (>= 0; +inf for an empty bvh)
  glm::dvec3 normal{0.0};  ///< unit, from a to b: overlap: the direction to move b out of a; else pointB - pointA
  glm::dvec3 pointA{0.0};  ///< on a's surface: overlap: a's point deepest in b; else a's point nearest b
  glm::dvec3 pointB{0.0};  ///< on b's surface: overlap: b's point deepest in a; else b's point nearest a

  /// The signed separation: distance when separated, -depth when overlapping.
  [[nodiscard]] double separation() const { return overlap ? -depth : distance; }
};

/// The contact of (b, a) given that of (a, b): the normal reversed, the points swapped.
[[nodiscard]] Contact mirrored(const Contact& c);

/// The checked door: validates both (fw::Error as validate()) and places each by its own matrix.
/// Symmetric: contact(b, a) == mirrored(contact(a, b)), bit for bit.
[[nodiscard]] Contact contact(const Collider& a, const Collider& b);
/// The contact of two placed colliders (a bvh: its deepest colliding leaf pair, else its nearest).
[[nodiscard]] Contact contact(const PlacedCollider& a, const PlacedCollider& b);
/// The contact of two world forms (non-bvh leaves).
[[nodiscard]] Contact contact(const PlacedCollider::Form& a, const PlacedCollider::Form& b);

/// The contact of two placed colliders when they overlap (contact(a, b), bit for bit), nullopt when
/// they are apart: two boxes then skip the distance and closest points (their verdict stops at the
/// first separating axis). What a rigid-body solver asks, and all a box-box manifold detector answers.
[[nodiscard]] std::optional<Contact> penetration(const PlacedCollider& a, const PlacedCollider& b);

/// One point of a contact manifold.
struct ManifoldPoint {
  glm::dvec3 pointA{0.0};     ///< on a's surface
  glm::dvec3 pointB{0.0};     ///< on b's surface; pointA - pointB = depth * the manifold's normal
  double depth = 0.0;         ///< the overlap along the normal at this point (>= 0)
  std::uint32_t feature = 0;  ///< which features made it (docs/collision.md, "Manifolds"): stable while they touch
};

/// The contact and, for two boxes touching face to face, the points of their contact region.
struct Manifold {
  Contact contact;                      ///< as contact(a, b)
  std::array<ManifoldPoint, 4> points;  ///< the first `count` are used
  int count = 0;                        ///< 0 when separated; 1 (the contact's witnesses) unless a box face is met
};

/// The manifold of two placed colliders: for two boxes (aabb, obb, sheared too) whose normal is a
/// face normal of one of them, b's or a's incident face clipped to that reference face (up to 4
/// points kept: the deepest, then the farthest apart); otherwise (other shapes, edge contacts, a
/// bvh) the contact's one witness pair.
[[nodiscard]] Manifold contactManifold(const PlacedCollider& a, const PlacedCollider& b);

/// The manifold of two placed colliders when they overlap (contactManifold(a, b), bit for bit),
/// nullopt when they are apart: two boxes then stop at their verdict's first separating axis (no
/// distance, no closest points). What a rigid-body solver asks, and what Bullet's box-box detector answers.
[[nodiscard]] std::optional<Manifold> penetrationManifold(const PlacedCollider& a, const PlacedCollider& b);

}  // namespace fw::collision
