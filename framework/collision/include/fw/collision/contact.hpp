// Contacts: how deep two colliders overlap and along which direction, or how far apart they are,
// with a witness point on each (docs/collision.md, "Contacts").
//
// Every robust leaf is a zonotope core (a point, a segment or a parallelepiped) swept by a ball, so
// one method serves every pair: the distance of the cores (closed form for points and segments,
// GJK otherwise); when the cores meet, the separating-axis test over every cross product of two
// core generators (the facet normals of the cores' Minkowski difference) gives the least overlap
// and its axis; the witness points come from the closest points of the pair pushed just apart
// along that axis. A bvh answers with its deepest colliding leaf pair, else its nearest one.
#pragma once

#include "fw/collision/collider.hpp"
#include "fw/collision/placed.hpp"

#include <glm/glm.hpp>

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

}  // namespace fw::collision
